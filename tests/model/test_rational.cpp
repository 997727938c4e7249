// test_rational.cpp -- rational segments (docs/algorithm.md section 7): exact landing, the
// lattice limit against the rational curve and the true circle, equal weights = exact mode,
// the exact remainder invariant checked against an independent evaluation, the choice of m,
// the rational core image, exact homogeneous subdivision, the report and the chord baseline.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "decas/analysis/analyse.hpp"
#include "decas/baseline/chords.hpp"
#include "decas/formats/steps.hpp"
#include "decas/geometry/bezier.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/kernel/subdivide.hpp"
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

namespace decas {
namespace {

using test::random_fractional_segment;
using test::random_rational_segment;

std::vector<StepRecord> run_steps(const Segment& segment, Mode mode, int m) {
    Path path;
    for (std::size_t a = 0; a < segment.points.front().size(); ++a) path.axes.push_back("a" + std::to_string(a));
    path.segments.push_back(segment);
    RunOptions options;
    options.mode = mode;
    options.m = m;
    return run_path(path, options).steps;
}

TEST(Rational, EqualWeightsRunTheStepsOfExactMode) {
    std::mt19937_64 rng(71);
    int compared = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const int degree = 1 + trial % 7;
        const int f = (trial / 7) % 3 == 0 ? 0 : ((trial / 7) % 3 == 1 ? 3 : 8);
        const Segment polynomial = random_fractional_segment(rng, degree, 1 + trial % 3, f, 6);
        Segment weighted = polynomial;
        weighted.weights.assign(polynomial.points.size(), uniform_int(rng, 1, kMaxWeight));
        const int m = velocity_m(polynomial);
        const std::vector<StepRecord> exact = run_steps(polynomial, Mode::Exact, m);
        EXPECT_EQ(run_steps(weighted, Mode::Exact, m), exact) << "trial " << trial;
        EXPECT_EQ(run_steps(polynomial, Mode::Rational, m), exact) << "trial " << trial;
        compared += static_cast<int>(exact.size());
    }
    EXPECT_GT(compared, 1000);
}

// Y(j) and V(j) of docs/algorithm.md 7.1 straight from the Bernstein form (not by differences).
void evaluate_direct(const Segment& s, int m, std::uint64_t j, int axis, WideInt& y, WideInt& v) {
    const int d = s.degree(), f = s.fraction_bits;
    WideInt h(0), w(0);
    const auto binomial = [](int n, int k) {
        std::int64_t r = 1;
        for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
        return r;
    };
    for (int k = 0; k <= d; ++k) {
        WideInt basis(binomial(d, k));
        for (int e = 0; e < k; ++e) basis = basis * static_cast<std::int64_t>(j);
        for (int e = 0; e < d - k; ++e) basis = basis * static_cast<std::int64_t>((std::uint64_t{1} << m) - j);
        w += basis * s.weights[k];
        h += (basis * s.weights[k]) * s.points[k][axis];
    }
    // scale degree N = d: 2^(N m) b_k(j h) is exactly `basis`
    y = h.shifted_left(1) + w.shifted_left(f);
    v = w.shifted_left(f + 1);
}

TEST(Rational, EveryIterationIsTheNearestLatticePointOfTheRationalCurve) {
    std::mt19937_64 rng(72);
    std::uint64_t checked = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const int degree = 1 + trial % 6;
        const int axes = 1 + trial % 3;
        const int f = trial % 2 == 0 ? 8 : 0;
        const Segment s = random_rational_segment(rng, degree, axes, f, 5 + trial % 4, 20 + trial % 12, 4 + trial % 3);
        const int m = *smallest_valid_m(s, Mode::Exact);
        EXPECT_LE(m, rational_bound_m(s));
        auto cascade = make_cascade(s, Mode::Exact, m, degree);
        Point p = nearest_lattice_point(s.points.front(), f);
        const std::uint64_t every = cascade->iterations() > 4096 ? 97 : 1;
        for (std::uint64_t j = 0;; ++j) {
            if (j % every == 0 || j == cascade->iterations()) {
                for (int a = 0; a < axes; ++a) {
                    WideInt y, v;
                    evaluate_direct(s, m, j, a, y, v);
                    const WideInt r = y - v * p[a];
                    ASSERT_FALSE(r.negative()) << "trial " << trial << " j " << j << " axis " << a;
                    ASSERT_TRUE((r - v).negative()) << "trial " << trial << " j " << j << " axis " << a;
                    EXPECT_EQ(cascade->rational_remainder(a, 0), r) << "trial " << trial << " j " << j;
                    EXPECT_EQ(cascade->rational_weight(0), v) << "trial " << trial << " j " << j;
                    ++checked;
                }
            }
            if (cascade->done()) break;
            const StepVector step = cascade->step();
            ASSERT_FALSE(cascade->overflowed()) << "trial " << trial << ": " << cascade->overflow()->describe();
            for (int a = 0; a < axes; ++a) p[a] += step[a];
        }
        EXPECT_EQ(p, nearest_lattice_point(s.points.back(), f)) << "trial " << trial << ": exact landing";
    }
    std::printf("checked %llu (iteration, axis) remainders against the direct evaluation\n",
                static_cast<unsigned long long>(checked));
    EXPECT_GT(checked, 10000U);
}

