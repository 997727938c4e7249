// The chord baseline (decas/baseline/chords.hpp): landing, one step per axis per iteration,
// the chord deviation against the double-precision geometry, the rounding, the step file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "decas/analysis/analyse.hpp"
#include "decas/baseline/chords.hpp"
#include "decas/formats/steps.hpp"
#include "decas/geometry/bezier.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/test/random_segments.hpp"

namespace decas {
namespace {

// Distance of p from the segment a..b, in doubles, written apart from the baseline's own.
double segment_distance(const DPoint& p, const DPoint& a, const DPoint& b) {
    double along = 0, length2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        along += (p[i] - a[i]) * (b[i] - a[i]);
        length2 += (b[i] - a[i]) * (b[i] - a[i]);
    }
    const double t = length2 > 0 ? std::clamp(along / length2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) d2 += std::pow(p[i] - (a[i] + t * (b[i] - a[i])), 2);
    return std::sqrt(d2);
}

// The largest distance of B(u), u in [u0, u1], from the chord B(u0)..B(u1), sampled densely.
double sampled_deviation(const Segment& segment, double u0, double u1, int samples = 400) {
    const DPoint a = bezier_point(segment, u0), b = bezier_point(segment, u1);
    double worst = 0;
    for (int s = 1; s < samples; ++s) {
        const double u = u0 + (u1 - u0) * s / samples;
        worst = std::max(worst, segment_distance(bezier_point(segment, u), a, b));
    }
    return worst;
}

// A path of random segments of the given degrees, joined end to start, on `axes` axes.
Path random_path(std::uint64_t seed, int axes, const std::vector<int>& degrees, std::int64_t max_leg) {
    std::mt19937_64 rng(seed);
    Path path;
    for (int a = 0; a < axes; ++a) path.axes.push_back(std::string(1, static_cast<char>('X' + a)));
    for (int degree : degrees) {
        Segment segment = random_segment(rng, degree, axes, max_leg, 100000);
        if (!path.segments.empty()) {
            const Point shift = path.segments.back().points.back();
            const Point first = segment.points.front();
            for (auto& p : segment.points) {
                for (int a = 0; a < axes; ++a) p[a] += shift[a] - first[a];
            }
        }
        path.segments.push_back(segment);
    }
    return path;
}

Path example_path() { return random_path(7, 2, {3, 1, 5, 15, 2, 9}, 400); }

TEST(Chords, LandsOnEveryRoundedChordEndAndThePathEnd) {
    for (int axes : {2, 3}) {
        const Path path = random_path(11 + axes, axes, {2, 3, 7, 12, 15}, 300);
        const ChordRun run = run_chords(path, kDefaultChordTolerance);
        ASSERT_FALSE(run.lines.empty());
        Point position = path.start();
        std::size_t record = 0;
        for (const ChordLine& line : run.lines) {
            for (; record < run.steps.size() && run.steps[record].tick <= line.end_tick; ++record) {
                for (int a = 0; a < axes; ++a) position[a] += run.steps[record].step[a];
            }
            ASSERT_EQ(position, line.end) << "line ending at tick " << line.end_tick;
        }
        EXPECT_EQ(record, run.steps.size());
        EXPECT_EQ(position, path.segments.back().points.back());
    }
}

TEST(Chords, AtMostOneStepPerAxisPerIteration) {
    const Path path = example_path();
    const ChordRun run = run_chords(path, kDefaultChordTolerance);
    ASSERT_EQ(run.steps.size(), run.total_iterations);
    for (std::size_t i = 0; i < run.steps.size(); ++i) {
        const StepRecord& r = run.steps[i];
        ASSERT_EQ(r.tick, i);  // one record per iteration, in order
        bool moved = false;
        for (int a = 0; a < path.axis_count(); ++a) {
            ASSERT_LE(std::abs(r.step[a]), 1);
            moved = moved || r.step[a] != 0;
        }
        EXPECT_TRUE(moved) << "iteration " << i << " stepped no axis";
    }
}

// Against the geometry: every chord within the tolerance of its stretch of curve, and no chord
// needlessly short (a chord other than a segment's last one cannot grow much: its deviation
// is close to the tolerance), so the baseline sends no more lines than it must.
TEST(Chords, DeviationWithinToleranceAndChordsNearTheLongestThatFit) {
    const Path path = example_path();
    for (double tolerance : {0.1, 0.5, 2.0}) {
        for (const Segment& segment : path.segments) {
            const SegmentChords chords = segment_chords(segment, tolerance);
            const auto& u = chords.parameters;
            ASSERT_EQ(u.front(), 0.0);
            ASSERT_EQ(u.back(), 1.0);
            for (std::size_t i = 0; i + 1 < u.size(); ++i) {
                ASSERT_LT(u[i], u[i + 1]);
                const double deviation = sampled_deviation(segment, u[i], u[i + 1]);
                EXPECT_LE(deviation, tolerance) << "degree " << segment.degree() << " chord " << i;
                EXPECT_LE(deviation, chord_deviation_bound(to_dpoints(segment), u[i], u[i + 1]) + 1e-9);
                if (i + 2 < u.size()) {
                    EXPECT_GE(deviation, 0.5 * tolerance) << "degree " << segment.degree() << " chord " << i << " of "
                                                          << u.size() - 1 << " is needlessly short";
                }
            }
        }
    }
}

// The rounding a host does: nearest lattice point, halves away from zero; the segment's end
// is its integer end point; repeated rounded ends are not sent twice.
TEST(Chords, ChordEndsAreTheCurvePointsRoundedToTheLattice) {
    EXPECT_EQ(round_to_lattice({2.5, -2.5, 2.4999, -0.5, 7.0}), (Point{3, -3, 2, -1, 7}));
    const Path path = example_path();
    for (const Segment& segment : path.segments) {
        const SegmentChords chords = segment_chords(segment, kDefaultChordTolerance);
        std::vector<Point> expected{segment.points.front()};
        for (std::size_t i = 1; i < chords.parameters.size(); ++i) {
            const DPoint exact = bezier_point(segment, chords.parameters[i]);
            Point rounded;
            for (double c : exact) rounded.push_back(static_cast<std::int64_t>(std::round(c)));
            if (i + 1 == chords.parameters.size()) rounded = segment.points.back();
            if (rounded != expected.back()) expected.push_back(rounded);
        }
        EXPECT_EQ(chords.ends, expected) << "degree " << segment.degree();
    }
}

// The flat de Casteljau split the bound stands on: the halves are the curve over [0, u], [u, 1].
TEST(Chords, SplitAtGivesTheTwoStretchesOfTheCurve) {
    const Path path = random_path(5, 3, {9}, 500);
    const Segment& segment = path.segments[0];
    const std::vector<DPoint> control = to_dpoints(segment);
    std::vector<double> flat, left(30), right(30);
    for (const auto& p : control) flat.insert(flat.end(), p.begin(), p.end());
    const double u = 0.3;
    split_at(flat.data(), 9, 3, u, left.data(), right.data());
    std::vector<DPoint> left_points, right_points;
    for (int k = 0; k <= 9; ++k) {
        left_points.push_back({left[3 * k], left[3 * k + 1], left[3 * k + 2]});
        right_points.push_back({right[3 * k], right[3 * k + 1], right[3 * k + 2]});
    }
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
        const DPoint on_left = bezier_point(left_points, t), on_right = bezier_point(right_points, t);
        const DPoint exact_left = bezier_point(segment, u * t), exact_right = bezier_point(segment, u + (1 - u) * t);
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(on_left[a], exact_left[a], 1e-6) << t;
            EXPECT_NEAR(on_right[a], exact_right[a], 1e-6) << t;
        }
    }
}

