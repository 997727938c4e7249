// run.cpp -- a governed run: the exact-mode core model and the governor, clock by clock, with
// the clocks in which only the budget changes taken in one go (docs/governor.md, "Model").
#include <array>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "decas/governor/governor.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/errors.hpp"

namespace decas::governor {

namespace {

constexpr std::uint64_t kForever = std::numeric_limits<std::uint64_t>::max();

// The core as the governor sees it: segment images queued without a gap (the next one is
// pending whenever a segment ends), the active cascade, its D_1 registers normalized. With a
// serial core (docs/governor.md 3.2) the cascade is the core's own (its DEGREE and FRAC_BITS,
// as its load image sets it up), so that the D_1 copy the norm samples has the core's words.
class CoreModel {
public:
    CoreModel(const Path& path, const std::vector<int>& ms, int governor_axes, GovernedRun& out, bool trace,
              const CoreConfig* serial)
        : path_(path), ms_(ms), axes_(governor_axes), out_(out), trace_(trace), serial_(serial) {}

    // The first image becomes active (clock 0, the core idle).
    void activate_first() { load(0); }
    // The normalized D_1 of every governor axis this clock (0 for axes the path lacks); the
    // serial core's D_1 copy.
    void sample(std::int64_t* x) const {
        const Segment& segment = path_.segments[segment_];
        if (serial_) {
            const int s = cascade_->m() * serial_->degree + serial_->frac_bits;
            for (int a = 0; a < axes_; ++a) {
                x[a] = a < cascade_->axes()
                           ? normalize_d1(d1_copy_[static_cast<std::size_t>(a)].wrapped(serial_->diff_width(1)), s)
                           : 0;
            }
            return;
        }
        const int s = cascade_->m() * segment.degree() + segment.fraction_bits;
        for (int a = 0; a < axes_; ++a) x[a] = a < cascade_->axes() ? normalize_d1(cascade_->exact_register(a, 1), s) : 0;
    }
    // One iteration, its steps registered at the edge of clock `tick`. Returns whether it was the
    // segment's last; `activate` tells whether a next image becomes active at this edge (false
    // at the path's end).
    bool iterate(std::uint64_t tick, bool& activate) {
        if (cascade_->iteration() == 0) out_.run.segments[segment_].first_tick = tick;
        const StepVector step = cascade_->step();
        bool any = false;
        for (int a = 0; a < cascade_->axes(); ++a) any |= step[a] != 0;
        if (any) out_.run.steps.push_back(StepRecord{tick, static_cast<int>(segment_), step});
        if (trace_) out_.iteration_clocks.push_back(tick);
        ++out_.run.total_iterations;
        activate = false;
        if (!cascade_->done()) return false;
        if (segment_ + 1 < path_.segments.size()) {
            load(segment_ + 1);
            activate = true;
        }
        return true;
    }
    std::size_t segment() const { return segment_; }

