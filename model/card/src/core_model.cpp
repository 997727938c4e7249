// core_model.cpp -- the governed core fed by load words (see core_model.hpp).
#include "decas/card/core_model.hpp"

#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/setup.hpp"

namespace decas::card {

// ---------------------------------------------------------------- FrameBuffer

FrameBuffer::FrameBuffer(int words) : words_(words) {
    if (words < 2) throw std::invalid_argument("FrameBuffer: a frame has at least 2 words");
    reset();
}

void FrameBuffer::reset() {
    frame_.clear();
    filling_.clear();
    skip_ = pending_ = error_ = false;
}

bool FrameBuffer::clock(bool reset, bool valid, std::uint32_t data, bool last, bool take) {
    if (reset) {
        this->reset();
        return false;
    }
    const bool accept = valid && !pending_;
    const bool last_word = static_cast<int>(filling_.size()) == words_ - 1;
    bool complete = false;
    error_ = false;
    if (accept && skip_) {
        if (last) skip_ = false;  // the end of the rejected frame
    } else if (accept) {
        if (last != last_word) {  // marker early, or missing
            error_ = true;
            filling_.clear();
            skip_ = !last;
        } else if (last_word) {
            filling_.push_back(data);
            frame_ = std::move(filling_);
            filling_.clear();
            complete = true;
        } else {
            filling_.push_back(data);
        }
    }
    if (complete) pending_ = true;
    else if (take) pending_ = false;
    return complete;
}

// ---------------------------------------------------------------- image and profile words

namespace {

// Words [first, first + count) as a signed number of `bits` bits (low word first).
WideInt signed_field(const std::vector<std::uint32_t>& words, std::size_t first, int count, int bits) {
    std::vector<std::uint64_t> limbs(static_cast<std::size_t>((count + 1) / 2), 0);
    for (int w = 0; w < count; ++w) {
        limbs[static_cast<std::size_t>(w / 2)] |= static_cast<std::uint64_t>(words.at(first + static_cast<std::size_t>(w)))
                                                  << (32 * (w % 2));
    }
    return WideInt::from_words(limbs.data(), static_cast<int>(limbs.size())).wrapped(bits);
}

}  // namespace

std::unique_ptr<Cascade> exact_cascade_from_image(const std::vector<std::uint32_t>& image, const CoreConfig& core) {
    if (static_cast<int>(image.size()) != core.words_per_segment()) {
        throw std::invalid_argument("exact_cascade_from_image: " + std::to_string(image.size()) + " words, the core takes " +
                                    std::to_string(core.words_per_segment()));
    }
    ExactSetup setup;
    setup.degree = core.degree;
    setup.scale_degree = core.degree;
    setup.fraction_bits = core.frac_bits;
    setup.m = static_cast<int>((image[0] >> DECAS_HDR_M_LSB) & ((1U << DECAS_HDR_M_BITS) - 1));
    if (setup.m < kMinM || setup.m > core.m_max) {
        throw std::invalid_argument("exact_cascade_from_image: header m " + std::to_string(setup.m) + " outside " +
                                    std::to_string(kMinM) + " .. " + std::to_string(core.m_max));
    }
    std::size_t next = 1;
    for (int a = 0; a < core.axes; ++a) {
        setup.diffs.emplace_back();
        for (int t = 0; t <= core.degree; ++t) {
            const int words = core.words_of_register(t);
            const int bits = t == 0 ? core.x_width() : core.diff_width(t);
            setup.diffs.back().push_back(signed_field(image, next, words, bits));
            next += static_cast<std::size_t>(words);
        }
    }
    return make_exact_cascade(setup);
}

governor::SegmentProfile profile_from_words(const std::vector<std::uint32_t>& words, int axes) {
    if (words.size() != static_cast<std::size_t>(governor::kProfileWords)) {
        throw std::invalid_argument("profile_from_words: a profile has " + std::to_string(governor::kProfileWords) + " words");
    }
    const int vw = governor::GovernorConfig{axes}.feed_width();
    const std::uint64_t mask = vw >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << vw) - 1;
    const auto pair = [&](std::size_t i) { return (words[i] | (static_cast<std::uint64_t>(words[i + 1]) << 32)) & mask; };
    governor::SegmentProfile p;
    p.cruise = pair(0);
    p.exit = pair(2);
    p.accel = pair(4);
    p.decel_iteration = words[6];
    p.length = words[governor::kProfileLenWord] |
               (static_cast<std::uint64_t>(words[governor::kProfileLenWord + 1]) << 32);  // the governor takes its LW bits
    return p;
}

