// Exact host subdivision (docs/algorithm.md 4.8): pieces join exactly, end where the segment
// does, stay within 2^-(F+1) per axis of the original curve, and fit the requested m.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "decas/geometry/bezier.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/kernel/subdivide.hpp"
#include "decas/kernel/wide_int.hpp"
#include "test_support.hpp"

namespace decas {
namespace {

using test::random_fractional_segment;

TEST(WideInt, ShiftedRightIsFloorDivision) {
    EXPECT_EQ(WideInt(-7).shifted_right(1), WideInt(-4));
    EXPECT_EQ(WideInt(7).shifted_right(1), WideInt(3));
    EXPECT_EQ(WideInt(-1).shifted_right(200), WideInt(-1));
    EXPECT_EQ(WideInt::power_of_two(300).shifted_right(236), WideInt::power_of_two(64));
    EXPECT_EQ((-WideInt::power_of_two(130)).shifted_right(65), -WideInt::power_of_two(65));
}

TEST(Subdivide, PiecesJoinExactlyAndStayWithinTheRoundingBound) {
    std::mt19937_64 rng(4);
    double worst = 0;
    int pieces_checked = 0;
    for (int fraction_bits : {0, 8}) {
        for (int degree = 1; degree <= 7; ++degree) {
            const Segment segment = random_fractional_segment(rng, degree, 3, fraction_bits, 12);
            for (int k : {1, 3, 5}) {
                const std::vector<Segment> pieces = split_dyadic(segment, k);
                ASSERT_EQ(pieces.size(), std::size_t{1} << k);
                EXPECT_EQ(pieces.front().points.front(), segment.points.front());
                EXPECT_EQ(pieces.back().points.back(), segment.points.back());
                for (std::size_t i = 0; i < pieces.size(); ++i) {
                    if (i > 0) ASSERT_EQ(pieces[i].points.front(), pieces[i - 1].points.back()) << "piece " << i;
                    // The piece against the original on its parameter interval, per axis.
                    const double u0 = static_cast<double>(i) / static_cast<double>(pieces.size());
                    for (int sample = 0; sample <= 16; ++sample) {
                        const double v = sample / 16.0;
                        const DPoint a = bezier_point(pieces[i], v);
                        const DPoint b = bezier_point(segment, u0 + v / static_cast<double>(pieces.size()));
                        for (int axis = 0; axis < 3; ++axis) worst = std::max(worst, std::fabs(a[axis] - b[axis]));
                    }
                    ++pieces_checked;
                }
            }
            const double bound = std::ldexp(1.0, -(fraction_bits + 1)) + 1e-6;
            EXPECT_LE(worst, bound) << "F " << fraction_bits;
        }
        std::printf("F %d: %d pieces, worst per-axis distance to the original %.6f BLU\n", fraction_bits, pieces_checked, worst);
        worst = 0;
        pieces_checked = 0;
    }
}

TEST(Subdivide, FitToMMaxCutsOnlyWhatItMustAndLandsExactly) {
    std::mt19937_64 rng(9);
    Path path;
    path.axes = {"X", "Y"};
    for (int degree = 4; degree <= 7; ++degree) {
        Segment s = random_fractional_segment(rng, degree, 2, 8, 11);
        if (!path.segments.empty()) s.points.front() = path.segments.back().points.back();
        path.segments.push_back(s);
    }
    path.segments.push_back(Segment{{path.segments.back().points.back(), path.segments.back().points.back()}, 12.5, false, 8});
    const FittedPath fitted = fit_to_m_max(path, 6);
    ASSERT_EQ(fitted.pieces.size(), path.segments.size());
    EXPECT_EQ(fitted.pieces.back(), 1);  // no motion: m = 1 fits
    EXPECT_EQ(fitted.split_segments, 4);
    EXPECT_DOUBLE_EQ(fitted.rounding_bound, std::ldexp(std::sqrt(2.0), -9));
    for (const Segment& piece : fitted.path.segments) EXPECT_LE(velocity_m(piece), 6);
    EXPECT_EQ(fitted.path.segments.back().feed, 12.5);
    validate_path(fitted.path, "fitted");
    // The tool lands exactly on the rounded end of every original segment.
    const RunResult run = run_path(fitted.path, {});
    Point position = fitted.path.start();
    std::size_t next = 0;
    for (std::size_t piece = 0; piece < fitted.path.segments.size(); ++piece) {
        while (next < run.steps.size() && run.steps[next].segment == static_cast<int>(piece)) {
            for (int a = 0; a < 2; ++a) position[a] += run.steps[next].step[a];
            ++next;
        }
        const bool last_piece = piece + 1 == fitted.path.segments.size() || fitted.source[piece + 1] != fitted.source[piece];
        if (last_piece) EXPECT_EQ(position, nearest_lattice_point(path.segments[fitted.source[piece]].points.back(), 8));
    }
    // A path that fits is returned as it is.
    const FittedPath same = fit_to_m_max(path, 30);
    EXPECT_EQ(same.path, path);
    EXPECT_EQ(same.split_segments, 0);
    EXPECT_EQ(same.rounding_bound, 0);
}

TEST(Subdivide, TooManyPiecesIsAnInputErrorNamingTheSegment) {
    Path path;
    path.axes = {"X"};
    path.segments.push_back(Segment{{{0}, {std::int64_t{1} << 23}}, std::nullopt, false});
    try {
        fit_to_m_max(path, 1);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("segment 0: needs m = 23"), std::string::npos) << e.what();
    }
    EXPECT_THROW(split_dyadic(path.segments[0], kMaxSplitLevels + 1), std::invalid_argument);
}

}  // namespace
}  // namespace decas
