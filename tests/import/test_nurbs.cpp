// test_nurbs.cpp -- LinuxCNC knot vectors, Bezier decomposition against de Boor's algorithm, and
// the cubic approximation of smooth curves.
#include <chrono>
#include <numbers>
#include <random>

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

// The decomposition as it was before it was made linear (issue #12): insert the leftmost
// interior knot of multiplicity below the degree, into a copy of the whole polygon, until none
// is left. Quadratic, obviously right; the reference for the linear version.
std::vector<RationalBezier> quadratic_reference(const std::vector<DPoint>& points, const std::vector<double>& weights,
                                                std::vector<double> knots, int p) {
    const std::size_t dims = points.front().size();
    std::vector<DPoint> cw;
    for (std::size_t i = 0; i < points.size(); ++i) {
        DPoint h(dims + 1);
        for (std::size_t a = 0; a < dims; ++a) h[a] = points[i][a] * weights[i];
        h[dims] = weights[i];
        cw.push_back(h);
    }
    const double lo = knots[p], hi = knots[knots.size() - 1 - p];
    for (bool inserted = true; inserted;) {
        inserted = false;
        for (std::size_t i = p + 1; i + p + 1 < knots.size(); ++i) {
            const double u = knots[i];
            if (u <= lo || u >= hi) continue;
            int mult = 0;
            while (i + mult < knots.size() && knots[i + mult] == u) ++mult;
            if (mult >= p) {
                i += mult - 1;
                continue;
            }
            const std::size_t k = i + mult - 1;
            std::vector<DPoint> next;
            for (std::size_t j = 0; j <= cw.size(); ++j) {
                if (j + p <= k) {
                    next.push_back(cw[j]);
                } else if (j > k) {
                    next.push_back(cw[j - 1]);
                } else {
                    const double alpha = (u - knots[j]) / (knots[j + p] - knots[j]);
                    DPoint q(dims + 1);
                    for (std::size_t a = 0; a <= dims; ++a) q[a] = (1 - alpha) * cw[j - 1][a] + alpha * cw[j][a];
                    next.push_back(q);
                }
            }
            cw = next;
            knots.insert(knots.begin() + static_cast<std::ptrdiff_t>(k) + 1, u);
            inserted = true;
            break;
        }
    }
    std::vector<RationalBezier> pieces;
    for (std::size_t start = 0; start + p < cw.size(); start += p) {
        RationalBezier piece;
        for (int j = 0; j <= p; ++j) {
            DPoint c(dims);
            for (std::size_t a = 0; a < dims; ++a) c[a] = cw[start + j][a] / cw[start + j][dims];
            piece.points.push_back(c);
            piece.weights.push_back(cw[start + j][dims]);
        }
        pieces.push_back(piece);
    }
    return pieces;
}

}  // namespace

TEST(Nurbs, LinearDecompositionMatchesTheQuadraticReference) {
    std::mt19937 random(12);
    std::uniform_real_distribution<double> coordinate(-5e6, 5e6), weight(0.001, 1000);
    for (int order = 2; order <= 16; ++order) {
        for (const int extra : {0, 1, 7, 40}) {
            for (const bool rational : {false, true}) {
                const int count = order + extra;
                std::vector<DPoint> pts;
                std::vector<double> w;
                for (int i = 0; i < count; ++i) {
                    pts.push_back({coordinate(random), coordinate(random), coordinate(random)});
                    w.push_back(rational ? weight(random) : 1.0);
                }
                // LinuxCNC's knots, and a vector with repeated interior knots.
                std::vector<std::vector<double>> knot_vectors{linuxcnc_knots(count, order)};
                if (extra >= 7) {
                    std::vector<double> repeated = linuxcnc_knots(count, order);
                    for (std::size_t i = order + 1; i + order < repeated.size(); i += 3) repeated[i] = repeated[i - 1];
                    knot_vectors.push_back(repeated);
                }
                for (const auto& U : knot_vectors) {
                    const auto expected = quadratic_reference(pts, w, U, order - 1);
                    const auto pieces = nurbs_to_bezier(pts, w, U, order - 1);
                    ASSERT_EQ(pieces.size(), expected.size()) << "order " << order << " points " << count;
                    for (std::size_t s = 0; s < pieces.size(); ++s) {
                        ASSERT_EQ(pieces[s].points.size(), expected[s].points.size());
                        for (std::size_t j = 0; j < pieces[s].points.size(); ++j) {
                            EXPECT_NEAR(pieces[s].weights[j], expected[s].weights[j], 1e-9 * expected[s].weights[j]);
                            for (int a = 0; a < 3; ++a)
                                EXPECT_NEAR(pieces[s].points[j][a], expected[s].points[j][a], 1e-9)
                                    << "order " << order << " piece " << s << " point " << j;
                        }
                    }
                }
            }
        }
    }
}

TEST(Nurbs, DecompositionTimeIsLinearInThePoints) {
    // 5000 control points of degree 15 took 112 s when every insertion copied the polygon.
    std::vector<DPoint> pts;
    for (int i = 0; i < 5000; ++i) pts.push_back({100.0 * i, 100.0 * (i * 37 % 100)});
    const std::vector<double> w(pts.size(), 1.0);
    const auto start = std::chrono::steady_clock::now();
    const auto pieces = nurbs_to_bezier(pts, w, linuxcnc_knots(5000, 16), 15);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);  // ~0.05 s
    EXPECT_EQ(pieces.size(), 5000u - 15u);
}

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
