// lockstep.cpp -- the cycle-level interface reference, the lockstep driver and the random
// segments of the testbenches (see lockstep.hpp).
#include "lockstep.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <utility>

#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/test/random_segments.hpp"

namespace decas::tb {

void append_iterations(const SegmentSpec& spec, int scale_degree, int frac_bits, std::uint64_t segment,
                       std::uint32_t tag, std::deque<IterationExpectation>& out) {
    auto cascade = make_cascade(with_fraction_bits(spec.segment, frac_bits), Mode::Exact, spec.m, scale_degree);
    while (!cascade->done()) {
        IterationExpectation e;
        e.segment = segment;
        e.iteration = cascade->iteration();
        e.step = cascade->step();
        e.seg_last = cascade->done();
        e.tag = tag;
        out.push_back(e);
    }
}

std::string describe_segment(const SegmentSpec& spec) {
    std::ostringstream out;
    out << "degree " << spec.segment.degree() << ", "
        << (spec.segment.points.empty() ? 0 : spec.segment.points.front().size()) << " axes, m " << spec.m
        << ", " << spec.segment.fraction_bits << " fraction bits, points [";
    for (std::size_t k = 0; k < spec.segment.points.size(); ++k) {
        out << (k ? ", " : "") << "[";
        for (std::size_t a = 0; a < spec.segment.points[k].size(); ++a) {
            out << (a ? "," : "") << spec.segment.points[k][a];
        }
        out << "]";
    }
    out << "]";
    if (spec.segment.rational()) {
        out << ", weights [";
        for (std::size_t k = 0; k < spec.segment.weights.size(); ++k) out << (k ? ", " : "") << spec.segment.weights[k];
        out << "]";
    }
    if (spec.edit_image) out << ", image altered";
    return out.str();
}

// ---------------------------------------------------------------- InterfaceModel

namespace {

// A rational core's model cascade started from the registers of an image (docs/algorithm.md
// 7.5: V_0 .. V_N, then T_0 .. T_N per axis, each ceil(WR/32) words, sign-extended from WR bits).
std::unique_ptr<Cascade> rational_cascade_from_image(const std::vector<std::uint32_t>& image, const CoreConfig& core) {
    const int width = core.rational_register_width();
    const int words = CoreConfig::words_for(width);
    RationalSetup setup;
    setup.degree = core.degree;
    setup.scale_degree = core.degree;
    setup.m = static_cast<int>((image[0] >> DECAS_HDR_M_LSB) & ((1U << DECAS_HDR_M_BITS) - 1));
    setup.fraction_bits = core.frac_bits;
    setup.weight_bits = core.weight_bits;
    std::size_t next = 1;
    const auto read = [&] {
        std::vector<std::uint64_t> limbs(static_cast<std::size_t>((words + 1) / 2), 0);
        for (int w = 0; w < words; ++w, ++next) {
            limbs[static_cast<std::size_t>(w / 2)] |= static_cast<std::uint64_t>(image.at(next)) << (32 * (w % 2));
        }
        return WideInt::from_words(limbs.data(), static_cast<int>(limbs.size())).wrapped(width);
    };
    for (int t = 0; t <= core.degree; ++t) setup.v.push_back(read());
    for (int a = 0; a < core.axes; ++a) {
        setup.remainder.emplace_back();
        for (int t = 0; t <= core.degree; ++t) setup.remainder.back().push_back(read());
    }
    return make_rational_cascade(setup);
}

}  // namespace

InterfaceModel::InterfaceModel(const CoreParams& params, int fault_latency)
    : params_(params), config_(to_config(params)), words_per_segment_(config_.words_per_segment()),
      fault_latency_(fault_latency) {}

void InterfaceModel::push_job(std::shared_ptr<const Job> job) { loading_.push_back(std::move(job)); }

std::unique_ptr<InterfaceModel::Active> InterfaceModel::make_active(std::shared_ptr<const Job> job) const {
    auto active = std::make_unique<Active>();
    // Exact mode: the core's binary point is DEGREE * m + FRAC_BITS, so the model runs with
    // scale degree N and the points shifted up to the core's fraction bits (as the image is).
    // Rational mode likewise (the image is built so); an altered image is run from its registers.
    const bool exact = params_.mode == Mode::Exact || params_.mode == Mode::Rational;
    const Segment& segment = job->spec.segment;
    if (params_.mode == Mode::Rational && job->spec.edit_image) {
        active->cascade = rational_cascade_from_image(job->image, config_);
    } else {
        active->cascade = make_cascade(exact ? with_fraction_bits(segment, params_.frac_bits) : segment, params_.mode,
                                       job->spec.m, exact ? params_.degree : 0);
    }
    active->job = std::move(job);
    return active;
}

bool InterfaceModel::velocity_rule_broken() const {
    if (params_.mode != Mode::Exact || !active_) return false;
    const int axes = std::min(active_->cascade->axes(), params_.axes);
    for (int a = 0; a < axes; ++a) {
        if (!config_.exact_d1_within_velocity_rule(active_->cascade->exact_register(a, 1), active_->cascade->m())) {
            return true;
        }
    }
    return false;
}

// docs/algorithm.md 7.4, before the iteration, on the model's exact registers: V'_0 > 0 and
// -V'_0 <= T'_0 < 2 V'_0 on every axis (the core's axes beyond the segment's hold T = 0).
bool InterfaceModel::rational_test_fails() const {
    if (params_.mode != Mode::Rational || !active_) return false;
    const Cascade& cascade = *active_->cascade;
    const WideInt v0 = cascade.rational_weight(0) + cascade.rational_weight(1);
    if (v0.negative() || v0 == WideInt(0)) return true;
    for (int a = 0; a < params_.axes; ++a) {
        const WideInt t0 = cascade.rational_remainder(a, 0) + cascade.rational_remainder(a, 1);
        if ((t0 + v0).negative() || !(t0 - v0 - v0).negative()) return true;
    }
    return false;
}

// One accepted word of the load stream: the framing of decas_load_buffer (docs/rtl.md).
void InterfaceModel::accept_word(bool last_mark) {
    if (loading_.empty()) throw std::logic_error("InterfaceModel: a load word without a job");
    const std::shared_ptr<const Job> job = loading_.front();
    const bool last_word = words_received_ + 1 == words_per_segment_;
    if (skipping_) {
        if (last_mark) skipping_ = false;
    } else if (last_mark != last_word) {
        // marker early (a word missing) or absent (a word too many): the frame is rejected
        words_received_ = 0;
        skipping_ = !last_mark;
        frame_error_ = true;
        events_.frame_rejected = true;
    } else if (last_word) {
        words_received_ = 0;
        pending_ = true;
        pending_segment_ = make_active(job);
        events_.image_completed = true;
    } else {
        ++words_received_;
    }
    // The words of a frame belong to the job that sent them, whatever became of the frame.
    if (++front_words_ == job->image.size()) {
        loading_.pop_front();
        front_words_ = 0;
    }
}

const Expected& InterfaceModel::edge(const DutInputs& in) {
    events_ = EdgeEvents{};
    if (in.reset) {
        events_.reset_on_activation =
            pending_ && (active_ == nullptr ||
                         (in.ce && !out_.fault && active_->iteration + 1 == active_->cascade->iterations()));
        if (clear_jobs_on_reset_) loading_.clear();
        words_received_ = 0;
        skipping_ = false;
        front_words_ = 0;
        frame_error_ = false;
        pending_ = false;
        pending_segment_.reset();
        active_.reset();
        finished_.reset();
        out_ = Expected{};
        last_ = Where{};
        fault_pending_ = false;
        return out_;
    }
    const bool accept = in.ld_valid && !pending_;
    // A fault halts the core from the clock it is known: no iteration, no activation. The
    // velocity check looks at the registers before the iteration, which is then not performed.
    const bool velocity_fault = !out_.fault && !fault_pending_ && velocity_rule_broken();
    // The rational fault test likewise (docs/algorithm.md 7.4): checked before the iteration.
    const bool rational_fault = !out_.fault && !fault_pending_ && !velocity_fault && rational_test_fails();
    const bool halted = out_.fault || fault_pending_ || velocity_fault || rational_fault;
    const bool iterate = active_ != nullptr && in.ce && !halted;
    const bool last = active_ != nullptr && active_->iteration + 1 == active_->cascade->iterations();
    const bool activate = pending_ && (active_ == nullptr || (iterate && last)) && !halted;

    Expected next;
    next.tag = out_.tag;
    next.fault = out_.fault;
    next.fault_code = out_.fault_code;
    next.ld_errors = out_.ld_errors;
    if (frame_error_ && next.ld_errors < (1 << DECAS_LD_ERROR_COUNT_BITS) - 1) ++next.ld_errors;
    frame_error_ = false;
    if (fault_pending_) {
        next.fault = true;
        next.fault_code = DECAS_FAULT_PAPER_OVERFLOW;
    } else if (velocity_fault) {
        next.fault = true;
        next.fault_code = DECAS_FAULT_VELOCITY;
    } else if (rational_fault) {
        next.fault = true;
        next.fault_code = DECAS_FAULT_RATIONAL;
        ++overflows_;
    }
    fault_pending_ = false;
    if (iterate) {
        next.tick = true;
        next.tag = active_->job->tag & kTagMask;
        next.seg_last = last;
        last_ = Where{active_->job, active_->iteration};
        if (!active_->overflowed) {
            next.step = active_->cascade->step();
            if (active_->cascade->overflowed()) {
                active_->overflowed = true;
                if (fault_latency_ == 0) {
                    next.fault = true;
                    next.fault_code = DECAS_FAULT_PAPER_OVERFLOW;
                } else {
                    fault_pending_ = true;
                }
                ++overflows_;
            }
        }
        next.step_known = !active_->overflowed;
        ++active_->iteration;
    }
    if (activate) {
        // The header rules: an image that breaks them is taken but not run.
        const std::uint32_t header = pending_segment_->job->rtl_header;
        const int m = static_cast<int>((header >> DECAS_HDR_M_LSB) & ((1U << DECAS_HDR_M_BITS) - 1));
        const int degree = static_cast<int>((header >> DECAS_HDR_DEGREE_LSB) & ((1U << DECAS_HDR_DEGREE_BITS) - 1));
        const bool bad_m = m < kMinM || m > params_.m_max;
        const bool bad_degree = degree < 1 || degree > params_.degree;
        if (bad_m || bad_degree) {
            if (!next.fault) {
                next.fault = true;
                next.fault_code = bad_m ? DECAS_FAULT_BAD_M : DECAS_FAULT_BAD_DEGREE;
            }
            active_.reset();
            pending_segment_.reset();
        } else {
            active_ = std::move(pending_segment_);
        }
        finished_.reset();
        pending_ = false;
    } else if (iterate && last) {
        finished_ = std::move(active_);
    }
    events_.last_iteration = iterate && last;
    events_.activated = activate;
    if (accept) accept_word(in.ld_last);
    out_ = next;
    return out_;
}

// ---------------------------------------------------------------- Lockstep

Lockstep::Lockstep(Dut& dut, const StimulusOptions& options, std::uint64_t seed)
    : dut_(dut), options_(options), rng_(seed), model_(dut.params(), options.fault_latency),
      next_index_(options.first_index) {}

std::string Lockstep::summary() const {
    return "matched " + std::to_string(stats_.iterations) + " iterations, " + std::to_string(stats_.steps) + " steps";
}

std::string LockstepStats::corner_cases() const {
    return std::to_string(last_word_on_last_edge) + " last-word-on-last-edge, " + std::to_string(resets_on_activation) +
           " resets-on-activation, " + std::to_string(long_ce_low_runs) + " long-ce-low, " +
           std::to_string(ld_errors) + " rejected frames";
}

bool Lockstep::fail(const std::string& what) {
    failure_ = "[" + dut_.name() + "] mismatch at cycle " + std::to_string(dut_.cycles()) + ": " + what +
               "\n  after " + summary();
    if (dut_.tracing()) {
        dut_.flush_trace();
        failure_ += "\n  (trace flushed)";
    }
    return false;
}

std::string Lockstep::describe_current() const {
    return describe_iteration(model_.last_iteration(), iteration_index_);
}

namespace {
const char* bit(bool b) { return b ? "1" : "0"; }
}  // namespace

std::string check_before_edge(const InterfaceModel& model, const DutInputs& in, const DutOutputs& out) {
    if (out.ld_ready != model.ld_ready(in)) {
        return std::string("o_ld_ready: expected ") + bit(model.ld_ready(in)) + ", actual " + bit(out.ld_ready);
    }
    if (out.busy != model.busy()) return std::string("o_busy: expected ") + bit(model.busy()) + ", actual " + bit(out.busy);
    if (out.pending != model.pending()) {
        return std::string("o_pending: expected ") + bit(model.pending()) + ", actual " + bit(out.pending);
    }
    return "";
}

std::string check_after_edge(int axes, const Expected& exp, const DutOutputs& out, int* steps) {
    if (out.tick != exp.tick) return std::string("o_tick: expected ") + bit(exp.tick) + ", actual " + bit(out.tick);
    int count = 0;
    for (int a = 0; a < axes; ++a) {
        const bool s = ((out.step >> a) & 1U) != 0;
        const bool d = ((out.dir >> a) & 1U) != 0;
        if (!s && d) return "axis " + std::to_string(a) + ": o_dir set without o_step";
        const int actual = s ? (d ? -1 : 1) : 0;
        if (exp.tick && !exp.step_known) continue;  // paper overflow: the model has no step
        const int expected = exp.tick ? exp.step[a] : 0;
        if (actual != expected) {
            return "axis " + std::to_string(a) + ": expected step " + std::to_string(expected) + ", actual " +
                   std::to_string(actual);
        }
        count += expected != 0 ? 1 : 0;
    }
    if (out.fault != exp.fault) return std::string("o_fault: expected ") + bit(exp.fault) + ", actual " + bit(out.fault);
    if (out.fault_code != exp.fault_code) {
        return "o_fault_code: expected " + std::to_string(exp.fault_code) + " (" + fault_code_name(exp.fault_code) +
               "), actual " + std::to_string(out.fault_code) + " (" + fault_code_name(out.fault_code) + ")";
    }
    if (out.ld_errors != exp.ld_errors) {
        return "o_ld_errors: expected " + std::to_string(exp.ld_errors) + ", actual " + std::to_string(out.ld_errors);
    }
    // o_tag holds the tag of the last o_tick (0 after reset): compared every clock.
    if (out.tag != exp.tag) return "o_tag: expected " + std::to_string(exp.tag) + ", actual " + std::to_string(out.tag);
    if (exp.tick) {
        if (out.seg_last != exp.seg_last) {
            return std::string("o_seg_last: expected ") + bit(exp.seg_last) + ", actual " + bit(out.seg_last);
        }
    } else if (out.seg_last) {
        return "o_seg_last set without o_tick";
    }
    if (steps) *steps = count;
    return "";
}

std::string describe_iteration(const InterfaceModel::Where& where, std::uint64_t global_iteration) {
    std::ostringstream out;
    out << "iteration " << global_iteration;
    if (where.job) {
        out << " (segment #" << where.job->index << " tag " << (where.job->tag & kTagMask) << ", local iteration "
            << where.local_iteration << " of " << (std::uint64_t{1} << where.job->spec.m) << "; "
            << describe_segment(where.job->spec) << ")";
    }
    return out.str();
}

bool Lockstep::compare_before_edge(const DutInputs& in) {
    const std::string error = check_before_edge(model_, in, dut_.outputs());
    return error.empty() ? true : fail(error);
}

bool Lockstep::compare_after_edge(const Expected& exp) {
    const DutOutputs out = dut_.outputs();
    iteration_index_ = rtl_iterations_;  // 0-based global iteration of this edge
    if (out.tick) ++rtl_iterations_;
    int steps = 0;
    const std::string error = check_after_edge(dut_.params().axes, exp, out, &steps);
    if (!error.empty()) return fail(error + " at " + describe_current());
    if (exp.tick) {
        ++stats_.iterations;
        stats_.steps += static_cast<std::uint64_t>(steps);
        if (exp.seg_last) ++stats_.segments;
    }
    return compare_rational_registers();
}

// Rational core: every register as held (modulo 2^WR) equals the model cascade's, after every
// edge at which a segment is active (at activation: the image's; after a fault: unchanged).
bool Lockstep::compare_rational_registers() {
    if (dut_.params().mode != Mode::Rational) return true;
    const Cascade* cascade = model_.active_cascade();
    if (cascade == nullptr) return true;
    const std::vector<std::uint32_t> state = dut_.rational_state();
    const CoreParams& core = dut_.params();
    const int width = to_config(core).rational_register_width();
    const int registers = (core.axes + 1) * (core.degree + 1);
    if (state.size() * 32 < static_cast<std::size_t>(registers * width)) {
        return fail("the rational core does not expose its registers (rational_state, " + std::to_string(state.size()) +
                    " words)");
    }
    // 64 bits of the state from bit `at` on (zeros beyond its end).
    const auto bits64 = [&state](std::size_t at) {
        std::uint64_t value = 0;
        for (std::size_t w = at / 32, shift = 0; w < state.size() && shift < 64 + at % 32; ++w, shift += 32) {
            const std::uint64_t word = state[w];
            const std::size_t place = shift;  // bit of `word` within the window starting at (at / 32) * 32
            if (place >= at % 32) {
                value |= word << (place - at % 32);
            } else {
                value |= word >> (at % 32 - place);
            }
        }
        return value;
    };
    const int limbs = (width + 63) / 64;
    const std::uint64_t top_mask = width % 64 == 0 ? ~std::uint64_t{0} : (std::uint64_t{1} << (width % 64)) - 1;
    for (int k = 0; k < registers; ++k) {
        const int t = k % (core.degree + 1);
        const int axis = k / (core.degree + 1) - 1;  // -1: the shared V
        const WideInt expected = axis < 0 ? cascade->rational_weight(t) : cascade->rational_remainder(axis, t);
        bool equal = true;
        std::vector<std::uint64_t> actual_limbs(WideInt::kLimbs, 0);
        for (int i = 0; i < limbs; ++i) {
            const std::uint64_t mask = i + 1 == limbs ? top_mask : ~std::uint64_t{0};
            actual_limbs[static_cast<std::size_t>(i)] =
                bits64(static_cast<std::size_t>(k) * static_cast<std::size_t>(width) + 64 * static_cast<std::size_t>(i)) & mask;
            if (actual_limbs[static_cast<std::size_t>(i)] != (expected.limbs()[static_cast<std::size_t>(i)] & mask)) equal = false;
        }
        if (!equal) {
            const WideInt actual = WideInt::from_words(actual_limbs.data(), WideInt::kLimbs).wrapped(width);
            const std::string name = axis < 0 ? "V_" + std::to_string(t)
                                              : "T_" + std::to_string(t) + " of axis " + std::to_string(axis);
            return fail("register " + name + " (mod 2^" + std::to_string(width) + "): expected " +
                        expected.wrapped(width).to_string() + ", actual " + actual.to_string() + " after " +
                        describe_current() + ", model at local iteration " + std::to_string(cascade->iteration()));
        }
    }
    ++stats_.register_checks;
    return true;
}

bool Lockstep::run(const SegmentSource& source, std::uint64_t max_iterations) {
    std::bernoulli_distribution ce(options_.ce_probability);
    std::bernoulli_distribution valid(options_.valid_probability);
    std::bernoulli_distribution reset(options_.reset_probability);
    std::bernoulli_distribution idle(options_.idle_probability);

    const CoreConfig config = to_config(dut_.params());
    if (dut_.rtl_words_per_segment() >= 0 && dut_.rtl_words_per_segment() != config.words_per_segment()) {
        return fail("WORDS_PER_SEGMENT: model " + std::to_string(config.words_per_segment()) + ", RTL " +
                    std::to_string(dut_.rtl_words_per_segment()));
    }

    std::shared_ptr<Job> current;
    std::size_t position = 0;
    int idle_wait = 0;
    int reset_left = 2;  // start with a reset
    bool in_reset_started = false;
    bool synced = false;  // the first reset edge has passed
    bool exhausted = false;
    std::uint64_t last_progress = 0;
    std::uint64_t fault_cycle = 0;
    int ce_low_run = 0;  // consecutive i_ce-low clocks while busy

    for (std::uint64_t cycle = 0;; ++cycle) {
        DutInputs in;
        if (reset_left == 0 && synced && options_.reset_probability > 0 && reset(rng_)) {
            reset_left = 1 + static_cast<int>(rng_() % 3);
            in_reset_started = false;
        }
        in.reset = reset_left > 0;
        if (in.reset && !in_reset_started) {
            in_reset_started = true;
            if (synced) ++stats_.resets;
        }
        in.ce = ce(rng_);
        if (!current && !exhausted && idle_wait == 0 && !in.reset) {
            std::optional<SegmentSpec> spec = source();
            if (!spec) {
                exhausted = true;
            } else {
                current = std::make_shared<Job>();
                current->spec = std::move(*spec);
                current->index = next_index_++;
                current->tag = static_cast<std::uint32_t>(current->index & kTagMask);
                current->image = make_load_image(current->spec.segment, current->spec.m, current->tag, config);
                if (current->spec.edit_image) current->spec.edit_image(current->image);
                current->rtl_header = current->image[0];
                position = 0;
                std::shared_ptr<Job> altered;
                if (options_.corrupt_first_image && current->index == options_.first_index) {
                    // The RTL gets the altered words, the model keeps the segment (and sees the
                    // header the RTL gets: the core checks it).
                    altered = std::make_shared<Job>(*current);
                    options_.corrupt_first_image(altered->image);
                    current->rtl_header = altered->image[0];
                }
                if (options_.misframe_image && current->index == options_.first_index + options_.misframe_offset) {
                    // Both sides see the misframed stream (the model decides from its words).
                    options_.misframe_image(*current);
                }
                model_.push_job(current);
                if (altered) {
                    current = altered;
                }
            }
        }
        if (current) {
            in.ld_valid = valid(rng_);
            in.ld_data = current->image[position];
            in.ld_last = current->marked(position);
        } else {
            in.ld_valid = false;
            in.ld_data = static_cast<std::uint32_t>(rng_());
            in.ld_last = (rng_() & 1U) != 0;  // ignored without i_ld_valid
        }

        dut_.set_inputs(in);
        dut_.eval();
        if (synced && !compare_before_edge(in)) return false;
        const bool accepted = in.ld_valid && model_.ld_ready(in);
        dut_.tick();
        const Expected& exp = model_.edge(in);
        if (synced && !compare_after_edge(exp)) return false;
        const EdgeEvents& events = model_.events();
        if (synced) {
            if (events.image_completed && events.last_iteration) ++stats_.last_word_on_last_edge;
            if (events.reset_on_activation) ++stats_.resets_on_activation;
            ce_low_run = (!in.ce && !in.reset && model_.busy()) ? ce_low_run + 1 : 0;
            if (ce_low_run == options_.long_ce_low) ++stats_.long_ce_low_runs;
            stats_.ld_errors = exp.ld_errors;
        }
        if (exp.tick || accepted) last_progress = cycle;
        if (exp.fault && stats_.faults < model_.overflows()) stats_.faults = model_.overflows();
        if (exp.fault) {
            if (stats_.fault_code == 0) fault_cycle = cycle;
            stats_.fault_code = exp.fault_code;
            if (!exp.tick) ++stats_.clocks_after_fault;
        }

        if (in.reset) {
            current.reset();
            --reset_left;
            synced = true;
            last_progress = cycle;
        } else if (accepted && ++position == current->image.size()) {
            current.reset();
            if (options_.idle_probability > 0 && idle(rng_)) idle_wait = 1 + static_cast<int>(rng_() % 64);
        }
        if (!current && idle_wait > 0) --idle_wait;
        stats_.cycles = cycle + 1;

        if (stats_.iterations >= max_iterations) break;
        if (exhausted && !current && reset_left == 0 && model_.idle()) break;
        // A fault halts the core until a reset: watch it stay halted, then stop.
        if (exp.fault && reset_left == 0 && cycle - fault_cycle >= static_cast<std::uint64_t>(options_.clocks_after_fault)) break;
        if (cycle - last_progress > 200000) return fail("no progress for 200000 clocks (core stalled?)");
    }
    if (dut_.tracing()) dut_.flush_trace();
    return true;
}

// ---------------------------------------------------------------- random segments

namespace {

std::int64_t uniform(std::mt19937_64& rng, std::int64_t lo, std::int64_t hi) {
    return uniform_int(rng, lo, hi);
}

// The coordinate limit in units of 2^-F BLU.
std::int64_t coord_limit(int fraction_bits) { return kCoordLimit << fraction_bits; }
std::int64_t clamp_coord(std::int64_t v, int fraction_bits) {
    return std::clamp<std::int64_t>(v, -coord_limit(fraction_bits), coord_limit(fraction_bits));
}

// Smallest m for the mode up to m_max, or -1. Paper mode searches only a few m above the
// velocity rule (each candidate is a dry run of 2^m iterations).
int minimum_m(const Segment& segment, Mode mode, int m_max) {
    return smallest_valid_m(segment, mode, m_max, 4).value_or(-1);
}

// Points in units of 2^-F BLU (F = fraction_bits; `leg` in the same units), so that with F > 0
// the start and every leg have random fraction bits.
Segment make_points(std::mt19937_64& rng, int degree, int axes, std::int64_t leg, SegmentKind kind,
                    int fraction_bits) {
    const std::int64_t limit = coord_limit(fraction_bits);
    const std::int64_t near = std::int64_t{1000} << fraction_bits;
    Segment seg;
    seg.fraction_bits = fraction_bits;
    seg.points.assign(static_cast<std::size_t>(degree) + 1, Point(static_cast<std::size_t>(axes), 0));
    for (int a = 0; a < axes; ++a) {
        std::int64_t start = 0;
        switch (kind) {
        case SegmentKind::NearLimits: {
            const std::int64_t sign = (rng() & 1U) ? 1 : -1;
            // At the limit itself, or within one leg-span of it.
            start = (rng() % 4 == 0) ? sign * limit : sign * (limit - uniform(rng, 0, leg * degree));
            break;
        }
        case SegmentKind::LongLegs: start = uniform(rng, -(limit / 2), limit / 2); break;
        case SegmentKind::Degenerate:
            start = (rng() % 4 == 0) ? ((rng() & 1U) ? limit : -limit) : uniform(rng, -limit, limit);
            break;
        default: start = (rng() % 2 == 0) ? uniform(rng, -near, near) : uniform(rng, -limit, limit); break;
        }
        seg.points[0][a] = clamp_coord(start, fraction_bits);
        // LongLegs: one leg of every axis is exactly +-leg (the velocity rule's bound).
        const int full_leg = static_cast<int>(rng() % static_cast<unsigned>(degree));
        for (int k = 1; k <= degree; ++k) {
            std::int64_t delta = 0;
            if (kind != SegmentKind::Degenerate) {
                const bool at_bound = (kind == SegmentKind::LongLegs && k - 1 == full_leg) || rng() % 4 == 0;
                delta = at_bound ? ((rng() & 1U) ? leg : -leg) : uniform(rng, -leg, leg);
            }
            seg.points[k][a] = clamp_coord(seg.points[k - 1][a] + delta, fraction_bits);
        }
    }
    return seg;
}

}  // namespace

SegmentSpec random_segment(std::mt19937_64& rng, const CoreParams& core, const SegmentOptions& options) {
    SegmentKind kind = options.kind;
    if (kind == SegmentKind::Mixed) {
        const auto r = rng() % 10;
        kind = r == 0 ? SegmentKind::NearLimits : (r == 1 ? SegmentKind::Degenerate : SegmentKind::Random);
    }
    const int max_axes = options.max_axes > 0 ? std::min(options.max_axes, core.axes) : core.axes;
    const int min_axes = std::clamp(options.min_axes, 1, max_axes);
    const int cap = std::clamp(options.m_cap, 1, core.m_max);
    // Exact and rational mode: points with the core's fraction bits (the velocity rule's legs
    // are then up to 2^(m+F) / degree units of 2^-F BLU); paper mode works on whole BLU.
    const int fraction_bits = core.mode == Mode::Paper ? 0 : core.frac_bits;
    std::bernoulli_distribution weighted(core.mode == Mode::Rational ? options.rational_share : 0.0);
    for (int attempt = 0;; ++attempt) {
        const int degree = static_cast<int>(uniform(rng, 1, core.degree));
        const int axes = static_cast<int>(uniform(rng, min_axes, max_axes));
        int m_target = 1;
        switch (kind) {
        case SegmentKind::NearLimits: m_target = static_cast<int>(uniform(rng, 1, std::min(cap, 8))); break;
        case SegmentKind::LongLegs: m_target = std::max(1, core.m_max - attempt / 8); break;  // paper: back off
        case SegmentKind::Degenerate: m_target = static_cast<int>(uniform(rng, 1, std::min(cap, 4))); break;
        default: m_target = static_cast<int>(uniform(rng, 1, cap)); break;
        }
        // Paper mode needs more m than the velocity rule; shrink the legs on later attempts.
        int shrink = core.mode == Mode::Paper && kind != SegmentKind::LongLegs ? std::min(attempt / 4, m_target) : 0;
        // Rational core: weights spread 1:2^spread within the segment (the end weights exactly
        // at both ends of the spread), their scale anywhere up to 2^WEIGHT_BITS - 1; the legs
        // shrink with the spread, which speeds the curve up (docs/algorithm.md 7.3).
        // Drawn only for a rational core, so that the other cores see the random sequence they
        // always saw (a draw with probability 0 still consumes the generator).
        const bool rational = core.mode == Mode::Rational && kind != SegmentKind::LongLegs && weighted(rng);
        const int spread = rational ? static_cast<int>(uniform(rng, 0, 6)) : 0;
        if (rational) shrink = std::min(spread, m_target);
        const std::int64_t leg = (std::int64_t{1} << (m_target - shrink + fraction_bits)) / degree;
        Segment seg = make_points(rng, degree, axes, leg, kind, fraction_bits);
        if (rational) {
            const std::int64_t w_limit = (std::int64_t{1} << core.weight_bits) - 1;
            const int top = static_cast<int>(uniform(rng, spread, core.weight_bits));
            const std::int64_t hi = std::min(w_limit, std::int64_t{1} << top);
            const std::int64_t lo = std::max<std::int64_t>(1, hi >> spread);
            for (int k = 0; k <= degree; ++k) seg.weights.push_back(uniform(rng, lo, hi));
            const int k_lo = static_cast<int>(uniform(rng, 0, degree));
            const int k_hi = (k_lo + 1 + static_cast<int>(uniform(rng, 0, degree - 1))) % (degree + 1);
            seg.weights[static_cast<std::size_t>(k_lo)] = lo;
            seg.weights[static_cast<std::size_t>(k_hi)] = hi;
        }
        const int m_min = minimum_m(seg, core.mode, core.m_max);
        if (m_min < 0 || m_min > core.m_max) continue;
        if (rational && m_min > cap + 2) continue;  // keep the runs short
        int m = m_min;
        if (kind != SegmentKind::LongLegs) {
            const int upper = std::max(m_min, kind == SegmentKind::Degenerate ? std::min(cap, 4) : cap);
            if (rng() % 2 == 0) m = static_cast<int>(uniform(rng, m_min, upper));
            if (core.mode == Mode::Paper && m != m_min && !m_is_valid(seg, Mode::Paper, m)) m = m_min;
            // the dry run's smallest m runs clean; a larger one is checked (7.3)
            if (rational && m != m_min && !m_is_valid(seg, Mode::Rational, m)) m = m_min;
        } else if (kind == SegmentKind::LongLegs && core.mode == Mode::Exact && m != core.m_max) {
            continue;  // exact long legs run at exactly M_MAX
        }
        return SegmentSpec{std::move(seg), m};
    }
}

std::optional<SegmentSpec> overflowing_paper_segment(std::mt19937_64& rng, const CoreParams& core) {
    if (core.degree < 2) return std::nullopt;  // a degree-1 integrand is constant: no overflow
    for (int attempt = 0; attempt < 2000; ++attempt) {
        const int degree = static_cast<int>(uniform(rng, 2, core.degree));
        const int axes = static_cast<int>(uniform(rng, 1, core.axes));
        const int m_target = static_cast<int>(uniform(rng, 2, std::min(core.m_max, 8)));
        const std::int64_t leg = (std::int64_t{1} << m_target) / degree;
        Segment seg = make_points(rng, degree, axes, leg, SegmentKind::Random, 0);
        const int m = velocity_m(seg);
        if (m > core.m_max || m_is_valid(seg, Mode::Paper, m)) continue;
        return SegmentSpec{std::move(seg), m};
    }
    return std::nullopt;
}

SegmentSource random_source(std::uint64_t seed, const CoreParams& core, const SegmentOptions& options,
                            std::uint64_t count) {
    auto rng = std::make_shared<std::mt19937_64>(seed);
    auto left = std::make_shared<std::uint64_t>(count);
    return [rng, left, core, options]() -> std::optional<SegmentSpec> {
        if (*left == 0) return std::nullopt;
        --*left;
        return random_segment(*rng, core, options);
    };
}

SegmentSource list_source(std::vector<SegmentSpec> specs) {
    auto list = std::make_shared<std::vector<SegmentSpec>>(std::move(specs));
    auto next = std::make_shared<std::size_t>(0);
    return [list, next]() -> std::optional<SegmentSpec> {
        if (*next >= list->size()) return std::nullopt;
        return (*list)[(*next)++];
    };
}

}  // namespace decas::tb