// ---------------------------------------------------------------- GovernedCoreModel

namespace {
governor::GovernorConfig governor_config(const CoreConfig& core, bool stop_ahead) {
    governor::GovernorConfig config;
    config.axes = core.axes;
    config.stop_ahead = stop_ahead;
    config.m_max = core.m_max;
    return config;
}
}  // namespace

GovernedCoreModel::GovernedCoreModel(const CoreConfig& core, Datapath datapath, bool stop_ahead)
    : core_(core), datapath_(datapath), stop_ahead_(stop_ahead), image_(2), profile_(governor::kProfileWords),
      governor_(governor_config(core, stop_ahead)) {
    core_.validate();
    if (core_.mode != Mode::Exact) throw std::invalid_argument("GovernedCoreModel: the governed core is exact mode only");
    image_ = FrameBuffer(core_.words_per_segment());
    reset();
}

void GovernedCoreModel::reset() {
    image_.reset();
    profile_.reset();
    governor_ = governor::Governor(governor_config(core_, stop_ahead_));
    active_.reset();
    finished_.reset();
    active_tag_ = 0;
    active_iteration_ = 0;
    gv_ld_errors_ = 0;
    out_ = GovernedCoreOutputs{};
    in_flight_ = false;
    age_ = 0;
    d1_copy_.assign(static_cast<std::size_t>(core_.axes), WideInt{});
    d1_next_ = d1_copy_;
}

bool GovernedCoreModel::velocity_rule_broken() const {
    if (!active_) return false;
    for (int a = 0; a < core_.axes; ++a) {
        if (!core_.exact_d1_within_velocity_rule(active_->exact_register(a, 1), active_->m())) return true;
    }
    return false;
}

// The governor's norm pipeline samples the D_1 registers with o_m_onehot's m: the active
// segment's, else the last finished one's, 0 after a reset or a rejected header.
// The serial core's norm sample is its D_1 copy, S+2 bits of it.
std::vector<std::int64_t> GovernedCoreModel::norm_inputs() const {
    std::vector<std::int64_t> x(static_cast<std::size_t>(core_.axes), 0);
    const Cascade* c = active_ ? active_.get() : finished_.get();
    if (c) {
        for (int a = 0; a < core_.axes; ++a) {
            const WideInt d1 = datapath_ == Datapath::Serial ? d1_copy_[static_cast<std::size_t>(a)].wrapped(core_.diff_width(1))
                                                             : c->exact_register(a, 1);
            x[static_cast<std::size_t>(a)] = governor::normalize_d1(d1, core_.degree * c->m() + core_.frac_bits);
        }
    }
    return x;
}

void GovernedCoreModel::set_d1_copy_from_active() {
    for (int a = 0; a < core_.axes; ++a) d1_copy_[static_cast<std::size_t>(a)] = active_->exact_register(a, 1);
}

bool GovernedCoreModel::iter_ready() const {
    if (datapath_ == Datapath::Parallel) return true;
    return active_ && !in_flight_ && !out_.fault && !velocity_rule_broken();
}

bool GovernedCoreModel::ce(const GovernedCoreInput& in) const {
    return !in.reset && governor_.fire(busy(), !in.enable || out_.fault, iter_ready());
}

