// sc_serial.cpp -- SystemC lockstep bench of the bare serial datapath (rtl/decas_serial_core.v,
// docs/rtl.md "Serial datapath"), DEGREE 3, AXES 3, verilated with --sc, beside the model
// wrapped as SystemC modules:
//   Stimulus  SC_CTHREAD: random segments (decas::tb::random_segment) as load frames with
//             random i_ld_valid gaps, a random i_ce, and rare resets (the Checker drops what the
//             reset drops: the segment in flight, the one pending and the frame being sent; the
//             next frame comes after the reset)
//   Starts    SC_METHOD on the rising edge: the edges that start an iteration (i_ce and
//             o_iter_ready before the edge)
//   Checker   SC_METHOD on the falling edge: every o_tick against the model's next iteration
//             (decas::Cascade of the segment: the step of every axis, o_seg_last, o_tag), exactly
//             serial_clocks_per_iteration() - 1 edges after the edge that started it; no
//             o_step/o_dir without o_tick; no fault (the segments obey the velocity rule)
// Prints "matched N clocks, M iterations, K steps"; exit status 1 on a mismatch or when nothing
// was compared.
//   decas_sc_serial [--seed S] [--segments N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <random>
#include <string>

#include <systemc.h>

#include "Vsc_decas_serial_core.h"
#include "decas/kernel/core_config.hpp"
#include "lockstep.hpp"
#include "sc_options.hpp"

namespace {

constexpr int kDegree = 3;
constexpr int kAxes = 3;
constexpr int kMMax = DECAS_SC_SERIAL_M_MAX;
bool g_failed = false;

decas::tb::CoreParams params() { return decas::tb::CoreParams{kDegree, kAxes, kMMax, decas::Mode::Exact, 0}; }
decas::CoreConfig config() { return decas::tb::to_config(params()); }

using Expectation = decas::tb::IterationExpectation;

struct Signals {
    sc_signal<bool> i_reset{"i_reset", true}, i_ld_valid{"i_ld_valid", false}, i_ld_last{"i_ld_last", false},
        i_ce{"i_ce", false};
    sc_signal<uint32_t> i_ld_data{"i_ld_data", 0};
    sc_signal<bool> o_ld_ready, o_iter_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault, o_activate;
    sc_signal<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors, o_m_onehot;
    sc_signal<sc_bv<kAxes*(kDegree * kMMax + 2)>> o_d1;  // D1_PORT = 0: constant 0
};

SC_MODULE(Stimulus) {
    sc_in<bool> clk;
    Signals* s = nullptr;
    std::uint64_t seed = 1, segments = 0, resets = 0, sent = 0;
    std::deque<Expectation> expected;  // the iterations of the frames accepted so far, in order
    bool done = false;

    SC_CTOR(Stimulus) { SC_CTHREAD(run, clk.pos()); }

    void run() {
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution valid(0.8), ce(0.9), reset_draw(0.00005);
        decas::tb::SegmentOptions options;
        options.kind = decas::tb::SegmentKind::Mixed;
        options.m_cap = std::min(kMMax, 9);
        std::vector<std::uint32_t> frame;
        std::size_t word = 0;
        int reset_left = 4;
        while (true) {
            // The signals still hold the values of the clock the edge just ended.
            if (!s->i_reset.read() && s->i_ld_valid.read() && s->o_ld_ready.read() && word < frame.size()) ++word;
            if (reset_left > 0) --reset_left;
            if (reset_left == 0 && sent > 0 && reset_draw(rng)) {
                reset_left = 3;
                ++resets;
                frame.clear();
                word = 0;
            }
            // A new frame only from the clock after the last reset edge (the Checker clears the
            // expectations at each reset edge).
            if (word == frame.size() && reset_left == 0 && !s->i_reset.read() && sent < segments) {
                const decas::tb::SegmentSpec spec = decas::tb::random_segment(rng, params(), options);
                const auto tag = static_cast<std::uint32_t>(sent + 1) & ((1U << DECAS_HDR_TAG_BITS) - 1);
                frame = decas::make_load_image(spec.segment, spec.m, tag, config());
                word = 0;
                decas::tb::append_iterations(spec, kDegree, 0, sent, tag, expected);
                ++sent;
            }
            done = sent == segments && word == frame.size() && reset_left == 0;
            const bool offer = word < frame.size() && reset_left == 0 && valid(rng);
            s->i_reset.write(reset_left > 0);
            s->i_ld_valid.write(offer);
            s->i_ld_data.write(offer ? frame[word] : 0);
            s->i_ld_last.write(offer && word + 1 == frame.size());
            s->i_ce.write(ce(rng));
            wait();
        }
    }
};

SC_MODULE(Starts) {
    sc_in<bool> clk;
    const Signals* s = nullptr;
    std::uint64_t edges = 0;
    std::deque<std::uint64_t> starts;  // edges that started an iteration

    SC_CTOR(Starts) {
        SC_METHOD(edge);
        sensitive << clk.pos();
        dont_initialize();
    }
    void edge() {  // the values from before the edge
        if (s->i_reset.read()) starts.clear();
        else if (s->i_ce.read() && s->o_iter_ready.read()) starts.push_back(edges);
        ++edges;
    }
};

SC_MODULE(Checker) {
    sc_in<bool> clk;
    const Signals* s = nullptr;
    Stimulus* stimulus = nullptr;
    Starts* starts = nullptr;
    std::uint64_t clocks = 0, iterations = 0, steps = 0;
    bool finished = false, was_reset = true;
    const std::uint64_t period = static_cast<std::uint64_t>(config().serial_clocks_per_iteration());

    SC_CTOR(Checker) {
        SC_METHOD(check);
        sensitive << clk.neg();
        dont_initialize();
    }

    void fail(const std::string& what) {
        std::printf("[serial d3_a3_m%d] mismatch at %s (clock %llu): %s\n  after matched %llu clocks, %llu iterations, %llu steps\n",
                    kMMax, sc_time_stamp().to_string().c_str(), static_cast<unsigned long long>(clocks), what.c_str(),
                    static_cast<unsigned long long>(clocks), static_cast<unsigned long long>(iterations),
                    static_cast<unsigned long long>(steps));
        g_failed = true;
        sc_stop();
    }

    void check() {
        if (finished) return;
        const std::uint64_t edge = starts->edges - 1;  // the edge that just passed
        const bool reset = was_reset;                  // the edge was a reset edge
        was_reset = s->i_reset.read();
        if (reset) stimulus->expected.clear();         // it dropped the segments in flight and pending
        const auto step = s->o_step.read(), dir = s->o_dir.read();
        if (s->o_fault.read()) return fail("o_fault with code " + std::to_string(s->o_fault_code.read()));
        if (!s->o_tick.read()) {
            if (step != 0 || dir != 0) return fail("o_step/o_dir without o_tick");
        } else if (!reset) {
            if (starts->starts.empty()) return fail("an o_tick without a started iteration");
            const std::uint64_t latency = edge - starts->starts.front();
            starts->starts.pop_front();
            if (latency != period - 1)
                return fail("o_tick " + std::to_string(latency) + " edges after its start, documented " +
                            std::to_string(period - 1));
            if (stimulus->expected.empty()) return fail("an o_tick beyond the model's iterations");
            const Expectation e = stimulus->expected.front();
            stimulus->expected.pop_front();
            const std::string where = "segment " + std::to_string(e.segment) + " iteration " + std::to_string(e.iteration);
            for (int a = 0; a < kAxes; ++a) {
                const bool st = ((step >> a) & 1U) != 0, d = ((dir >> a) & 1U) != 0;
                const int actual = st ? (d ? -1 : 1) : 0;
                if (!st && d) return fail(where + " axis " + std::to_string(a) + ": o_dir without o_step");
                if (actual != e.step[static_cast<std::size_t>(a)])
                    return fail(where + " axis " + std::to_string(a) + ": expected step " +
                                std::to_string(e.step[static_cast<std::size_t>(a)]) + ", actual " + std::to_string(actual));
                steps += st ? 1 : 0;
            }
            if (s->o_seg_last.read() != e.seg_last) return fail(where + ": o_seg_last " + std::to_string(s->o_seg_last.read()));
            if (s->o_tag.read() != e.tag)
                return fail(where + ": expected tag " + std::to_string(e.tag) + ", actual " + std::to_string(s->o_tag.read()));
            ++iterations;
        }
        ++clocks;
        if (stimulus->done && stimulus->expected.empty() && !s->o_busy.read() && !s->o_pending.read()) {
            finished = true;
            sc_stop();
        }
        if (clocks > 200000000ULL) fail("no end after 2e8 clocks");
    }
};

struct Bench {
    Signals s;
    Vsc_decas_serial_core dut;
    Stimulus stimulus;
    Starts starts;
    Checker checker;

