// sc_governed.cpp -- SystemC lockstep bench of the governed core (rtl/decas_governed_core.v,
// DEGREE 3, AXES 3, FRAC_BITS DECAS_SC_GOV_FRAC_BITS = 8: random fractional control points,
// docs/algorithm.md 4.7) verilated with --sc, beside the model wrapped as SystemC modules:
//   Loader     SC_CTHREAD: per segment the governor's profile frame, then the core's image
//              frame, with random valid gaps and rare resets
//   ModelCore  SC_METHOD on the rising edge: decas::tb::InterfaceModel (the core) and
//              decas::governor::Governor (docs/governor.md), which decides the model's i_ce
//   Checker    SC_METHOD on the falling edge: the core's outputs, the governor's decision
//              o_ce, its feed and budget, against the model
// Prints "matched N clocks, M iterations, K steps"; exit status 1 on a mismatch or when nothing
// was compared.
//   decas_sc_governed [--seed S] [--segments N]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <systemc.h>

#include "Vsc_decas_governed_core_d3_a3.h"
#include "decas/governor/governor.hpp"
#include "lockstep.hpp"
#include "sc_core_outputs.hpp"
#include "sc_options.hpp"

using decas::governor::Governor;
using decas::governor::GovernorConfig;
using decas::governor::SegmentProfile;
using decas::tb::CoreParams;
using decas::tb::DutInputs;
using decas::tb::DutOutputs;
using decas::tb::InterfaceModel;

