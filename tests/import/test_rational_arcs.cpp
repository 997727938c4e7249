// test_rational_arcs.cpp -- arcs, ellipses and rational NURBS as exact rational segments
// (docs/import.md, "Arcs"): the weights and points of the rational quadratics, exact landing on
// the programmed end, every iteration of the exact run within the lattice bound of the TRUE
// circle (evaluated here, independently of the importer), SVG ellipses, and G5.2 NURBS against a
// de Boor evaluation written here.
#include <cmath>
#include <numbers>

#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "test_helpers.hpp"

using namespace decas;
using namespace decas::import;
using namespace decas::import::testing;

namespace {

using LD = long double;
constexpr LD kPiL = 3.141592653589793238462643383279502884L;
const std::int64_t kOne = std::int64_t{1} << kImportWeightOneLog2;
// The rounding error a 2-axis rational segment may show at F = 8: each point moves by at most
// 2^-9 BLU per axis (a convex combination keeps that), the weights' rounding (2^-31 relative)
// adds below 1e-3 BLU for extents below 2^21 BLU.
const double kRoundingError = std::ldexp(1.0, -9) * std::sqrt(2.0) + 1e-3;

// G-code in BLU (1 step per mm), F = 8.
Imported gcode_blu(const std::string& text, int max_m = kImportMaxM) {
    GcodeOptions options;
    options.steps_per_mm = {{'X', 1.0}, {'Y', 1.0}};
    options.max_m = max_m;
    return import_gcode(text, "t.ngc", options);
}

// A rational Bezier at u in long double (Bernstein sums, not de Casteljau: an independent form).
std::vector<LD> rational_at(const std::vector<std::vector<LD>>& points, const std::vector<LD>& weights, LD u) {
    const int d = static_cast<int>(points.size()) - 1;
    std::vector<LD> x(points.front().size(), 0);
    LD w = 0;
    for (int k = 0; k <= d; ++k) {
        const LD b = std::tgamma(LD(d + 1)) / (std::tgamma(LD(k + 1)) * std::tgamma(LD(d - k + 1))) *
                     std::pow(u, LD(k)) * std::pow(1 - u, LD(d - k));
        for (std::size_t a = 0; a < x.size(); ++a) x[a] += b * weights[k] * points[k][a];
        w += b * weights[k];
    }
    for (LD& c : x) c /= w;
    return x;
}

// The segment's own rational curve (rounded integers) at u, BLU.
std::vector<LD> segment_at(const Segment& s, LD u) {
    std::vector<std::vector<LD>> points;
    for (const Point& p : s.points) {
        std::vector<LD> q;
        for (auto c : p) q.push_back(std::ldexp(LD(c), -s.fraction_bits));
        points.push_back(q);
    }
    std::vector<LD> weights(s.weights.begin(), s.weights.end());
    return rational_at(points, weights, u);
}

// The true circle, centre (cx, cy), radius r, from angle a0 over `sweep`, cut into n equal
// pieces: piece k's exact rational quadratic (weights 1, cos h, 1) at u.
std::vector<LD> true_arc_point(LD cx, LD cy, LD r, LD a0, LD sweep, int n, int k, LD u) {
    const LD h = sweep / n / 2, a = a0 + sweep * k / n, m = a + h;
    const std::vector<std::vector<LD>> points = {
        {cx + r * std::cos(a), cy + r * std::sin(a)},
        {cx + r * std::cos(m) / std::cos(h), cy + r * std::sin(m) / std::cos(h)},
        {cx + r * std::cos(a + 2 * h), cy + r * std::sin(a + 2 * h)}};
    return rational_at(points, {1, std::cos(h), 1}, u);
}

struct LatticeCheck {
    LD max_axis_error = 0;    // per axis against the true curve point of the same u
    LD max_radial_error = 0;  // | |p - c| - r | of every visited lattice point
    bool lands = true;        // every segment ends on its rounded last point
    std::uint64_t iterations = 0;
};

// Runs the path (exact mode, m per segment) and measures every iteration's lattice point.
LatticeCheck run_against_circle(const Path& path, LD cx, LD cy, LD r, LD a0, LD sweep) {
    const RunResult run = run_path(path, RunOptions{});
    LatticeCheck check;
    Point position = path.start();
    std::size_t next = 0;
    const int n = static_cast<int>(path.segments.size());
    for (int i = 0; i < n; ++i) {
        const SegmentTiming& t = run.segments[i];
        for (std::uint64_t j = 0; j < t.iterations; ++j) {
            const std::uint64_t tick = t.first_tick + j;
            if (next < run.steps.size() && run.steps[next].tick == tick) {
                for (int a = 0; a < 2; ++a) position[a] += run.steps[next].step[a];
                ++next;
            }
            const LD u = LD(j + 1) / LD(t.iterations);
            const std::vector<LD> exact = true_arc_point(cx, cy, r, a0, sweep, n, i, u);
            for (int a = 0; a < 2; ++a)
                check.max_axis_error = std::max(check.max_axis_error, std::fabs(LD(position[a]) - exact[a]));
            check.max_radial_error =
                std::max(check.max_radial_error, std::fabs(std::hypot(LD(position[0]) - cx, LD(position[1]) - cy) - r));
        }
        check.lands = check.lands && position == nearest_lattice_point(path.segments[i].points.back(), path.fraction_bits());
        check.iterations += t.iterations;
    }
    return check;
}

Point scaled(std::int64_t x, std::int64_t y) { return {x * 256, y * 256}; }

}  // namespace

