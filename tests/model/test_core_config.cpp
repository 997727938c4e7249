// The segment image for the RTL and the wide integers of the set-up.
#include <gtest/gtest.h>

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
    EXPECT_EQ(exact.diff_width(), 62);
    EXPECT_EQ(exact.words_per_segment(), 1 + 3 * 4 * 2);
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