namespace {

constexpr int kDegree = 3;
constexpr int kAxes = 3;
constexpr int kFracBits = DECAS_SC_GOV_FRAC_BITS;
bool g_failed = false;

SC_MODULE(ModelCore) {
    sc_in<bool> clk, i_reset, i_ld_valid, i_ld_last, i_gv_valid, i_gv_last;
    sc_in<uint32_t> i_ld_data, i_gv_data;
    InterfaceModel model;
    Governor governor{GovernorConfig{kAxes}};
    std::uint64_t fires = 0;
    std::vector<std::uint32_t> profile_words;  // of the profile frame being received

    ModelCore(sc_module_name name, const CoreParams& params) : sc_module(name), model(params) {
        model.set_clear_jobs_on_reset(false);  // the Loader discards its images itself
        SC_METHOD(edge);
        sensitive << clk.pos();
        dont_initialize();
    }
    SC_HAS_PROCESS(ModelCore);

    static SegmentProfile profile_of(const std::vector<std::uint32_t>& w) {
        auto pair = [&](std::size_t i) { return std::uint64_t{w.at(i)} | (std::uint64_t{w.at(i + 1)} << 32); };
        SegmentProfile p;
        p.cruise = pair(0);
        p.exit = pair(2);
        p.accel = pair(4);
        p.decel_iteration = w.at(6);
        return p;
    }
    bool ld_ready() const { return !model.pending() && !i_reset.read(); }
    bool gv_ready() const { return !governor.profile_pending() && !i_reset.read(); }

    void edge() {  // reads the values from before the edge
        DutInputs in;
        in.reset = i_reset.read();
        in.ld_valid = i_ld_valid.read();
        in.ld_data = i_ld_data.read();
        in.ld_last = i_ld_last.read();
        const bool busy = model.busy();
        std::vector<std::int64_t> x(kAxes, 0);
        if (const decas::Cascade* c = model.d1_cascade()) {
            for (int a = 0; a < kAxes && a < c->axes(); ++a) {
                // binary point s = DEGREE m + FRAC_BITS
                x[static_cast<std::size_t>(a)] =
                    decas::governor::normalize_d1(c->exact_register(a, 1), kDegree * c->m() + kFracBits);
            }
        }
        const bool fire = !in.reset && governor.fire(busy);
        in.ce = fire;
        const bool profile_word = !in.reset && i_gv_valid.read() && gv_ready();
        model.edge(in);
        if (in.reset) {
            governor = Governor(GovernorConfig{kAxes});
            profile_words.clear();
        } else {
            governor.clock(busy, model.events().activated, x);
            if (profile_word) {
                profile_words.push_back(i_gv_data.read());
                // The loader frames correctly: the marked word is the profile's last.
                if (i_gv_last.read()) {
                    governor.push_profile(profile_of(profile_words));
                    profile_words.clear();
                }
            }
            fires += fire ? 1 : 0;
        }
    }
};

SC_MODULE(Loader) {
    sc_in<bool> clk;
    sc_in<bool> o_ld_ready, o_gv_ready;
    sc_out<bool> i_reset, i_ld_valid, i_ld_last, i_gv_valid, i_gv_last;
    sc_out<uint32_t> i_ld_data, i_gv_data;
    ModelCore* model = nullptr;
    CoreParams params;
    std::uint64_t segments = 0;
    std::uint64_t seed = 0;
    bool done = false;
    std::uint64_t resets = 0;

    SC_CTOR(Loader) { SC_CTHREAD(run, clk.pos()); }

    SegmentProfile random_profile(std::mt19937_64& rng, int m) const {
        const GovernorConfig config{kAxes};
        const double unit = config.gain() * std::ldexp(1.0, DECAS_GOV_NORM_FRAC_BITS + DECAS_GOV_BUDGET_SHIFT);
        auto feed = [&](double lo, double hi) {
            return static_cast<std::uint64_t>(std::exp2(std::uniform_real_distribution<double>(lo, hi)(rng)) * unit);
        };
        SegmentProfile p;
        p.cruise = feed(-7, 1);
        p.exit = feed(-7, 1);
        p.accel = std::max<std::uint64_t>(1, feed(-16, -4));
        p.decel_iteration = std::uniform_int_distribution<std::uint32_t>(0, 1U << m)(rng);
        return p;
    }

    void run() {
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution valid(0.8), reset(0.0002);
        decas::tb::SegmentOptions options;
        options.kind = decas::tb::SegmentKind::Random;
        options.m_cap = 7;
        const decas::CoreConfig config = decas::tb::to_config(params);
        std::shared_ptr<decas::tb::Job> job;
        std::vector<std::uint32_t> profile;
        std::size_t position = 0;  // words of profile, then image, sent
        std::uint64_t index = 0;
        int reset_left = 0;
        while (true) {
            // Here the signals still hold the values of the edge that just happened.
            const bool was_reset = i_reset.read();
            const bool accepted = !was_reset && ((i_ld_valid.read() && o_ld_ready.read()) ||
                                                 (i_gv_valid.read() && o_gv_ready.read()));
            if (was_reset) {
                job.reset();
                model->model.discard_loading();
            } else if (accepted && ++position == profile.size() + job->image.size()) {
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
                job->spec.m = std::max(job->spec.m, 5);
                job->index = index++;
                job->tag = static_cast<std::uint32_t>(job->index & decas::kTagMask);
                job->image = decas::make_load_image(job->spec.segment, job->spec.m, job->tag, config);
                job->rtl_header = job->image[0];
                profile = decas::governor::profile_words(random_profile(rng, job->spec.m));
                position = 0;
                model->model.push_job(job);  // the model counts the core port's words only
            }
            done = !job && !resetting && index >= segments;
            const bool offer = job != nullptr && valid(rng);
            const bool in_profile = job && position < profile.size();
            i_reset.write(resetting);
            i_gv_valid.write(offer && in_profile);
            i_gv_data.write(in_profile ? profile[position] : 0);
            i_gv_last.write(in_profile && position + 1 == profile.size());
            i_ld_valid.write(offer && job && !in_profile);
            i_ld_data.write(job && !in_profile ? job->image[position - profile.size()] : 0);
            i_ld_last.write(job && !in_profile && position + 1 == profile.size() + job->image.size());
            wait();
        }
    }
};

SC_MODULE(Checker) {
    sc_in<bool> clk;
    sc_in<bool> o_ld_ready, o_gv_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault, o_ce, o_gv_fault;
    sc_in<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors;
    sc_in<uint64_t> o_feed, o_budget;
    sc_in<bool> o_at_target;
    ModelCore* model = nullptr;
    Loader* loader = nullptr;
    std::uint64_t clocks = 0, iterations = 0, steps = 0;
    bool finished = false;

    SC_CTOR(Checker) {
        SC_METHOD(check);
        sensitive << clk.neg();
        dont_initialize();
    }

    void fail(const std::string& what) {
        std::printf("[governed d3_a3] mismatch at %s (clock %llu): %s\n  after matched %llu clocks, %llu iterations, %llu steps\n",
                    sc_time_stamp().to_string().c_str(), static_cast<unsigned long long>(clocks), what.c_str(),
                    static_cast<unsigned long long>(clocks), static_cast<unsigned long long>(iterations),
                    static_cast<unsigned long long>(steps));
        g_failed = true;
        sc_stop();
    }

    void check() {
        if (finished) return;
        const DutOutputs out = decas::tb::read_core_outputs(*this);
        const decas::tb::Expected& exp = model->model.expected();
        int count = 0;
        std::string error = decas::tb::check_after_edge(kAxes, exp, out, &count);
        if (!error.empty()) return fail(error);
        const Governor& g = model->governor;
        const int bw = GovernorConfig{kAxes}.budget_width();
        const std::uint64_t mask = bw >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bw) - 1;
        if (!model->i_reset.read()) {
            const bool fire = g.fire(model->model.busy());
            if (o_ce.read() != fire) return fail(std::string("o_ce: expected ") + (fire ? "1" : "0"));
            if (o_feed.read() != g.feed()) return fail("o_feed: expected " + std::to_string(g.feed()) + ", actual " + std::to_string(o_feed.read()));
            if ((o_budget.read() & mask) != (static_cast<std::uint64_t>(g.budget()) & mask))
                return fail("o_budget: expected " + std::to_string(g.budget()));
            if (o_gv_fault.read() != g.fault()) return fail("o_gv_fault");
            const bool at_target = g.control().target_feed(false) == g.feed();  // i_feed_hold is low here
            if (o_at_target.read() != at_target) return fail(std::string("o_at_target: expected ") + (at_target ? "1" : "0"));
        }
        ++clocks;
        if (exp.tick) {
            ++iterations;
            steps += static_cast<std::uint64_t>(count);
        }
        if (loader->done && model->model.idle()) {
            finished = true;
            sc_stop();
        }
    }
};

