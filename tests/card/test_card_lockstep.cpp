// test_card_lockstep.cpp -- the whole card (rtl/decas_card.v, verilated) against the card model
// (decas::card::Card) at the pins, every clock: MISO, every step and dir pin, enable, the state
// byte, the position counters and the queue level. The host library's LinkClient drives both
// over SPI through a Transport that clocks the pair (docs/card.md, "Card top"). The scenarios
// (card_scenarios.hpp) are those the SystemC co-simulation (systemc/sc_card.cpp) runs too; here
// each gets a freshly built pair.
#include <Vdecas_card.h>

#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "card_scenarios.hpp"
#include "decas/card/card.hpp"
#include "spi_master.hpp"
#include "decas/test/verilated_harness.hpp"

namespace decas::card::test {
namespace {

using decas::test::VerilatedHarness;
using decas::test::Where;

constexpr int kAxes = kCardAxes;

std::uint32_t signal_word(const VlWide<(kAxes * 32 + 31) / 32>& w, int i) { return w[static_cast<std::size_t>(i)]; }

// The RTL and the model side by side, compared after every edge.
class CardPair : public CardBench {
public:
    explicit CardPair(const std::string& trace) : harness_(trace, "card", 1), model_(card_config()) {
        Vdecas_card& r = harness_.rtl();
        r.i_reset = 1;
        r.i_sclk = 0;
        r.i_cs_n = 1;
        r.i_mosi = 0;
        r.i_estop = 0;
        harness_.edge();
        harness_.edge();
        r.i_reset = 0;
        model_.reset();
        compare();
    }

    bool miso() const override { return model_.outputs().miso; }

    // A mismatch is reported through the harness.
    bool clock(const SpiPins& spi) override {
        if (harness_.failed()) return false;
        Vdecas_card& r = harness_.rtl();
        r.i_sclk = spi.sclk;
        r.i_cs_n = spi.cs_n;
        r.i_mosi = spi.mosi;
        r.i_estop = estop;
        CardPins pins;
        pins.sclk = spi.sclk;
        pins.cs_n = spi.cs_n;
        pins.mosi = spi.mosi;
        pins.estop = estop;
        model_.clock(pins);
        harness_.edge();
        ++clocks_;
        steps_ += static_cast<std::uint64_t>(__builtin_popcount(model_.stage().outputs().step_event));
        return compare();
    }

    bool compare() {
        const Vdecas_card& r = harness_.rtl();
        const CardOutputs want = model_.outputs();
        Where where{clocks_, frame, -1};
        bool ok = harness_.compare(where, "o_miso", want.miso, r.o_miso) &&
                  harness_.compare(where, "o_enable", want.enable, r.o_enable) &&
                  harness_.compare(where, "o_state", want.state, r.o_state) &&
                  harness_.compare(where, "o_queue_level", want.queue_level, r.o_queue_level) &&
                  harness_.compare(where, "o_tag", want.tag, r.o_tag);
        for (int a = 0; ok && a < kAxes; ++a) {
            where.axis = a;
            ok = harness_.compare(where, "o_step_pin", (want.step_pin >> a) & 1U, (r.o_step_pin >> a) & 1U) &&
                 harness_.compare(where, "o_dir_pin", (want.dir_pin >> a) & 1U, (r.o_dir_pin >> a) & 1U) &&
                 harness_.compare(where, "o_positions", want.positions[static_cast<std::size_t>(a)],
                                  signal_word(r.o_positions, a));
        }
        return ok;
    }

    const Card& model() const override { return model_; }
    std::uint64_t clocks() const override { return clocks_; }
    std::uint64_t steps() const override { return steps_; }
    bool failed() const override { return harness_.failed(); }

private:
    VerilatedHarness<Vdecas_card> harness_;
    Card model_;
    std::uint64_t clocks_ = 0, steps_ = 0;
};

// Each scenario on a pair of its own (the trace, kept on a mismatch, named after it).
void run(const char* name) {
    for (const CardScenario& scenario : card_scenarios()) {
        if (std::string(scenario.name) != name) continue;
        CardPair pair(std::string("card_") + name + ".vcd");
        scenario.run(pair);
        return;
    }
    FAIL() << "no scenario " << name;
}

TEST(CardLockstep, StreamsAPathThroughAFullQueueToItsEnd) { run("stream"); }
TEST(CardLockstep, FeedHoldStopsOnThePathAndResumeFinishesIt) { run("hold"); }
TEST(CardLockstep, EstopStopsEveryStepPinAndKeepsThePositions) { run("estop"); }
TEST(CardLockstep, CorruptedFramesAreRetriedAndChangeNothing) { run("corrupt"); }
TEST(CardLockstep, LostPushRepliesAreSentAgainAndQueuedOnce) { run("lost"); }
TEST(CardLockstep, AnUnderrunStopsAndStreamingGoesOn) { run("underrun"); }
TEST(CardLockstep, AbortFlushesTheQueueAndLatches) { run("abort"); }
TEST(CardLockstep, TheFeedOverrideStretchesTimeAndKeepsThePath) { run("override"); }

}  // namespace
}  // namespace decas::card::test
