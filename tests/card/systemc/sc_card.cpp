// sc_card.cpp -- SystemC co-simulation of the whole motion card (docs/card.md, "Card top"):
// rtl/decas_card.v verilated with --sc and the card model (decas::card::Card) on one sc_clock,
// each with its pins as sc_signals:
//   ModelCard  SC_METHOD on the rising edge: the model at the pins (reset() under i_reset)
//   HostDriver SC_THREAD: the scenarios of ../card_scenarios.hpp (the C++ lockstep's) through
//              the host library's LinkClient, over a Transport that drives SCLK/CS/MOSI clock
//              by clock (wait() on the clock) and samples the RTL's MISO
//   Checker    SC_METHOD on the falling edge: MISO, every step and dir pin, o_enable, o_state,
//              o_positions, o_queue_level and o_tag of the RTL against the model, every clock
// All scenarios run in one simulation, the card reset between them (see CMakeLists.txt); each
// is a GoogleTest test, paused (sc_pause) at its end. A mismatch names the clock, frame, axis,
// signal, expected and actual, stops the simulation and keeps the VCD of both cards' pins.
//   decas_sc_card [--scenario NAME] [--trace BASENAME] [gtest flags]
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <systemc.h>
#include <verilated.h>

#include "Vsc_decas_card.h"
#include "card_scenarios.hpp"

namespace decas::card::test {
namespace {

constexpr int kAxes = kCardAxes;
constexpr int kPositionBits = kAxes * 32;
using PositionBits = sc_bv<kPositionBits>;

// One card's output pins.
struct CardSignals {
    explicit CardSignals(const std::string& prefix)
        : miso((prefix + "_miso").c_str()), enable((prefix + "_enable").c_str()),
          step_pin((prefix + "_step_pin").c_str()), dir_pin((prefix + "_dir_pin").c_str()),
          state((prefix + "_state").c_str()), queue_level((prefix + "_queue_level").c_str()),
          tag((prefix + "_tag").c_str()), positions((prefix + "_positions").c_str()) {}
    sc_signal<bool> miso, enable;
    sc_signal<std::uint32_t> step_pin, dir_pin, state, queue_level, tag;
    sc_signal<PositionBits> positions;

    void trace(sc_trace_file* file, const std::string& prefix) const {
        sc_trace(file, miso, prefix + ".o_miso");
        sc_trace(file, enable, prefix + ".o_enable");
        sc_trace(file, step_pin, prefix + ".o_step_pin");
        sc_trace(file, dir_pin, prefix + ".o_dir_pin");
        sc_trace(file, state, prefix + ".o_state");
        sc_trace(file, queue_level, prefix + ".o_queue_level");
        sc_trace(file, tag, prefix + ".o_tag");
        sc_trace(file, positions, prefix + ".o_positions");
    }
};

// The card model at the pins, clocked at the rising edge with the pins from before it.
class ModelCard : public sc_module {
public:
    sc_in<bool> clk, i_reset, i_sclk, i_cs_n, i_mosi, i_estop;
    sc_out<bool> o_miso, o_enable;
    sc_out<std::uint32_t> o_step_pin, o_dir_pin, o_state, o_queue_level, o_tag;
    sc_out<PositionBits> o_positions;

    SC_HAS_PROCESS(ModelCard);
    explicit ModelCard(sc_module_name name) : sc_module(name), card_(card_config()) {
        SC_METHOD(edge);
        sensitive << clk.pos();
        dont_initialize();
    }
    const Card& card() const { return card_; }
    std::uint64_t steps() const { return steps_; }  // step pulses started since power-up

private:
    void edge() {
        if (i_reset.read()) {
            card_.reset();
        } else {
            CardPins pins;
            pins.sclk = i_sclk.read();
            pins.cs_n = i_cs_n.read();
            pins.mosi = i_mosi.read();
            pins.estop = i_estop.read();
            card_.clock(pins);
            steps_ += static_cast<std::uint64_t>(__builtin_popcount(card_.stage().outputs().step_event));
        }
        const CardOutputs out = card_.outputs();
        o_miso.write(out.miso);
        o_enable.write(out.enable);
        o_step_pin.write(out.step_pin);
        o_dir_pin.write(out.dir_pin);
        o_state.write(out.state);
        o_queue_level.write(out.queue_level);
        o_tag.write(out.tag);
        PositionBits positions;
        for (int a = 0; a < kAxes; ++a) positions.range(32 * a + 31, 32 * a) = out.positions[static_cast<std::size_t>(a)];
        o_positions.write(positions);
    }

