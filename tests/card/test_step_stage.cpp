// test_step_stage.cpp -- rtl/decas_step_stage.v, verilated, in lockstep with the model
// (decas::card::StepStage) at every clock: o_ready, the step and dir pins, the step events, the
// overrun flag; random timing and polarity per axis, a random source that honours o_ready,
// direction turns and e-stops. The pins also go through the independent timing checker. On a
// mismatch: the clock, the signal, the axis, expected and actual, and the VCD trace is kept.
// Prints "matched N clocks, M steps" and fails on zero.
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "Vdecas_step_stage.h"
#include "decas/card/pin_timing.hpp"
#include "decas/card/step_stage.hpp"
#include "decas/test/verilated_harness.hpp"

namespace decas::card {
namespace {

constexpr int kAxes = DECAS_STEP_STAGE_AXES;
constexpr int kTimingBits = DECAS_STEP_STAGE_TIMING_BITS;

class StageBench {
public:
    StageBench(const std::vector<AxisTiming>& timing, const std::string& trace_name)
        : harness_(trace_name, "stage"), model_(kAxes, kTimingBits, timing) {
        Vdecas_step_stage& r = harness_.rtl();
        r.i_step_len = r.i_step_space = r.i_dir_setup = r.i_dir_hold = 0;
        r.i_step_invert = r.i_dir_invert = 0;
        for (int a = 0; a < kAxes; ++a) {
            const int shift = a * kTimingBits;
            r.i_step_len |= timing[a].step_len << shift;
            r.i_step_space |= timing[a].step_space << shift;
            r.i_dir_setup |= timing[a].dir_setup << shift;
            r.i_dir_hold |= timing[a].dir_hold << shift;
            r.i_step_invert |= static_cast<unsigned>(timing[a].step_invert) << a;
            r.i_dir_invert |= static_cast<unsigned>(timing[a].dir_invert) << a;
        }
        r.i_reset = 1;
        r.i_valid = 0;
        r.i_estop = 0;
        r.i_clk = 0;
        r.eval();
        harness_.edge();
        r.i_reset = 0;
    }

    struct Seen {
        bool ok = true;       // the RTL matched the model in this cycle
        bool ready = false;   // o_ready
        StageOutputs pins;    // the outputs before the edge
    };
    // One cycle with these inputs: compare, then the clock edge.
    Seen cycle(const StageInput& in) {
        Vdecas_step_stage& r = harness_.rtl();
        r.i_valid = in.valid;
        r.i_step = in.step;
        r.i_dir = in.dir;
        r.i_estop = in.estop;
        r.eval();
        const StageOutputs want = model_.outputs();
        const bool want_ready = model_.ready(in);
        bool ok = compare("o_ready", want_ready, r.o_ready, false) && compare("o_step_pin", want.step_pin, r.o_step_pin) &&
                  compare("o_dir_pin", want.dir_pin, r.o_dir_pin) &&
                  compare("o_step_event", want.step_event, r.o_step_event) &&
                  compare("o_step_negative", want.step_negative, r.o_step_negative) &&
                  compare("o_overrun", want.overrun, r.o_overrun, false);
        for (int a = 0; a < kAxes; ++a) steps_ += (want.step_event >> a) & 1U;
        model_.clock(in);
        harness_.edge();
        ++clocks_;
        return {ok, want_ready, want};
    }
    std::uint64_t clocks() const { return clocks_; }
    std::uint64_t steps() const { return steps_; }
    bool failed() const { return harness_.failed(); }

private:
    // Names the first axis whose bit differs (per_axis), expected and actual.
    bool compare(const char* what, std::uint32_t want, std::uint32_t got, bool per_axis = true) {
        if (want == got) return true;
        for (int a = 0; a < kAxes; ++a) {
            if (((want ^ got) >> a) & 1U) {
                return harness_.fail("clock " + std::to_string(clocks_) + ", " + what +
                                     (per_axis ? " axis " + std::to_string(a) : std::string()) + ": expected " +
                                     std::to_string((want >> a) & 1U) + ", got " + std::to_string((got >> a) & 1U));
            }
        }
        return harness_.fail("clock " + std::to_string(clocks_) + ", " + what + ": expected " + std::to_string(want) +
                             ", got " + std::to_string(got));
    }

    decas::test::VerilatedHarness<Vdecas_step_stage> harness_;
    StepStage model_;
    std::uint64_t clocks_ = 0, steps_ = 0;
};

TEST(StepStage, MatchesTheModelEveryClock) {
    std::mt19937_64 rng(11);
    std::uint64_t clocks = 0, steps = 0;
    for (int trial = 0; trial < 24; ++trial) {
        std::vector<AxisTiming> timing;
        for (int a = 0; a < kAxes; ++a) {
            // short settings most of the time (many turns and waits), now and then long ones
            const std::uint32_t top = trial % 4 == 3 ? 40 : 6;
            timing.push_back({static_cast<std::uint32_t>(rng() % top), static_cast<std::uint32_t>(rng() % top),
                              static_cast<std::uint32_t>(rng() % top), static_cast<std::uint32_t>(rng() % top),
                              rng() % 2 == 0, rng() % 2 == 0});
        }
        StageBench bench(timing, "step_stage_trial" + std::to_string(trial) + ".vcd");
        PinTimingChecker checker(timing);
        std::mt19937_64 source(rng());
        const std::uint64_t step_per_mille = 100 + 100 * (trial % 8);
        std::uint32_t dir = 0;
        bool ready_before = true, estop_before = false;
        for (int c = 0; c < 6000; ++c) {
            // The source performs an iteration on 9 of 10 clocks the stage is ready; its steps
            // appear in the next clock. E-stops of 10 clocks.
            StageInput in;
            in.estop = c % 2000 >= 1990;
            if (ready_before && source() % 10 != 0) {
                in.valid = true;
                for (int a = 0; a < kAxes; ++a) {
                    if (source() % 1000 < step_per_mille) in.step |= 1U << a;
                    if (source() % 20 == 0) dir ^= 1U << a;
                }
                in.dir = dir;
            }
            const StageBench::Seen seen = bench.cycle(in);
            ASSERT_TRUE(seen.ok) << "trial " << trial;
            checker.cycle(seen.pins.step_pin, seen.pins.dir_pin, estop_before);
            ready_before = seen.ready;
            estop_before = in.estop;
        }
        EXPECT_FALSE(checker.violation()) << "trial " << trial << ": " << *checker.violation();
        clocks += bench.clocks();
        steps += bench.steps();
    }
    std::printf("matched %llu clocks, %llu steps\n", static_cast<unsigned long long>(clocks),
                static_cast<unsigned long long>(steps));
    EXPECT_GT(clocks, 0U);
    EXPECT_GT(steps, 0U);
}

}  // namespace
}  // namespace decas::card
