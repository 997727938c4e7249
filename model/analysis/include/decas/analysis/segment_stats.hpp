// segment_stats.hpp -- one segment run alone from its P_0, measured at every iteration against
// the curve point of the same u: what algorithm exploration and the paper-mode figures need.
// (analyse.hpp measures whole step files against paths; this measures the cascade directly.)
//
// Errors: paper mode may throw CascadeOverflow (kernel/cascade.hpp) when m is too small;
// choose m with choose_m or m_is_valid first.
#pragma once

#include <cstdint>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"

namespace decas {

struct SegmentStats {
    double max_axis_error = 0;  // BLU, over all iterations and axes
    double closure = 0;         // max over axes |end - P_d|
    std::uint64_t iterations = 0;
    std::uint64_t steps = 0;    // sum over axes of |step|
};
SegmentStats measure_segment(const Segment& segment, Mode mode, int m);

}  // namespace decas