TEST(RationalArcs, QuarterArcIsOneRationalQuadratic) {
    const Imported r = gcode_blu("G0 X1000\nG3 X0 Y1000 I-1000 J0\n");
    ASSERT_EQ(r.path.segments.size(), 2u);
    const Segment& arc = r.path.segments[1];
    EXPECT_EQ(arc.degree(), 2);
    EXPECT_EQ(arc.points, (std::vector<Point>{scaled(1000, 0), scaled(1000, 1000), scaled(0, 1000)}));
    EXPECT_EQ(arc.weights, (std::vector<std::int64_t>{kOne, std::llround(std::cos(std::numbers::pi / 4) * kOne), kOne}));
    ASSERT_TRUE(r.notes[1].approximation_error);
    EXPECT_LT(*r.notes[1].approximation_error, kRoundingError);
    EXPECT_EQ(r.unrounded_weights[1].size(), 3u);
    EXPECT_TRUE(r.unrounded_weights[0].empty());
    EXPECT_NO_THROW(validate_path(r.path, "t"));
}

TEST(RationalArcs, AnglesDirectionsAndFormsLandOnTheEndAndStayOnTheCircle) {
    struct Case {
        const char* program;
        LD cx, cy, r, a0, sweep;
        std::size_t pieces;
    };
    const LD pi = kPiL;
    const std::vector<Case> cases = {
        {"G0 X100\nG3 X86.602540378 Y50 I-100\n", 0, 0, 100, 0, pi / 6, 1},
        {"G0 X100\nG2 X86.602540378 Y-50 I-100\n", 0, 0, 100, 0, -pi / 6, 1},
        {"G0 X100\nG3 X-100 Y0 I-100\n", 0, 0, 100, 0, pi, 2},
        {"G0 X100\nG2 X0 Y100 I-100\n", 0, 0, 100, 0, -3 * pi / 2, 3},
        {"G0 X100\nG3 X0 Y-100 I-100\n", 0, 0, 100, 0, 3 * pi / 2, 3},
        {"G0 X100\nG2 X100 Y0 I-100\n", 0, 0, 100, 0, -2 * pi, 4},           // full circle
        {"G0 X100\nG3 X100 Y0 I-100 P3\n", 0, 0, 100, 0, 6 * pi, 12},         // three turns
        {"G0 X10 Y20\nG3 X50 Y60 R40\n", 10, 60, 40, -pi / 2, pi / 2, 1},   // R: the short arc
        {"G0 X10 Y20\nG3 X50 Y60 R-40\n", 50, 20, 40, pi, 3 * pi / 2, 3},   // R < 0: the long one
        {"G0 X-300 Y0\nG90.1 G2 X0 Y300 I0 J0\n", 0, 0, 300, pi, -pi / 2, 1},  // absolute centre
        {"G0 X30 Y40\nG3 X-40 Y30 I-30 J-40\n", 0, 0, 50, std::atan2(LD(40), LD(30)), pi / 2, 1},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.program);
        const Imported r = gcode_blu(c.program);
        Path arc;
        arc.axes = r.path.axes;
        arc.segments.assign(r.path.segments.begin() + 1, r.path.segments.end());
        ASSERT_EQ(arc.segments.size(), c.pieces);
        for (std::size_t k = 0; k < arc.segments.size(); ++k) {
            const Segment& s = arc.segments[k];
            EXPECT_EQ(s.degree(), 2);
            ASSERT_EQ(s.weights.size(), 3u);
            EXPECT_EQ(s.weights[0], kOne);
            EXPECT_EQ(s.weights[2], kOne);
            EXPECT_EQ(s.weights[1], std::llround(std::cos(double(c.sweep) / double(c.pieces) / 2) * kOne));
            EXPECT_LT(*r.notes[k + 1].approximation_error, kRoundingError);
        }
        // The programmed end, exactly (2^-8 BLU units of the G-code end).
        const Point end = arc.segments.back().points.back();
        const LD ex = c.cx + c.r * std::cos(c.a0 + c.sweep), ey = c.cy + c.r * std::sin(c.a0 + c.sweep);
        EXPECT_NEAR(double(end[0]), double(std::llround(ex * 256)), 1.0);
        EXPECT_NEAR(double(end[1]), double(std::llround(ey * 256)), 1.0);
        const LatticeCheck check = run_against_circle(arc, c.cx, c.cy, c.r, c.a0, c.sweep);
        EXPECT_TRUE(check.lands);
        EXPECT_LE(check.max_axis_error, 0.5L + 0.01L);
        EXPECT_LE(check.max_radial_error, 0.5L * std::sqrt(2.0L) + 0.01L);
    }
}

