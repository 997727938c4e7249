// segment_stats.cpp -- one segment run alone, measured at every iteration (segment_stats.hpp).
#include "decas/analysis/segment_stats.hpp"

#include <algorithm>
#include <cmath>

#include "decas/geometry/bezier.hpp"
#include "decas/kernel/cascade.hpp"

namespace decas {

SegmentStats measure_segment(const Segment& segment, Mode mode, int m) {
    auto cascade = make_cascade(segment, mode, m);
    const int axes = cascade->axes();
    const int n = segment.degree();
    // Coordinates relative to P_0 keep double evaluation exact to ~1e-9 BLU. The tool starts at
    // the lattice point nearest P_0: `start_offset` from P_0 (0 without fraction bits).
    const int f = segment.fraction_bits;
    const Point start = nearest_lattice_point(segment.points[0], f);
    double control[kMaxAxes][kMaxDegree + 1];
    double start_offset[kMaxAxes];
    for (int a = 0; a < axes; ++a) {
        for (int k = 0; k <= n; ++k) control[a][k] = std::ldexp(static_cast<double>(segment.points[k][a] - segment.points[0][a]), -f);
        start_offset[a] = std::ldexp(static_cast<double>((start[a] << f) - segment.points[0][a]), -f);
    }
    std::int64_t offset[kMaxAxes] = {};
    SegmentStats stats;
    const double scale = 1.0 / static_cast<double>(cascade->iterations());
    while (!cascade->done()) {
        const StepVector step = cascade->step();
        const double u = static_cast<double>(cascade->iteration()) * scale;
        for (int a = 0; a < axes; ++a) {
            offset[a] += step[a];
            stats.steps += step[a] != 0;
            double w[kMaxDegree + 1];
            std::copy(control[a], control[a] + n + 1, w);
            const double exact = segment.rational()
                                     ? bezier_point(segment, u)[a] - std::ldexp(static_cast<double>(segment.points[0][a]), -f)
                                     : de_casteljau_in_place(w, n, u);
            stats.max_axis_error =
                std::max(stats.max_axis_error, std::fabs(start_offset[a] + static_cast<double>(offset[a]) - exact));
        }
        ++stats.iterations;
    }
    const Point end = nearest_lattice_point(segment.points.back(), f);
    for (int a = 0; a < axes; ++a) {
        stats.closure = std::max(stats.closure, std::fabs(static_cast<double>(start[a] + offset[a] - end[a])));
    }
    return stats;
}

}  // namespace decas