    Bench(sc_clock& clk, std::uint64_t seed, std::uint64_t segments)
        : dut("serial_dut"), stimulus("serial_stimulus"), starts("serial_starts"), checker("serial_checker") {
        dut.i_clk(clk);
        dut.i_reset(s.i_reset);
        dut.i_ld_valid(s.i_ld_valid);
        dut.o_ld_ready(s.o_ld_ready);
        dut.i_ld_data(s.i_ld_data);
        dut.i_ld_last(s.i_ld_last);
        dut.i_ce(s.i_ce);
        dut.o_iter_ready(s.o_iter_ready);
        dut.o_tick(s.o_tick);
        dut.o_step(s.o_step);
        dut.o_dir(s.o_dir);
        dut.o_tag(s.o_tag);
        dut.o_seg_last(s.o_seg_last);
        dut.o_busy(s.o_busy);
        dut.o_pending(s.o_pending);
        dut.o_fault(s.o_fault);
        dut.o_fault_code(s.o_fault_code);
        dut.o_ld_errors(s.o_ld_errors);
        dut.o_activate(s.o_activate);
        dut.o_d1(s.o_d1);
        dut.o_m_onehot(s.o_m_onehot);
        stimulus.clk(clk);
        stimulus.s = &s;
        stimulus.seed = seed;
        stimulus.segments = segments;
        starts.clk(clk);
        starts.s = &s;
        checker.clk(clk);
        checker.s = &s;
        checker.stimulus = &stimulus;
        checker.starts = &starts;
    }
};

}  // namespace

int sc_main(int argc, char* argv[]) {
    decas::tb::ScOptions options;
    options.segments = 60;
    if (!decas::tb::parse_sc_options(argc, argv, options)) return 2;
    sc_clock clk("clk", 10, SC_NS);
    auto bench = std::make_unique<Bench>(clk, options.seed, options.segments);
    sc_start();
    const Checker& c = bench->checker;
    std::printf("[serial d3_a3_m%d] SystemC seed %llu, %llu segments, %llu resets, %llu clocks per iteration: "
                "matched %llu clocks, %llu iterations, %llu steps%s\n",
                kMMax, static_cast<unsigned long long>(options.seed), static_cast<unsigned long long>(options.segments),
                static_cast<unsigned long long>(bench->stimulus.resets), static_cast<unsigned long long>(c.period),
                static_cast<unsigned long long>(c.clocks), static_cast<unsigned long long>(c.iterations),
                static_cast<unsigned long long>(c.steps), c.finished ? "" : " (not finished)");
    const bool ok = !g_failed && c.iterations > 0 && c.finished;
    bench->dut.final();
    return ok ? 0 : 1;
}
