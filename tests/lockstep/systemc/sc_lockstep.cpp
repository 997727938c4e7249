// sc_lockstep.cpp -- SystemC lockstep bench: decas_core (DEGREE 3, AXES 3) verilated with --sc,
// in exact, paper and rational mode (the rational core gets rational segments with weights
// spread up to 1:64, and polynomial ones), each beside the C++ model wrapped as SystemC modules:
//   Loader     SC_CTHREAD: streams segment images with random i_ld_valid gaps, random resets
//   CeDriver   SC_CTHREAD: i_ce with random gaps (runs of high and low clocks)
//   ModelCore  SC_METHOD on the rising edge: decas::tb::InterfaceModel (decas::Cascade inside)
//   Checker    SC_METHOD on the falling edge: compares every output of the core with the model
// Both benches share one sc_clock. Prints "matched N iterations, M steps" per bench and in
// total; exit status 1 on a mismatch or when nothing was compared.
//   decas_sc_lockstep [--seed S] [--segments N]
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>

#include <systemc.h>

#include "Vsc_decas_core_d3_a3_exact.h"
#include "Vsc_decas_core_d3_a3_paper.h"
#include "Vsc_decas_core_d3_a3_rational.h"
#include "lockstep.hpp"
#include "sc_core_outputs.hpp"
#include "sc_options.hpp"

using decas::tb::CoreParams;
using decas::tb::DutInputs;
using decas::tb::DutOutputs;
using decas::tb::InterfaceModel;

