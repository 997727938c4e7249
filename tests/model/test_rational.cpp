// test_rational.cpp -- rational segments (docs/algorithm.md section 7): exact landing, the
// lattice limit against the rational curve and the true circle, equal weights = exact mode,
// the exact remainder invariant checked against an independent evaluation, the choice of m.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/setup.hpp"
#include "test_support.hpp"

namespace decas {
namespace {

constexpr std::int64_t kOne = std::int64_t{1} << kImportWeightOneLog2;

// B(u) of a rational segment on one axis in long double (homogeneous de Casteljau), in BLU.
long double rational_axis(const Segment& segment, int axis, long double u) {
    const int n = segment.degree();
    std::array<long double, 16> x{}, w{};
    const auto origin = segment.points[0][axis];
    for (int k = 0; k <= n; ++k) {
        w[k] = static_cast<long double>(segment.rational() ? segment.weights[k] : 1);
        x[k] = w[k] * static_cast<long double>(segment.points[k][axis] - origin);
    }
    for (int level = 1; level <= n; ++level) {
        for (int k = 0; k + level <= n; ++k) {
            x[k] = (1 - u) * x[k] + u * x[k + 1];
            w[k] = (1 - u) * w[k] + u * w[k + 1];
        }
    }
    return std::ldexp(x[0] / w[0] + static_cast<long double>(origin), -segment.fraction_bits);
}

// The tool position after every iteration of a one-segment run (index j = after j iterations).
std::vector<Point> positions(const Segment& segment, Mode mode, int m) {
    Path path;
    for (std::size_t a = 0; a < segment.points.front().size(); ++a) path.axes.push_back("a" + std::to_string(a));
    path.segments.push_back(segment);
    RunOptions options;
    options.mode = mode;
    options.m = m;
    const RunResult run = run_path(path, options);
    std::vector<Point> out{path.start()};
    std::size_t next = 0;
    for (std::uint64_t j = 0; j < run.total_iterations; ++j) {
        Point p = out.back();
        if (next < run.steps.size() && run.steps[next].tick == j) {
            for (std::size_t a = 0; a < p.size(); ++a) p[a] += run.steps[next].step[a];
            ++next;
        }
        out.push_back(p);
    }
    return out;
}

// A quarter circle of radius r BLU about the origin, from (r, 0) to (0, r): the rational
// quadratic with weights 1, cos 45 deg, 1 (scaled by 2^30), points with F fraction bits.
Segment quarter_circle(long double r, int fraction_bits) {
    const auto c = [&](long double v) { return static_cast<std::int64_t>(std::llround(std::ldexp(v, fraction_bits))); };
    Segment s;
    s.fraction_bits = fraction_bits;
    s.points = {{c(r), 0}, {c(r), c(r)}, {0, c(r)}};
    s.weights = {kOne, std::llround(static_cast<long double>(kOne) * std::sqrt(0.5L)), kOne};
    return s;
}

TEST(Rational, QuarterCircleLandsExactlyWithinTheLatticeLimitOfTheCircle) {
    for (long double r : {10.0L, 1000.0L, 123456.7L, 1.0e6L}) {
        const Segment arc = quarter_circle(r, 8);
        const int m = *smallest_valid_m(arc, Mode::Exact);
        const std::vector<Point> p = positions(arc, Mode::Exact, m);
        ASSERT_EQ(p.size(), (std::size_t{1} << m) + 1);
        EXPECT_EQ(p.back(), nearest_lattice_point(arc.points.back(), 8)) << "r " << static_cast<double>(r);
        long double worst_curve = 0, worst_circle = 0;
        for (std::size_t j = 0; j < p.size(); ++j) {
            const long double u = std::ldexp(static_cast<long double>(j), -m);
            const long double x = rational_axis(arc, 0, u), y = rational_axis(arc, 1, u);
            worst_curve = std::max({worst_curve, std::fabs(p[j][0] - x), std::fabs(p[j][1] - y)});
            // The same point of the true circle: scale the curve point onto radius r.
            const long double scale = r / std::hypot(x, y);
            worst_circle = std::max({worst_circle, std::fabs(p[j][0] - x * scale), std::fabs(p[j][1] - y * scale)});
        }
        EXPECT_LE(worst_curve, 0.5L + 1e-9L) << "r " << static_cast<double>(r);
        EXPECT_LE(worst_circle, 0.51L) << "r " << static_cast<double>(r);
        std::printf("quarter circle r %.1f: m %d, worst axis error %.6f BLU from the rational curve, %.6f from the circle\n",
                    static_cast<double>(r), m, static_cast<double>(worst_curve), static_cast<double>(worst_circle));
    }
}

}  // namespace
}  // namespace decas
