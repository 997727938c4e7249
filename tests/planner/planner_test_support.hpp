// planner_test_support.hpp -- references for the planner tests, independent of the planner's
// own quadrature: long-double Simpson integration of |B'|, dense polylines, test curves.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/test/random_segments.hpp"

namespace decas::planner::test {

// A segment of these control points, no feed, not rapid.
inline Segment bezier(std::vector<Point> points) {
    Segment segment;
    segment.points = std::move(points);
    return segment;
}

// B(u) of one axis in long double, relative to the first control point.
inline long double point_axis(const Segment& segment, int axis, long double u) {
    std::array<long double, 16> w{};
    const int n = segment.degree();
    for (int k = 0; k <= n; ++k) w[k] = static_cast<long double>(segment.points[k][axis] - segment.points[0][axis]);
    for (int level = 1; level <= n; ++level) {
        for (int k = 0; k + level <= n; ++k) w[k] = (1 - u) * w[k] + u * w[k + 1];
    }
    return w[0];
}

// |B'(u)| in long double, from the hodograph.
inline long double speed(const Segment& segment, long double u) {
    const int n = segment.degree();
    long double sum = 0;
    for (std::size_t axis = 0; axis < segment.points[0].size(); ++axis) {
        std::array<long double, 16> w{};
        for (int k = 0; k < n; ++k) w[k] = n * static_cast<long double>(segment.points[k + 1][axis] - segment.points[k][axis]);
        for (int level = 1; level < n; ++level) {
            for (int k = 0; k + level < n; ++k) w[k] = (1 - u) * w[k] + u * w[k + 1];
        }
        sum += w[0] * w[0];
    }
    return std::sqrt(sum);
}

// |B'|^3 / |B' x B''| of a planar segment, in long double.
inline long double radius_of_curvature(const Segment& segment, long double u) {
    const long double h = 1e-5L;
    auto at = [&](int axis, long double t) { return point_axis(segment, axis, t); };
    // Central differences of B in long double: plenty for a radius to 1e-6 on a smooth cubic.
    const long double dx = (at(0, u + h) - at(0, u - h)) / (2 * h), dy = (at(1, u + h) - at(1, u - h)) / (2 * h);
    const long double ddx = (at(0, u + h) - 2 * at(0, u) + at(0, u - h)) / (h * h);
    const long double ddy = (at(1, u + h) - 2 * at(1, u) + at(1, u - h)) / (h * h);
    const long double speed = std::sqrt(dx * dx + dy * dy);
    return speed * speed * speed / std::abs(dx * ddy - dy * ddx);
}

// Integral of |B'| over [a, b], composite Simpson with `panels` (even) panels in long double
// (error of order h^4: far below the 1e-9 the tests ask for on smooth integrands).
inline long double reference_length(const Segment& segment, long double a, long double b, int panels = 1 << 14) {
    const long double h = (b - a) / panels;
    long double sum = speed(segment, a) + speed(segment, b);
    for (int k = 1; k < panels; ++k) sum += (k % 2 ? 4 : 2) * speed(segment, a + k * h);
    return sum * h / 3;
}

// Length of the polyline through B(k / pieces), k = 0..pieces, in long double.
inline long double polyline_length(const Segment& segment, int pieces) {
    const int axes = static_cast<int>(segment.points[0].size());
    std::vector<long double> previous(axes), current(axes);
    for (int a = 0; a < axes; ++a) previous[a] = point_axis(segment, a, 0);
    long double total = 0;
    for (int k = 1; k <= pieces; ++k) {
        long double sum = 0;
        for (int a = 0; a < axes; ++a) {
            current[a] = point_axis(segment, a, static_cast<long double>(k) / pieces);
            sum += (current[a] - previous[a]) * (current[a] - previous[a]);
        }
        total += std::sqrt(sum);
        previous.swap(current);
    }
    return total;
}

// The usual cubic of a quarter circle of radius r about the origin, handles 0.5523 r (the
// kappa that makes the cubic pass through the arc's midpoint), rounded to BLU.
inline Segment quarter_circle(std::int64_t r) {
    const auto h = static_cast<std::int64_t>(std::llround(0.5522847498 * static_cast<double>(r)));
    return bezier({{r, 0}, {r, h}, {h, r}, {0, r}});
}

// Control points uniform in [-spread, spread] on every axis.
inline Segment random_bezier(std::mt19937_64& rng, int degree, int axes, std::int64_t spread) {
    Segment segment;
    for (int k = 0; k <= degree; ++k) {
        Point p(axes);
        for (auto& c : p) c = decas::uniform_int(rng, -spread, spread);
        segment.points.push_back(p);
    }
    return segment;
}

}  // namespace decas::planner::test
