// test_helpers.hpp -- shared helpers of the importer tests.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "decas/kernel/errors.hpp"
#include "decas/import/geometry.hpp"
#include "decas/import/import.hpp"

namespace decas::import::testing {

inline std::vector<DPoint> as_double(const Segment& s) {
    std::vector<DPoint> out;
    for (const Point& p : s.points) out.emplace_back(p.begin(), p.end());
    return out;
}

// Largest |distance(B(t)) - expected| for a Bezier segment, given a distance function.
template <typename Distance>
double max_deviation(const Segment& s, Distance distance, int samples = 200) {
    double worst = 0;
    const auto pts = as_double(s);
    for (int i = 0; i <= samples; ++i) worst = std::max(worst, distance(bezier_point(pts, double(i) / samples)));
    return worst;
}

// The message of the InputError that `body` throws ("" if none).
template <typename Body>
std::string input_error(Body&& body) {
    try {
        body();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

inline void expect_continuous(const Path& path) {
    for (std::size_t i = 1; i < path.segments.size(); ++i)
        EXPECT_EQ(path.segments[i].points.front(), path.segments[i - 1].points.back()) << "segment " << i;
}

// Rounding each control point moves the curve by at most 0.5 BLU per axis (convex combination).
inline double rounding_bound(int axes) { return 0.5 * std::sqrt(double(axes)); }

}  // namespace decas::import::testing