namespace {

int g_running_benches = 0;
bool g_failed = false;

SC_MODULE(ModelCore) {
    sc_in<bool> clk, i_reset, i_ld_valid, i_ld_last, i_ce;
    sc_in<uint32_t> i_ld_data;
    InterfaceModel model;

    ModelCore(sc_module_name name, const CoreParams& params) : sc_module(name), model(params) {
        model.set_clear_jobs_on_reset(false);  // the Loader discards its images itself
        SC_METHOD(edge);
        sensitive << clk.pos();
        dont_initialize();
    }
    SC_HAS_PROCESS(ModelCore);

    DutInputs inputs() const {
        DutInputs in;
        in.reset = i_reset.read();
        in.ld_valid = i_ld_valid.read();
        in.ld_data = i_ld_data.read();
        in.ld_last = i_ld_last.read();
        in.ce = i_ce.read();
        return in;
    }
    void edge() { model.edge(inputs()); }  // reads the values from before the edge
};

SC_MODULE(Loader) {
    sc_in<bool> clk;
    sc_in<bool> o_ld_ready;
    sc_out<bool> i_reset, i_ld_valid, i_ld_last;
    sc_out<uint32_t> i_ld_data;
    ModelCore* model = nullptr;
    CoreParams params;
    std::uint64_t segments = 0;
    std::uint64_t seed = 0;
    bool done = false;
    std::uint64_t resets = 0;

    SC_CTOR(Loader) { SC_CTHREAD(run, clk.pos()); }

    void run() {
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution valid(0.7), reset(0.002);
        decas::tb::SegmentOptions options;
        options.kind = decas::tb::SegmentKind::Mixed;
        const decas::CoreConfig config = decas::tb::to_config(params);
        std::shared_ptr<decas::tb::Job> job;
        std::size_t position = 0;
        std::uint64_t index = 0;
        int reset_left = 0;
        while (true) {
            // Here the signals still hold the values of the edge that just happened.
            const bool was_reset = i_reset.read();
            const bool accepted = !was_reset && i_ld_valid.read() && o_ld_ready.read();
            if (was_reset) {
                job.reset();
                model->model.discard_loading();
            } else if (accepted && ++position == job->image.size()) {
                job.reset();
            }
            if (reset_left > 0) --reset_left;
            if (reset_left == 0 && reset(rng)) {
                reset_left = 1 + static_cast<int>(rng() % 3);
                ++resets;
            }
            const bool resetting = reset_left > 0;
            if (!job && !resetting && index < segments) {
                job = std::make_shared<decas::tb::Job>();
                job->spec = decas::tb::random_segment(rng, params, options);
                job->index = index++;
                job->tag = static_cast<std::uint32_t>(job->index & decas::kTagMask);
                job->image = decas::make_load_image(job->spec.segment, job->spec.m, job->tag, config);
                job->rtl_header = job->image[0];
                position = 0;
                model->model.push_job(job);
            }
            done = !job && !resetting && index >= segments;
            i_reset.write(resetting);
            i_ld_valid.write(job != nullptr && valid(rng));
            i_ld_data.write(job ? job->image[position] : static_cast<uint32_t>(rng()));
            i_ld_last.write(job ? position + 1 == job->image.size() : (rng() & 1) != 0);
            wait();
        }
    }
};

SC_MODULE(CeDriver) {
    sc_in<bool> clk;
    sc_out<bool> i_ce;
    std::uint64_t seed = 0;

    SC_CTOR(CeDriver) { SC_CTHREAD(run, clk.pos()); }

    void run() {
        std::mt19937_64 rng(seed);
        while (true) {
            // Runs of high (1..200 clocks) and low (0..20 clocks) i_ce.
            const int high = 1 + static_cast<int>(rng() % 200);
            const int low = static_cast<int>(rng() % 21);
            for (int i = 0; i < high; ++i) {
                i_ce.write(true);
                wait();
            }
            for (int i = 0; i < low; ++i) {
                i_ce.write(false);
                wait();
            }
        }
    }
};

SC_MODULE(Checker) {
    sc_in<bool> clk;
    sc_in<bool> i_reset, i_ld_valid, i_ce;
    sc_in<uint32_t> i_ld_data;
    sc_in<bool> o_ld_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault;
    sc_in<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors;
    ModelCore* model = nullptr;
    Loader* loader = nullptr;
    std::string name_;
    int axes = 3;
    std::uint64_t iterations = 0, steps = 0, global_iteration = 0;
    bool finished = false;

    SC_CTOR(Checker) {
        SC_METHOD(check);
        sensitive << clk.neg();
        dont_initialize();
    }

    void check() {
        if (finished) return;
        const DutOutputs out = decas::tb::read_core_outputs(*this);
        const decas::tb::Expected& exp = model->model.expected();
        int count = 0;
        std::string error = decas::tb::check_after_edge(axes, exp, out, &count);
        if (error.empty()) error = decas::tb::check_before_edge(model->model, model->inputs(), out);
        if (!error.empty()) {
            std::printf("[%s] mismatch at %s: %s at %s\n  after matched %llu iterations, %llu steps\n", name_.c_str(),
                        sc_time_stamp().to_string().c_str(), error.c_str(),
                        decas::tb::describe_iteration(model->model.last_iteration(), global_iteration).c_str(),
                        static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(steps));
            g_failed = true;
            sc_stop();
            return;
        }
        if (exp.tick) {
            ++iterations;
            ++global_iteration;
            steps += static_cast<std::uint64_t>(count);
        }
        if (loader->done && model->model.idle()) {
            finished = true;
            if (--g_running_benches == 0) sc_stop();
        }
    }
};

template <class V>
struct Bench {
    sc_signal<bool> i_reset{"i_reset", true}, i_ld_valid{"i_ld_valid", false}, i_ld_last{"i_ld_last", false},
        i_ce{"i_ce", false};
    sc_signal<uint32_t> i_ld_data{"i_ld_data", 0};
    sc_signal<bool> o_ld_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault;
    sc_signal<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors;
    // The feed governor's taps of the core (docs/governor.md): bound, not checked here.
    sc_signal<bool> o_activate;
    sc_signal<sc_bv<3 * (3 * DECAS_SC_M_MAX + 2)>> o_d1;
    sc_signal<uint32_t> o_m_onehot;
    V dut;
    ModelCore model;
    Loader loader;
    CeDriver ce;
    Checker checker;
    std::string name;

