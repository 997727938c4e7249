// test_support.hpp -- random segments and exact curve evaluation shared by the model tests.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "decas/kernel/path.hpp"
#include "decas/test/random_segments.hpp"

namespace decas::test {

using decas::random_segment;

// B(u) on one axis, de Casteljau in long double, relative to the first control point so that
// large absolute coordinates keep full precision.
inline long double bezier_axis(const Segment& segment, int axis, long double u) {
    std::array<long double, 16> w{};
    const int n = segment.degree();
    const auto origin = segment.points[0][axis];
    for (int k = 0; k <= n; ++k) w[k] = static_cast<long double>(segment.points[k][axis] - origin);
    for (int level = 1; level <= n; ++level) {
        for (int k = 0; k + level <= n; ++k) w[k] = (1 - u) * w[k] + u * w[k + 1];
    }
    return w[0] + static_cast<long double>(origin);
}

}  // namespace decas::test
