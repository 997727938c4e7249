// Measurement: curve distance accuracy, replay of step files, check == run on the same steps.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "decas/analysis/analyse.hpp"
#include "decas/analysis/curve_distance.hpp"
#include "decas/geometry/bezier.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/test/random_segments.hpp"
#include "decas/kernel/run.hpp"

namespace decas {
namespace {

// Brute force distance by dense sampling plus local refinement. The dense samples of a segment
// are taken once (`dense_samples`) and serve every query on it.
constexpr int kSamples = 20000;

std::vector<std::vector<double>> dense_samples(const Segment& segment) {
    std::vector<std::vector<double>> points;
    points.reserve(kSamples + 1);
    for (int i = 0; i <= kSamples; ++i) points.push_back(bezier_point(segment, static_cast<double>(i) / kSamples));
    return points;
}

double brute_distance(const Segment& segment, const std::vector<std::vector<double>>& samples,
                      const std::vector<double>& p) {
    double best = 1e300, best_u = 0;
    for (int i = 0; i <= kSamples; ++i) {
        const auto& c = samples[static_cast<std::size_t>(i)];
        double d2 = 0;
        for (std::size_t a = 0; a < p.size(); ++a) d2 += (c[a] - p[a]) * (c[a] - p[a]);
        if (d2 < best) best = d2, best_u = static_cast<double>(i) / kSamples;
    }
    for (double h = 1.0 / kSamples; h > 1e-12; h *= 0.5) {
        for (double u : {best_u - h, best_u + h}) {
            if (u < 0 || u > 1) continue;
            const auto c = bezier_point(segment, u);
            double d2 = 0;
            for (std::size_t a = 0; a < p.size(); ++a) d2 += (c[a] - p[a]) * (c[a] - p[a]);
            if (d2 < best) best = d2, best_u = u;
        }
    }
    return std::sqrt(best);
}

TEST(CurveDistance, AgreesWithBruteForceToAHundredth) {
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 30; ++trial) {
        const Segment segment = random_segment(rng, 1 + trial % 7, 2 + trial % 2, 3000, 100000);
        const CurveDistance curve(segment);
        const auto samples = dense_samples(segment);
        for (int q = 0; q < 20; ++q) {
            const double u = static_cast<double>(rng() % 1001) / 1000.0;
            auto p = bezier_point(segment, u);
            for (auto& c : p) c += static_cast<double>(static_cast<int>(rng() % 200) - 100) / 50.0;
            // A deliberately bad hint: the tree must still find the nearest piece.
            EXPECT_NEAR(curve.distance(p, 1.0 - u), brute_distance(segment, samples, p), 0.01) << "trial " << trial;
        }
    }
}

TEST(Analysis, CheckAgreesWithRunOnItsOwnSteps) {
    Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(Segment{{{0, 0}, {300, 900}, {1200, -400}, {1500, 200}}});
    path.segments.push_back(Segment{{{1500, 200}, {1000, 1000}, {0, 0}}});
    for (Mode mode : {Mode::Exact, Mode::Paper}) {
        RunOptions options;
        options.mode = mode;
        const RunResult run = run_path(path, options);
        const StepFile steps = make_step_file(path, run);
        AnalysisOptions with_run;
        with_run.run = &run;
        const Report from_run = analyse(path, steps, with_run);
        const Report from_check = analyse(path, parse_step_file(format_step_file(steps), "s.txt"), AnalysisOptions{});
        EXPECT_EQ(from_run.closure_error, from_check.closure_error);
        EXPECT_EQ(from_run.max_contour_error, from_check.max_contour_error);
        EXPECT_EQ(from_run.steps, from_check.steps);
        EXPECT_EQ(from_run.iterations, from_check.iterations);
        EXPECT_TRUE(from_run.max_axis_error.has_value());
        EXPECT_FALSE(from_check.max_axis_error.has_value());
        if (mode == Mode::Exact) {
            EXPECT_EQ(from_run.closure_error, 0.0);
            EXPECT_LE(from_run.max_contour_error, 0.5 * std::sqrt(2.0) + 1e-3);
            EXPECT_LE(*from_run.max_axis_error, 0.5);
        }
    }
}

// A continuous random path: each segment starts at the previous one's end.
Path random_path(std::mt19937_64& rng, int axes, int segments) {
    Path path;
    for (int a = 0; a < axes; ++a) path.axes.push_back(std::string(1, static_cast<char>('X' + a % 3)) + std::to_string(a));
    Point at(axes, 0);
    for (int i = 0; i < segments; ++i) {
        Segment segment = random_segment(rng, 1 + static_cast<int>(rng() % 7), axes, 400);
        const Point offset = segment.points.front();
        for (auto& p : segment.points) {
            for (int a = 0; a < axes; ++a) p[a] = p[a] - offset[a] + at[a];
        }
        at = segment.points.back();
        path.segments.push_back(segment);
    }
    return path;
}

TEST(Analysis, ExactModeContourBoundOnRandomPaths) {
    // 0.5 sqrt(N): 0.7071 on 2 axes, 0.8660 on 3; measured to 1e-3 (polyline tolerance).
    std::mt19937_64 rng(2026);
    for (int axes = 2; axes <= 3; ++axes) {
        for (int trial = 0; trial < 20; ++trial) {
            const Path path = random_path(rng, axes, 8);
            const RunResult run = run_path(path, RunOptions{});
            AnalysisOptions options;
            options.run = &run;
            const Report report = analyse(path, make_step_file(path, run), options);
            EXPECT_EQ(report.closure_error, 0.0);
            EXPECT_LE(report.max_contour_error, 0.5 * std::sqrt(static_cast<double>(axes)) + 1e-3) << "axes " << axes;
            EXPECT_LE(*report.max_axis_error, 0.5);
        }
    }
}

TEST(Analysis, ForeignStepsAreMeasuredHonestly) {
    // A hand-made step file that stops one step short of the end: closure 1.
    Path path;
    path.axes = {"X"};
    path.segments.push_back(Segment{{{0}, {3}}});
    StepFile steps;
    steps.axes = 1;
    steps.start = {0};
    for (std::uint64_t t = 0; t < 2; ++t) steps.steps.push_back(StepRecord{t, 0, StepVector{1}});
    const Report report = analyse(path, steps, AnalysisOptions{});
    EXPECT_EQ(report.closure_error, 1.0);
    EXPECT_EQ(report.mode, "unknown");
    steps.start = {1};
    EXPECT_THROW(analyse(path, steps, AnalysisOptions{}), InputError);
    steps.start = {0};
    steps.steps.push_back(StepRecord{9, 4, StepVector{1}});
    EXPECT_THROW(analyse(path, steps, AnalysisOptions{}), InputError);
}

}  // namespace
}  // namespace decas
