// verilator_backend.cpp -- the decas command's verilator backend (see verilator_backend.hpp).
#include "decas/sim/verilator_backend.hpp"

#include <algorithm>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "decas/kernel/core_config.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/sim/cores.hpp"
#include "decas/sim/governed.hpp"

namespace decas::verilator_backend {

namespace {

// Exact and rational mode: a core takes the path's points when its FRAC_BITS is at least the
// path's F (make_load_image shifts them up, exactly). Paper mode runs the rounded points on any core.
bool takes_fraction_bits(const sim::CoreParams& core, Mode mode, int path_fraction_bits) {
    return mode == Mode::Paper || core.frac_bits >= path_fraction_bits;
}

// The mode of the core that runs the path: a path with weighted segments, or --mode rational,
// needs a rational core (docs/algorithm.md 7.5: it runs every segment, polynomial ones with
// equal weights, which gives exact mode's steps); paper mode takes no weights.
Mode core_mode(const Path& path, Mode mode) {
    if (!path.has_rational()) return mode;
    if (mode == Mode::Paper) {
        throw InputError("--backend verilator: paper mode takes polynomial segments only (the path has weights)");
    }
    return Mode::Rational;
}

// The core takes every segment's weights (below 2^WEIGHT_BITS; polynomial segments always).
bool takes_all_weights(const sim::CoreInfo& core, const Path& path) {
    const CoreConfig config = core.config();
    return std::all_of(path.segments.begin(), path.segments.end(),
                       [&](const Segment& segment) { return config.takes_weights(segment); });
}

// "the path's control points have 9 fraction bits (F), more than the FRAC_BITS of every
// verilated core that holds it (0, 8)"
std::string fraction_bits_refusal(int path_fraction_bits, const std::set<int>& frac_bits) {
    std::string text = "the path's control points have " + std::to_string(path_fraction_bits) +
                       " fraction bits (F), more than the FRAC_BITS of every verilated core that holds it (";
    bool first = true;
    for (int f : frac_bits) {
        text += (first ? "" : ", ") + std::to_string(f);
        first = false;
    }
    return text + ")";
}

const sim::CoreInfo& choose(const Path& path, Mode path_mode, const std::vector<int>& ms) {
    const Mode mode = core_mode(path, path_mode);
    const int degree = path.max_degree();
    const int axes = path.axis_count();
    const int fraction_bits = path.fraction_bits();
    const int m = ms.empty() ? 1 : *std::max_element(ms.begin(), ms.end());
    const sim::CoreInfo* best = nullptr;
    std::set<int> too_few_fraction_bits;  // FRAC_BITS of the cores that fit but for F
    bool weights_too_large = false;       // a rational core fits but for WEIGHT_BITS
    for (const sim::CoreInfo& core : sim::verilated_cores()) {
        const sim::CoreParams& p = core.params;
        if (p.mode != mode || p.degree < degree || p.axes < axes || p.m_max < m) continue;
        if (!takes_fraction_bits(p, mode, fraction_bits)) {
            too_few_fraction_bits.insert(p.frac_bits);
            continue;
        }
        if (!takes_all_weights(core, path)) {
            weights_too_large = true;
            continue;
        }
        // The smallest core; among equal ones the fewest fraction bits (the narrowest registers).
        if (best == nullptr || std::tuple(p.degree, p.axes, p.frac_bits) <
                                   std::tuple(best->params.degree, best->params.axes, best->params.frac_bits)) {
            best = &core;
        }
    }
    if (best == nullptr && weights_too_large) {
        throw InputError("--backend verilator: the path has weights of 2^WEIGHT_BITS or more for every rational "
                         "core that holds it; available: " + available_cores());
    }
    if (best == nullptr && !too_few_fraction_bits.empty()) {
        throw InputError("--backend verilator: " + fraction_bits_refusal(fraction_bits, too_few_fraction_bits) +
                         "; available: " + available_cores());
    }
    if (best == nullptr) {
        throw InputError("--backend verilator: no verilated core holds degree " + std::to_string(degree) + " with " +
                         std::to_string(axes) + " axes and m " + std::to_string(m) + " in " + mode_name(mode) +
                         " mode; available: " + available_cores());
    }
    return *best;
}

}  // namespace

std::string available_cores() {
    std::set<std::pair<int, int>> sets;
    std::set<int> m_max;
    std::set<int> frac_bits;
    std::set<std::string> modes;
    for (const sim::CoreInfo& core : sim::verilated_cores()) {
        sets.insert({core.params.degree, core.params.axes});
        m_max.insert(core.params.m_max);
        frac_bits.insert(core.params.frac_bits);
        modes.insert(mode_name(core.params.mode));
    }
    std::ostringstream out;
    out << "(DEGREE, AXES) =";
    bool first = true;
    for (const auto& [d, a] : sets) {
        out << (first ? " " : ", ") << "(" << d << ", " << a << ")";
        first = false;
    }
    out << "; M_MAX";
    for (int m : m_max) out << " " << m;
    out << "; FRAC_BITS";
    for (int f : frac_bits) out << " " << f;
    out << "; modes";
    for (const auto& m : modes) out << " " << m;
    return out.str();
}

int m_max_to_fit(const Path& path, const RunOptions& options) {
    const std::vector<int> ms = plan_path(path, options.mode, options.m);
    const int m = *std::max_element(ms.begin(), ms.end());
    try {
        choose(path, options.mode, ms);
        return 0;
    } catch (const InputError&) {
        // A forced m is not cut, nor a paper-mode path; a rational one is (fit_to_m_max cuts it
        // in homogeneous coordinates, docs/algorithm.md 7.6).
        if (options.mode == Mode::Paper || options.m > 0) throw;
        const Mode mode = core_mode(path, options.mode);
        int largest = 0;  // M_MAX of the cores that hold the path but for its m
        for (const sim::CoreInfo& core : sim::verilated_cores()) {
            const sim::CoreParams& p = core.params;
            if (p.mode == mode && p.degree >= path.max_degree() && p.axes >= path.axis_count() &&
                takes_fraction_bits(p, mode, path.fraction_bits()) && p.m_max < m) {
                largest = std::max(largest, p.m_max);
            }
        }
        if (largest == 0) throw;
        return largest;
    }
}

int governed_m_max_to_fit(const Path& path) {
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    const int m = *std::max_element(ms.begin(), ms.end());
    int largest = 0;
    for (const sim::GovernedCoreInfo& core : sim::governed_cores()) {
        const sim::CoreParams& p = core.params;
        if (p.axes != path.axis_count() || p.degree < path.max_degree() ||
            !takes_fraction_bits(p, Mode::Exact, path.fraction_bits())) {
            continue;
        }
        if (p.m_max >= m) return 0;
        largest = std::max(largest, p.m_max);
    }
    return largest;  // 0 also when no governed core holds the path: run_governed says why
}

std::string select_core(const Path& path, const RunOptions& options) {
    return choose(path, options.mode, plan_path(path, options.mode, options.m)).name;
}

RunResult run_path(const Path& path, const RunOptions& options) {
    return verilator_backend::run_planned(path, plan_path(path, options.mode, options.m), options);
}

RunResult run_planned(const Path& path, const std::vector<int>& ms, const RunOptions& options) {
    if (ms.size() != path.segments.size()) {
        throw std::invalid_argument("verilator_backend::run_planned: one m per segment");
    }
    const sim::CoreInfo& info = choose(path, options.mode, ms);
    const CoreConfig config = info.config();

    RunResult result;
    result.mode = options.mode;
    result.segments = segment_timings(path, ms);
    if (path.segments.empty()) return result;

    std::unique_ptr<sim::Dut> dut = info.make();
    const std::string trace = sim::trace_file_from_env("decas_" + info.name);
    if (!trace.empty() && !dut->open_trace(trace)) {
        throw InternalError("DECAS_TRACE is set but the verilated cores were built without tracing");
    }
    dut->reset(2);

    const std::size_t count = path.segments.size();
    std::size_t loading = 0;      // segment whose image is being sent
    std::size_t word = 0;
    std::vector<std::uint32_t> image = make_load_image(path.segments[0], ms[0], 0, config);
    std::size_t running = 0;      // segment of the next o_tick
    std::uint64_t tick = 0;
    std::uint64_t idle_clocks = 0;
    const auto axes = static_cast<int>(path.axis_count());

    while (running < count) {
        sim::DutInputs in;
        in.ce = true;
        in.ld_valid = loading < count;
        in.ld_data = in.ld_valid ? image[word] : 0;
        in.ld_last = in.ld_valid && word + 1 == image.size();
        dut->set_inputs(in);
        dut->eval();
        const bool accepted = in.ld_valid && dut->outputs().ld_ready;
        dut->tick();
        const sim::DutOutputs out = dut->outputs();
        if (accepted && ++word == image.size()) {
            word = 0;
            if (++loading < count) {
                image = make_load_image(path.segments[loading], ms[loading],
                                        static_cast<std::uint32_t>(loading & kTagMask), config);
            }
        }
        if (out.ld_errors != 0) {
            dut->flush_trace();
            throw InternalError("verilated core " + info.name + " rejected the load frame of segment " +
                                std::to_string(loading) + " (o_ld_errors = " + std::to_string(out.ld_errors) + ")");
        }
        if (out.fault) {
            dut->flush_trace();
            throw InternalError("verilated core " + info.name + " raised o_fault (" + fault_code_name(out.fault_code) +
                                ") in segment " + std::to_string(running) + " at tick " + std::to_string(tick));
        }
        if (!out.tick) {
            if (++idle_clocks > 4 * static_cast<std::uint64_t>(config.words_per_segment()) + 16) {
                dut->flush_trace();
                throw InternalError("verilated core " + info.name + " stalled before segment " +
                                         std::to_string(running));
            }
            continue;
        }
        idle_clocks = 0;
        if (out.tag != (running & kTagMask)) {
            dut->flush_trace();
            throw InternalError("verilated core " + info.name + ": o_tag " + std::to_string(out.tag) +
                                     " at tick " + std::to_string(tick) + ", expected segment " +
                                     std::to_string(running));
        }
        if ((out.step >> axes) != 0) {
            dut->flush_trace();
            throw InternalError("verilated core " + info.name + " stepped an axis the path does not have at tick " +
                                     std::to_string(tick));
        }
        if (out.step != 0) {
            StepRecord record;
            record.tick = tick;
            record.segment = static_cast<int>(running);
            for (int a = 0; a < axes; ++a) {
                if ((out.step >> a) & 1U) record.step[a] = ((out.dir >> a) & 1U) ? -1 : 1;
            }
            result.steps.push_back(record);
        }
        ++tick;
        if (out.seg_last) {
            const SegmentTiming& timing = result.segments[running];
            if (tick != timing.first_tick + timing.iterations) {
                dut->flush_trace();
                throw InternalError("verilated core " + info.name + ": segment " + std::to_string(running) +
                                         " ended after " + std::to_string(tick - timing.first_tick) +
                                         " iterations, expected " + std::to_string(timing.iterations));
            }
            ++running;
        }
    }
    dut->close_trace();
    result.total_iterations = tick;
    return result;
}

std::string available_governed_cores() {
    std::ostringstream out;
    out << "(DEGREE, AXES, M_MAX, FRAC_BITS) =";
    bool first = true;
    for (const sim::GovernedCoreInfo& core : sim::governed_cores()) {
        out << (first ? " " : ", ") << "(" << core.params.degree << ", " << core.params.axes << ", " << core.params.m_max
            << ", " << core.params.frac_bits << ")";
        first = false;
    }
    if (first) out << " none";
    return out.str();
}

governor::GovernedRun run_governed(const Path& path, const std::vector<int>& ms, const governor::GovernorPlan& plan,
                                   const governor::GovernedRunOptions& options) {
    if (ms.size() != path.segments.size() || plan.profiles.size() != path.segments.size()) {
        throw std::invalid_argument("verilator_backend::run_governed: one m and one profile per segment");
    }
    const int degree = path.max_degree();
    const int axes = path.axis_count();
    const int fraction_bits = path.fraction_bits();
    const int m = ms.empty() ? 1 : *std::max_element(ms.begin(), ms.end());
    const sim::GovernedCoreInfo* info = nullptr;
    std::set<int> too_few_fraction_bits;  // FRAC_BITS of the governed cores that fit but for F
    for (const sim::GovernedCoreInfo& core : sim::governed_cores()) {
        const sim::CoreParams& p = core.params;
        if (p.axes != axes || p.degree < degree || p.m_max < m) continue;
        if (!takes_fraction_bits(p, Mode::Exact, fraction_bits)) {
            too_few_fraction_bits.insert(p.frac_bits);
            continue;
        }
        if (info == nullptr || std::pair(p.degree, p.frac_bits) < std::pair(info->params.degree, info->params.frac_bits)) {
            info = &core;
        }
    }
    if (info == nullptr && !too_few_fraction_bits.empty()) {
        throw InputError("--backend verilator with --feed: " +
                         fraction_bits_refusal(fraction_bits, too_few_fraction_bits) +
                         "; available: " + available_governed_cores());
    }
    if (info == nullptr) {
        throw InputError("--backend verilator with --feed: no verilated governed core has " + std::to_string(axes) +
                         " axes (the governor's norm is bit-exact only with the path's axes), degree >= " +
                         std::to_string(degree) + " and M_MAX >= " + std::to_string(m) +
                         "; available: " + available_governed_cores());
    }
    const CoreConfig config = info->config();

    governor::GovernedRun result;
    result.run.mode = Mode::Exact;
    result.run.segments = segment_timings(path, ms);
    if (path.segments.empty()) return result;

    std::unique_ptr<sim::GovernedDut> dut = info->make();
    const std::string trace = sim::trace_file_from_env("decas_" + info->name);
    if (!trace.empty() && !dut->open_trace(trace)) {
        throw InternalError("DECAS_TRACE is set but the verilated cores were built without tracing");
    }
    dut->reset(2);
    const auto fail = [&](const std::string& what) {
        dut->flush_trace();
        throw InternalError("verilated governed core " + info->name + ": " + what);
    };

    const std::size_t count = path.segments.size();
    // The loader: segment `profile_of` is the next profile to send, `image_of` the next image;
    // an image goes only after its own profile (so the governor has it at the activation).
    std::size_t profile_of = 0, profile_word = 0, image_of = 0, image_word = 0;
    std::vector<std::uint32_t> profile = governor::profile_words(plan.profiles[0]);
    std::vector<std::uint32_t> image = make_load_image(path.segments[0], ms[0], 0, config);
    std::size_t running = 0;  // segment of the next o_tick
    std::uint64_t clock = 0;  // loop clocks
    std::optional<std::uint64_t> first_busy;
    std::uint64_t iterations = 0;
    bool segment_started = false;  // the running segment's first o_tick was seen
    // No fire for this long while busy means the governor is stuck (a feed of one register
    // unit per clock still fires within 2^(CF+SH) clocks per 2^-CF BLU; the plan's feeds are
    // far above that): bound the run by its planned time instead.
    const double planned_clocks = plan.plan.ideal_time * plan.request.clock_hz;
    const std::uint64_t clock_limit = static_cast<std::uint64_t>(std::min(4.0 * planned_clocks + 1e6, 1e15));

    while (running < count) {
        sim::GovernedInputs in;
        const bool send_profile = profile_of < count;
        in.gv_valid = send_profile;
        in.gv_data = send_profile ? profile[profile_word] : 0;
        in.gv_last = send_profile && profile_word + 1 == profile.size();
        const bool send_image = image_of < count && image_of < profile_of;
        in.ld_valid = send_image;
        in.ld_data = send_image ? image[image_word] : 0;
        in.ld_last = send_image && image_word + 1 == image.size();
        dut->set_inputs(in);
        dut->eval();
        const sim::GovernedOutputs before = dut->outputs();
        if (before.core.busy && !first_busy) first_busy = clock;
        dut->tick();
        const sim::GovernedOutputs out = dut->outputs();
        if (send_profile && before.gv_ready && ++profile_word == profile.size()) {
            profile_word = 0;
            if (++profile_of < count) profile = governor::profile_words(plan.profiles[profile_of]);
        }
        if (send_image && before.core.ld_ready && ++image_word == image.size()) {
            image_word = 0;
            if (++image_of < count) {
                image = make_load_image(path.segments[image_of], ms[image_of], static_cast<std::uint32_t>(image_of & kTagMask),
                                        config);
            }
        }
        ++clock;
        if (out.core.ld_errors != 0 || out.gv_ld_errors != 0) fail("a load frame was rejected");
        if (out.core.fault) fail(std::string("o_fault (") + fault_code_name(out.core.fault_code) + ") in segment " + std::to_string(running));
        if (out.gv_fault) fail("governor fault " + std::to_string(out.gv_fault_code) + " in segment " + std::to_string(running));
        if (first_busy && !out.core.busy && !out.core.tick && running < count) {
            throw InputError("--backend verilator with --feed: the load stream could not keep up: the core ran out of "
                             "segments before segment " + std::to_string(running) + " (an underrun; the model assumes "
                             "the queue never runs dry): lower --feed or raise --clock-hz");
        }
        if (clock > clock_limit) fail("no progress after " + std::to_string(clock) + " clocks in segment " + std::to_string(running));
        if (!out.core.tick) continue;
        if (out.core.tag != (running & kTagMask)) fail("o_tag " + std::to_string(out.core.tag) + ", expected segment " + std::to_string(running));
        if ((out.core.step >> axes) != 0) fail("stepped an axis the path does not have");
        const std::uint64_t tick = clock - 1 - *first_busy;
        if (!segment_started) result.run.segments[running].first_tick = tick;
        segment_started = true;
        if (out.core.step != 0) {
            StepRecord record;
            record.tick = tick;
            record.segment = static_cast<int>(running);
            for (int a = 0; a < axes; ++a) {
                if ((out.core.step >> a) & 1U) record.step[static_cast<std::size_t>(a)] = ((out.core.dir >> a) & 1U) ? -1 : 1;
            }
            result.run.steps.push_back(record);
        }
        if (options.trace_iterations) result.iteration_clocks.push_back(tick);
        ++iterations;
        result.clocks = tick + 1;
        if (out.core.seg_last) {
            ++running;
            segment_started = false;
        }
    }
    dut->close_trace();
    result.run.total_iterations = iterations;
    return result;
}

}  // namespace decas::verilator_backend