    Card card_;
    std::uint64_t steps_ = 0;
};

// Every output of the RTL against the model's, at the falling edge (both settled after the
// rising one). Armed by the host once the first reset edge is behind.
class Checker : public sc_module {
public:
    sc_in<bool> clk;
    bool armed = false;
    std::uint64_t compared = 0;       // clocks compared since armed
    std::uint64_t scenario_start = 0;  // `compared` when the present scenario's first clock began
    const char* scenario = "(none)";   // the present scenario, for messages
    const CardBench* bench = nullptr;  // the host's side (its frame count), for messages
    std::string trace_path;
    bool failed = false;

    SC_HAS_PROCESS(Checker);
    Checker(sc_module_name name, const CardSignals& rtl, const CardSignals& model)
        : sc_module(name), rtl_(rtl), model_(model) {
        SC_METHOD(check);
        sensitive << clk.neg();
        dont_initialize();
    }

private:
    bool compare(const char* signal, int axis, std::uint64_t want, std::uint64_t got) {
        if (want == got) return true;
        // the clock of the scenario, counted like the scenario's clocks (the first is 1)
        const long long clock = static_cast<long long>(compared + 1) - static_cast<long long>(scenario_start);
        std::string where = std::string(scenario) + ": clock " + std::to_string(clock) + " (" +
                            sc_time_stamp().to_string() + "), frame " + std::to_string(bench->frame);
        if (axis >= 0) where += ", axis " + std::to_string(axis);
        ADD_FAILURE() << where << ", " << signal << ": expected " << want << ", actual " << got
                      << " (trace kept: " << trace_path << ")";
        std::fflush(stdout);
        failed = true;
        sc_stop();  // the trace ends here; the file is closed (flushed) after sc_start returns
        return false;
    }

    void check() {
        if (!armed || failed) return;
        bool ok = compare("o_miso", -1, model_.miso.read(), rtl_.miso.read()) &&
                  compare("o_enable", -1, model_.enable.read(), rtl_.enable.read()) &&
                  compare("o_state", -1, model_.state.read(), rtl_.state.read()) &&
                  compare("o_queue_level", -1, model_.queue_level.read(), rtl_.queue_level.read()) &&
                  compare("o_tag", -1, model_.tag.read(), rtl_.tag.read());
        const std::uint32_t want_step = model_.step_pin.read(), got_step = rtl_.step_pin.read();
        const std::uint32_t want_dir = model_.dir_pin.read(), got_dir = rtl_.dir_pin.read();
        const PositionBits want_positions = model_.positions.read(), got_positions = rtl_.positions.read();
        for (int a = 0; ok && a < kAxes; ++a) {
            ok = compare("o_step_pin", a, (want_step >> a) & 1U, (got_step >> a) & 1U) &&
                 compare("o_dir_pin", a, (want_dir >> a) & 1U, (got_dir >> a) & 1U) &&
                 compare("o_positions", a, want_positions.range(32 * a + 31, 32 * a).to_uint(),
                         got_positions.range(32 * a + 31, 32 * a).to_uint());
        }
        if (ok) ++compared;
    }

    const CardSignals& rtl_;
    const CardSignals& model_;
};

// The host: runs the scenario it is given on the card, then pauses the simulation.
class HostDriver : public sc_module, public CardBench {
public:
    sc_in<bool> clk;
    sc_in<bool> rtl_miso;
    sc_out<bool> i_reset, i_sclk, i_cs_n, i_mosi, i_estop;

    SC_HAS_PROCESS(HostDriver);
    HostDriver(sc_module_name name, const ModelCard& model, Checker& checker)
        : sc_module(name), model_(model), checker_(checker) {
        checker_.bench = this;
        SC_THREAD(run);
    }

