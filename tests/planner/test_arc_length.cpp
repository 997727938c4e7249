// test_arc_length.cpp -- decas::planner::ArcLength against closed forms and long-double
// references: lines, a parabola, a cubic quarter circle, a cusp, a degree-15 curve on 6 axes.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "decas/planner/arc_length.hpp"
#include "planner_test_support.hpp"

namespace {

using decas::Segment;
using decas::planner::ArcLength;
using decas::planner::kArcLengthTolerance;
using namespace decas::planner::test;

void expect_length(const Segment& segment, long double reference) {
    const ArcLength arc(segment);
    const double error = std::abs(arc.length() - static_cast<double>(reference));
    EXPECT_LE(error, kArcLengthTolerance * static_cast<double>(reference)) << "length " << arc.length();
    EXPECT_LE(arc.error_estimate(), kArcLengthTolerance * arc.length());
    // The margin the quadrature keeps below the promise (docs/feed.md, "Arc length").
    EXPECT_LE(error, 1e-9 * static_cast<double>(reference));
    // The estimate bounds the true error, up to the rounding of the sums.
    EXPECT_LE(error, arc.error_estimate() + 1e-13 * arc.length()) << "estimate " << arc.error_estimate();
}

TEST(ArcLength, LineIsTheDistance) {
    expect_length(bezier({{0, 0}, {3000, 4000}}), 5000);
    expect_length(bezier({{1, 2, 3, 4, 5, 6}, {2, 4, 6, 8, 10, 12}}), std::sqrt(91.0L));
}

TEST(ArcLength, LineWithUnevenSpeedIsStillTheDistance) {
    // Collinear control points far from evenly spaced: |B'| varies by a factor of hundreds.
    expect_length(bezier({{0, 0}, {2, 1}, {4, 2}, {6000, 3000}}), std::sqrt(6000.0L * 6000 + 3000.0L * 3000));
}

TEST(ArcLength, QuadraticClosedForm) {
    const Segment segment = bezier({{0, 0}, {1000, 3000}, {4000, 0}});
    // B'(u) = 2 (a + b u), a = P1 - P0, b = P2 - 2 P1 + P0; L = 2 * integral of |a + b u|.
    const long double ax = 1000, ay = 3000, bx = 2000, by = -6000;
    const long double qa = bx * bx + by * by, qb = 2 * (ax * bx + ay * by), qc = ax * ax + ay * ay;
    auto primitive = [&](long double u) {
        const long double q = std::sqrt(qa * u * u + qb * u + qc);
        return (2 * qa * u + qb) * q / (4 * qa) +
               (4 * qa * qc - qb * qb) / (8 * qa * std::sqrt(qa)) * std::log(2 * std::sqrt(qa) * q + 2 * qa * u + qb);
    };
    expect_length(segment, 2 * (primitive(1) - primitive(0)));
}

TEST(ArcLength, CubicQuarterCircleAgainstLongDoubleQuadrature) {
    const Segment segment = quarter_circle(1000000);
    const long double reference = reference_length(segment, 0, 1);
    expect_length(segment, reference);
    // The cubic stays within 2.8e-4 of the circle, so its length does too.
    EXPECT_NEAR(static_cast<double>(reference), std::numbers::pi / 2 * 1e6, 2.8e-4 * 1e6);
}

TEST(ArcLength, Degree15OnSixAxesAgainstDensePolyline) {
    std::mt19937_64 rng(15);
    const Segment segment = random_bezier(rng, 15, 6, 100000);
    // Chords of 2^15 and 2^16 pieces, Richardson-extrapolated (the chord error is O(h^2)).
    const long double coarse = polyline_length(segment, 1 << 15), fine = polyline_length(segment, 1 << 16);
    expect_length(segment, (4 * fine - coarse) / 3);
}

TEST(ArcLength, InteriorCuspHasNoNaN) {
    // B'(1/3) = 0 (hodograph H2 = -4 (H0 + H1)): the curve comes to rest and leaves at an angle,
    // away from the first panel ends of the quadrature.
    const Segment segment = bezier({{0, 0}, {300, 0}, {300, 300}, {-900, -900}});
    const ArcLength arc(segment);
    EXPECT_LT(arc.speed_at(1.0 / 3), 1e-12);
    const long double third = 1.0L / 3;
    const long double before = reference_length(segment, 0, third);
    expect_length(segment, before + reference_length(segment, third, 1));
    EXPECT_NEAR(arc.s_at(1.0 / 3), static_cast<double>(before), 1e-9 * arc.length());
    EXPECT_NEAR(arc.u_at(static_cast<double>(before)), 1.0 / 3, 1e-5);
    EXPECT_GT(arc.pieces(), 4u);  // the cusp made the quadrature refine
    for (int k = 0; k <= 100; ++k) EXPECT_TRUE(std::isfinite(arc.u_at(arc.length() * k / 100)));
}

TEST(ArcLength, NearCuspAndWildDegree15) {
    // Nearly a cusp: |B'(1/3)| = 1/3 BLU per unit u against |B''| in the thousands, so |B'| has
    // a corner a few 1e-4 wide.
    const Segment near_cusp = bezier({{0, 0}, {300, 0}, {300, 300}, {-900, -899}});
    expect_length(near_cusp, reference_length(near_cusp, 0, 1, 1 << 18));
    // Degree 15 with control points zig-zagging by 10^5: the curve swings and turns sharply.
    std::vector<decas::Point> zigzag;
    for (int k = 0; k <= 15; ++k) zigzag.push_back({1000 * k, k % 2 ? 100000 : -100000, 0, 0, 0, 7 * k * k});
    const Segment wild = bezier(zigzag);
    expect_length(wild, reference_length(wild, 0, 1, 1 << 16));
}

TEST(ArcLength, ReversalInsideOneSegment) {
    // 1-D there and back: B = 20 u (1 - u) reaches 5 at u = 1/2 and returns.
    const ArcLength arc(bezier({{0}, {10}, {0}}));
    EXPECT_NEAR(arc.length(), 10.0, 1e-12);
    EXPECT_NEAR(arc.s_at(0.5), 5.0, 1e-12);
    EXPECT_NEAR(arc.s_at(0.75), 6.25, 1e-12);  // B(3/4) = 3.75 on the way back
    EXPECT_NEAR(arc.u_at(7.5), (1 + std::sqrt(0.5)) / 2, 1e-9);  // B = 2.5 on the way back
}

TEST(ArcLength, PointSegmentIsZeroEverywhere) {
    const ArcLength arc(bezier({{7, 7}, {7, 7}, {7, 7}}));
    EXPECT_TRUE(arc.is_point());
    EXPECT_EQ(arc.length(), 0.0);
    EXPECT_EQ(arc.s_at(0.3), 0.0);
    EXPECT_EQ(arc.u_at(0.0), 0.0);
    EXPECT_EQ(arc.speed_at(0.5), 0.0);
    EXPECT_TRUE(std::isinf(arc.min_radius_of_curvature()));
}

TEST(ArcLength, VanishingEndDerivatives) {
    // P0 = P1 and P2 = P3: B' = 0 at both ends.
    const Segment segment = bezier({{0, 0}, {0, 0}, {300, 500}, {300, 500}});
    expect_length(segment, std::sqrt(300.0L * 300 + 500.0L * 500));
    const ArcLength arc(segment);
    for (double s : {0.0, 1e-9, 1.0, 100.0, arc.length() - 1e-9}) {
        const double u = arc.u_at(s);
        EXPECT_TRUE(std::isfinite(u));
        EXPECT_NEAR(arc.s_at(u), s, 1e-10 * arc.length());
    }
}

TEST(ArcLength, CumulativeLengthMatchesReference) {
    std::mt19937_64 rng(3);
    for (int degree : {2, 3, 5, 9, 15}) {
        const Segment segment = random_bezier(rng, degree, 3, 5000);
        const ArcLength arc(segment);
        for (double u : {0.1, 0.25, 0.5, 0.8, 0.999}) {
            const double reference = static_cast<double>(reference_length(segment, 0, u));
            EXPECT_NEAR(arc.s_at(u), reference, 1e-9 * arc.length()) << "degree " << degree << " u " << u;
        }
    }
}

TEST(ArcLength, InverseRoundTrip) {
    std::mt19937_64 rng(4);
    for (int degree : {1, 3, 7, 15}) {
        for (int trial = 0; trial < 5; ++trial) {
            const Segment segment = random_bezier(rng, degree, 2 + trial % 5, 20000);
            const ArcLength arc(segment);
            for (int k = 0; k <= 64; ++k) {
                const double s = arc.length() * k / 64;
                const double u = arc.u_at(s);
                ASSERT_GE(u, 0.0);
                ASSERT_LE(u, 1.0);
                EXPECT_NEAR(arc.s_at(u), s, 1e-10 * arc.length()) << "degree " << degree << " k " << k;
                if (arc.speed_at(u) > 1e-3 * arc.length()) {
                    // Where the curve moves, u is determined: back to the same u from s(u).
                    EXPECT_NEAR(arc.u_at(arc.s_at(u)), u, 1e-8);
                }
            }
            double previous = 0;
            for (int k = 0; k <= 100; ++k) {
                const double s = arc.s_at(k / 100.0);
                EXPECT_GE(s, previous - 1e-12 * arc.length());
                previous = s;
            }
        }
    }
}

TEST(ArcLength, RadiusOfQuarterCircle) {
    const Segment segment = quarter_circle(1000000);
    const ArcLength arc(segment);
    // Against a dense sample of |B'|^3 / |B' x B''| in long double; the cubic's radius dips to
    // 0.992 r in the middle.
    long double smallest = 1e30L;
    for (int k = 0; k <= 20000; ++k) smallest = std::min(smallest, radius_of_curvature(segment, k / 20000.0L));
    EXPECT_NEAR(arc.min_radius_of_curvature(), static_cast<double>(smallest), 1e-6 * 1e6);
    EXPECT_NEAR(arc.min_radius_of_curvature(), 0.992 * 1e6, 1e-3 * 1e6);
    EXPECT_TRUE(std::isinf(ArcLength(bezier({{0, 0}, {5, 5}, {10, 10}})).min_radius_of_curvature()));
}

TEST(ArcLength, ArgumentsOutsideTheContract) {
    const ArcLength arc(bezier({{0, 0}, {10, 0}}));
    EXPECT_THROW((void)arc.s_at(-0.1), std::out_of_range);
    EXPECT_THROW((void)arc.s_at(std::nan("")), std::out_of_range);
    EXPECT_THROW((void)arc.u_at(10.5), std::out_of_range);
    EXPECT_THROW((void)arc.speed_at(1.5), std::out_of_range);
    EXPECT_THROW(ArcLength(bezier({{0, 0}})), std::invalid_argument);
    EXPECT_THROW(ArcLength(bezier({{0, 0}, {1}})), std::invalid_argument);
    EXPECT_THROW(ArcLength(bezier({{0, 0, 0, 0, 0, 0, 0}, {1, 1, 1, 1, 1, 1, 1}})), std::invalid_argument);
}

}  // namespace