TEST(Chords, LinesAndStillSegments) {
    Segment line{{{0, 0}, {1000, -7}}};
    EXPECT_EQ(segment_chords(line, 0.1).ends, (std::vector<Point>{{0, 0}, {1000, -7}}));
    Segment still{{{5, 5}, {5, 5}, {5, 5}}};
    EXPECT_EQ(segment_chords(still, 0.1).ends, (std::vector<Point>{{5, 5}}));
}

TEST(Chords, BresenhamLineStaysWithinHalfAStepOfTheLine) {
    const Point from{10, -4, 0}, to{17, -9, 2};
    std::vector<StepRecord> records;
    std::uint64_t tick = 100;
    step_line(from, to, 4, tick, records);
    ASSERT_EQ(records.size(), 7u);
    EXPECT_EQ(tick, 107u);
    Point position = from;
    for (std::size_t i = 0; i < records.size(); ++i) {
        EXPECT_EQ(records[i].segment, 4);
        EXPECT_EQ(records[i].tick, 100 + i);
        for (int a = 0; a < 3; ++a) {
            position[a] += records[i].step[a];
            const double on_line = from[a] + (to[a] - from[a]) * static_cast<double>(i + 1) / 7.0;
            EXPECT_LE(std::fabs(position[a] - on_line), 0.5) << "iteration " << i << " axis " << a;
        }
    }
    EXPECT_EQ(position, to);
    EXPECT_THROW(step_line({0, 0}, {1}, 0, tick, records), std::invalid_argument);
}

