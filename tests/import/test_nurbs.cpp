// test_nurbs.cpp -- LinuxCNC knot vectors, Bezier decomposition against de Boor's algorithm, and
// the cubic approximation of smooth curves.
#include <numbers>

#include "test_helpers.hpp"

using namespace decas::import;

namespace {

// de Boor evaluation of a NURBS (homogeneous), independent of the decomposition code.
DPoint de_boor(const std::vector<DPoint>& pts, const std::vector<double>& w, const std::vector<double>& U, int p,
               double u) {
    int k = p;
    while (k + 1 < static_cast<int>(U.size()) - p - 1 && U[k + 1] <= u) ++k;
    std::vector<DPoint> d;
    for (int j = 0; j <= p; ++j) {
        const DPoint& c = pts[k - p + j];
        d.push_back({c[0] * w[k - p + j], c[1] * w[k - p + j], w[k - p + j]});
    }
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const double a = (u - U[j + k - p]) / (U[j + 1 + k - r] - U[j + k - p]);
            for (int x = 0; x < 3; ++x) d[j][x] = (1 - a) * d[j - 1][x] + a * d[j][x];
        }
    return {d[p][0] / d[p][2], d[p][1] / d[p][2]};
}

}  // namespace

TEST(Nurbs, LinuxCncKnotVector) {
    EXPECT_EQ(linuxcnc_knots(5, 3), (std::vector<double>{0, 0, 0, 1, 2, 3, 3, 3}));
    EXPECT_EQ(linuxcnc_knots(4, 4), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
    EXPECT_EQ(linuxcnc_knots(6, 4), (std::vector<double>{0, 0, 0, 0, 1, 2, 3, 3, 3, 3}));
}

TEST(Nurbs, DecompositionMatchesDeBoor) {
    const std::vector<DPoint> pts{{0, 0}, {10, 30}, {40, 35}, {50, 0}, {80, -20}, {90, 10}, {120, 40}};
    for (int order = 2; order <= 5; ++order) {
        for (const bool rational : {false, true}) {
            std::vector<double> w(pts.size(), 1.0);
            if (rational) w = {1, 2, 0.5, 1, 3, 1, 1};
            const auto U = linuxcnc_knots(static_cast<int>(pts.size()), order);
            const int p = order - 1;
            const auto pieces = nurbs_to_bezier(pts, w, U, p);
            const int spans = static_cast<int>(pts.size()) - order + 1;
            ASSERT_EQ(static_cast<int>(pieces.size()), spans) << "order " << order;
            for (int s = 0; s < spans; ++s) {
                EXPECT_EQ(static_cast<int>(pieces[s].points.size()), order);
                for (int i = 0; i <= 10; ++i) {
                    const double t = i / 10.0;
                    const DPoint a = rational_point(pieces[s], t);
                    const DPoint b = de_boor(pts, w, U, p, s + t * 0.999999999);
                    EXPECT_NEAR(a[0], b[0], 1e-6);
                    EXPECT_NEAR(a[1], b[1], 1e-6);
                }
                if (!rational)
                    for (double wt : pieces[s].weights) EXPECT_NEAR(wt, 1.0, 1e-12);
            }
            EXPECT_EQ(pieces.front().points.front(), pts.front());
            EXPECT_NEAR(pieces.back().points.back()[0], pts.back()[0], 1e-12);
        }
    }
}

TEST(Approximation, CircleWithinToleranceIndependentlyChecked) {
    for (const double r : {10.0, 1000.0, 100000.0}) {
        SmoothCurve c;
        c.at = [r](double t) { return DPoint{r * std::cos(t), r * std::sin(t)}; };
        c.derivative = [r](double t) { return DPoint{-r * std::sin(t), r * std::cos(t)}; };
        c.t0 = 0;
        c.t1 = 2 * std::numbers::pi;
        c.angular = true;
        c.max_piece = std::numbers::pi / 2;
        const CubicApproximation a = approximate_by_cubics(c, kApproximationTolerance);
        EXPECT_LE(a.error, kApproximationTolerance);
        double worst = 0;
        for (const auto& piece : a.pieces)
            for (int i = 0; i <= 1000; ++i) {
                const DPoint p = bezier_point(piece, i / 1000.0);
                worst = std::max(worst, std::fabs(std::hypot(p[0], p[1]) - r));
            }
        EXPECT_LE(worst, kApproximationTolerance) << "r " << r;
        EXPECT_NEAR(worst, a.error, 0.02) << "r " << r;  // the reported error is the real one
        EXPECT_GE(a.pieces.size(), 4u);
    }
}