TEST(Rational, TheChosenMIsTheSmallestCleanOneAndTheBoundIsClean) {
    std::mt19937_64 rng(73);
    for (int trial = 0; trial < 40; ++trial) {
        const Segment s = random_rational_segment(rng, 1 + trial % 5, 2, 8, 6, 24, 4 + trial % 5);
        const int m = *smallest_valid_m(s, Mode::Exact);
        EXPECT_TRUE(rational_runs_clean(s, m));
        if (m > kMinM) EXPECT_FALSE(rational_runs_clean(s, m - 1)) << "trial " << trial;
        EXPECT_TRUE(rational_runs_clean(s, rational_bound_m(s))) << "trial " << trial;
        EXPECT_EQ(m_problem(s, Mode::Exact, m), "");
    }
}

TEST(Rational, ATooSmallMIsRefusedNamingTheSegment) {
    const Segment arc = quarter_circle(1000, 8);
    Path path{{"x", "y"}, {arc}};
    RunOptions options;
    options.m = 4;
    try {
        run_path(path, options);
        FAIL() << "m = 4 ran";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("segment 0"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("two steps"), std::string::npos) << e.what();
    }
    options.m = 0;
    options.mode = Mode::Paper;
    EXPECT_THROW(run_path(path, options), InputError);
}

TEST(Rational, ACorruptRemainderFaultsWithoutAStep) {
    const Segment arc = quarter_circle(100, 0);
    RationalSetup setup = make_rational_setup(arc, 9, 2);
    setup.remainder[1][0] = setup.v[0].shifted_left(1) + setup.v[0];  // 3 V: beyond [-V, 2V)
    auto cascade = make_rational_cascade(setup);
    const StepVector step = cascade->step();
    ASSERT_TRUE(cascade->overflowed());
    EXPECT_TRUE(cascade->overflow()->rational);
    EXPECT_EQ(cascade->overflow()->axis, 1);
    EXPECT_EQ(step[0], 0);
    EXPECT_EQ(step[1], 0);
    // The iteration was not performed: every register as loaded (the RTL keeps them too).
    EXPECT_EQ(cascade->iteration(), 0U);
    for (int t = 0; t <= 2; ++t) {
        EXPECT_EQ(cascade->rational_weight(t), setup.v[t]) << "V_" << t;
        for (int a = 0; a < 2; ++a) EXPECT_EQ(cascade->rational_remainder(a, t), setup.remainder[a][t]) << "T_" << t;
    }
}