    // The serial core's start of an iteration (at the fire's edge): the D_1 its stage C will
    // write back, D_1 + D_2 (D_1 stays for DEGREE 1).
    void start_serial_iteration() {
        for (int a = 0; a < cascade_->axes(); ++a) {
            d1_next_[static_cast<std::size_t>(a)] =
                serial_->degree >= 2
                    ? (cascade_->exact_register(a, 1) + cascade_->exact_register(a, 2)).wrapped(serial_->diff_width(1))
                    : d1_copy_[static_cast<std::size_t>(a)];
        }
    }
    // Stage C writes word `word` of the new D_1 into the copy.
    void write_back_d1_word(int word) {
        for (std::size_t a = 0; a < d1_copy_.size(); ++a) d1_copy_[a] = d1_copy_[a].with_word_from(d1_next_[a], word);
    }

private:
    void load(std::size_t index) {
        segment_ = index;
        if (serial_) {
            cascade_ = make_cascade(with_fraction_bits(path_.segments[index], serial_->frac_bits), Mode::Exact,
                                    ms_[index], serial_->degree);
            d1_copy_.assign(static_cast<std::size_t>(cascade_->axes()), WideInt{});
            for (int a = 0; a < cascade_->axes(); ++a) d1_copy_[static_cast<std::size_t>(a)] = cascade_->exact_register(a, 1);
            d1_next_ = d1_copy_;
        } else {
            cascade_ = make_cascade(path_.segments[index], Mode::Exact, ms_[index], 0);
        }
    }
    const Path& path_;
    const std::vector<int>& ms_;
    int axes_;
    GovernedRun& out_;
    bool trace_;
    const CoreConfig* serial_;
    std::size_t segment_ = 0;
    std::unique_ptr<Cascade> cascade_;
    std::vector<WideInt> d1_copy_, d1_next_;  // serial: the copy the norm samples, the D_1 being written back
};

void check_arguments(const Path& path, const std::vector<int>& ms, const GovernorPlan& plan) {
    const std::size_t n = path.segments.size();
    if (n == 0) throw std::invalid_argument("run_governed: no segment");
    if (ms.size() != n || plan.profiles.size() != n) {
        throw std::invalid_argument("run_governed: " + std::to_string(ms.size()) + " values of m and " +
                                    std::to_string(plan.profiles.size()) + " profiles for " + std::to_string(n) +
                                    " segments");
    }
    plan.config.validate();
    if (path.axis_count() > plan.config.axes) throw std::invalid_argument("run_governed: more path axes than governor axes");
}

void check_serial_core(const Path& path, const std::vector<int>& ms, const GovernorPlan& plan, const CoreConfig& core) {
    core.validate();
    if (core.mode != Mode::Exact) throw std::invalid_argument("run_governed: the serial core runs exact mode only");
    if (core.axes != plan.config.axes) throw std::invalid_argument("run_governed: the serial core's AXES is not the governor's");
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& segment = path.segments[i];
        if (!core.holds(segment.degree(), ms[i]) || segment.fraction_bits > core.frac_bits || segment.rational()) {
            throw std::invalid_argument("run_governed: segment " + std::to_string(i) + " (degree " +
                                        std::to_string(segment.degree()) + ", m " + std::to_string(ms[i]) +
                                        ") does not fit the serial core");
        }
    }
}

[[noreturn]] void never_fires(std::size_t segment) {
    throw InternalError("governed run: the governor would never fire again in segment " + std::to_string(segment) +
                        " (a profile with a zero feed)");
}

// The reference: Governor (norm pipeline included), one clock at a time.
void run_clock_by_clock(const GovernorPlan& plan, CoreModel& core, GovernedRun& out) {
    const GovernorConfig& config = plan.config;
    Governor governor(config);
    std::vector<std::int64_t> x(config.axes, 0);  // the core's D_1 registers after reset
    governor.push_profile(plan.profiles[0]);
    governor.clock(false, true, x);  // clock 0: the first image and profile become active
    core.activate_first();
    std::size_t next_profile = 1;
    if (next_profile < plan.profiles.size()) governor.push_profile(plan.profiles[next_profile++]);
    core.sample(x.data());
    for (std::uint64_t clock = 1;; ++clock) {
        bool activate = false;
        bool last = false;
        const bool fire = governor.fire(true);
        if (fire) last = core.iterate(clock - 1, activate);
        if (!fire && governor.control().quiet_clocks(governor.norm()) == kForever) never_fires(core.segment());
        governor.clock(true, activate, x);
        if (activate && next_profile < plan.profiles.size()) governor.push_profile(plan.profiles[next_profile++]);
        if (last && !activate) {
            out.clocks = clock;  // the last fire's tick + 1
            return;
        }
        if (fire) core.sample(x.data());
    }
}

// The norm output c as a function of the clock: c(t) = norm_of(sample(t - P)). The sample only
// changes at the edge of a fire, so c is piecewise constant; the changes still in the pipeline
// (at most P + 1) wait here with the clock from which they hold.
class NormQueue {
public:
    void push(std::uint64_t from, std::int64_t value) {
        if (count_ == kSize) throw std::logic_error("NormQueue overflow");
        entries_[(head_ + count_++) % kSize] = {from, value};
    }
    // c at `clock`; clocks only move forward.
    std::int64_t at(std::uint64_t clock) {
        while (count_ > 0 && entries_[head_].from <= clock) {
            current_ = entries_[head_].value;
            head_ = (head_ + 1) % kSize;
            --count_;
        }
        return current_;
    }
    std::uint64_t next_change() const { return count_ > 0 ? entries_[head_].from : kForever; }
    std::int64_t last_pushed() const { return count_ > 0 ? entries_[(head_ + count_ - 1) % kSize].value : current_; }

private:
    struct Entry {
        std::uint64_t from;
        std::int64_t value;
    };
    static constexpr int kSize = 64;  // > P + 1 for every axis count
    std::array<Entry, kSize> entries_{};
    int head_ = 0, count_ = 0;
    std::int64_t current_ = 0;
};

// The fast run: GovernorControl with c from NormQueue, quiet clocks skipped in one go.
void run_skipping(const GovernorPlan& plan, CoreModel& core, GovernedRun& out) {
    const GovernorConfig& config = plan.config;
    const std::uint64_t latency = static_cast<std::uint64_t>(config.latency());
    GovernorControl control(config);
    NormQueue norms;
    std::array<std::int64_t, kMaxAxes> x{};
    control.push_profile(plan.profiles[0]);
    control.clock(false, true, 0);  // clock 0; c is 0 until the first sample comes out
    core.activate_first();
    std::size_t next_profile = 1;
    if (next_profile < plan.profiles.size()) control.push_profile(plan.profiles[next_profile++]);
    core.sample(x.data());
    norms.push(1 + latency, norm_of(x.data(), config.axes));  // sampled from clock 1 on
    std::uint64_t clock = 1;
    for (;;) {
        const std::int64_t c = norms.at(clock);
        const bool fire = control.fire(true, c);
        if (!fire) {
            std::uint64_t quiet = control.quiet_clocks(c);
            if (quiet > 0) {
                const std::uint64_t next = norms.next_change();
                if (next != kForever && next - clock < quiet) quiet = next - clock;
                if (quiet == kForever) never_fires(core.segment());
                control.skip_quiet_clocks(quiet, c);
                clock += quiet;
                continue;
            }
        }
        bool activate = false;
        bool last = false;
        if (fire) last = core.iterate(clock - 1, activate);
        control.clock(true, activate, c);
        if (activate && next_profile < plan.profiles.size()) control.push_profile(plan.profiles[next_profile++]);
        if (last && !activate) {
            out.clocks = clock;
            return;
        }
        if (fire) {
            core.sample(x.data());
            const std::int64_t norm = norm_of(x.data(), config.axes);
            if (norm != norms.last_pushed()) norms.push(clock + 1 + latency, norm);
        }
        ++clock;
    }
}

// The fast run on the serial core (docs/governor.md 3.2): as run_skipping, with the core's
// iteration in flight for P_s clocks after its fire (not ready, so no fire), stage C's write-back
// of D_1 word w at the edge kSerialStagesAfterRead + w (N + 1) + 2 after the start (a change of
// the norm's sample), and the steps and the activation at the edge P_s - 1 after it.
void run_serial_skipping(const GovernorPlan& plan, const CoreConfig& serial, CoreModel& core, GovernedRun& out) {
    const GovernorConfig& config = plan.config;
    const std::uint64_t latency = static_cast<std::uint64_t>(config.latency());
    const std::uint64_t regs = static_cast<std::uint64_t>(serial.degree + 1);
    const std::uint64_t words = static_cast<std::uint64_t>(CoreConfig::words_for(serial.diff_width(1)));
    const std::uint64_t last_edge = static_cast<std::uint64_t>(serial.serial_clocks_per_iteration() - 1);
    const std::uint64_t first_write = CoreConfig::kSerialStagesAfterRead + 2;  // slot 2 of word 0: D_1 + D_2
    GovernorControl control(config);
    NormQueue norms;
    std::array<std::int64_t, kMaxAxes> x{};
    const auto resample = [&](std::uint64_t clock) {  // the sample changed at the edge of `clock`
        core.sample(x.data());
        const std::int64_t norm = norm_of(x.data(), config.axes);
        if (norm != norms.last_pushed()) norms.push(clock + 1 + latency, norm);
    };
    control.push_profile(plan.profiles[0]);
    control.clock(false, true, 0);
    core.activate_first();
    std::size_t next_profile = 1;
    if (next_profile < plan.profiles.size()) control.push_profile(plan.profiles[next_profile++]);
    resample(0);
    bool in_flight = false;
    std::uint64_t start = 0;  // the clock of the fire of the iteration in flight
    std::uint64_t pending_write = 0;  // the next word of D_1 to write back
    std::uint64_t clock = 1;
    for (;;) {
        const std::int64_t c = norms.at(clock);
        const bool ready = !in_flight;
        const bool fire = control.fire(true, c, false, ready);
        if (!fire) {
            std::uint64_t quiet = control.quiet_clocks(c);
            if (quiet > 0) {
                const std::uint64_t next = norms.next_change();
                if (next != kForever && next - clock < quiet) quiet = next - clock;
                if (in_flight) {
                    const std::uint64_t write = serial.degree >= 2 && pending_write < words
                                                    ? start + first_write + pending_write * regs
                                                    : kForever;
                    const std::uint64_t event = std::min(write, start + last_edge);
                    if (event - clock < quiet) quiet = event - clock;
                }
                if (quiet == kForever) never_fires(core.segment());
                if (quiet > 0) {
                    control.skip_quiet_clocks(quiet, c);
                    clock += quiet;
                    continue;
                }
            }
        }
        bool activate = false;
        bool last = false;
        bool resampled = false;
        if (in_flight) {
            const std::uint64_t age = clock - start;
            if (serial.degree >= 2 && pending_write < words && age == first_write + pending_write * regs) {
                core.write_back_d1_word(static_cast<int>(pending_write++));
                resampled = true;
            }
            if (age == last_edge) {
                last = core.iterate(clock - 1, activate);
                in_flight = false;
                resampled = resampled || activate;
            }
        } else if (fire) {
            in_flight = true;
            start = clock;
            pending_write = 0;
            core.start_serial_iteration();
        }
        control.clock(true, activate, c, false, false, ready);
        if (activate && next_profile < plan.profiles.size()) control.push_profile(plan.profiles[next_profile++]);
        if (last && !activate) {
            out.clocks = clock;
            return;
        }
        if (resampled) resample(clock);
        ++clock;
    }
}

}  // namespace

GovernedRun run_governed(const Path& path, const std::vector<int>& ms, const GovernorPlan& plan,
                         const GovernedRunOptions& options) {
    check_arguments(path, ms, plan);
    GovernedRun out;
    out.run.mode = Mode::Exact;
    out.run.segments = segment_timings(path, ms);
    CoreModel core(path, ms, plan.config.axes, out, options.trace_iterations, options.serial_core);
    if (options.serial_core) {
        if (!options.bulk_skip) {
            throw std::invalid_argument("run_governed: the serial datapath's clock-by-clock reference is "
                                        "decas::card::GovernedCoreModel");
        }
        check_serial_core(path, ms, plan, *options.serial_core);
        run_serial_skipping(plan, *options.serial_core, core, out);
    } else if (options.bulk_skip) {
        run_skipping(plan, core, out);
    } else {
        run_clock_by_clock(plan, core, out);
    }
    return out;
}

}  // namespace decas::governor