    // The scenario the next sc_start() runs.
    void request(const CardScenario& scenario) {
        pending_ = &scenario;
        finished_ = false;
    }
    bool finished() const { return finished_; }  // the requested scenario ran to its end

    // CardBench, for the scenarios: MISO as the host sees it (the RTL's pin, after the last edge).
    bool miso() const override { return rtl_miso.read(); }
    bool clock(const SpiPins& spi) override {
        if (checker_.failed) return false;
        drive(spi, false);
        wait(clk.negedge_event());  // the rising edge samples the pins; the checker runs now
        ++clocks_;
        return !checker_.failed;  // a mismatch stops the simulation anyway
    }
    bool failed() const override { return checker_.failed; }
    std::uint64_t clocks() const override { return clocks_; }
    std::uint64_t steps() const override { return model_.steps() - steps_start_; }
    const Card& model() const override { return model_.card(); }

private:
    void drive(const SpiPins& spi, bool reset) {
        i_reset.write(reset);
        i_sclk.write(spi.sclk);
        i_cs_n.write(spi.cs_n);
        i_mosi.write(spi.mosi);
        i_estop.write(estop);
    }

    // Two clocks under i_reset with the pins idle, as the C++ bench starts its pair; the
    // checker compares the second (the card just out of reset) and all after.
    void reset_card() {
        estop = false;
        drive(SpiPins{}, true);
        wait(clk.negedge_event());
        wait(SC_ZERO_TIME);  // past the checker's turn at this edge
        checker_.armed = true;
        wait(clk.negedge_event());
        drive(SpiPins{}, false);
        wait(SC_ZERO_TIME);
        checker_.scenario_start = checker_.compared;
        clocks_ = 0;
        steps_start_ = model_.steps();
        frame = 0;
    }

    void run() {
        while (true) {
            while (pending_ == nullptr) wait(clk.negedge_event());
            const CardScenario& scenario = *pending_;
            pending_ = nullptr;
            checker_.scenario = scenario.name;
            reset_card();
            try {
                scenario.run(*this);
            } catch (const std::exception& e) {
                ADD_FAILURE() << scenario.name << ": " << e.what();
            }
            wait(SC_ZERO_TIME);  // the checker has compared the last clock
            if (!checker_.failed) {
                EXPECT_EQ(checker_.compared - checker_.scenario_start, clocks_)
                    << scenario.name << ": the checker compared every clock the host drove";
            }
            finished_ = true;
            sc_pause();
            wait(clk.negedge_event());
        }
    }

    const ModelCard& model_;
    Checker& checker_;
    const CardScenario* pending_ = nullptr;
    bool finished_ = false;
    std::uint64_t clocks_ = 0, steps_start_ = 0;
};

// The RTL card, the model card, the host and the checker on one clock, with the VCD.
struct CardCosim {
    sc_clock clk{"clk", 10, SC_NS};
    sc_signal<bool> i_reset{"i_reset", true}, i_sclk{"i_sclk", false}, i_cs_n{"i_cs_n", true}, i_mosi{"i_mosi", false},
        i_estop{"i_estop", false};
    CardSignals rtl_out{"rtl"}, model_out{"model"};
    Vsc_decas_card rtl{"rtl_card"};
    ModelCard model{"model_card"};
    Checker checker{"checker", rtl_out, model_out};
    HostDriver host{"host", model, checker};
    sc_trace_file* trace = nullptr;
    std::string trace_path;

