// sc_governed_serial.cpp -- SystemC lockstep bench of the feed governor driving the serial
// datapath (rtl/decas_governed_core.v with DATAPATH = 1, docs/governor.md 3.2), DEGREE 3,
// AXES 2, verilated with --sc, beside the model wrapped as SystemC modules:
//   Stimulus   SC_CTHREAD: per segment the governor's profile frame and the core's image frame
//              on their two ports, with random valid gaps, holds (i_enable low) and rare resets
//   ModelCore  SC_METHOD on the rising edge: decas::card::GovernedCoreModel (Datapath::Serial)
//              clocked with the inputs from before the edge
//   Checker    SC_METHOD on the falling edge: every registered output of the core and the
//              governor, and the combinational o_ce, o_ld_ready and o_gv_ready for this clock's
//              inputs, against the model
// Prints "matched N clocks, M iterations, K steps"; exit status 1 on a mismatch or when nothing
// was compared.
//   decas_sc_governed_serial [--seed S] [--segments N]
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <memory>
#include <random>
#include <string>

#include <systemc.h>

#include "Vsc_decas_governed_serial_core.h"
#include "decas/card/core_model.hpp"
#include "decas/governor/governor.hpp"
#include "governed_jobs.hpp"
#include "lockstep.hpp"
#include "sc_options.hpp"

using decas::card::GovernedCoreInput;
using decas::card::GovernedCoreModel;