TEST(RationalArcs, RadiiFrom10To1e6BluStayWithinTheLatticeBoundOfTheTrueCircle) {
    for (const double radius : {10.0, 100.0, 1e3, 1e4, 1e5, 1e6}) {
        SCOPED_TRACE(radius);
        // A full circle up to 10^4 BLU, a quarter beyond (the run is 2^m iterations a piece).
        const bool full = radius <= 1e4;
        const std::string r = std::to_string(static_cast<long long>(radius));
        const Imported imported = gcode_blu("G0 X" + r + "\nG3 X" + (full ? r + " Y0" : "0 Y" + r) + " I-" + r + "\n");
        Path arc;
        arc.axes = imported.path.axes;
        arc.segments.assign(imported.path.segments.begin() + 1, imported.path.segments.end());
        for (const Segment& s : arc.segments) {
            ASSERT_TRUE(s.rational());
            const auto m = smallest_valid_m(s, Mode::Exact);
            ASSERT_TRUE(m);
            EXPECT_LE(*m, kImportMaxM);
        }
        const LatticeCheck check = run_against_circle(arc, 0, 0, radius, 0, full ? 2 * kPiL : kPiL / 2);
        EXPECT_TRUE(check.lands);
        EXPECT_LE(check.max_axis_error, 0.5L + 0.01L);
        EXPECT_LE(check.max_radial_error, 0.5L * std::sqrt(2.0L) + 0.01L);
    }
}

TEST(RationalArcs, MaxMCutsTheArcIntoMorePiecesFromTheCircle) {
    const std::string program = "G0 X1000000\nG3 X0 Y1000000 I-1000000\n";
    const Imported at20 = gcode_blu(program, 20), at16 = gcode_blu(program, 16);
    EXPECT_GT(at20.path.segments.size(), 2u);  // one quarter needs m > 20
    EXPECT_GT(at16.path.segments.size(), at20.path.segments.size());
    for (const Imported* r : {&at20, &at16}) {
        const int max_m = r == &at20 ? 20 : 16;
        const int n = static_cast<int>(r->path.segments.size()) - 1;
        for (int k = 0; k < n; ++k) {
            const Segment& s = r->path.segments[k + 1];
            EXPECT_LE(*smallest_valid_m(s, Mode::Exact), max_m);
            // Each piece is the circle's own piece (angle 90 deg / n), not a cut of another.
            EXPECT_EQ(s.weights[1], std::llround(std::cos(std::numbers::pi / 2 / n / 2) * kOne));
            for (int i = 0; i <= 16; ++i) {
                const std::vector<LD> p = segment_at(s, LD(i) / 16);
                EXPECT_NEAR(double(std::hypot(p[0], p[1])), 1e6, 1e-2);
            }
        }
        EXPECT_EQ(r->path.segments.back().points.back(), scaled(0, 1000000));
    }
}

TEST(RationalArcs, HelixStaysCubic) {
    const Imported r = gcode_blu("G2 X10 Y0 Z-5 I5 J0\n");
    for (const Segment& s : r.path.segments) {
        EXPECT_FALSE(s.rational());
        EXPECT_EQ(s.degree(), 3);
    }
}

TEST(RationalArcs, CubicOptionKeepsTheCubicApproximation) {
    GcodeOptions options;
    options.arcs = ArcForm::Cubic;
    const Imported r = import_gcode("G0 X10\nG3 X0 Y10 I-10 J0\n", "t.ngc", options);
    for (std::size_t i = 1; i < r.path.segments.size(); ++i) {
        EXPECT_FALSE(r.path.segments[i].rational());
        EXPECT_EQ(r.path.segments[i].degree(), 3);
    }
}