TEST(Rational, ValidatePathChecksTheWeights) {
    Path path{{"x", "y"}, {quarter_circle(10, 0)}};
    EXPECT_NO_THROW(validate_path(path, "p.json"));
    path.segments[0].weights = {1, 2};
    EXPECT_THROW(validate_path(path, "p.json"), InputError);
    path.segments[0].weights = {1, 0, 1};
    try {
        validate_path(path, "p.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("p.json: segment 0: weight 1: 0 is outside"), std::string::npos) << e.what();
    }
    path.segments[0].weights = {1, kMaxWeight + 1, 1};
    EXPECT_THROW(validate_path(path, "p.json"), InputError);
}

TEST(Rational, TheRationalCoreImageHoldsTheSetUpModuloItsWidth) {
    CoreConfig core{3, 2, 12, Mode::Rational, 8, 31};
    EXPECT_EQ(core.rational_register_width(), 3 * 12 + 8 + 31 + 3);
    const int words = CoreConfig::words_for(core.rational_register_width());
    EXPECT_EQ(core.words_per_segment(), 1 + 3 * 4 * words);
    const Segment arc = quarter_circle(300, 8);
    const int m = *smallest_valid_m(arc, Mode::Exact);
    const std::vector<std::uint32_t> image = make_load_image(arc, m, 5, core);
    ASSERT_EQ(static_cast<int>(image.size()), core.words_per_segment());
    EXPECT_EQ(image[0], image_header(m, 2, 5));
    const RationalSetup setup = make_rational_setup(arc, m, 3);
    const auto word_value = [&](int reg) {
        std::vector<std::uint64_t> limbs((words + 1) / 2, 0);
        for (int w = 0; w < words; ++w) limbs[w / 2] |= static_cast<std::uint64_t>(image[1 + reg * words + w]) << (32 * (w % 2));
        return WideInt::from_words(limbs.data(), static_cast<int>(limbs.size())).wrapped(core.rational_register_width());
    };
    for (int t = 0; t <= 3; ++t) {
        const WideInt v = t <= 2 ? setup.v[t] : WideInt(0);
        EXPECT_EQ(word_value(t), v.wrapped(core.rational_register_width())) << "V_" << t;
        for (int a = 0; a < 2; ++a) {
            const WideInt r = t <= 2 ? setup.remainder[a][t] : WideInt(0);
            EXPECT_EQ(word_value(4 + 4 * a + t), r.wrapped(core.rational_register_width())) << "T_" << t << " axis " << a;
        }
    }
    // An exact core does not take weights; a rational core not weights of WEIGHT_BITS or more.
    EXPECT_THROW(make_load_image(arc, m, 0, CoreConfig{3, 2, 12, Mode::Exact, 8}), std::invalid_argument);
    EXPECT_THROW(make_load_image(arc, m, 0, CoreConfig{3, 2, 12, Mode::Rational, 8, 30}), std::invalid_argument);
}

}  // namespace
}  // namespace decas

namespace decas {
namespace {

TEST(Rational, SplitPiecesJoinExactlyAndStayOnTheCurve) {
    // r = 10^6 BLU needs m = 21; cut to M_MAX 20 by exact homogeneous de Casteljau.
    const Segment arc = quarter_circle(1.0e6L, 8);
    const Path path{{"x", "y"}, {arc}};
    const FittedPath fitted = fit_to_m_max(path, 20);
    ASSERT_EQ(fitted.split_segments, 1);
    ASSERT_GE(fitted.path.segments.size(), 2U);
    EXPECT_LT(fitted.weight_bound, 1e-3);  // weights rounded to 2^-30 relative, times the extent ~7e5 BLU
    EXPECT_EQ(fitted.path.segments.front().points.front(), arc.points.front());
    EXPECT_EQ(fitted.path.segments.back().points.back(), arc.points.back());
    validate_path(fitted.path, "fitted");  // continuity: every piece starts where the last ended
    long double worst = 0;
    const std::size_t pieces = fitted.path.segments.size();
    for (std::size_t i = 0; i < pieces; ++i) {
        const Segment& piece = fitted.path.segments[i];
        ASSERT_TRUE(piece.rational());
        const int m = *smallest_valid_m(piece, Mode::Exact, 20);
        const std::vector<Point> p = positions(piece, Mode::Exact, m);
        EXPECT_EQ(p.back(), nearest_lattice_point(piece.points.back(), 8));
        for (std::size_t j = 0; j < p.size(); j += 7) {
            const long double u = (static_cast<long double>(i) + std::ldexp(static_cast<long double>(j), -m)) / pieces;
            for (int a = 0; a < 2; ++a) worst = std::max(worst, std::fabs(p[j][a] - rational_axis(arc, a, u)));
        }
    }
    std::printf("r 1e6 quarter circle: %zu pieces, worst axis error %.6f BLU from the uncut curve (bound 0.5 + %.2e)\n",
                pieces, static_cast<double>(worst), fitted.rounding_bound / std::sqrt(2.0));
    EXPECT_LE(worst, 0.5L + fitted.rounding_bound);
}

}  // namespace
}  // namespace decas