struct Bench {
    sc_signal<bool> i_reset{"i_reset", true}, i_ld_valid{"i_ld_valid", false}, i_ld_last{"i_ld_last", false},
        i_gv_valid{"i_gv_valid", false}, i_gv_last{"i_gv_last", false}, i_enable{"i_enable", true},
        i_feed_hold{"i_feed_hold", false};  // the card's feed hold: covered by the C++ governed bench
    sc_signal<uint32_t> i_ld_data{"i_ld_data", 0}, i_gv_data{"i_gv_data", 0};
    sc_signal<uint64_t> i_ahead{"i_ahead", 0};  // STOP_AHEAD = 0: unused
    sc_signal<bool> o_ld_ready, o_gv_ready, o_tick, o_seg_last, o_busy, o_pending, o_fault, o_ce, o_gv_fault, o_activate,
        o_gv_pending;
    sc_signal<uint32_t> o_step, o_dir, o_tag, o_fault_code, o_ld_errors, o_gv_fault_code, o_gv_ld_errors;
    sc_signal<uint64_t> o_feed, o_budget;
    sc_signal<bool> o_at_target;
    sc_signal<uint32_t> o_norm;  // NW = 25 bits for 3 axes
    Vsc_decas_governed_core_d3_a3 dut;
    ModelCore model;
    Loader loader;
    Checker checker;

    Bench(sc_clock& clk, const CoreParams& params, std::uint64_t seed, std::uint64_t segments)
        : dut("governed_dut"), model("governed_model", params), loader("governed_loader"), checker("governed_checker") {
        dut.i_clk(clk);
        dut.i_reset(i_reset);
        dut.i_ld_valid(i_ld_valid);
        dut.o_ld_ready(o_ld_ready);
        dut.i_ld_data(i_ld_data);
        dut.i_ld_last(i_ld_last);
        dut.i_gv_valid(i_gv_valid);
        dut.o_gv_ready(o_gv_ready);
        dut.i_gv_data(i_gv_data);
        dut.i_gv_last(i_gv_last);
        dut.i_ahead(i_ahead);
        dut.i_enable(i_enable);
        dut.i_feed_hold(i_feed_hold);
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
        dut.o_feed(o_feed);
        dut.o_budget(o_budget);
        dut.o_at_target(o_at_target);
        dut.o_norm(o_norm);
        dut.o_activate(o_activate);
        dut.o_gv_pending(o_gv_pending);
        dut.o_gv_fault(o_gv_fault);
        dut.o_gv_fault_code(o_gv_fault_code);
        dut.o_gv_ld_errors(o_gv_ld_errors);

        model.clk(clk);
        model.i_reset(i_reset);
        model.i_ld_valid(i_ld_valid);
        model.i_ld_data(i_ld_data);
        model.i_ld_last(i_ld_last);
        model.i_gv_valid(i_gv_valid);
        model.i_gv_data(i_gv_data);
        model.i_gv_last(i_gv_last);

        loader.clk(clk);
        loader.o_ld_ready(o_ld_ready);
        loader.o_gv_ready(o_gv_ready);
        loader.i_reset(i_reset);
        loader.i_ld_valid(i_ld_valid);
        loader.i_ld_data(i_ld_data);
        loader.i_ld_last(i_ld_last);
        loader.i_gv_valid(i_gv_valid);
        loader.i_gv_data(i_gv_data);
        loader.i_gv_last(i_gv_last);
        loader.model = &model;
        loader.params = params;
        loader.segments = segments;
        loader.seed = seed;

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
        checker.o_feed(o_feed);
        checker.o_budget(o_budget);
        checker.o_at_target(o_at_target);
        checker.model = &model;
        checker.loader = &loader;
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
    const CoreParams params{kDegree, kAxes, DECAS_SC_GOV_M_MAX, decas::Mode::Exact, kFracBits};
    auto bench = std::make_unique<Bench>(clk, params, seed, segments);
    sc_start();
    const Checker& c = bench->checker;
    std::printf("[governed d3_a3_f%d] SystemC seed %llu, %llu segments, %llu resets: matched %llu clocks, %llu iterations, "
                "%llu steps (%llu fires)%s\n",
                kFracBits, static_cast<unsigned long long>(seed), static_cast<unsigned long long>(segments),
                static_cast<unsigned long long>(bench->loader.resets), static_cast<unsigned long long>(c.clocks),
                static_cast<unsigned long long>(c.iterations), static_cast<unsigned long long>(c.steps),
                static_cast<unsigned long long>(bench->model.fires), c.finished ? "" : " (not finished)");
    const bool ok = !g_failed && c.iterations > 0 && c.finished;
    bench->dut.final();
    return ok ? 0 : 1;
}
