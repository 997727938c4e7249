// random_segments.hpp -- reproducible random numbers and Bezier segments for tests and
// benchmarks (plain modulo mapping, the same on every standard library).
//
// uniform_int is the one random-integer primitive of the tests. On it stand three stimulus
// generators, each for its own purpose: random_segment here (one segment anywhere in the
// coordinate range, short legs: figures and benchmarks), the lockstep bench's corner-case kinds
// (tests/lockstep/lockstep.cpp: near the limits, full-speed legs, degenerate) and its continuous
// multi-segment paths (tests/lockstep/test_util.hpp).
#pragma once

#include <cstdint>
#include <random>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"

namespace decas {

// A uniform integer in [lo, hi]. Not std::uniform_int_distribution, whose output differs between
// standard libraries: fixed seeds give the same numbers everywhere.
inline std::int64_t uniform_int(std::mt19937_64& rng, std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
}

// A random segment of `degree` on `axes` axes: a base point anywhere in the coordinate range
// and control legs up to `max_leg`, so that m stays small while coordinates reach the limits.
inline Segment random_segment(std::mt19937_64& rng, int degree, int axes, std::int64_t max_leg,
                              std::int64_t limit = kCoordLimit) {
    Segment segment;
    auto uniform = [&rng](std::int64_t lo, std::int64_t hi) { return uniform_int(rng, lo, hi); };
    const std::int64_t reach = limit - max_leg * degree;
    Point base;
    for (int a = 0; a < axes; ++a) base.push_back(uniform(-reach, reach));
    for (int k = 0; k <= degree; ++k) {
        Point p;
        for (int a = 0; a < axes; ++a) p.push_back(base[a] + (k == 0 ? 0 : uniform(-max_leg, max_leg)));
        segment.points.push_back(p);
    }
    return segment;
}

}  // namespace decas
