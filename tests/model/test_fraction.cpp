// Fractional control points (docs/algorithm.md 4.7): with F fraction bits the tool starts at the
// lattice point nearest P_0, stays within 0.5 BLU per axis of the fractional curve, and lands on
// the lattice point nearest P_d; whole-BLU paths mean what they meant; the file format.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "decas/formats/path_json.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "test_support.hpp"

namespace decas {
namespace {

using test::random_fractional_segment;

TEST(Fraction, NearestLatticePointRoundsHalvesUp) {
    // 3.5 -> 4, -3.5 -> -3, 3.49 -> 3, -3.51 -> -4 (floor(x + 1/2)), in units of 2^-8 BLU.
    EXPECT_EQ(nearest_lattice_point({3 * 256 + 128, -3 * 256 - 128, 3 * 256 + 127, -3 * 256 - 129}, 8),
              (Point{4, -3, 3, -4}));
    EXPECT_EQ(nearest_lattice_point({5, -5}, 0), (Point{5, -5}));
    EXPECT_EQ(with_fraction_bits(-7, 0, 8), -7 * 256);
    EXPECT_EQ(with_fraction_bits(3 * 16 + 8, 4, 2), 3 * 4 + 2);  // 3.5 BLU: exact at 2 fraction bits
}

TEST(Fraction, ExactModeStaysWithinHalfABluOfTheFractionalCurveAndLandsOnTheRoundedEnd) {
    std::mt19937_64 rng(20261215);
    long double worst = 0;
    std::uint64_t iterations = 0;
    int segments = 0;
    for (int fraction_bits : {1, 8, 16}) {
        for (int degree = 1; degree <= 7; ++degree) {
            for (int trial = 0; trial < 6; ++trial) {
                const int axes = 1 + trial % 3;
                const Segment segment = random_fractional_segment(rng, degree, axes, fraction_bits, 7);
                const int m = velocity_m(segment);
                auto cascade = make_cascade(segment, Mode::Exact, m);
                Point position = nearest_lattice_point(segment.points.front(), fraction_bits);
                while (!cascade->done()) {
                    const StepVector step = cascade->step();
                    const long double u = static_cast<long double>(cascade->iteration()) / cascade->iterations();
                    for (int a = 0; a < axes; ++a) {
                        ASSERT_LE(std::abs(step[a]), 1);
                        position[a] += step[a];
                        const long double exact = std::ldexp(test::bezier_axis(segment, a, u), -fraction_bits);
                        const long double error = std::fabs(static_cast<long double>(position[a]) - exact);
                        worst = std::max(worst, error);
                        ASSERT_LE(error, 0.5L + 1e-9L) << "F " << fraction_bits << " degree " << degree << " axis " << a
                                                       << " iteration " << cascade->iteration();
                    }
                    ++iterations;
                }
                EXPECT_EQ(position, nearest_lattice_point(segment.points.back(), fraction_bits))
                    << "F " << fraction_bits << " degree " << degree;
                ++segments;
            }
        }
    }
    std::printf("%d fractional segments, %llu iterations, worst axis error %.6Lf BLU\n", segments,
                static_cast<unsigned long long>(iterations), worst);
    EXPECT_GT(iterations, 0u);
    EXPECT_GT(worst, 0.49L);  // the bound is approached: the measurement is not vacuous
}

TEST(Fraction, VelocityRuleCountsBluNotUnits) {
    Segment whole{{{0, 0}, {1000, 0}}, std::nullopt, false};
    EXPECT_EQ(velocity_m(whole), 10);  // 1 * 1000 <= 2^10
    EXPECT_EQ(velocity_m(with_fraction_bits(whole, 8)), 10);
    Segment fine{{{0}, {3}}, std::nullopt, false, 8};  // 3/256 BLU: the smallest m
    EXPECT_EQ(velocity_m(fine), kMinM);
}

TEST(Fraction, AWholeBluPathShiftedUpRunsTheSameSteps) {
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        Path path;
        path.axes = {"X", "Y", "Z"};
        path.segments.push_back(random_fractional_segment(rng, 1 + trial % 7, 3, 0, 9));
        const RunResult whole = run_path(path, {});
        const RunResult shifted = run_path(with_fraction_bits(path, 8), {});
        EXPECT_EQ(whole.steps, shifted.steps) << "trial " << trial;
        EXPECT_EQ(whole.total_iterations, shifted.total_iterations);
    }
}

TEST(Fraction, PaperModeRunsTheRoundedPoints) {
    std::mt19937_64 rng(11);
    Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(random_fractional_segment(rng, 3, 2, 8, 6));
    const RunResult fractional = run_path(path, {Mode::Paper});
    const RunResult rounded = run_path(with_fraction_bits(path, 0), {Mode::Paper});
    EXPECT_EQ(fractional.steps, rounded.steps);
    EXPECT_GT(rounded.steps.size(), 0u);
}

TEST(Fraction, CoreWidthsGrowByFAndAShiftedImageIsTheFractionalOne) {
    CoreConfig whole{3, 3, 20};
    CoreConfig fine = whole;
    fine.frac_bits = 8;
    EXPECT_EQ(fine.binary_point_max(), whole.binary_point_max() + 8);
    for (int t = 1; t <= 3; ++t) EXPECT_EQ(fine.diff_width(t), whole.diff_width(t) + 8) << "t " << t;
    const Segment segment{{{0, 0, 0}, {100, -40, 7}, {250, 30, 9}, {300, 0, 11}}, std::nullopt, false};
    const int m = velocity_m(segment);
    EXPECT_EQ(make_load_image(segment, m, 1, fine), make_load_image(with_fraction_bits(segment, 8), m, 1, fine));
    EXPECT_THROW(make_load_image(with_fraction_bits(segment, 8), m, 1, whole), std::invalid_argument);
    CoreConfig paper = fine;
    paper.mode = Mode::Paper;
    EXPECT_THROW(paper.validate(), std::invalid_argument);
    fine.frac_bits = kMaxFractionBits + 1;
    EXPECT_THROW(fine.validate(), std::invalid_argument);
}

TEST(Fraction, PathJsonReadsAndWritesFractionBits) {
    const std::string text =
        "{\"format\": \"decas-path/1\", \"axes\": [\"X\"], \"fraction_bits\": 8,\n"
        " \"segments\": [\n  {\"bezier\":[[0],[384]]},\n  {\"bezier\":[[384],[-128]]}\n]}\n";
    const Path path = parse_path_json(text, "f.json");
    EXPECT_EQ(path.fraction_bits(), 8);
    EXPECT_EQ(path.segments[1].fraction_bits, 8);
    EXPECT_EQ(path.start(), (Point{0}));
    EXPECT_EQ(path_to_json(path), text);
    // Without the key nothing changes, and the writer leaves it out.
    const Path whole = parse_path_json("{\"format\":\"decas-path/1\",\"axes\":[\"X\"],\"segments\":[{\"bezier\":[[0],[3]]}]}", "w.json");
    EXPECT_EQ(whole.fraction_bits(), 0);
    EXPECT_EQ(path_to_json(whole).find("fraction_bits"), std::string::npos);
}

TEST(Fraction, PathJsonRejectsBadFractionBitsAndScalesTheRange) {
    const auto error = [](const std::string& bits, const std::string& coordinate) {
        try {
            parse_path_json("{\"format\":\"decas-path/1\",\"axes\":[\"X\"],\"fraction_bits\":" + bits +
                                ",\"segments\":[{\"bezier\":[[0],[" + coordinate + "]]}]}",
                            "f.json");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_NE(error("-1", "1").find("f.json: fraction_bits: expected an integer 0 to 16"), std::string::npos);
    EXPECT_NE(error("17", "1").find("fraction_bits"), std::string::npos);
    EXPECT_NE(error("2.5", "1").find("fraction_bits"), std::string::npos);
    EXPECT_NE(error("\"8\"", "1").find("fraction_bits"), std::string::npos);
    // 2^23 BLU is the limit whatever F: 2^31 units of 2^-8 BLU is allowed, one more is not.
    EXPECT_EQ(error("8", "2147483648"), "");
    EXPECT_NE(error("8", "2147483649").find("segment 0: point 1: coordinate 2147483649 is out of range"), std::string::npos);
}

}  // namespace
}  // namespace decas
