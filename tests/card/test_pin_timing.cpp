// test_pin_timing.cpp -- the independent step/dir timing checker (decas::card::PinTimingChecker)
// finds each kind of violation in hand-made pin traces, and the model stage
// (decas::card::StepStage) keeps every setting on long random runs, throughput measured.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "decas/card/pin_timing.hpp"
#include "decas/card/step_stage.hpp"

namespace decas::card {
namespace {

// Feeds "step pin, dir pin" per cycle from two strings of '0'/'1' (one axis).
std::optional<std::string> check(const AxisTiming& t, const std::string& step, const std::string& dir) {
    PinTimingChecker checker({t});
    for (std::size_t c = 0; c < step.size(); ++c) checker.cycle(step[c] == '1', dir[c] == '1');
    return checker.violation();
}

TEST(PinTiming, FindsEveryKindOfViolation) {
    const AxisTiming t{2, 3, 2, 2};
    // clean: pulses of 2, spaces of 3, the dir turned 2 cycles after a pulse, 2 before the next
    EXPECT_FALSE(check(t, "0110001100000110", "0000000000111111"));
    EXPECT_TRUE(check(t, "0111000110", "0000000000"));   // a pulse of 3
    EXPECT_TRUE(check(t, "0100001100", "0000000000"));   // a pulse of 1
    EXPECT_TRUE(check(t, "0110011000", "0000000000"));   // a space of 2
    EXPECT_TRUE(check(t, "0110000110", "0001111111"));   // dir hold 1 after the pulse
    EXPECT_TRUE(check(t, "0110000110", "0000000111"));   // dir setup 1 before the pulse
    EXPECT_TRUE(check(t, "0110000110", "0000000011"));   // dir turned at the pulse's edge
    EXPECT_TRUE(check(t, "0110000110", "0100000000"));   // dir turned during a pulse
    const auto message = check(t, "0110011000", "0000000000");
    ASSERT_TRUE(message);
    EXPECT_NE(message->find("axis 0: step space 2 cycles, setting 3"), std::string::npos) << *message;
    // inverted polarity: the same clean trace, pins inverted
    const AxisTiming inverted{2, 3, 2, 2, true, true};
    EXPECT_FALSE(check(inverted, "1001110011111001", "1111111111000000"));
}

// A source that performs an iteration whenever the stage is ready (with probability `busy`):
// random steps, directions that turn now and then; random e-stops.
struct RandomSource {
    std::mt19937_64 rng;
    int axes;
    double step_probability, turn_probability, busy;
    std::uint32_t dir = 0;
    bool have = false;  // an item is presented this cycle
    StageInput next(bool ready_before, bool estop) {
        StageInput in;
        in.estop = estop;
        if (ready_before && std::uniform_real_distribution<>(0, 1)(rng) < busy) {
            in.valid = true;
            for (int a = 0; a < axes; ++a) {
                if (std::uniform_real_distribution<>(0, 1)(rng) < step_probability) in.step |= 1U << a;
                if (std::uniform_real_distribution<>(0, 1)(rng) < turn_probability) dir ^= 1U << a;
            }
            in.dir = dir;
        }
        return in;
    }
};

TEST(StepStageModel, KeepsEverySettingAndPassesOneIterationPerClockWhenItCan) {
    std::mt19937_64 rng(7);
    std::uint64_t pulses = 0;
    for (int trial = 0; trial < 30; ++trial) {
        std::vector<AxisTiming> timing;
        for (int a = 0; a < 3; ++a) {
            timing.push_back({static_cast<std::uint32_t>(rng() % 6), static_cast<std::uint32_t>(rng() % 6),
                              static_cast<std::uint32_t>(rng() % 5), static_cast<std::uint32_t>(rng() % 5), rng() % 2 == 0,
                              rng() % 2 == 0});
        }
        StepStage stage(3, 8, timing);
        PinTimingChecker checker(timing);
        RandomSource source{std::mt19937_64(rng()), 3, 0.3, 0.05, 0.9};
        bool ready_before = true, estop_before = false;
        for (int c = 0; c < 20000; ++c) {
            const bool estop = c % 5000 > 4990;
            const StageInput in = source.next(ready_before, estop);
            checker.cycle(stage.outputs().step_pin, stage.outputs().dir_pin, estop_before);
            ready_before = stage.ready(in);
            stage.clock(in);
            estop_before = estop;
        }
        EXPECT_FALSE(checker.violation()) << "trial " << trial << ": " << *checker.violation();
        EXPECT_FALSE(stage.outputs().overrun);
        pulses += checker.pulses();
    }
    EXPECT_GT(pulses, 10000U);
}

TEST(StepStageModel, StepsEveryFourClocksWithTwoClockPulseAndSpace) {
    const std::vector<AxisTiming> timing(3, AxisTiming{2, 2, 1, 1});
    StepStage stage(3, 8, timing);
    PinTimingChecker checker(timing);
    bool ready_before = true;
    const int cycles = 40000;
    for (int c = 0; c < cycles; ++c) {
        StageInput in;
        in.valid = ready_before;  // the source steps every axis in every iteration, positive
        in.step = ready_before ? 0b111 : 0;
        checker.cycle(stage.outputs().step_pin, stage.outputs().dir_pin);
        ready_before = stage.ready(in);
        stage.clock(in);
    }
    EXPECT_FALSE(checker.violation());
    const double per_clock = static_cast<double>(checker.pulses()) / 3.0 / cycles;
    std::printf("2-clock pulse and space: %.4f steps per clock per axis (%.1f MHz per axis at 48 MHz)\n", per_clock,
                per_clock * 48.0);
    EXPECT_GT(per_clock, 0.249);
}

}  // namespace
}  // namespace decas::card
