// run.cpp -- whole-path runs through the model.
#include "decas/kernel/run.hpp"

#include <algorithm>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>

#include "decas/kernel/errors.hpp"

namespace decas {

namespace {

constexpr std::uint64_t kSaturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return b > kSaturated - a ? kSaturated : a + b; }

void require_one_m_per_segment(const Path& path, std::size_t count, const char* function) {
    if (count != path.segments.size()) {
        throw std::invalid_argument(std::string(function) + ": " + std::to_string(count) + " values for " +
                                    std::to_string(path.segments.size()) + " segments");
    }
}

// Exact mode: how often axis `axis` of `segment` can step (see step_record_bound).
std::uint64_t exact_axis_step_bound(const Segment& segment, int axis) {
    std::uint64_t length = 0;
    int sign_changes = 0;
    int last_sign = 0;
    for (std::size_t k = 0; k + 1 < segment.points.size(); ++k) {
        const std::int64_t leg = segment.points[k + 1][axis] - segment.points[k][axis];
        length = saturating_add(length, static_cast<std::uint64_t>(leg < 0 ? -leg : leg));
        const int sign = (leg > 0) - (leg < 0);
        if (sign != 0 && last_sign != 0 && sign != last_sign) ++sign_changes;
        if (sign != 0) last_sign = sign;
    }
    if (length == 0) return 0;  // the coordinate is constant: no step
    // The length in BLU, rounded up (points in 2^-F BLU).
    const int f = segment.fraction_bits;
    const std::uint64_t blu = (length >> f) + ((length & ((std::uint64_t{1} << f) - 1)) != 0);
    return saturating_add(blu, static_cast<std::uint64_t>(sign_changes) + 1);
}

}  // namespace

std::vector<SegmentTiming> segment_timings(const Path& path, const std::vector<int>& ms) {
    require_one_m_per_segment(path, ms.size(), "segment_timings");
    std::vector<SegmentTiming> timings;
    std::uint64_t tick = 0;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        SegmentTiming timing;
        timing.degree = path.segments[i].degree();
        timing.m = ms[i];
        timing.first_tick = tick;
        timing.iterations = std::uint64_t{1} << ms[i];
        tick += timing.iterations;
        timings.push_back(timing);
    }
    return timings;
}

std::uint64_t step_record_bound(const Path& path, Mode mode, const std::vector<SegmentTiming>& timings) {
    require_one_m_per_segment(path, timings.size(), "step_record_bound");
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        std::uint64_t records = timings[i].iterations;
        // A rational segment: no bound from the legs; at most one record per iteration.
        if (lands_exactly(mode) && !path.segments[i].rational()) {
            std::uint64_t steps = 0;
            for (int a = 0; a < path.axis_count(); ++a) steps = saturating_add(steps, exact_axis_step_bound(path.segments[i], a));
            records = std::min(records, steps);
        }
        total = saturating_add(total, records);
    }
    return total;
}

RunResult run_planned(const Path& path, const std::vector<int>& ms, const RunOptions& options) {
    RunResult result;
    result.mode = options.mode;
    result.segments = segment_timings(path, ms);
    if (options.reserve_steps > 0) {
        try {
            result.steps.reserve(options.reserve_steps);
        } catch (const std::bad_alloc&) {
            // Only an optimisation: a bound far above the real count may be more than the system
            // lends at once; the vector then grows as it needs.
        }
    }
    const std::uint64_t total = result.segments.back().first_tick + result.segments.back().iterations;
    constexpr std::uint64_t kReportEvery = std::uint64_t{1} << 20;  // iterations between progress reports
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const SegmentTiming& timing = result.segments[i];
        auto cascade = make_cascade(path.segments[i], options.mode, timing.m, options.scale_degree);
        const int axes = cascade->axes();
        std::uint64_t tick = timing.first_tick;
        while (!cascade->done()) {
            const StepVector step = cascade->step();
            // plan_path's dry run rules this out; kept so that no wrong step can slip through.
            if (cascade->overflowed()) throw InputError("segment " + std::to_string(i) + ": " + cascade->overflow()->describe());
            bool any = false;
            for (int a = 0; a < axes; ++a) any |= step[a] != 0;
            if (any) result.steps.push_back(StepRecord{tick, static_cast<int>(i), step});
            ++tick;
            if (options.progress && tick % kReportEvery == 0) options.progress(tick, total);
        }
    }
    result.total_iterations = total;
    if (options.progress) options.progress(total, total);
    return result;
}

RunResult run_path(const Path& path, const RunOptions& options) {
    return run_planned(path, plan_path(path, options.mode, options.m), options);
}

}  // namespace decas
