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

// A random segment of `degree` with `fraction_bits` fraction bits: coordinates in units of
// 2^-F BLU, uniform in |c| < 2^(range + F).
inline Segment random_fractional_segment(std::mt19937_64& rng, int degree, int axes, int fraction_bits, int range) {
    std::uniform_int_distribution<std::int64_t> coordinate(-(std::int64_t{1} << (range + fraction_bits)) + 1,
                                                           (std::int64_t{1} << (range + fraction_bits)) - 1);
    Segment segment;
    segment.fraction_bits = fraction_bits;
    for (int k = 0; k <= degree; ++k) {
        Point p;
        for (int a = 0; a < axes; ++a) p.push_back(coordinate(rng));
        segment.points.push_back(p);
    }
    return segment;
}

// A random rational segment: random_fractional_segment with weights in [2^(bits-4), 2^bits)
// (spread up to 1:16, and more with `spread_log2`).
inline Segment random_rational_segment(std::mt19937_64& rng, int degree, int axes, int fraction_bits, int range,
                                       int bits = 24, int spread_log2 = 4) {
    Segment segment = random_fractional_segment(rng, degree, axes, fraction_bits, range);
    for (int k = 0; k <= degree; ++k) {
        segment.weights.push_back(uniform_int(rng, std::int64_t{1} << (bits - spread_log2), (std::int64_t{1} << bits) - 1));
    }
    return segment;
}

}  // namespace decas::test