    Bench(const std::string& bench_name, sc_clock& clk, const CoreParams& params, std::uint64_t seed, std::uint64_t segments)
        : dut((bench_name + "_dut").c_str()), model((bench_name + "_model").c_str(), params),
          loader((bench_name + "_loader").c_str()), ce((bench_name + "_ce").c_str()),
          checker((bench_name + "_checker").c_str()), name(bench_name) {
        dut.i_clk(clk);
        dut.i_reset(i_reset);
        dut.i_ld_valid(i_ld_valid);
        dut.o_ld_ready(o_ld_ready);
        dut.i_ld_data(i_ld_data);
        dut.i_ld_last(i_ld_last);
        dut.i_ce(i_ce);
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
        dut.o_activate(o_activate);
        dut.o_d1(o_d1);
        dut.o_m_onehot(o_m_onehot);

        model.clk(clk);
        model.i_reset(i_reset);
        model.i_ld_valid(i_ld_valid);
        model.i_ce(i_ce);
        model.i_ld_data(i_ld_data);
        model.i_ld_last(i_ld_last);

        loader.clk(clk);
        loader.o_ld_ready(o_ld_ready);
        loader.i_reset(i_reset);
        loader.i_ld_valid(i_ld_valid);
        loader.i_ld_data(i_ld_data);
        loader.i_ld_last(i_ld_last);
        loader.model = &model;
        loader.params = params;
        loader.segments = segments;
        loader.seed = seed;

        ce.clk(clk);
        ce.i_ce(i_ce);
        ce.seed = seed + 1;

        checker.clk(clk);
        checker.i_reset(i_reset);
        checker.i_ld_valid(i_ld_valid);
        checker.i_ce(i_ce);
        checker.i_ld_data(i_ld_data);
        checker.o_ld_ready(o_ld_ready);
        checker.o_tick(o_tick);
        checker.o_seg_last(o_seg_last);
        checker.o_busy(o_busy);
        checker.o_pending(o_pending);
        checker.o_fault(o_fault);
        checker.o_fault_code(o_fault_code);
        checker.o_ld_errors(o_ld_errors);
        checker.o_step(o_step);
        checker.o_dir(o_dir);
        checker.o_tag(o_tag);
        checker.model = &model;
        checker.loader = &loader;
        checker.name_ = bench_name;
        checker.axes = params.axes;
        ++g_running_benches;
    }
};

}  // namespace

int sc_main(int argc, char* argv[]) {
    decas::tb::ScOptions options;
    options.segments = 400;
    if (!decas::tb::parse_sc_options(argc, argv, options)) return 2;
    const std::uint64_t seed = options.seed;
    const std::uint64_t segments = options.segments;
    sc_clock clk("clk", 10, SC_NS);
    CoreParams exact{3, 3, DECAS_SC_M_MAX, decas::Mode::Exact};
    CoreParams paper{3, 3, DECAS_SC_M_MAX, decas::Mode::Paper};
    auto bench_exact = std::make_unique<Bench<Vsc_decas_core_d3_a3_exact>>("d3_a3_exact", clk, exact, seed, segments);
    auto bench_paper = std::make_unique<Bench<Vsc_decas_core_d3_a3_paper>>("d3_a3_paper", clk, paper, seed + 100, segments);
    CoreParams rational{3, 3, DECAS_SC_M_MAX, decas::Mode::Rational};
    auto bench_rational =
        std::make_unique<Bench<Vsc_decas_core_d3_a3_rational>>("d3_a3_rational", clk, rational, seed + 200, segments);
    sc_start();

    std::uint64_t iterations = 0, steps = 0;
    for (const Checker* checker : {&bench_exact->checker, &bench_paper->checker, &bench_rational->checker}) {
        std::printf("[%s] matched %llu iterations, %llu steps%s\n", checker->name_.c_str(),
                    static_cast<unsigned long long>(checker->iterations), static_cast<unsigned long long>(checker->steps),
                    checker->finished ? "" : " (not finished)");
        iterations += checker->iterations;
        steps += checker->steps;
    }
    std::printf("SystemC lockstep seed %llu, %llu segments per bench, %llu + %llu + %llu resets: matched %llu iterations, %llu steps\n",
                static_cast<unsigned long long>(seed), static_cast<unsigned long long>(segments),
                static_cast<unsigned long long>(bench_exact->loader.resets),
                static_cast<unsigned long long>(bench_paper->loader.resets),
                static_cast<unsigned long long>(bench_rational->loader.resets),
                static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(steps));
    const bool ok = !g_failed && iterations > 0 && bench_exact->checker.finished && bench_paper->checker.finished &&
                    bench_rational->checker.finished && bench_rational->checker.iterations > 0;
    bench_exact->dut.final();
    bench_paper->dut.final();
    bench_rational->dut.final();
    return ok ? 0 : 1;
}