namespace {

constexpr int kDegree = 3;
constexpr int kAxes = 2;
constexpr int kMMax = DECAS_SC_GOV_SERIAL_M_MAX;
bool g_failed = false;

decas::tb::CoreParams params() { return decas::tb::CoreParams{kDegree, kAxes, kMMax, decas::Mode::Exact, 0}; }

// The inputs of decas_governed_core, as signals.
struct InputSignals {
    sc_signal<bool> i_reset{"i_reset", true}, i_enable{"i_enable", true}, i_feed_hold{"i_feed_hold", false},
        i_ld_valid{"i_ld_valid", false}, i_ld_last{"i_ld_last", false}, i_gv_valid{"i_gv_valid", false},
        i_gv_last{"i_gv_last", false};
    sc_signal<uint32_t> i_ld_data{"i_ld_data", 0}, i_gv_data{"i_gv_data", 0};
    sc_signal<uint64_t> i_ahead{"i_ahead", 0};  // STOP_AHEAD = 0: unused
    GovernedCoreInput read() const {
        GovernedCoreInput in;
        in.reset = i_reset.read();
        in.enable = i_enable.read();
        in.feed_hold = i_feed_hold.read();
        in.ld_valid = i_ld_valid.read();
        in.ld_data = i_ld_data.read();
        in.ld_last = i_ld_last.read();
        in.gv_valid = i_gv_valid.read();
        in.gv_data = i_gv_data.read();
        in.gv_last = i_gv_last.read();
        return in;
    }
};

SC_MODULE(ModelCore) {
    sc_in<bool> clk;
    const InputSignals* inputs = nullptr;
    GovernedCoreModel model{decas::tb::to_config(params()), decas::card::Datapath::Serial};

    SC_CTOR(ModelCore) {
        SC_METHOD(edge);
        sensitive << clk.pos();
        dont_initialize();
    }
    void edge() { model.clock(inputs->read()); }  // the values from before the edge
};

SC_MODULE(Stimulus) {
    sc_in<bool> clk, o_ld_ready, o_gv_ready;
    InputSignals* inputs = nullptr;
    std::uint64_t seed = 1, segments = 0, resets = 0;
    bool done = false;

    SC_CTOR(Stimulus) { SC_CTHREAD(run, clk.pos()); }

    struct Word {
        std::uint32_t data;
        bool last;
    };

    void run() {
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution valid(0.8), reset_draw(0.0002), hold_draw(0.002);
        // Feeds from 2^-9 to 1 BLU per clock: below and above the serial core's rate.
        std::deque<decas::tb::GovernedJob> jobs =
            decas::tb::random_jobs(params(), seed, static_cast<int>(segments), 5, decas::tb::FeedRange{-9, 0});
        std::deque<Word> image, profile;
        int reset_left = 0, hold_left = 0;
        while (true) {
            // The signals still hold the values of the clock that the edge just ended (the
            // Checker compares the DUT's ready signals with the model's in every clock).
            const GovernedCoreInput last = inputs->read();
            if (!last.reset) {
                if (last.ld_valid && !image.empty() && o_ld_ready.read()) image.pop_front();
                if (last.gv_valid && !profile.empty() && o_gv_ready.read()) profile.pop_front();
            }
            if (reset_left > 0) --reset_left;
            if (hold_left > 0) --hold_left;
            if (reset_left == 0 && reset_draw(rng)) {
                reset_left = 1 + static_cast<int>(rng() % 3);
                ++resets;
                image.clear();
                profile.clear();
            }
            if (hold_left == 0 && hold_draw(rng)) hold_left = 1 + static_cast<int>(rng() % 64);
            if (image.empty() && profile.empty() && !jobs.empty() && reset_left == 0) {
                const decas::tb::GovernedJob job = jobs.front();
                jobs.pop_front();
                for (std::size_t i = 0; i < job.job->image.size(); ++i)
                    image.push_back({job.job->image[i], i + 1 == job.job->image.size()});
                const auto words = decas::governor::profile_words(job.profile);
                for (std::size_t i = 0; i < words.size(); ++i) profile.push_back({words[i], i + 1 == words.size()});
            }
            done = jobs.empty() && image.empty() && profile.empty() && reset_left == 0;
            GovernedCoreInput next;
            next.reset = reset_left > 0;
            next.enable = hold_left == 0;
            next.ld_valid = !image.empty() && valid(rng);
            next.ld_data = image.empty() ? 0 : image.front().data;
            next.ld_last = !image.empty() && image.front().last;
            next.gv_valid = !profile.empty() && valid(rng);
            next.gv_data = profile.empty() ? 0 : profile.front().data;
            next.gv_last = !profile.empty() && profile.front().last;
            inputs->i_reset.write(next.reset);
            inputs->i_enable.write(next.enable);
            inputs->i_ld_valid.write(next.ld_valid);
            inputs->i_ld_data.write(next.ld_data);
            inputs->i_ld_last.write(next.ld_last);
            inputs->i_gv_valid.write(next.gv_valid);
            inputs->i_gv_data.write(next.gv_data);
            inputs->i_gv_last.write(next.gv_last);
            wait();
        }
    }
};

SC_MODULE(Checker) {
    sc_in<bool> clk;
    sc_in<bool> o_ld_ready, o_gv_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault, o_ce, o_gv_fault;
    sc_in<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors, o_gv_fault_code, o_gv_ld_errors, o_norm;
    sc_in<uint64_t> o_feed, o_budget;
    const InputSignals* inputs = nullptr;
    const ModelCore* model = nullptr;
    const Stimulus* stimulus = nullptr;
    std::uint64_t clocks = 0, iterations = 0, steps = 0, fires = 0, waits = 0;
    bool finished = false;

    SC_CTOR(Checker) {
        SC_METHOD(check);
        sensitive << clk.neg();
        dont_initialize();
    }

    void fail(const std::string& what) {
        std::printf("[governed serial d3_a2] mismatch at %s (clock %llu): %s\n  after matched %llu clocks, %llu iterations, %llu steps\n",
                    sc_time_stamp().to_string().c_str(), static_cast<unsigned long long>(clocks), what.c_str(),
                    static_cast<unsigned long long>(clocks), static_cast<unsigned long long>(iterations),
                    static_cast<unsigned long long>(steps));
        g_failed = true;
        sc_stop();
    }
    bool differs(const char* signal, std::uint64_t want, std::uint64_t got) {
        if (want == got) return false;
        fail(std::string(signal) + ": expected " + std::to_string(want) + ", actual " + std::to_string(got));
        return true;
    }

    void check() {
        if (finished) return;
        const GovernedCoreModel& m = model->model;
        const GovernedCoreInput in = inputs->read();  // this clock's inputs
        const decas::card::GovernedCoreOutputs& out = m.outputs();
        // The registered outputs of the last edge.
        if (differs("o_tick", out.tick, o_tick.read()) || differs("o_step", out.step, o_step.read()) ||
            differs("o_dir", out.dir, o_dir.read()) || differs("o_tag", out.tag, o_tag.read()) ||
            differs("o_seg_last", out.seg_last, o_seg_last.read()) || differs("o_fault", out.fault, o_fault.read()) ||
            differs("o_fault_code", static_cast<std::uint64_t>(out.fault_code), o_fault_code.read()) ||
            differs("o_ld_errors", static_cast<std::uint64_t>(out.ld_errors), o_ld_errors.read()))
            return;
        if (!in.reset) {
            const int bw = decas::governor::GovernorConfig{kAxes}.budget_width();
            const std::uint64_t mask = (std::uint64_t{1} << bw) - 1;
            if (differs("o_ce", m.ce(in), o_ce.read()) || differs("o_ld_ready", m.ld_ready(in), o_ld_ready.read()) ||
                differs("o_gv_ready", m.gv_ready(in), o_gv_ready.read()) || differs("o_busy", m.busy(), o_busy.read()) ||
                differs("o_pending", m.pending(), o_pending.read()) || differs("o_feed", m.feed(), o_feed.read()) ||
                differs("o_budget", static_cast<std::uint64_t>(m.governor().budget()) & mask, o_budget.read() & mask) ||
                differs("o_gv_fault", m.governor_fault(), o_gv_fault.read()) ||
                differs("o_gv_fault_code", static_cast<std::uint64_t>(m.governor_fault_code()), o_gv_fault_code.read()) ||
                differs("o_gv_ld_errors", static_cast<std::uint64_t>(m.governor_ld_errors()), o_gv_ld_errors.read()))
                return;
            if (m.governor().control().running(m.busy())) {
                if (differs("o_norm", static_cast<std::uint64_t>(m.governor().norm()), o_norm.read())) return;
                if (!m.iter_ready() && m.governor().control().fire(true, m.governor().norm())) ++waits;
            }
            fires += m.ce(in) ? 1 : 0;
        }
        ++clocks;
        if (out.tick) {
            ++iterations;
            steps += static_cast<std::uint64_t>(__builtin_popcount(out.step));
        }
        if (stimulus->done && !m.busy() && !m.pending()) {
            finished = true;
            sc_stop();
        }
    }
};

struct Bench {
    InputSignals in;
    sc_signal<bool> o_ld_ready, o_gv_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault, o_ce, o_gv_fault, o_activate,
        o_gv_pending, o_at_target;
    sc_signal<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors, o_gv_fault_code, o_gv_ld_errors, o_norm;
    sc_signal<uint64_t> o_feed, o_budget;
    Vsc_decas_governed_serial_core dut;
    ModelCore model;
    Stimulus stimulus;
    Checker checker;