namespace decas {
namespace {

// A full circle of radius 500 BLU as four rational quarter circles, and a rational cubic.
Path rational_path() {
    Path path{{"x", "y"}, {}};
    const std::int64_t r = 500 << 8;
    const std::int64_t w = std::llround(static_cast<long double>(kOne) * std::sqrt(0.5L));
    const std::vector<Point> corners = {{r, 0}, {r, r}, {0, r}, {-r, r}, {-r, 0}, {-r, -r}, {0, -r}, {r, -r}, {r, 0}};
    for (int q = 0; q < 4; ++q) {
        Segment s;
        s.fraction_bits = 8;
        s.points = {corners[2 * q], corners[2 * q + 1], corners[2 * q + 2]};
        s.weights = {kOne, w, kOne};
        path.segments.push_back(s);
    }
    Segment cubic;
    cubic.fraction_bits = 8;
    cubic.points = {{r, 0}, {r + (300 << 8), 200 << 8}, {r + (100 << 8), -(400 << 8)}, {r + (600 << 8), 0}};
    cubic.weights = {3, 40, 11, 5};
    path.segments.push_back(cubic);
    return path;
}

TEST(Rational, TheReportMeasuresAgainstTheRationalCurve) {
    const Path path = rational_path();
    validate_path(path, "circle");
    const RunResult run = run_path(path, RunOptions{});
    AnalysisOptions options;
    options.run = &run;
    const Report report = analyse(path, make_step_file(path, run), options);
    EXPECT_EQ(report.closure_error, 0.0);
    EXPECT_LE(report.max_contour_error, 0.5 * std::sqrt(2.0) + 1e-6);
    ASSERT_TRUE(report.max_axis_error.has_value());
    EXPECT_LE(*report.max_axis_error, 0.5 + 1e-6);
    // As if the weights were not there (the control polygon's cubic/quadratic): far off.
    Path polynomial = path;
    for (Segment& s : polynomial.segments) s.weights.clear();
    const Report wrong = analyse(polynomial, make_step_file(path, run), AnalysisOptions{});
    EXPECT_GT(wrong.max_contour_error, 5.0);
    std::printf("circle r 500 + rational cubic: contour error %.4f BLU (as polynomials: %.1f)\n", report.max_contour_error,
                wrong.max_contour_error);
}

TEST(Rational, ChordsOfARationalSegmentStayWithinTheirTolerance) {
    const Path path = rational_path();
    for (const Segment& s : path.segments) {
        const SegmentChords chords = segment_chords(s, 0.25);
        ASSERT_GE(chords.parameters.size(), 3U);
        // Every chord's deviation from the exact rational curve, sampled densely.
        const std::vector<DPoint> ends = [&] {
            std::vector<DPoint> out;
            for (double u : chords.parameters) out.push_back(bezier_point(s, u));
            return out;
        }();
        for (std::size_t c = 0; c + 1 < chords.parameters.size(); ++c) {
            for (int k = 1; k < 16; ++k) {
                const double u = chords.parameters[c] + (chords.parameters[c + 1] - chords.parameters[c]) * k / 16;
                const DPoint p = bezier_point(s, u);
                const DPoint& a = ends[c];
                const DPoint& b = ends[c + 1];
                const double along = ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) /
                                     std::max(1e-30, (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
                const double t = std::clamp(along, 0.0, 1.0);
                EXPECT_LE(std::hypot(p[0] - (a[0] + t * (b[0] - a[0])), p[1] - (a[1] + t * (b[1] - a[1]))), 0.25 + 1e-9);
            }
        }
    }
}

}  // namespace
}  // namespace decas