// ---- SVG ------------------------------------------------------------------------------------

namespace {

// Distance bound of p to the ellipse c + U cos t + V sin t: the ellipse point at the angle of p
// mapped back to the unit circle (an upper bound of the distance to the curve).
double ellipse_distance(const std::vector<LD>& p, LD cx, LD cy, LD ux, LD uy, LD vx, LD vy) {
    const LD det = ux * vy - vx * uy;
    const LD dx = p[0] - cx, dy = p[1] - cy;
    const LD a = (vy * dx - vx * dy) / det, b = (-uy * dx + ux * dy) / det;
    const LD t = std::atan2(b, a);
    return double(std::hypot(cx + ux * std::cos(t) + vx * std::sin(t) - p[0], cy + uy * std::cos(t) + vy * std::sin(t) - p[1]));
}

}  // namespace

TEST(RationalArcs, SvgCircleAndRotatedTransformedEllipticalArc) {
    SvgOptions options;
    const Imported circle = import_svg(R"(<svg><circle cx="500" cy="400" r="300"/></svg>)", "c.svg", options);
    ASSERT_EQ(circle.path.segments.size(), 4u);
    for (const Segment& s : circle.path.segments) {
        ASSERT_TRUE(s.rational());
        EXPECT_EQ(s.weights[1], std::llround(std::cos(std::numbers::pi / 4) * kOne));
        for (int i = 0; i <= 64; ++i) {
            const std::vector<LD> p = segment_at(s, LD(i) / 64);
            EXPECT_NEAR(double(std::hypot(p[0] - 500, p[1] - 400)), 300, 2e-3);
        }
    }
    EXPECT_EQ(circle.path.segments.back().points.back(), scaled(800, 400));
    const LatticeCheck check = run_against_circle(circle.path, 500, 400, 300, 0, 2 * kPiL);
    EXPECT_TRUE(check.lands);
    EXPECT_LE(check.max_axis_error, 0.5L + 0.01L);

    // An ellipse arc rx 400 ry 150 rotated 30 deg, under scale(2, 1) skewX(10): an affine image
    // of a circle, so rational quadratics with the circle's weights, on the true curve.
    const Imported arc = import_svg(
        R"svg(<svg><g transform="scale(2,1) skewX(10)"><path d="M 100 100 a 400 150 30 1 1 300 200"/></g></svg>)svg", "e.svg",
        options);
    ASSERT_GE(arc.path.segments.size(), 2u);
    // Centre and axes of the arc as SVG defines them (F.6.5), in user space, then transformed.
    const LD phi = 30 * kPiL / 180, rx = 400, ry = 150;
    const LD x1 = 100, y1 = 100, x2 = 400, y2 = 300;
    const LD c = std::cos(phi), s = std::sin(phi);
    const LD x1p = c * (x1 - x2) / 2 + s * (y1 - y2) / 2, y1p = -s * (x1 - x2) / 2 + c * (y1 - y2) / 2;
    const LD root = std::sqrt((rx * rx * ry * ry - rx * rx * y1p * y1p - ry * ry * x1p * x1p) /
                              (rx * rx * y1p * y1p + ry * ry * x1p * x1p));
    const LD cxp = -root * rx * y1p / ry, cyp = root * ry * x1p / rx;  // large == sweep: the minus sign
    const LD ecx = c * cxp - s * cyp + (x1 + x2) / 2, ecy = s * cxp + c * cyp + (y1 + y2) / 2;
    const LD k = std::tan(10 * kPiL / 180);
    auto map = [k](LD x, LD y) { return std::pair<LD, LD>{2 * (x + k * y), y}; };
    auto lin = [k](LD x, LD y) { return std::pair<LD, LD>{2 * (x + k * y), y}; };
    const auto [mcx, mcy] = map(ecx, ecy);
    const auto [ux, uy] = lin(c * rx, s * rx);
    const auto [vx, vy] = lin(-s * ry, c * ry);
    for (std::size_t i = 0; i < arc.path.segments.size(); ++i) {
        const Segment& seg = arc.path.segments[i];
        ASSERT_TRUE(seg.rational());
        EXPECT_LT(*arc.notes[i].approximation_error, kRoundingError);
        for (int j = 0; j <= 64; ++j)
            EXPECT_LT(ellipse_distance(segment_at(seg, LD(j) / 64), mcx, mcy, ux, uy, vx, vy), 5e-3) << i << " " << j;
    }
    const auto [ex, ey] = map(x2, y2);
    EXPECT_EQ(arc.path.segments.back().points.back(), (Point{std::llround(ex * 256), std::llround(ey * 256)}));
}

