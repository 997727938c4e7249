// analyse.cpp -- replays a step stream from the path's start and measures it against the
// exact curves: closure per segment, contour error (distance to the curve), axis error.
#include "decas/analysis/analyse.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "decas/analysis/curve_distance.hpp"
#include "decas/geometry/bezier.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {

Report analyse(const Path& path, const StepFile& steps, const AnalysisOptions& options) {
    const int axes = path.axis_count();
    if (steps.axes != axes) {
        throw InputError("step file has " + std::to_string(steps.axes) + " axes, the path has " + std::to_string(axes));
    }
    if (steps.start != path.start()) throw InputError("step file's start is not the path's first point");
    const std::size_t segment_count = path.segments.size();
    if (!steps.steps.empty() && steps.steps.back().segment >= static_cast<int>(segment_count)) {
        throw InputError("step file names segment " + std::to_string(steps.steps.back().segment) + ", the path has " +
                         std::to_string(segment_count));
    }
    const bool have_timing = steps.timings.size() == segment_count;
    const RunResult* run = options.run;
    // A clock run's step ticks are clocks; the iteration of a step is found in the trace.
    const std::vector<std::uint64_t>* clocks = steps.clock_ticks() ? options.iteration_clocks : nullptr;
    const bool axis_errors = run && (!steps.clock_ticks() || clocks);
    if (clocks && run && clocks->size() != run->total_iterations) {
        throw std::invalid_argument("analyse: " + std::to_string(clocks->size()) + " iteration clocks for a run of " +
                                    std::to_string(run->total_iterations) + " iterations");
    }

    Report report;
    report.mode = steps.mode ? mode_name(*steps.mode) : "unknown";
    if (steps.chords) {  // the chord baseline: lines, no cascade mode
        report.mode.clear();
        report.interpolator = "chords";
        report.chord_tolerance = steps.chords->tolerance;
        report.chords = steps.chords->chords;
    } else if (!steps.mode) {
        report.interpolator = "unknown";
    }
    report.axes = axes;
    report.axis_names = path.axes;
    report.steps.assign(axes, 0);
    report.contour_trace.reserve(steps.steps.size());
    if (axis_errors) report.max_axis_error = 0.0;
    if (steps.clock_hz) {
        report.clock_hz = *steps.clock_hz;
        report.time_s = steps.steps.empty() ? 0.0 : static_cast<double>(steps.steps.back().tick) / *steps.clock_hz;
    }
    std::uint64_t first_iteration = 0;  // of the segment, over the whole run

    const Point start = path.start();
    DPoint position(start.begin(), start.end());
    std::size_t next = 0;
    for (std::size_t i = 0; i < segment_count; ++i) {
        const Segment& segment = path.segments[i];
        SegmentReport seg;
        seg.degree = segment.degree();
        seg.rapid = segment.rapid;
        if (have_timing) {
            seg.m = steps.timings[i].m;
            seg.iterations = steps.timings[i].iterations;
        }
        if (options.notes && i < options.notes->size()) {
            seg.approximation_error = (*options.notes)[i].approximation_error;
            seg.source = (*options.notes)[i].source;
            seg.machine = (*options.notes)[i].machine;
            seg.piece_of = (*options.notes)[i].piece_of;
        }
        if (axis_errors) seg.axis_error = 0.0;
        const CurveDistance curve(segment);
        double u_hint = 0;
        while (next < steps.steps.size() && steps.steps[next].segment == static_cast<int>(i)) {
            const StepRecord& record = steps.steps[next++];
            for (int a = 0; a < axes; ++a) {
                position[a] += record.step[a];
                report.steps[a] += record.step[a] != 0 ? 1 : 0;
            }
            ++seg.steps;
            if (axis_errors) {
                const SegmentTiming& t = run->segments[i];
                std::uint64_t iteration = record.tick - t.first_tick;  // within the segment, from 0
                if (clocks) {
                    const auto begin = clocks->begin() + static_cast<std::ptrdiff_t>(first_iteration);
                    const auto end = begin + static_cast<std::ptrdiff_t>(t.iterations);
                    iteration = static_cast<std::uint64_t>(std::lower_bound(begin, end, record.tick) - begin);
                }
                u_hint = static_cast<double>(iteration + 1) / static_cast<double>(t.iterations);
                const DPoint exact = bezier_point(segment, u_hint);
                for (int a = 0; a < axes; ++a) seg.axis_error = std::max(*seg.axis_error, std::fabs(position[a] - exact[a]));
            }
            const double error = curve.distance(position, u_hint);
            seg.contour_error = std::max(seg.contour_error, error);
            report.contour_trace.push_back(static_cast<float>(error));
            if (options.progress && next % 65536 == 0) options.progress(next, steps.steps.size());
        }
        // Against the lattice point the segment must land on: its end, rounded (4.7).
        const Point end = nearest_lattice_point(segment.points.back(), segment.fraction_bits);
        for (int a = 0; a < axes; ++a) seg.closure = std::max(seg.closure, std::fabs(position[a] - static_cast<double>(end[a])));
        report.closure_error = std::max(report.closure_error, seg.closure);
        report.max_contour_error = std::max(report.max_contour_error, seg.contour_error);
        if (axis_errors) report.max_axis_error = std::max(*report.max_axis_error, *seg.axis_error);
        if (run) first_iteration += run->segments[i].iterations;
        report.per_segment.push_back(seg);
    }
    if (options.progress) options.progress(steps.steps.size(), steps.steps.size());
    if (run) {
        report.iterations = run->total_iterations;
    } else if (have_timing && steps.clock_ticks()) {
        for (const SegmentTiming& t : steps.timings) report.iterations += t.iterations;
    } else if (have_timing) {
        report.iterations = steps.timings.back().first_tick + steps.timings.back().iterations;
    } else if (steps.clock_ticks()) {
        report.iterations = steps.steps.size();  // no timings: at least one iteration per step line
    } else {
        report.iterations = steps.steps.empty() ? 0 : steps.steps.back().tick + 1;
    }
    return report;
}

}  // namespace decas
