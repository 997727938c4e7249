// Exact mode: lands on P_n exactly and keeps every visited lattice point within 0.5 BLU per axis
// of the curve point of the same u (docs/algorithm.md 4.1, 4.2), over random segments.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/errors.hpp"
#include "test_support.hpp"

namespace decas {
namespace {

struct Outcome {
    long double worst_axis_error = 0;
    std::int64_t worst_closure = 0;
    std::uint64_t iterations = 0;
    std::uint64_t steps = 0;
};

// Runs one segment and measures it against long-double evaluation at every iteration.
Outcome run_and_measure(const Segment& segment, Mode mode, int m, int scale_degree = 0) {
    auto cascade = make_cascade(segment, mode, m, scale_degree);
    const int axes = cascade->axes();
    Point position = segment.points.front();
    Outcome outcome;
    while (!cascade->done()) {
        const StepVector step = cascade->step();
        const long double u = static_cast<long double>(cascade->iteration()) / cascade->iterations();
        for (int a = 0; a < axes; ++a) {
            position[a] += step[a];
            outcome.steps += step[a] != 0;
            const long double error = std::fabs(static_cast<long double>(position[a]) - test::bezier_axis(segment, a, u));
            outcome.worst_axis_error = std::max(outcome.worst_axis_error, error);
        }
        ++outcome.iterations;
    }
    for (int a = 0; a < axes; ++a) {
        outcome.worst_closure = std::max(outcome.worst_closure, std::abs(position[a] - segment.points.back()[a]));
    }
    return outcome;
}

TEST(ExactMode, LineIsTheClassicDda) {
    // Classic DDA with a half-loaded accumulator: p(i) = floor(P0 + i (P1 - P0) / 2^m + 1/2).
    Segment line{{{3, -5}, {-17, 40}}};
    const int m = 7;
    for (Mode mode : {Mode::Exact, Mode::Paper}) {
        auto cascade = make_cascade(line, mode, m);
        Point position = line.points[0];
        std::uint64_t i = 0;
        while (!cascade->done()) {
            const StepVector step = cascade->step();
            ++i;
            for (int a = 0; a < 2; ++a) {
                position[a] += step[a];
                const std::int64_t delta = line.points[1][a] - line.points[0][a];
                const std::int64_t scaled = line.points[0][a] * (1 << m) + static_cast<std::int64_t>(i) * delta + (1 << (m - 1));
                const std::int64_t expected = scaled >> m;  // arithmetic shift: floor division
                ASSERT_EQ(position[a], expected) << mode_name(mode) << " iteration " << i << " axis " << a;
            }
        }
        EXPECT_EQ(i, 128U);
        EXPECT_EQ(position, line.points[1]);
    }
}

TEST(ExactMode, RandomSegmentsLandExactlyWithinHalfUnit) {
    // 10,000 segments over degrees 1..7 and 1..6 axes, coordinates across the whole range.
    std::mt19937_64 rng(20261213);
    std::uint64_t iterations = 0, steps = 0;
    for (int trial = 0; trial < 10000; ++trial) {
        const int degree = 1 + trial % 7;
        const int axes = 1 + (trial / 7) % 6;
        const std::int64_t max_leg = std::int64_t{1} << (trial % 9);
        const Segment segment = random_segment(rng, degree, axes, max_leg);
        const int m = choose_m(segment, Mode::Exact, 0, trial);
        const Outcome outcome = run_and_measure(segment, Mode::Exact, m);
        ASSERT_EQ(outcome.worst_closure, 0) << "trial " << trial << " degree " << degree;
        ASSERT_LE(outcome.worst_axis_error, 0.5L + 1e-9L) << "trial " << trial << " degree " << degree;
        iterations += outcome.iterations;
        steps += outcome.steps;
    }
    std::printf("checked %llu iterations, %llu steps\n", static_cast<unsigned long long>(iterations),
                static_cast<unsigned long long>(steps));
    EXPECT_GT(steps, 1000000U);
}

TEST(ExactMode, HighDegreesUpToFifteen) {
    std::mt19937_64 rng(15);
    for (int degree = 8; degree <= kMaxDegree; ++degree) {
        for (int trial = 0; trial < 6; ++trial) {
            const Segment segment = random_segment(rng, degree, 2, 60);
            const int m = choose_m(segment, Mode::Exact, 0, trial);
            const Outcome outcome = run_and_measure(segment, Mode::Exact, m);
            EXPECT_EQ(outcome.worst_closure, 0) << "degree " << degree;
            EXPECT_LE(outcome.worst_axis_error, 0.5L + 1e-9L) << "degree " << degree;
        }
    }
}

TEST(ExactMode, LongLegsAndWideRegisters) {
    // Legs across the whole coordinate range need m up to 27: registers of several limbs.
    std::mt19937_64 rng(7);
    for (int degree = 1; degree <= 7; ++degree) {
        Segment segment;
        for (int k = 0; k <= degree; ++k) {
            const std::int64_t c = (k % 2 == 0 ? -1 : 1) * (kCoordLimit - static_cast<std::int64_t>(rng() % 1000));
            segment.points.push_back({c, -c / 3});
        }
        // Only every 4096th iteration is measured here to keep the test short: sample positions.
        const int m = choose_m(segment, Mode::Exact, 0, degree);
        EXPECT_GE(m, 24);
        auto cascade = make_cascade(segment, Mode::Exact, m);
        Point position = segment.points.front();
        long double worst = 0;
        while (!cascade->done()) {
            const StepVector step = cascade->step();
            position[0] += step[0];
            position[1] += step[1];
            if ((cascade->iteration() & 4095U) == 0) {
                const long double u = static_cast<long double>(cascade->iteration()) / cascade->iterations();
                worst = std::max(worst, std::fabs(position[0] - test::bezier_axis(segment, 0, u)));
                worst = std::max(worst, std::fabs(position[1] - test::bezier_axis(segment, 1, u)));
            }
        }
        EXPECT_EQ(position, segment.points.back()) << "degree " << degree;
        EXPECT_LE(worst, 0.5L + 1e-9L) << "degree " << degree;
    }
}

TEST(ExactMode, StepsDoNotDependOnScaleDegreeOrLargerM) {
    // The RTL scales by its own DEGREE: the pulse stream must be the same as the model's own.
    std::mt19937_64 rng(3);
    for (int degree = 1; degree <= 5; ++degree) {
        const Segment segment = random_segment(rng, degree, 3, 40);
        const int m = choose_m(segment, Mode::Exact, 0, 0);
        auto own = make_cascade(segment, Mode::Exact, m);
        auto scaled = make_cascade(segment, Mode::Exact, m, 7);
        while (!own->done()) ASSERT_EQ(own->step(), scaled->step()) << "degree " << degree << " iteration " << own->iteration();
        EXPECT_TRUE(scaled->done());
        const Outcome slower = run_and_measure(segment, Mode::Exact, m + 3);
        EXPECT_EQ(slower.worst_closure, 0);
        EXPECT_LE(slower.worst_axis_error, 0.5L + 1e-9L);
    }
}

TEST(ExactMode, RegistersHoldTheForwardDifferences) {
    // After the run, X = 2^s P_d + 2^(s-1) exactly: the registers are exact integers.
    const Segment segment{{{0, 0}, {100, 200}, {300, 200}, {400, 0}}};
    const int m = choose_m(segment, Mode::Exact, 0, 0);
    auto cascade = make_cascade(segment, Mode::Exact, m);
    while (!cascade->done()) cascade->step();
    const int s = 3 * m;
    const WideInt expected = WideInt(400).shifted_left(s) + WideInt::power_of_two(s - 1);
    EXPECT_EQ(cascade->exact_register(0, 0).wrapped(s + 2), expected.wrapped(s + 2));
    EXPECT_EQ(cascade->exact_register(1, 0).wrapped(s + 2), WideInt::power_of_two(s - 1).wrapped(s + 2));
}

TEST(ExactMode, DegenerateSegmentIsNoMotion) {
    const Segment still{{{5, 5, 5}, {5, 5, 5}, {5, 5, 5}}};
    const int m = choose_m(still, Mode::Exact, 0, 0);
    EXPECT_EQ(m, 1);
    const Outcome outcome = run_and_measure(still, Mode::Exact, m);
    EXPECT_EQ(outcome.iterations, 2U);
    EXPECT_EQ(outcome.steps, 0U);
}

TEST(ExactMode, MTooSmallIsAnError) {
    const Segment segment{{{0, 0}, {100, 0}, {300, 0}}};  // degree 2, leg 200: needs 2^m >= 400
    EXPECT_EQ(choose_m(segment, Mode::Exact, 0, 4), 9);
    EXPECT_THROW(choose_m(segment, Mode::Exact, 8, 4), InputError);
    EXPECT_EQ(choose_m(segment, Mode::Exact, 12, 4), 12);
    try {
        choose_m(segment, Mode::Exact, 8, 4);
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("segment 4"), std::string::npos) << error.what();
    }
}

}  // namespace
}  // namespace decas
