// run.cpp -- whole-path runs through the model.
#include "decas/kernel/run.hpp"

#include <string>

#include "decas/kernel/errors.hpp"

namespace decas {

std::vector<SegmentTiming> segment_timings(const Path& path, const std::vector<int>& ms) {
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

RunResult run_path(const Path& path, const RunOptions& options) {
    RunResult result;
    result.mode = options.mode;
    result.segments = segment_timings(path, plan_path(path, options.mode, options.m));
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

}  // namespace decas