TEST(Chords, ToleranceMustBeAtLeastTheFinestTaken) {
    const Path path = example_path();
    for (double bad : {0.0, -0.1, std::nan(""), HUGE_VAL, 1e-300, 0.999 * kMinChordTolerance}) {
        EXPECT_THROW(segment_chords(path.segments[0], bad), std::invalid_argument);
        EXPECT_THROW(run_chords(path, bad), std::invalid_argument);
    }
}

TEST(Chords, StepFileRoundTripAndAnalysis) {
    const Path path = random_path(3, 2, {4, 8}, 200);
    ChordRun run = run_chords(path, 0.25);
    StepFile file;
    file.axes = 2;
    file.start = path.start();
    file.chords = ChordHeader{0.25, run.lines.size()};
    file.steps = run.steps;
    const std::string text = format_step_file(file);
    EXPECT_NE(text.find("# interpolator=chords chord_tolerance=0.25 chords=" + std::to_string(run.lines.size()) + "\n"),
              std::string::npos);
    const StepFile parsed = parse_step_file(text, "c.txt");
    EXPECT_EQ(parsed.chords, file.chords);
    EXPECT_EQ(parsed.steps, file.steps);
    EXPECT_FALSE(parsed.mode);

    const Report report = analyse(path, parsed, {});
    EXPECT_EQ(report.interpolator, "chords");
    EXPECT_EQ(report.mode, "");
    EXPECT_EQ(report.chord_tolerance, 0.25);
    EXPECT_EQ(report.closure_error, 0.0);
    // Bresenham (minor axis 0.5) + rounded chord ends (0.5 per axis) + the tolerance.
    EXPECT_LE(report.max_contour_error, 0.5 + 0.5 * std::sqrt(2.0) + 0.25);
    EXPECT_GT(report.max_contour_error, 0.0);
}

TEST(Chords, MalformedInterpolatorLinesAreInputErrors) {
    const std::string head = "# decas-steps/1 axes=1 tick=iteration\n# start=0\n";
    for (const char* bad : {"# interpolator=lines\n", "# interpolator=chords chord_tolerance=0 chords=1\n",
                            "# interpolator=chords chord_tolerance=x chords=1\n",
                            "# interpolator=chords chord_tolerance=0.1\n",
                            "# interpolator=chords chord_tolerance=0.1 chords=-1\n"}) {
        EXPECT_THROW(parse_step_file(head + bad, "s.txt"), InputError) << bad;
    }
    EXPECT_FALSE(parse_step_file(head + "# interpolator=decas\n", "s.txt").chords);
}

}  // namespace
}  // namespace decas
