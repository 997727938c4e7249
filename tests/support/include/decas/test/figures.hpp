// figures.hpp -- the accuracy figures of a mode over a fixed set of random segments: what
// docs/paper-mode.md reports and tests/test_paper_mode.cpp pins.
#pragma once

#include <cstdint>

#include "decas/kernel/defs.hpp"

namespace decas {

struct ModeFigures {
    int segments = 0;
    double mean_max_axis_error = 0;   // mean over segments of each segment's largest axis error
    double max_axis_error = 0;        // largest over all
    double max_closure = 0;           // largest |end - P_d| (BLU)
    int not_closed = 0;               // segments whose end is not P_d
};

// `count` random segments of `degree` on `axes` axes with legs up to `max_leg` BLU, from `seed`.
ModeFigures mode_figures(Mode mode, int degree, int axes, std::int64_t max_leg, int count, std::uint64_t seed);

}  // namespace decas