    Bench(sc_clock& clk, std::uint64_t seed, std::uint64_t segments)
        : dut("governed_serial_dut"), model("governed_serial_model"), stimulus("governed_serial_stimulus"),
          checker("governed_serial_checker") {
        dut.i_clk(clk);
        dut.i_reset(in.i_reset);
        dut.i_enable(in.i_enable);
        dut.i_feed_hold(in.i_feed_hold);
        dut.i_ld_valid(in.i_ld_valid);
        dut.i_ld_data(in.i_ld_data);
        dut.i_ld_last(in.i_ld_last);
        dut.i_gv_valid(in.i_gv_valid);
        dut.i_gv_data(in.i_gv_data);
        dut.i_gv_last(in.i_gv_last);
        dut.i_ahead(in.i_ahead);
        dut.o_ld_ready(o_ld_ready);
        dut.o_gv_ready(o_gv_ready);
        dut.o_tick(o_tick);
        dut.o_step(o_step);
        dut.o_dir(o_dir);
        dut.o_tag(o_tag);
        dut.o_seg_last(o_seg_last);
        dut.o_busy(o_busy);
        dut.o_pending(o_pending);
        dut.o_fault(o_fault);
        dut.o_fault_code(o_fault_code);
        dut.o_ld_errors(o_ld_errors);
        dut.o_ce(o_ce);
        dut.o_activate(o_activate);
        dut.o_gv_pending(o_gv_pending);
        dut.o_gv_fault(o_gv_fault);
        dut.o_gv_fault_code(o_gv_fault_code);
        dut.o_gv_ld_errors(o_gv_ld_errors);
        dut.o_feed(o_feed);
        dut.o_at_target(o_at_target);
        dut.o_budget(o_budget);
        dut.o_norm(o_norm);

        model.clk(clk);
        model.inputs = &in;
        stimulus.clk(clk);
        stimulus.o_ld_ready(o_ld_ready);
        stimulus.o_gv_ready(o_gv_ready);
        stimulus.inputs = &in;
        stimulus.seed = seed;
        stimulus.segments = segments;

        checker.clk(clk);
        checker.o_ld_ready(o_ld_ready);
        checker.o_gv_ready(o_gv_ready);
        checker.o_tick(o_tick);
        checker.o_seg_last(o_seg_last);
        checker.o_busy(o_busy);
        checker.o_pending(o_pending);
        checker.o_fault(o_fault);
        checker.o_ce(o_ce);
        checker.o_gv_fault(o_gv_fault);
        checker.o_step(o_step);
        checker.o_dir(o_dir);
        checker.o_tag(o_tag);
        checker.o_fault_code(o_fault_code);
        checker.o_ld_errors(o_ld_errors);
        checker.o_gv_fault_code(o_gv_fault_code);
        checker.o_gv_ld_errors(o_gv_ld_errors);
        checker.o_norm(o_norm);
        checker.o_feed(o_feed);
        checker.o_budget(o_budget);
        checker.inputs = &in;
        checker.model = &model;
        checker.stimulus = &stimulus;
    }
};

}  // namespace

int sc_main(int argc, char* argv[]) {
    decas::tb::ScOptions options;
    options.segments = 60;
    if (!decas::tb::parse_sc_options(argc, argv, options)) return 2;
    const std::uint64_t seed = options.seed;
    const std::uint64_t segments = options.segments;
    sc_clock clk("clk", 10, SC_NS);
    auto bench = std::make_unique<Bench>(clk, seed, segments);
    sc_start();
    const Checker& c = bench->checker;
    std::printf("[governed serial d3_a2_m%d] SystemC seed %llu, %llu segments, %llu resets: matched %llu clocks, "
                "%llu iterations, %llu steps (%llu fires, %llu clocks the governor waited for the core)%s\n",
                kMMax, static_cast<unsigned long long>(seed), static_cast<unsigned long long>(segments),
                static_cast<unsigned long long>(bench->stimulus.resets), static_cast<unsigned long long>(c.clocks),
                static_cast<unsigned long long>(c.iterations), static_cast<unsigned long long>(c.steps),
                static_cast<unsigned long long>(c.fires), static_cast<unsigned long long>(c.waits),
                c.finished ? "" : " (not finished)");
    const bool ok = !g_failed && c.iterations > 0 && c.finished;
    bench->dut.final();
    return ok ? 0 : 1;
}
