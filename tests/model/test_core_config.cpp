// The segment image for the RTL and the wide integers of the set-up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"

namespace decas {
namespace {

TEST(WideInt, ArithmeticAndWrapping) {
    const WideInt big = WideInt(123456789).shifted_left(200) - WideInt(5);
    EXPECT_EQ((big + WideInt(5)).to_string(), (WideInt(123456789).shifted_left(100).shifted_left(100)).to_string());
    EXPECT_EQ((WideInt(-7) * -6).to_string(), "42");
    EXPECT_EQ((WideInt(-7) * 6).to_string(), "-42");
    EXPECT_EQ(WideInt(-1).wrapped(10), WideInt(-1));
    EXPECT_EQ(WideInt(1023).wrapped(10), WideInt(-1));
    EXPECT_EQ(WideInt(511).wrapped(10), WideInt(511));
    EXPECT_EQ(WideInt(5).signed_bits(), 4);
    EXPECT_EQ(WideInt(-4).signed_bits(), 3);
    EXPECT_EQ(WideInt(255).to_hex(12), "0ff");
    EXPECT_EQ(WideInt::power_of_two(64).to_string(), "18446744073709551616");
}

TEST(CoreConfig, WidthsFollowTheDocumentedRules) {
    const CoreConfig exact{3, 3, 20, Mode::Exact};
    EXPECT_EQ(exact.binary_point_max(), 60);
    EXPECT_EQ(exact.x_width(), 61);
    EXPECT_EQ(exact.diff_width(1), 62);
    // D_2, D_3: the bound of docs/algorithm.md 4.5.1 (table there)
    EXPECT_EQ(exact.diff_width(2), 44);
    EXPECT_EQ(exact.diff_width(3), 25);
    EXPECT_THROW((void)exact.diff_width(0), std::logic_error);
    EXPECT_THROW((void)exact.diff_width(4), std::logic_error);
    EXPECT_EQ(exact.words_per_segment(), 1 + 3 * (2 + 2 + 2 + 1));  // X, D_1 .. D_3
    const CoreConfig paper{7, 3, 20, Mode::Paper};
    EXPECT_EQ(paper.words_per_segment(), 1 + 3 * 28 * 1);
    // The integrand register is M_MAX+2 bits unless 2^M_MAX + 2*DEGREE needs more.
    EXPECT_EQ(paper.paper_integrand_register_width(), 22);
    EXPECT_EQ((CoreConfig{5, 1, 2, Mode::Paper}.paper_integrand_register_width()), 5);   // 4 + 10 <= 15
    EXPECT_EQ((CoreConfig{5, 1, 2, Mode::Paper}.words_per_segment()), 1 + 15);          // image unchanged
    EXPECT_EQ((CoreConfig{8, 2, 3, Mode::Paper}.paper_integrand_register_width()), 6);   // 8 + 16 <= 31
    EXPECT_EQ((CoreConfig{15, 1, 1, Mode::Paper}.paper_integrand_register_width()), 7);  // 2 + 30 <= 63
    EXPECT_EQ((CoreConfig{1, 1, 2, Mode::Paper}.paper_integrand_register_width()), 4);   // 4 + 2 <= 7
    EXPECT_THROW((CoreConfig{16, 3, 20, Mode::Exact}.validate()), std::invalid_argument);
    EXPECT_THROW((CoreConfig{3, 7, 20, Mode::Exact}.validate()), std::invalid_argument);
    EXPECT_THROW((CoreConfig{3, 3, 31, Mode::Exact}.validate()), std::invalid_argument);
}

// Per-difference register widths (docs/algorithm.md 4.5.1), checked by running the cascade.
struct DifferenceRun {
    std::vector<int> widest;   // [t]: largest signed width of D_t(j), j = 0 .. 2^m - 1
    bool narrow_matches = true;  // registers of `widths` bits track the exact ones (mod 2^W_t)
};

// Runs axis `axis` of `setup` (scale degree n) for its 2^m iterations twice: exactly (WideInt)
// and as the RTL does with D_t held in widths[t] bits (D_{t+1} sign-extended into the adder),
// and compares the two after every iteration, j = 0 .. 2^m.
DifferenceRun run_differences(const ExactSetup& setup, int axis, int n, const std::vector<int>& widths) {
    std::vector<WideInt> exact(static_cast<std::size_t>(n) + 1, WideInt(0));
    for (int t = 1; t <= setup.degree; ++t) exact[t] = setup.diffs[axis][t];
    std::vector<WideInt> narrow(exact.size());
    for (int t = 1; t <= n; ++t) narrow[t] = exact[t].wrapped(widths[t]);
    DifferenceRun run;
    run.widest.assign(exact.size(), 0);
    const std::int64_t iterations = std::int64_t{1} << setup.m;
    for (std::int64_t j = 0;; ++j) {
        for (int t = 1; t <= n; ++t) {
            if (!(narrow[t] == exact[t].wrapped(widths[t]))) run.narrow_matches = false;
        }
        if (j == iterations) break;
        for (int t = 1; t <= n; ++t) run.widest[t] = std::max(run.widest[t], exact[t].signed_bits());
        for (int t = 1; t < n; ++t) {  // ascending t: D_{t+1} is still the old value
            exact[t] += exact[t + 1];
            narrow[t] = (narrow[t] + narrow[t + 1]).wrapped(widths[t]);
        }
    }
    return run;
}

std::vector<int> core_widths(const CoreConfig& core) {
    std::vector<int> widths(static_cast<std::size_t>(core.degree) + 1, 0);
    for (int t = 1; t <= core.degree; ++t) widths[t] = core.diff_width(t);
    return widths;
}

// Extreme and random segments of degree d with m = core.m_max on six axes: legs of the largest
// size the velocity rule allows, floor(2^m / d), alternating in sign (both phases), all equal
// (both signs), and two axes of random legs within the rule.
Segment extreme_segment(int d, int m, std::mt19937_64& rng) {
    const std::int64_t leg = (std::int64_t{1} << m) / d;
    std::uniform_int_distribution<std::int64_t> any_leg(-leg, leg);
    std::uniform_int_distribution<std::int64_t> start(-1000000, 1000000);
    Segment segment;
    segment.points.assign(static_cast<std::size_t>(d) + 1, Point(6, 0));
    for (int a = 0; a < 6; ++a) segment.points[0][a] = start(rng);
    for (int k = 1; k <= d; ++k) {
        const std::int64_t alternating = (k % 2 == 0) ? leg : -leg;
        const std::int64_t legs[6] = {alternating, -alternating, leg, -leg, any_leg(rng), any_leg(rng)};
        for (int a = 0; a < 6; ++a) segment.points[k][a] = segment.points[k - 1][a] + legs[a];
    }
    return segment;
}

TEST(CoreConfig, NarrowDifferenceRegistersAreExactOnExtremeSegments) {
    // (N, M_MAX): the iteration count 2^M_MAX keeps this fast; the widths' extremes are at m = M_MAX.
    const int cores[][2] = {{1, 10}, {2, 12}, {3, 12}, {4, 10}, {5, 10}, {7, 8}, {15, 6}, {7, 3}, {3, 3}, {15, 4}};
    std::mt19937_64 rng(14);
    for (const auto& c : cores) {
        const CoreConfig core{c[0], 6, c[1], Mode::Exact};
        const std::vector<int> widths = core_widths(core);
        std::vector<int> slack(widths.size(), 1000);
        for (int d = 1; d <= core.degree; ++d) {
            for (int m : {core.m_max, std::max(1, core.m_max - 1)}) {
                for (int repeat = 0; repeat < 2; ++repeat) {
                    const Segment segment = extreme_segment(d, m, rng);
                    const ExactSetup setup = make_exact_setup(segment, m, core.degree);
                    for (int a = 0; a < 6; ++a) {
                        const DifferenceRun run = run_differences(setup, a, core.degree, widths);
                        EXPECT_TRUE(run.narrow_matches) << "core (" << c[0] << "," << c[1] << ") d " << d << " m " << m << " axis " << a;
                        for (int t = 2; t <= core.degree; ++t) {
                            // a width below the cap is the proven bound: D_t itself fits
                            if (widths[t] < widths[t - 1]) {
                                EXPECT_LE(run.widest[t], widths[t]) << "core (" << c[0] << "," << c[1] << ") t " << t << " d " << d;
                            }
                            slack[t] = std::min(slack[t], widths[t] - run.widest[t]);
                        }
                    }
                }
            }
        }
        std::printf("core (%d,%d): W_t - widest D_t seen, t = 2..N:", c[0], c[1]);
        for (int t = 2; t <= core.degree; ++t) std::printf(" %d", slack[t]);
        std::printf("\n");
    }
}

TEST(CoreConfig, DocumentedDifferenceWidths) {
    // The table of docs/algorithm.md 4.5.1: W_1 .. W_N and the words of a 3-axis image.
    struct Row {
        int degree, m_max;
        std::vector<int> widths;
        int words;
    };
    const Row rows[] = {
        {3, 20, {62, 44, 25}, 22},
        {5, 20, {102, 85, 67, 49, 30}, 52},
        {7, 20, {142, 125, 108, 91, 74, 56, 37}, 85},
        {15, 6, {92, 91, 90, 89, 88, 86, 85, 83, 80, 78, 75, 72, 68, 63, 58}, 139},
        {3, 3, {11, 10, 8}, 13},
        {7, 3, {23, 23, 23, 23, 23, 23, 20}, 25},
    };
    for (const Row& row : rows) {
        const CoreConfig core{row.degree, 3, row.m_max, Mode::Exact};
        std::vector<int> widths;
        for (int t = 1; t <= core.degree; ++t) widths.push_back(core.diff_width(t));
        EXPECT_EQ(widths, row.widths) << "(" << row.degree << "," << row.m_max << ")";
        EXPECT_EQ(core.words_per_segment(), row.words) << "(" << row.degree << "," << row.m_max << ")";
    }
}

TEST(CoreConfig, DifferenceWidthBoundIsAttained) {
    // Degree 2 at scale degree 2, legs -2^(m-1), +2^(m-1) (d * |leg| = 2^m: the velocity rule's
    // limit): D_2 = 2 * 2 * 2^(m-1) * 2^0 = 2^(m+1) needs W_2 = m + 3 bits, so one bit less
    // breaks the narrow cascade.
    const CoreConfig core{2, 1, 12, Mode::Exact};
    const std::vector<int> widths = core_widths(core);
    ASSERT_EQ(widths[2], core.m_max + 3);
    Segment segment;
    const std::int64_t half = std::int64_t{1} << (core.m_max - 1);
    segment.points = {Point{0}, Point{-half}, Point{0}};
    const ExactSetup setup = make_exact_setup(segment, core.m_max, core.degree);
    const DifferenceRun run = run_differences(setup, 0, core.degree, widths);
    EXPECT_TRUE(run.narrow_matches);
    EXPECT_EQ(run.widest[2], widths[2]);
    std::vector<int> one_bit_less = widths;
    --one_bit_less[2];
    EXPECT_FALSE(run_differences(setup, 0, core.degree, one_bit_less).narrow_matches);
}

TEST(CoreConfig, ExactImageCarriesTheScaledDifferences) {
    const Segment segment{{{10, -3}, {40, 7}}};
    const CoreConfig core{3, 2, 8, Mode::Exact};
    const int m = 6;
    const auto image = make_load_image(segment, m, 0x1234, core);
    ASSERT_EQ(static_cast<int>(image.size()), core.words_per_segment());
    EXPECT_EQ(image[0], image_header(m, 1, 0x1234));
    EXPECT_EQ(image[0], 0x12340000U | (1U << 8) | 6U);
    // Axis 0, register X = 2^s P_0 + 2^(s-1) with s = 3 * 6 = 18; D_1 = 2^(s-m) (P_1 - P_0).
    EXPECT_EQ(image[1], (10U << 18) + (1U << 17));
    EXPECT_EQ(image[2], 30U << 12);
    EXPECT_EQ(image[3], 0U);
    // Axis 1 starts after (N + 1) registers of one word each (S + 2 = 26 bits).
    EXPECT_EQ(image[1 + 4], static_cast<std::uint32_t>((-3 << 18) + (1 << 17)));
    EXPECT_EQ(image[1 + 4 + 1], 10U << 12);
    EXPECT_THROW(make_load_image(segment, 9, 0, core), std::invalid_argument);
}

TEST(CoreConfig, PaperImageCarriesTheInitialIntegrands) {
    const Segment segment{{{0}, {5}, {-2}}};
    const CoreConfig core{3, 1, 10, Mode::Paper};
    const auto image = make_load_image(segment, 5, 7, core);
    ASSERT_EQ(static_cast<int>(image.size()), 1 + 6);
    // Level 1: 1*(5-0), 1*(-2-5), then 0 for k = 2 (beyond the segment's degree); level 2: 2*(5-0)
    // and 0 for k = 1; level 3: 0 (above the segment's degree).
    const std::vector<std::uint32_t> expected = {5U, static_cast<std::uint32_t>(-7), 0U, 10U, 0U, 0U};
    EXPECT_EQ(std::vector<std::uint32_t>(image.begin() + 1, image.end()), expected);
}

TEST(CoreConfig, VelocityCheckIsTheClosedRangeOfTheHeldRegister) {
    const CoreConfig core{3, 3, 20, Mode::Exact};  // S = 60, D_1 held in 62 bits
    const int m = 2;                               // s = 6: one step is 64
    for (const std::int64_t inside : {0, 1, 63, 64, -1, -63, -64}) {
        EXPECT_TRUE(core.exact_d1_within_velocity_rule(WideInt(inside), m)) << inside;
    }
    for (const std::int64_t outside : {65, 160, -65, -160}) {
        EXPECT_FALSE(core.exact_d1_within_velocity_rule(WideInt(outside), m)) << outside;
    }
    // The register holds D_1 modulo 2^62: 2^62 + 3 reads as 3, 2^61 as -2^61.
    EXPECT_TRUE(core.exact_d1_within_velocity_rule(WideInt::power_of_two(62) + WideInt(3), m));
    EXPECT_FALSE(core.exact_d1_within_velocity_rule(WideInt::power_of_two(61), m));
    // At m = M_MAX the unit is 2^60, the largest the register holds with room for its sign.
    EXPECT_TRUE(core.exact_d1_within_velocity_rule(WideInt::power_of_two(60), 20));
    EXPECT_FALSE(core.exact_d1_within_velocity_rule(WideInt::power_of_two(60) + WideInt(1), 20));
    EXPECT_TRUE(core.exact_d1_within_velocity_rule(-WideInt::power_of_two(60), 20));
    EXPECT_THROW((void)core.exact_d1_within_velocity_rule(WideInt(0), 0), std::logic_error);
    EXPECT_THROW((void)core.exact_d1_within_velocity_rule(WideInt(0), 21), std::logic_error);
}

}  // namespace
}  // namespace decas
