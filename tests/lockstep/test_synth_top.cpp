// test_synth_top.cpp -- the board wrapper decas_core_synth_top (rtl/decas_core_synth_top.v),
// verilated and driven only through its pins: the reset button, the serial load stream
// (i_ld_sdi / i_ld_sclk / i_ld_last, slower than the clock, LSB first), the run pin. Every
// o_tick is compared with the model's next iteration (the step of every axis, o_seg_last, the
// tag's parity), so the synchronisers, the serial receiver and its one word of slack are
// covered, not only the core. Prints "matched N iterations, M steps" and fails on zero.
#include <cstdio>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <verilated.h>

#include "Vdecas_core_synth_top.h"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "lockstep.hpp"

namespace decas::tb {
namespace {

constexpr int kDegree = DECAS_SYNTH_TOP_DEGREE;
constexpr int kAxes = DECAS_SYNTH_TOP_AXES;
constexpr int kMMax = DECAS_SYNTH_TOP_M_MAX;
#ifndef DECAS_SYNTH_TOP_DATAPATH
#define DECAS_SYNTH_TOP_DATAPATH DECAS_DATAPATH_PARALLEL
#endif
// Clocks of one iteration: 1 (decas_core) or the serial datapath's (decas_serial_core).
inline int clocks_per_iteration() {
    if (DECAS_SYNTH_TOP_DATAPATH == DECAS_DATAPATH_PARALLEL) return 1;
    return to_config(CoreParams{kDegree, kAxes, kMMax, Mode::Exact}).serial_clocks_per_iteration();
}
constexpr int kHalfBit = 3;  // clocks per half period of i_ld_sclk (>= 2: the input is sampled)

class SynthTop {
public:
    SynthTop() : context_(std::make_unique<VerilatedContext>()) {
        context_->randReset(0);
        top_ = std::make_unique<Vdecas_core_synth_top>(context_.get(), "synth_top");
        top_->i_btn_n = 0;
        top_->i_ld_sdi = 0;
        top_->i_ld_sclk = 0;
        top_->i_ld_last = 0;
        top_->i_ce_pin = 0;
        top_->i_uart_rx = 1;
        top_->i_clk = 0;
        top_->eval();
    }
    ~SynthTop() { top_->final(); }

    Vdecas_core_synth_top& pins() { return *top_; }

    // One clock; on_edge sees the registered outputs after the rising edge.
    template <class OnEdge>
    void clock(OnEdge&& on_edge) {
        top_->i_clk = 1;
        top_->eval();
        on_edge(*top_);
        top_->i_clk = 0;
        top_->eval();
        ++cycles_;
    }
    std::uint64_t cycles() const { return cycles_; }

private:
    std::unique_ptr<VerilatedContext> context_;
    std::unique_ptr<Vdecas_core_synth_top> top_;
    std::uint64_t cycles_ = 0;
};

struct Expectation {
    StepVector step;
    bool seg_last = false;
    bool tag_parity = false;
};

class SynthTopTest : public ::testing::Test {
protected:
    CoreParams params() const { return CoreParams{kDegree, kAxes, kMMax, Mode::Exact}; }