// ---- G5.2 NURBS ------------------------------------------------------------------------------

namespace {

// de Boor in homogeneous coordinates at parameter t of a clamped NURBS (knots, degree p).
std::vector<double> de_boor(const std::vector<std::array<double, 2>>& points, const std::vector<double>& weights,
                            const std::vector<double>& knots, int p, double t) {
    int span = p;
    while (span + 1 < static_cast<int>(points.size()) && knots[span + 1] <= t) ++span;
    std::vector<std::array<double, 3>> d;
    for (int j = 0; j <= p; ++j) {
        const int i = span - p + j;
        d.push_back({points[i][0] * weights[i], points[i][1] * weights[i], weights[i]});
    }
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const int i = span - p + j;
            const double alpha = (t - knots[i]) / (knots[i + p - r + 1] - knots[i]);
            for (int a = 0; a < 3; ++a) d[j][a] = (1 - alpha) * d[j - 1][a] + alpha * d[j][a];
        }
    return {d[p][0] / d[p][2], d[p][1] / d[p][2]};
}

}  // namespace

TEST(RationalArcs, G52WithUnequalWeightsMatchesDeBoor) {
    // Order 3 and order 4 NURBS with unequal weights (mm = BLU here), LinuxCNC's knots.
    struct Case {
        std::string program;
        int order;
        std::vector<std::array<double, 2>> points;
        std::vector<double> weights;
    };
    const std::vector<Case> cases = {
        {"G0 X0 Y0\nG5.2 X0 Y0 P1 L3\nX100 Y300 P2.5\nX400 Y300 P0.5\nX500 Y0 P1\nX800 Y-100 P3\nG5.3\n", 3,
         {{0, 0}, {0, 0}, {100, 300}, {400, 300}, {500, 0}, {800, -100}}, {1, 1, 2.5, 0.5, 1, 3}},
        {"G0 X0 Y0\nG5.2 X10 Y0 P1 L4\nX200 Y400 P4\nX600 Y-200 P0.3\nX900 Y100 P1.5\nX1000 Y500 P1\nG5.3\n", 4,
         {{0, 0}, {10, 0}, {200, 400}, {600, -200}, {900, 100}, {1000, 500}}, {1, 1, 4, 0.3, 1.5, 1}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.program);
        const Imported r = gcode_blu(c.program);
        const int count = static_cast<int>(c.points.size());
        const std::vector<double> knots = linuxcnc_knots(count, c.order);
        const int spans = count - c.order + 1;
        ASSERT_EQ(static_cast<int>(r.path.segments.size()), spans);
        for (int k = 0; k < spans; ++k) {
            const Segment& s = r.path.segments[k];
            ASSERT_TRUE(s.rational());
            EXPECT_EQ(s.degree(), c.order - 1);
            EXPECT_EQ(*std::max_element(s.weights.begin(), s.weights.end()), kOne);
            EXPECT_LT(*r.notes[k].approximation_error, kRoundingError);
            for (int j = 0; j <= 50; ++j) {
                const double u = j / 50.0;
                const std::vector<double> expected = de_boor(c.points, c.weights, knots, c.order - 1, k + u);
                const std::vector<LD> got = segment_at(s, u);
                EXPECT_NEAR(double(got[0]), expected[0], 3e-3) << "span " << k << " u " << u;
                EXPECT_NEAR(double(got[1]), expected[1], 3e-3) << "span " << k << " u " << u;
            }
        }
        EXPECT_EQ(r.path.segments.back().points.back(), scaled(static_cast<std::int64_t>(c.points.back()[0]),
                                                               static_cast<std::int64_t>(c.points.back()[1])));
        const RunResult run = run_path(r.path, RunOptions{});
        Point position = r.path.start();
        for (const StepRecord& step : run.steps)
            for (int a = 0; a < 2; ++a) position[a] += step.step[a];
        EXPECT_EQ(position, nearest_lattice_point(r.path.segments.back().points.back(), 8));
    }
}

TEST(RationalArcs, G52WithEqualWeightsStaysPolynomial) {
    const Imported r = gcode_blu("G0 X0 Y0\nG5.2 X0 Y0 P1 L3\nX100 Y300 P1\nX400 Y300\nX500 Y0 P1\nG5.3\n");
    for (const Segment& s : r.path.segments) EXPECT_FALSE(s.rational());
}
