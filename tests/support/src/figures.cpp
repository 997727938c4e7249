// figures.cpp -- the accuracy figures of a mode over reproducible random segments (figures.hpp).
#include "decas/test/figures.hpp"

#include <algorithm>
#include <random>

#include "decas/analysis/segment_stats.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/test/random_segments.hpp"

namespace decas {

ModeFigures mode_figures(Mode mode, int degree, int axes, std::int64_t max_leg, int count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    ModeFigures figures;
    for (int i = 0; i < count; ++i) {
        const Segment segment = random_segment(rng, degree, axes, max_leg);
        const SegmentStats stats = measure_segment(segment, mode, choose_m(segment, mode, 0, i));
        ++figures.segments;
        figures.mean_max_axis_error += stats.max_axis_error;
        figures.max_axis_error = std::max(figures.max_axis_error, stats.max_axis_error);
        figures.max_closure = std::max(figures.max_closure, stats.closure);
        figures.not_closed += stats.closure > 0 ? 1 : 0;
    }
    if (count > 0) figures.mean_max_axis_error /= count;
    return figures;
}

}  // namespace decas