    explicit CardCosim(const std::string& trace_base) : trace_path(trace_base + ".vcd") {
        rtl.i_clk(clk);
        rtl.i_reset(i_reset);
        rtl.i_sclk(i_sclk);
        rtl.i_cs_n(i_cs_n);
        rtl.i_mosi(i_mosi);
        rtl.i_estop(i_estop);
        rtl.o_miso(rtl_out.miso);
        rtl.o_enable(rtl_out.enable);
        rtl.o_step_pin(rtl_out.step_pin);
        rtl.o_dir_pin(rtl_out.dir_pin);
        rtl.o_state(rtl_out.state);
        rtl.o_positions(rtl_out.positions);
        rtl.o_queue_level(rtl_out.queue_level);
        rtl.o_tag(rtl_out.tag);

        model.clk(clk);
        model.i_reset(i_reset);
        model.i_sclk(i_sclk);
        model.i_cs_n(i_cs_n);
        model.i_mosi(i_mosi);
        model.i_estop(i_estop);
        model.o_miso(model_out.miso);
        model.o_enable(model_out.enable);
        model.o_step_pin(model_out.step_pin);
        model.o_dir_pin(model_out.dir_pin);
        model.o_state(model_out.state);
        model.o_positions(model_out.positions);
        model.o_queue_level(model_out.queue_level);
        model.o_tag(model_out.tag);

        checker.clk(clk);
        checker.trace_path = trace_path;

        host.clk(clk);
        host.rtl_miso(rtl_out.miso);
        host.i_reset(i_reset);
        host.i_sclk(i_sclk);
        host.i_cs_n(i_cs_n);
        host.i_mosi(i_mosi);
        host.i_estop(i_estop);

        trace = sc_create_vcd_trace_file(trace_base.c_str());
        sc_trace(trace, clk, "clk");
        sc_trace(trace, i_reset, "i_reset");
        sc_trace(trace, i_sclk, "i_sclk");
        sc_trace(trace, i_cs_n, "i_cs_n");
        sc_trace(trace, i_mosi, "i_mosi");
        sc_trace(trace, i_estop, "i_estop");
        rtl_out.trace(trace, "rtl");
        model_out.trace(trace, "model");
    }
    // Closes (flushes) the trace; removes it unless a comparison failed.
    void close_trace() {
        if (!trace) return;
        sc_close_vcd_trace_file(trace);
        trace = nullptr;
        if (!checker.failed) std::filesystem::remove(trace_path);
    }
};

CardCosim* g_cosim = nullptr;

class ScenarioTest : public testing::Test {
public:
    explicit ScenarioTest(const CardScenario& scenario) : scenario_(scenario) {}
    void TestBody() override {
        ASSERT_NE(sc_get_status(), SC_STOPPED) << "not run: the simulation stopped at a mismatch";
        g_cosim->host.request(scenario_);
        sc_start();  // until the host pauses at the scenario's end, or the checker stops
        EXPECT_FALSE(g_cosim->checker.failed);
        EXPECT_TRUE(g_cosim->host.finished()) << "the scenario did not run to its end";
    }

private:
    const CardScenario& scenario_;
};

int usage(const char* argv0) {
    std::fprintf(stderr, "usage: %s [--scenario NAME] [--trace BASENAME] [gtest flags]\n  NAME:", argv0);
    for (const CardScenario& s : card_scenarios()) std::fprintf(stderr, " %s", s.name);
    std::fprintf(stderr, "\n");
    return 2;
}

}  // namespace
}  // namespace decas::card::test

int sc_main(int argc, char* argv[]) {
    using namespace decas::card::test;
    testing::InitGoogleTest(&argc, argv);
    std::string only;
    std::string trace_base = "card_systemc";
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        if (key == "--scenario" && i + 1 < argc) {
            only = argv[++i];
        } else if (key == "--trace" && i + 1 < argc) {
            trace_base = argv[++i];
        } else {
            return usage(argv[0]);
        }
    }
    bool known = only.empty();
    for (const CardScenario& s : card_scenarios()) {
        if (!only.empty() && only != s.name) continue;
        known = true;
        testing::RegisterTest("CardSystemC", s.name, nullptr, nullptr, __FILE__, __LINE__,
                              [&s]() -> testing::Test* { return new ScenarioTest(s); });
    }
    if (!known) return usage(argv[0]);

    Verilated::randReset(0);  // as the C++ bench: registers without a reset start at 0
    auto cosim = std::make_unique<CardCosim>(trace_base);
    g_cosim = cosim.get();
    const int result = RUN_ALL_TESTS();
    cosim->close_trace();
    cosim->rtl.final();
    g_cosim = nullptr;
    return result;
}
