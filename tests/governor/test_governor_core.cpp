// test_governor_core.cpp -- the governor's constants, the norm and its pipeline, and the
// registers clock by clock (docs/governor.md sections 1-3).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "decas/governor/governor.hpp"
#include "decas/test/random_segments.hpp"

namespace decas::governor {
namespace {

TEST(GovernorConstants, GainsAreRoundedPowersOfTheCordicGain) {
    // K from the stage count alone, independent of cordic_gain().
    long double k = 1;
    for (int i = 0; i < kCordicStages; ++i) k *= std::sqrt(1.0L + std::ldexp(1.0L, -2 * i));
    for (int j = 1; j <= 4; ++j) {
        EXPECT_EQ(kGainQ16[j - 1], std::llround(std::pow(k, j) * 65536.0L)) << "GAIN_Q16_" << j;
    }
    EXPECT_NEAR(cordic_gain(), static_cast<double>(k), 1e-15);
    EXPECT_NEAR(cordic_gain(), 1.6467435, 1e-7);
}

TEST(GovernorConstants, DerivedWidths) {
    GovernorConfig config;
    config.axes = 3;
    EXPECT_EQ(config.norm_width(), 25);
    EXPECT_EQ(config.latency(), 17);
    EXPECT_EQ(config.feed_width(), 51);
    EXPECT_EQ(config.budget_width(), 20 + 3 + 28 + 5 + 1);
    EXPECT_EQ(config.budget_cap(), (std::int64_t{1} << 56) - 1);
    config.axes = 6;
    EXPECT_EQ(config.latency(), 41);
    EXPECT_EQ(config.budget_width(), 61);
    config.axes = 1;
    EXPECT_EQ(config.latency(), 1);
    EXPECT_DOUBLE_EQ(config.gain(), 1.0);
    config.axes = 0;
    EXPECT_THROW(config.validate(), std::invalid_argument);
    config.axes = 7;
    EXPECT_THROW(config.validate(), std::invalid_argument);
}

TEST(GovernorConstants, ProfileWords) {
    const SegmentProfile p{0x123456789ULL, 0xABCDEF0123ULL, 77, 0xFFFFFFFFU, 0x2000000005ULL};
    const std::vector<std::uint32_t> expected = {0x23456789U, 0x1U, 0xCDEF0123U, 0xABU, 77U, 0U, 0xFFFFFFFFU, 5U, 0x20U};
    EXPECT_EQ(profile_words(p), expected);
    EXPECT_EQ(static_cast<int>(expected.size()), kProfileWords);
}

TEST(NormalizeD1, TakesBitsSMinusCFToS) {
    // s >= CF: floor(|d1| / 2^(s - CF)).
    EXPECT_EQ(normalize_d1(WideInt(std::int64_t{1} << 40), 40), std::int64_t{1} << 20);
    EXPECT_EQ(normalize_d1(WideInt(-(std::int64_t{3} << 37) - 5), 40), (std::int64_t{3} << 17));
    EXPECT_EQ(normalize_d1(WideInt((std::int64_t{1} << 20) - 1), 40), 0);
    // s < CF: shifted left.
    EXPECT_EQ(normalize_d1(WideInt(-3), 2), std::int64_t{3} << 18);
    // Wide registers: the window straddles limbs.
    const WideInt big = WideInt::power_of_two(200) - WideInt::power_of_two(150);  // 2^200 (1 - 2^-50)
    EXPECT_EQ(normalize_d1(big, 200), (std::int64_t{1} << 20) - 1);
    EXPECT_EQ(normalize_d1(-big, 200), (std::int64_t{1} << 20) - 1);
    EXPECT_EQ(normalize_d1(WideInt::power_of_two(200), 200), std::int64_t{1} << 20);
    EXPECT_EQ(normalize_d1(WideInt::power_of_two(190) * 3, 200), 3 << 10);
    EXPECT_THROW(normalize_d1(WideInt(1), -1), std::invalid_argument);
}

// The bound docs/governor.md section 2 states for c against G |x| (units of 2^-CF BLU).
double norm_error_bound(int axes, double g_norm) {
    const int cordics = axes - 1;
    const double relative = cordics * std::ldexp(1.0, -(2 * kCordicStages - 1)) + (axes > 2 ? axes - 2 : 0) * 5e-6;
    return relative * g_norm + cordics * (kCordicStages + 1) * cordic_gain() * (axes - 1 > 0 ? std::pow(cordic_gain(), axes - 2) : 1.0);
}

TEST(NormOf, WithinTheDocumentedBoundOfTheEuclideanNorm) {
    std::mt19937_64 rng(7);
    const std::int64_t one = std::int64_t{1} << kNormFracBits;
    for (int axes = 1; axes <= kMaxAxes; ++axes) {
        GovernorConfig config;
        config.axes = axes;
        double worst_units = 0, worst_relative = 0;
        for (int trial = 0; trial < 20000; ++trial) {
            std::vector<std::int64_t> x(axes);
            // Mix of full-range vectors, short ones (few units: truncation dominates) and
            // vectors with zero axes.
            const std::int64_t range = trial % 3 == 0 ? one : trial % 3 == 1 ? 1000 : one / 7;
            for (auto& v : x) v = uniform_int(rng, 0, range) * (uniform_int(rng, 0, 5) == 0 ? 0 : 1);
            if (trial == 0) std::fill(x.begin(), x.end(), one);
            long double sum = 0;
            for (auto v : x) sum += static_cast<long double>(v) * v;
            const double g_norm = config.gain() * static_cast<double>(std::sqrt(sum));
            const std::int64_t c = norm_of(x);
            const double error = std::abs(static_cast<double>(c) - g_norm);
            ASSERT_LE(error, norm_error_bound(axes, g_norm)) << "axes " << axes << " trial " << trial;
            ASSERT_LT(c, std::int64_t{1} << (kNormFracBits + axes)) << "c must fit NW - 1 bits";
            worst_units = std::max(worst_units, error);
            if (g_norm > 1e5) worst_relative = std::max(worst_relative, error / g_norm);
        }
        std::printf("norm_of, %d axes: largest error %.1f units, %.2e relative (norms above 1e5 units)\n", axes,
                    worst_units, worst_relative);
    }
    EXPECT_EQ(norm_of(std::vector<std::int64_t>{5}), 5);
    EXPECT_THROW(norm_of(std::vector<std::int64_t>{}), std::invalid_argument);
    EXPECT_THROW(norm_of(std::vector<std::int64_t>{2 * one, 0}), std::invalid_argument);  // wider than stage register 0
    EXPECT_THROW(norm_of(std::vector<std::int64_t>{-1}), std::invalid_argument);
}

TEST(NormPipeline, OutputIsTheNormOfTheSamplePClocksAgo) {
    std::mt19937_64 rng(11);
    const std::int64_t one = std::int64_t{1} << kNormFracBits;
    for (int axes = 1; axes <= kMaxAxes; ++axes) {
        GovernorConfig config;
        config.axes = axes;
        NormPipeline pipeline(config);
        const int p = config.latency();
        std::vector<std::vector<std::int64_t>> samples;
        for (int t = 0; t < 400; ++t) {
            // Output before edge t: the sample of edge t - P (zero before the first).
            const std::int64_t expected = t - p >= 0 ? norm_of(samples[t - p]) : 0;
            ASSERT_EQ(pipeline.output(), expected) << "axes " << axes << " clock " << t;
            std::vector<std::int64_t> x(axes);
            // From clock 200 on also samples above 2^CF (CF + 1 bits: a D_1 that breaks the velocity
            // rule, as the serial core's half-rewritten copy can be), which the RTL takes as they are.
            for (auto& v : x) v = uniform_int(rng, 0, t < 200 ? one : 2 * one - 1);
            samples.push_back(x);
            pipeline.clock(x.data());
        }
        pipeline.reset();
        EXPECT_EQ(pipeline.output(), 0);
    }
}

// A profile with these registers.
SegmentProfile profile(std::uint64_t cruise, std::uint64_t exit, std::uint64_t accel, std::uint32_t kd) {
    return SegmentProfile{cruise, exit, accel, kd};
}

TEST(GovernorControl, IdleWarmUpAndFirstFire) {
    GovernorConfig config;
    config.axes = 2;
    GovernorControl gov(config);
    const int p = config.latency();
    gov.push_profile(profile(1000, 1000, 1000, 5));
    EXPECT_TRUE(gov.profile_pending());
    EXPECT_FALSE(gov.fire(false, 0));
    gov.clock(false, true, 0);  // clock 0: the core activates the first segment
    EXPECT_FALSE(gov.profile_pending());
    EXPECT_EQ(gov.warm(), p);
    for (int i = 0; i < p; ++i) {
        EXPECT_FALSE(gov.fire(true, 0));
        gov.clock(true, false, 0);
    }
    EXPECT_EQ(gov.warm(), 0);
    // Running: c = 1, need B >= 2^SH; V ramps 1000 per clock up to 1000.
    const std::int64_t unit = std::int64_t{1} << kBudgetShift;
    EXPECT_FALSE(gov.fire(true, 1));
    gov.clock(true, false, 1);
    EXPECT_EQ(gov.feed(), 1000U);
    EXPECT_EQ(gov.budget(), 0);  // B took the old V (0)
    gov.clock(true, false, 1);
    EXPECT_EQ(gov.budget(), 1000);
    // A c of 0 (a zero D_1) fires at once, and counts in flight.
    EXPECT_TRUE(gov.fire(true, 0));
    gov.clock(true, false, 0);
    EXPECT_EQ(gov.in_flight(), 1);
    EXPECT_EQ(gov.fired_history(), 1U);
    EXPECT_EQ(gov.segment_iterations(), 1U);
    EXPECT_EQ(gov.budget(), 2000);
    // P - 1 clocks later F[P] is set; the next clock charges c 2^SH (a large c meanwhile: no fire).
    for (int i = 0; i < p - 1; ++i) {
        EXPECT_FALSE(gov.fire(true, 1 << 20));
        gov.clock(true, false, 1 << 20);
    }
    EXPECT_EQ(gov.fired_history(), std::uint64_t{1} << (p - 1));
    const std::int64_t before = gov.budget();
    EXPECT_FALSE(gov.fire(true, 3));  // B < 2^SH * (1 + 1) * 3
    gov.clock(true, false, 3);
    EXPECT_EQ(gov.budget(), before + 1000 - 3 * unit);
    EXPECT_EQ(gov.in_flight(), 0);
    EXPECT_EQ(gov.fired_history(), 0U);
    // Idle clears everything but the profile.
    gov.clock(false, false, 0);
    EXPECT_EQ(gov.feed(), 0U);
    EXPECT_EQ(gov.budget(), 0);
    EXPECT_EQ(gov.segment_iterations(), 0U);
    EXPECT_EQ(gov.warm(), p);
    EXPECT_FALSE(gov.fault());
}

TEST(GovernorControl, RampToCruiseThenExitAtTheDecelIteration) {
    GovernorConfig config;
    config.axes = 1;
    GovernorControl gov(config);
    gov.push_profile(profile(10, 3, 4, 2));
    gov.clock(false, true, 0);
    gov.clock(true, false, 0);  // warm-up, P = 1
    std::vector<std::uint64_t> feeds;
    // c huge: no fire, V goes 4 8 10 10.
    const std::int64_t c = std::int64_t{1} << 20;
    for (int i = 0; i < 4; ++i) {
        gov.clock(true, false, c);
        feeds.push_back(gov.feed());
    }
    EXPECT_EQ(feeds, (std::vector<std::uint64_t>{4, 8, 10, 10}));
    // Two fires with c = 0: k reaches kd = 2, the target becomes Vx = 3: V 10 -> 6 -> 3.
    gov.clock(true, false, 0);
    gov.clock(true, false, 0);
    EXPECT_EQ(gov.segment_iterations(), 2U);
    EXPECT_EQ(gov.target_feed(), 3U);
    gov.clock(true, false, c);
    EXPECT_EQ(gov.feed(), 6U);
    gov.clock(true, false, c);
    EXPECT_EQ(gov.feed(), 3U);
    gov.clock(true, false, c);
    EXPECT_EQ(gov.feed(), 3U);
}

TEST(GovernorControl, BudgetSaturatesAtTheCap) {
    GovernorConfig config;
    config.axes = 1;
    GovernorControl gov(config);
    const std::uint64_t big = std::uint64_t{1} << (config.feed_width() - 1);
    gov.push_profile(profile(big, big, big, 0xFFFFFFFFU));
    gov.clock(false, true, 0);
    gov.clock(true, false, 0);
    // Every clock fires an iteration that costs less than V: the excess is forgotten at CAP.
    for (int i = 0; i < 100; ++i) {
        if (i > 2) {
            EXPECT_TRUE(gov.fire(true, 1));
        }
        gov.clock(true, false, 1);
    }
    EXPECT_EQ(gov.budget(), config.budget_cap());
}

TEST(GovernorControl, ACoreFaultFreezesTheRegisters) {
    GovernorConfig config;
    config.axes = 2;
    GovernorControl gov(config);
    gov.push_profile(profile(1000, 1000, 300, 100));
    gov.clock(false, true, 0);
    for (int i = 0; i < config.latency() + 2; ++i) gov.clock(true, false, 1 << 20);
    const GovernorControl before = gov;
    EXPECT_TRUE(gov.fire(true, 0));
    EXPECT_FALSE(gov.fire(true, 0, true));
    for (int i = 0; i < 10; ++i) gov.clock(i % 2 == 0, false, 0, true);  // busy or not: frozen
    EXPECT_EQ(gov.feed(), before.feed());
    EXPECT_EQ(gov.budget(), before.budget());
    EXPECT_EQ(gov.warm(), before.warm());
    EXPECT_EQ(gov.segment_iterations(), before.segment_iterations());
    EXPECT_FALSE(gov.fault());
    gov.clock(true, false, 1 << 20);  // the fault gone (reset of the core): running again
    EXPECT_EQ(before.feed(), 600U);
    EXPECT_EQ(gov.feed(), 900U);
}

TEST(GovernorControl, ActivateWithoutProfileFaults) {
    GovernorConfig config;
    config.axes = 3;
    GovernorControl gov(config);
    gov.push_profile(profile(1 << 20, 1 << 20, 1 << 20, 100));
    EXPECT_THROW(gov.push_profile(profile(1, 1, 1, 1)), std::logic_error);
    gov.clock(false, true, 0);
    for (int i = 0; i < config.latency(); ++i) gov.clock(true, false, 0);
    EXPECT_TRUE(gov.fire(true, 0));
    // The last iteration fires and the core activates the next segment: nothing pending.
    gov.clock(true, true, 0);
    EXPECT_TRUE(gov.fault());
    EXPECT_EQ(gov.fault_code(), static_cast<int>(GovernorFault::NoProfile));
    for (int i = 0; i < 50; ++i) {
        EXPECT_FALSE(gov.fire(true, 0));
        gov.clock(true, false, 0);
    }
    // Frozen: idle does not clear the registers; a profile arriving late does not clear the
    // fault; reset does.
    const std::uint64_t feed = gov.feed();
    gov.push_profile(profile(1, 1, 1, 1));
    gov.clock(false, true, 0);
    EXPECT_TRUE(gov.fault());
    EXPECT_EQ(gov.feed(), feed);
    EXPECT_EQ(feed, std::uint64_t{1} << 20);
    gov.reset();
    EXPECT_FALSE(gov.fault());
    EXPECT_FALSE(gov.profile_pending());
}

// skip_quiet_clocks(n) is n clocks with busy high, activate low and the same c.
TEST(GovernorControl, SkipEqualsClockByClock) {
    std::mt19937_64 rng(3);
    int ramping = 0;
    for (int trial = 0; trial < 1000; ++trial) {
        GovernorConfig config;
        config.axes = 1 + trial % kMaxAxes;
        GovernorControl a(config);
        // Random cruise, exit, acceleration and decel iteration: skips start on either ramp or
        // at the target.
        const auto feed = [&] { return static_cast<std::uint64_t>(uniform_int(rng, 1, std::int64_t{1} << 40)); };
        const std::uint64_t accel = static_cast<std::uint64_t>(uniform_int(rng, 1, std::int64_t{1} << uniform_int(rng, 0, 40)));
        a.push_profile(profile(feed(), feed(), accel, static_cast<std::uint32_t>(uniform_int(rng, 0, 20))));
        a.clock(false, true, 0);
        // Random history: a few fires with random norms.
        for (int i = 0; i < config.latency() + uniform_int(rng, 0, 200); ++i) {
            a.clock(true, false, uniform_int(rng, 0, 1 << 12));
        }
        const std::int64_t c = uniform_int(rng, 0, std::int64_t{1} << 20);
        const std::uint64_t quiet = a.quiet_clocks(c);
        GovernorControl b = a;
        GovernorControl beyond = a;
        const std::uint64_t count = std::min<std::uint64_t>(quiet, 5000);
        for (std::uint64_t i = 0; i < count; ++i) {
            ASSERT_FALSE(b.fire(true, c));
            b.clock(true, false, c);
        }
        a.skip_quiet_clocks(count, c);
        ASSERT_EQ(a.budget(), b.budget()) << trial;
        ASSERT_EQ(a.fired_history(), b.fired_history()) << trial;
        ASSERT_EQ(a.feed(), b.feed());
        ASSERT_EQ(a.in_flight(), b.in_flight());
        if (quiet == count && quiet > 0) {
            // The quiet run ends with a fire, a charge, or the end of a ramp (V at T).
            const bool charge_due = ((a.fired_history() >> (config.latency() - 1)) & 1U) != 0;
            EXPECT_TRUE(a.fire(true, c) || charge_due || a.feed() == a.target_feed()) << trial;
        }
        ramping += b.feed() != b.target_feed() || count > 0;
        if (quiet < std::numeric_limits<std::uint64_t>::max()) {
            EXPECT_THROW(beyond.skip_quiet_clocks(quiet + 1, c), std::logic_error);
        }
    }
    EXPECT_GT(ramping, 100);
}

TEST(Governor, PipelineFeedsTheControl) {
    GovernorConfig config;
    config.axes = 3;
    Governor gov(config);
    gov.push_profile(profile(1 << 30, 1 << 30, 1 << 30, 1000));
    const std::vector<std::int64_t> x = {3 << 18, 4 << 18, 0};
    gov.clock(false, true, x);
    for (int i = 0; i < config.latency(); ++i) gov.clock(true, false, x);
    EXPECT_EQ(gov.norm(), norm_of(x));
    EXPECT_FALSE(gov.fire(false));
    EXPECT_THROW(gov.clock(true, false, {1, 2}), std::invalid_argument);
}

}  // namespace
}  // namespace decas::governor
