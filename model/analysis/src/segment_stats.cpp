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
    // Coordinates relative to P_0 keep double evaluation exact to ~1e-9 BLU.
    double control[kMaxAxes][kMaxDegree + 1];
    for (int a = 0; a < axes; ++a) {
        for (int k = 0; k <= n; ++k) control[a][k] = static_cast<double>(segment.points[k][a] - segment.points[0][a]);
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
            const double exact = de_casteljau_in_place(w, n, u);
            stats.max_axis_error = std::max(stats.max_axis_error, std::fabs(static_cast<double>(offset[a]) - exact));
        }
        ++stats.iterations;
    }
    for (int a = 0; a < axes; ++a) {
        const double end = static_cast<double>(segment.points[0][a] + offset[a]);
        stats.closure = std::max(stats.closure, std::fabs(end - static_cast<double>(segment.points.back()[a])));
    }
    return stats;
}

}  // namespace decas