void GovernedCoreModel::clock(const GovernedCoreInput& in) {
    if (in.reset) {
        reset();
        return;
    }
    const bool fire = ce(in);
    const bool was_busy = busy();
    const bool ready = iter_ready();
    const std::vector<std::int64_t> x = norm_inputs();

    // decas_core, exact mode: a velocity fault (found on the registers before the iteration)
    // halts it from this edge: no iteration, no activation.
    const bool velocity_fault = !out_.fault && velocity_rule_broken();
    const bool halted = out_.fault || velocity_fault;
    // decas_core performs the iteration at the edge of its fire. decas_serial_core starts it
    // there (a fire needs o_iter_ready: active, not halted, none in flight), writes D_1's chunk
    // c back (slot c (N+1) + 2) kSerialStagesAfterRead + c (N+1) + 2 edges later and registers
    // its results P - 1 edges after the start.
    bool iterate = false;
    if (datapath_ == Datapath::Parallel) {
        iterate = active_ && fire && !halted;
    } else if (in_flight_) {
        ++age_;
        const int regs = core_.degree + 1;
        const int slot = age_ - CoreConfig::kSerialStagesAfterRead;  // the slot written back at this edge
        if (core_.degree >= 2 && slot >= 0 && slot % regs == 2) {     // D_1 + D_2 into D_1
            for (std::size_t a = 0; a < d1_copy_.size(); ++a) d1_copy_[a] = d1_copy_[a].with_word_from(d1_next_[a], slot / regs);
        }
        iterate = age_ == core_.serial_clocks_per_iteration() - 1;
        if (iterate) in_flight_ = false;
    } else if (fire) {
        in_flight_ = true;
        age_ = 0;
        if (core_.degree >= 2) {
            for (int a = 0; a < core_.axes; ++a) {
                d1_next_[static_cast<std::size_t>(a)] =
                    (active_->exact_register(a, 1) + active_->exact_register(a, 2)).wrapped(core_.diff_width(1));
            }
        }
    }
    const bool last = active_ && active_iteration_ + 1 == active_->iterations();
    const bool activate = image_.pending() && (!active_ || (iterate && last)) && !halted;

    GovernedCoreOutputs next;
    next.tag = out_.tag;
    next.fault = out_.fault;
    next.fault_code = out_.fault_code;
    next.ld_errors = out_.ld_errors;
    if (image_.error() && next.ld_errors < (1 << DECAS_LD_ERROR_COUNT_BITS) - 1) ++next.ld_errors;
    if (profile_.error() && gv_ld_errors_ < (1 << DECAS_LD_ERROR_COUNT_BITS) - 1) ++gv_ld_errors_;
    if (velocity_fault) {
        next.fault = true;
        next.fault_code = DECAS_FAULT_VELOCITY;
    }
    if (iterate) {
        next.tick = true;
        next.tag = active_tag_;
        next.seg_last = last;
        const StepVector steps = active_->step();
        for (int a = 0; a < core_.axes; ++a) {
            if (steps[static_cast<std::size_t>(a)] != 0) next.step |= 1U << a;
            if (steps[static_cast<std::size_t>(a)] < 0) next.dir |= 1U << a;
        }
        ++active_iteration_;
        ++iterations_;
    }
    if (activate) {
        // The header rules: an image that breaks them is taken but not run.
        const std::uint32_t header = image_.frame()[0];
        const int m = static_cast<int>((header >> DECAS_HDR_M_LSB) & ((1U << DECAS_HDR_M_BITS) - 1));
        const int degree = static_cast<int>((header >> DECAS_HDR_DEGREE_LSB) & ((1U << DECAS_HDR_DEGREE_BITS) - 1));
        const bool bad_m = m < kMinM || m > core_.m_max;
        const bool bad_degree = degree < 1 || degree > core_.degree;
        if (bad_m || bad_degree) {
            if (!next.fault) {
                next.fault = true;
                next.fault_code = bad_m ? DECAS_FAULT_BAD_M : DECAS_FAULT_BAD_DEGREE;
            }
            active_.reset();
        } else {
            active_ = exact_cascade_from_image(image_.frame(), core_);
            active_tag_ = (header >> DECAS_HDR_TAG_LSB) & ((1U << DECAS_HDR_TAG_BITS) - 1);
            active_iteration_ = 0;
            set_d1_copy_from_active();
        }
        finished_.reset();
    } else if (iterate && last) {
        finished_ = std::move(active_);
    }

    // The governor (its hold: a low i_enable or the core's registered fault) and the profile port.
    governor_.clock(was_busy, activate, x, !in.enable || out_.fault, in.feed_hold, ready, in.ahead);
    const bool gv_take = activate && profile_.pending();
    if (profile_.clock(false, in.gv_valid, in.gv_data, in.gv_last, gv_take)) {
        governor_.push_profile(profile_from_words(profile_.frame(), core_.axes));
    }
    image_.clock(false, in.ld_valid, in.ld_data, in.ld_last, activate);
    out_ = next;
}

}  // namespace decas::card