    // Streams `frames` (word, last mark) through the pins with the run pin high, compares every
    // o_tick with `expected`, and returns the number of clocks run.
    void run(const std::vector<std::vector<std::pair<std::uint32_t, bool>>>& frames,
             std::deque<Expectation> expected, bool expect_fault_led) {
        SynthTop dut;
        auto& p = dut.pins();
        std::uint64_t iterations = 0, steps = 0;
        std::string failure;
        const auto on_edge = [&](Vdecas_core_synth_top& t) {
            if (!failure.empty() || !t.o_tick) {
                if (!t.o_tick && t.o_step != 0) failure = "o_step without o_tick at cycle " + std::to_string(dut.cycles());
                return;
            }
            if (expected.empty()) {
                failure = "an o_tick beyond the model's iterations at cycle " + std::to_string(dut.cycles());
                return;
            }
            const Expectation e = expected.front();
            expected.pop_front();
            for (int a = 0; a < kAxes; ++a) {
                const bool s = ((t.o_step >> a) & 1U) != 0;
                const bool d = ((t.o_dir >> a) & 1U) != 0;
                const int actual = s ? (d ? -1 : 1) : 0;
                if (actual != e.step[static_cast<std::size_t>(a)]) {
                    failure = "iteration " + std::to_string(iterations) + " axis " + std::to_string(a) + ": expected step " +
                              std::to_string(e.step[static_cast<std::size_t>(a)]) + ", actual " + std::to_string(actual);
                    return;
                }
                steps += s ? 1 : 0;
            }
            if ((t.o_seg_last != 0) != e.seg_last) failure = "iteration " + std::to_string(iterations) + ": o_seg_last";
            if ((t.o_tag_parity != 0) != e.tag_parity) failure = "iteration " + std::to_string(iterations) + ": o_tag_parity";
            ++iterations;
        };
        for (int i = 0; i < 8; ++i) dut.clock(on_edge);  // the button pressed: reset
        p.i_btn_n = 1;
        p.i_ce_pin = 1;
        for (const auto& frame : frames) {
            for (const auto& [word, last] : frame) {
                std::uint64_t waited = 0;
                while (!p.o_ld_ready) {
                    dut.clock(on_edge);
                    ASSERT_LT(++waited, 10'000'000U) << "o_ld_ready stays low";
                }
                p.i_ld_last = last ? 1 : 0;
                for (int b = 0; b < kLoadWordBits; ++b) {
                    p.i_ld_sdi = (word >> b) & 1U;
                    p.i_ld_sclk = 0;
                    for (int c = 0; c < kHalfBit; ++c) dut.clock(on_edge);
                    p.i_ld_sclk = 1;
                    for (int c = 0; c < kHalfBit; ++c) dut.clock(on_edge);
                }
                p.i_ld_sclk = 0;
                for (int c = 0; c < kHalfBit; ++c) dut.clock(on_edge);
                ASSERT_TRUE(failure.empty()) << failure;
            }
        }
        const auto per = static_cast<std::uint64_t>(clocks_per_iteration());
        for (std::uint64_t c = 0; c < (std::uint64_t{1} << kMMax) * 4 * per + 64 && !expected.empty(); ++c) dut.clock(on_edge);
        for (std::uint64_t c = 0; c < 64 * per; ++c) dut.clock(on_edge);  // nothing more may tick
        std::printf("[synth_top d%d_a%d_m%d, %d clocks per iteration] matched %llu iterations, %llu steps (%llu clocks)\n", kDegree, kAxes, kMMax,
                    clocks_per_iteration(), static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(steps),
                    static_cast<unsigned long long>(dut.cycles()));
        EXPECT_TRUE(failure.empty()) << failure;
        EXPECT_TRUE(expected.empty()) << expected.size() << " iterations of the model did not come";
        EXPECT_GT(iterations, 0U) << "nothing was compared";
        EXPECT_EQ(p.o_led_fault_n == 0, expect_fault_led);
    }

    // The model's iterations of `spec` (the same cascade the core runs: scale degree DEGREE).
    static void expect_segment(const SegmentSpec& spec, std::uint32_t tag, std::deque<Expectation>& out) {
        auto cascade = make_cascade(spec.segment, Mode::Exact, spec.m, kDegree);
        bool parity = false;
        for (std::uint32_t t = tag & kTagMask; t != 0; t &= t - 1) parity = !parity;
        while (!cascade->done()) {
            Expectation e;
            e.step = cascade->step();
            e.seg_last = cascade->done();
            e.tag_parity = parity;
            out.push_back(e);
        }
    }
    static std::vector<std::pair<std::uint32_t, bool>> frame_of(const std::vector<std::uint32_t>& image) {
        std::vector<std::pair<std::uint32_t, bool>> frame;
        for (std::size_t i = 0; i < image.size(); ++i) frame.emplace_back(image[i], i + 1 == image.size());
        return frame;
    }
};

TEST_F(SynthTopTest, SerialLoadAndStepsMatchTheModel) {
    std::mt19937_64 rng(20261215);
    SegmentOptions options;
    options.kind = SegmentKind::Mixed;
    const CoreConfig config = to_config(params());
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> frames;
    std::deque<Expectation> expected;
    for (std::uint32_t tag = 1; tag <= 12; ++tag) {
        const SegmentSpec spec = random_segment(rng, params(), options);
        frames.push_back(frame_of(make_load_image(spec.segment, spec.m, tag, config)));
        expect_segment(spec, tag, expected);
    }
    run(frames, std::move(expected), /*expect_fault_led=*/false);
}

TEST_F(SynthTopTest, AMisframedImageIsRejectedAndShownOnTheFaultLed) {
    // The second of three images loses a word: the wrapper's core rejects it, runs the other
    // two, and the fault LED lights (the rejected-frame count has no pins of its own).
    std::mt19937_64 rng(7);
    SegmentOptions options;
    options.kind = SegmentKind::Random;
    const CoreConfig config = to_config(params());
    std::vector<std::vector<std::pair<std::uint32_t, bool>>> frames;
    std::deque<Expectation> expected;
    for (std::uint32_t tag = 1; tag <= 3; ++tag) {
        const SegmentSpec spec = random_segment(rng, params(), options);
        auto frame = frame_of(make_load_image(spec.segment, spec.m, tag, config));
        if (tag == 2) {
            frame.erase(frame.begin() + 1);
        } else {
            expect_segment(spec, tag, expected);
        }
        frames.push_back(std::move(frame));
    }
    run(frames, std::move(expected), /*expect_fault_led=*/true);
}

}  // namespace
}  // namespace decas::tb
