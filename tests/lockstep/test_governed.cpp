// test_governed.cpp -- the governed core (rtl/decas_governed_core.v: decas_core in exact mode and
// the feed governor rtl/decas_governor.v), verilated for one (DEGREE, AXES, M_MAX), in lockstep
// with the model at every clock: decas::tb::InterfaceModel is the core, decas::governor::Governor
// the governor (docs/governor.md), fed with the core model's registers. Before every edge the
// governor's decision o_ce, its feed o_feed, its budget o_budget, its norm o_norm (while running)
// and the ready signals are compared; after every edge every output of the core
// (check_after_edge: o_tick, the signed steps, o_tag, o_seg_last, the faults). On a mismatch the
// message names the clock, the segment, the axis, expected and actual, and the last clocks are
// printed (the trace). Prints "matched N clocks, M iterations, K steps" and fails on zero.
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <verilated.h>

#include "Vdecas_governed_core_d3_a3_m8.h"
#include "Vdecas_governed_core_d5_a2_m10.h"
#include "Vdecas_governed_core_d7_a3_m8.h"
#include "decas/governor/governor.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "lockstep.hpp"

namespace decas::tb {
namespace {

using governor::Governor;
using governor::GovernorConfig;
using governor::SegmentProfile;

constexpr std::size_t kTraceClocks = 24;  // clocks kept for the message of a mismatch

// A verilated governed core and its parameters.
template <class V, int Degree, int Axes, int MMax>
struct GovernedCore {
    using Top = V;
    static constexpr int kDegree = Degree;
    static constexpr int kAxes = Axes;
    static constexpr int kMMax = MMax;
    static CoreParams params() { return CoreParams{Degree, Axes, MMax, Mode::Exact}; }
};
using CoreD3A3 = GovernedCore<Vdecas_governed_core_d3_a3_m8, 3, 3, 8>;
using CoreD5A2 = GovernedCore<Vdecas_governed_core_d5_a2_m10, 5, 2, 10>;
using CoreD7A3 = GovernedCore<Vdecas_governed_core_d7_a3_m8, 7, 3, 8>;

// One segment of a governed run: the core's job and the governor's profile.
struct GovernedJob {
    std::shared_ptr<Job> job;
    SegmentProfile profile;
};

struct BenchOptions {
    double valid_probability = 1.0;  // a word is offered at a clock
    double reset_probability = 0.0;  // a reset of 1..3 clocks starts at a clock
    bool send_profiles = true;       // false: the core runs without profiles (a governor fault)
};

struct BenchStats {
    std::uint64_t clocks = 0, fires = 0, iterations = 0, steps = 0, segments = 0, resets = 0;
    std::uint64_t running_clocks = 0;  // clocks with the governor running (norm compared)
    std::uint64_t underruns = 0;       // the core went idle with segments still to come
    std::uint64_t saturations = 0;     // clocks with the budget at its cap
    std::string summary() const {
        return "matched " + std::to_string(clocks) + " clocks, " + std::to_string(iterations) + " iterations, " +
               std::to_string(steps) + " steps (" + std::to_string(fires) + " fires, " + std::to_string(segments) +
               " segments, " + std::to_string(running_clocks) + " running clocks, " + std::to_string(underruns) +
               " underruns, " + std::to_string(saturations) + " saturated clocks, " + std::to_string(resets) +
               " resets)";
    }
};

template <class Core>
class GovernedBench {
public:
    using Top = typename Core::Top;
    static constexpr int kDegree = Core::kDegree;
    static constexpr int kAxes = Core::kAxes;
    static constexpr int kMMax = Core::kMMax;
    static CoreParams core_params() { return Core::params(); }

    GovernedBench(const BenchOptions& options, std::uint64_t seed)
        : options_(options), rng_(seed), context_(std::make_unique<VerilatedContext>()), model_(core_params()),
          governor_(GovernorConfig{kAxes}) {
        context_->randReset(0);
        top_ = std::make_unique<Top>(context_.get(), "governed");
        top_->i_clk = 0;
        top_->i_reset = 1;
        top_->eval();
    }
    ~GovernedBench() { top_->final(); }

    // Streams `jobs` (profile frame, then image frame, per segment) and compares every clock
    // until everything has run. Returns false on a mismatch (failure()).
    bool run(std::deque<GovernedJob> jobs, std::uint64_t max_clocks) {
        const std::size_t total = jobs.size();
        for (int i = 0; i < 2; ++i) {
            if (!clock(/*reset=*/true)) return false;
        }
        std::uint64_t quiet = 0;
        while (stats_.clocks < max_clocks) {
            if (!jobs.empty() && sending_.empty()) {
                start_sending(jobs.front());
                jobs.pop_front();
            }
            bool reset = false;
            if (reset_left_ > 0) {
                --reset_left_;
                reset = true;
            } else if (std::bernoulli_distribution(options_.reset_probability)(rng_)) {
                reset_left_ = std::uniform_int_distribution<int>(0, 2)(rng_);
                reset = true;
                ++stats_.resets;
            }
            if (!clock(reset)) return false;
            const bool idle = jobs.empty() && sending_.empty() && model_.idle();
            // Everything ran (or the governor stopped on a fault): 64 more clocks in which
            // nothing may happen.
            quiet = (idle || governor_.fault()) ? quiet + 1 : 0;
            if (quiet > 64) break;
        }
        std::printf("[governed d%d_a%d_m%d] %s\n", kDegree, kAxes, kMMax, stats_.summary().c_str());
        if (stats_.clocks >= max_clocks) return fail("the run did not finish in " + std::to_string(max_clocks) + " clocks");
        if (options_.reset_probability == 0 && !governor_.fault() && stats_.segments < total)
            return fail(std::to_string(total - stats_.segments) + " segments did not run");
        return true;
    }

    const BenchStats& stats() const { return stats_; }
    const std::string& failure() const { return failure_; }
    Top& top() { return *top_; }
    const Governor& governor() const { return governor_; }

private:
    // A word of the loader: to the governor's port (profile) or to the core's (image).
    struct Word {
        bool to_governor = false;
        std::uint32_t data = 0;
        bool last = false;
        std::shared_ptr<const Job> job;  // the image's job, with the first image word
        std::optional<SegmentProfile> profile;  // with the last profile word
    };

    void start_sending(const GovernedJob& g) {
        if (options_.send_profiles) {
            const auto words = governor::profile_words(g.profile);
            for (std::size_t i = 0; i < words.size(); ++i) {
                Word w;
                w.to_governor = true;
                w.data = words[i];
                w.last = i + 1 == words.size();
                if (w.last) w.profile = g.profile;
                sending_.push_back(w);
            }
        }
        for (std::size_t i = 0; i < g.job->image.size(); ++i) {
            Word w;
            w.data = g.job->image[i];
            w.last = i + 1 == g.job->image.size();
            if (i == 0) w.job = g.job;
            sending_.push_back(w);
        }
    }

    bool fail(const std::string& what) {
        failure_ = what + " (clock " + std::to_string(stats_.clocks) + ", " + std::to_string(stats_.iterations) +
                   " iterations matched before)\n  last clocks (clock ce feed budget norm):";
        for (const std::string& line : trace_) failure_ += "\n    " + line;
        return false;
    }

    std::string where() const {
        const Cascade* c = model_.active_cascade();
        const auto& last = model_.last_iteration();
        std::string s = c ? "active segment of m=" + std::to_string(c->m()) + " at iteration " + std::to_string(c->iteration())
                          : "no active segment";
        if (last.job) s += ", last iteration: segment " + std::to_string(last.job->index) + " iteration " +
                           std::to_string(last.local_iteration);
        return s;
    }

    // One clock: drive the inputs, compare the combinational outputs, edge, compare the
    // registered outputs.
    bool clock(bool reset) {
        DutInputs in;
        in.reset = reset;
        // The loader offers its next word on its port when that port is ready (from the RTL).
        const bool offer = !sending_.empty() && std::bernoulli_distribution(options_.valid_probability)(rng_);
        const Word* word = offer ? &sending_.front() : nullptr;
        top_->i_reset = reset;
        top_->i_ld_valid = word && !word->to_governor;
        top_->i_ld_data = word && !word->to_governor ? word->data : 0;
        top_->i_ld_last = word && !word->to_governor && word->last;
        top_->i_gv_valid = word && word->to_governor;
        top_->i_gv_data = word && word->to_governor ? word->data : 0;
        top_->i_gv_last = word && word->to_governor && word->last;
        top_->eval();
        in.ld_valid = top_->i_ld_valid;
        in.ld_data = top_->i_ld_data;
        in.ld_last = top_->i_ld_last;

        // The model governor's view of the core before the edge.
        const bool busy = model_.busy();
        std::vector<std::int64_t> x(static_cast<std::size_t>(kAxes), 0);
        if (const Cascade* c = model_.active_cascade()) {
            for (int a = 0; a < kAxes && a < c->axes(); ++a) {
                x[static_cast<std::size_t>(a)] = governor::normalize_d1(c->exact_register(a, 1), kDegree * c->m());
            }
        }
        const bool fire = !reset && governor_.fire();
        in.ce = fire;
        const bool gv_ready = !reset && !governor_.profile_pending();

        char line[160];
        std::snprintf(line, sizeof line, "%llu %d %llu %lld %lld", static_cast<unsigned long long>(stats_.clocks),
                      fire ? 1 : 0, static_cast<unsigned long long>(governor_.feed()),
                      static_cast<long long>(governor_.budget()), static_cast<long long>(governor_.norm()));
        trace_.push_back(line);
        if (trace_.size() > kTraceClocks) trace_.pop_front();

        // Before the edge: the governor's decision and registers, the handshakes.
        if (!reset) {
            if ((top_->o_ce != 0) != fire)
                return fail(std::string("o_ce: expected ") + (fire ? "1" : "0") + ", actual " +
                            std::to_string(top_->o_ce) + "; " + where());
            if (static_cast<std::uint64_t>(top_->o_feed) != governor_.feed())
                return fail("o_feed (V): expected " + std::to_string(governor_.feed()) + ", actual " +
                            std::to_string(static_cast<std::uint64_t>(top_->o_feed)) + "; " + where());
            const std::int64_t rtl_budget = sign_extend(static_cast<std::uint64_t>(top_->o_budget),
                                                        GovernorConfig{kAxes}.budget_width());
            if (rtl_budget != governor_.budget())
                return fail("o_budget (B): expected " + std::to_string(governor_.budget()) + ", actual " +
                            std::to_string(rtl_budget) + "; " + where());
            if (governor_.running()) {
                ++stats_.running_clocks;
                if (static_cast<std::int64_t>(top_->o_norm) != governor_.norm())
                    return fail("o_norm (c): expected " + std::to_string(governor_.norm()) + ", actual " +
                                std::to_string(static_cast<std::uint64_t>(top_->o_norm)) + "; " + where());
            }
            if ((top_->o_gv_ready != 0) != gv_ready)
                return fail(std::string("o_gv_ready: expected ") + (gv_ready ? "1" : "0"));
            if ((top_->o_ld_ready != 0) != model_.ld_ready(in))
                return fail(std::string("o_ld_ready: expected ") + (model_.ld_ready(in) ? "1" : "0"));
            if ((top_->o_busy != 0) != busy) return fail(std::string("o_busy: expected ") + (busy ? "1" : "0"));
            if (governor_.budget() == GovernorConfig{kAxes}.budget_cap()) ++stats_.saturations;
        }
        const bool gv_accept = word && word->to_governor && top_->o_gv_ready && !reset;
        const bool ld_accept = word && !word->to_governor && top_->o_ld_ready && !reset;
        if (ld_accept && word->job) model_.push_job(word->job);

        // The edge.
        top_->i_clk = 1;
        top_->eval();
        const Expected& exp = model_.edge(in);
        if (reset) {
            governor_ = Governor(GovernorConfig{kAxes});
            sending_.clear();
        } else {
            governor_.clock(busy, model_.events().activated, x);
            if (gv_accept && word->last) governor_.push_profile(*word->profile);
        }
        if (fire) ++stats_.fires;
        if (!reset && (gv_accept || ld_accept)) sending_.pop_front();
        if (model_.events().last_iteration && !model_.busy() && !sending_.empty()) ++stats_.underruns;

        // After the edge: the core's registered outputs.
        DutOutputs out;
        out.tick = top_->o_tick;
        out.step = top_->o_step;
        out.dir = top_->o_dir;
        out.tag = top_->o_tag;
        out.seg_last = top_->o_seg_last;
        out.fault = top_->o_fault;
        out.fault_code = top_->o_fault_code;
        out.ld_errors = top_->o_ld_errors;
        int steps = 0;
        const std::string diff = check_after_edge(kAxes, exp, out, &steps);
        if (!diff.empty()) return fail(diff + "; " + where());
        if ((top_->o_gv_fault != 0) != governor_.fault())
            return fail(std::string("o_gv_fault: expected ") + (governor_.fault() ? "1" : "0"));
        if (exp.tick) {
            ++stats_.iterations;
            stats_.steps += static_cast<std::uint64_t>(steps);
            if (exp.seg_last) ++stats_.segments;
        }
        top_->i_clk = 0;
        top_->eval();
        ++stats_.clocks;
        return true;
    }

    static std::int64_t sign_extend(std::uint64_t value, int bits) {
        const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
        value &= (sign << 1) - 1;
        return static_cast<std::int64_t>(value ^ sign) - static_cast<std::int64_t>(sign);
    }

    BenchOptions options_;
    std::mt19937_64 rng_;
    std::unique_ptr<VerilatedContext> context_;
    std::unique_ptr<Top> top_;
    InterfaceModel model_;
    Governor governor_;
    std::deque<Word> sending_;
    std::deque<std::string> trace_;
    BenchStats stats_;
    std::string failure_;
    int reset_left_ = 0;
};

// Random profiles: cruise and exit feeds from 2^-7 to 2 BLU per clock (above one iteration per
// clock too: the budget saturates), accelerations from 2^-16 to 2^-4 BLU per clock^2, the
// deceleration at any iteration of the segment (or never). Slower feeds only take more clocks
// of the same arithmetic (the model's own tests cover them).
SegmentProfile random_profile(std::mt19937_64& rng, int m, int axes) {
    const GovernorConfig config{axes};
    const double unit = config.gain() * std::ldexp(1.0, DECAS_GOV_NORM_FRAC_BITS + DECAS_GOV_BUDGET_SHIFT);
    const double vmax = std::ldexp(1.0, config.feed_width()) - 1;
    auto feed = [&](double lo_log2, double hi_log2) {
        const double v = std::exp2(std::uniform_real_distribution<double>(lo_log2, hi_log2)(rng)) * unit;
        return static_cast<std::uint64_t>(std::min(v, vmax));
    };
    SegmentProfile p;
    p.cruise = feed(-7, 1);
    p.exit = feed(-7, 1);
    p.accel = std::max<std::uint64_t>(1, feed(-16, -4));
    p.decel_iteration = std::uniform_int_distribution<std::uint32_t>(0, (1U << m))(rng);
    return p;
}

template <class Core>
std::deque<GovernedJob> random_jobs(std::uint64_t seed, int count, int m_min) {
    std::mt19937_64 rng(seed);
    SegmentOptions options;
    options.kind = SegmentKind::Random;
    options.m_cap = std::min(Core::kMMax, 7);
    const CoreParams core_params = Core::params();
    const CoreConfig config = to_config(core_params);
    std::deque<GovernedJob> jobs;
    for (int i = 0; i < count; ++i) {
        SegmentSpec spec = random_segment(rng, core_params, options);
        spec.m = std::max(spec.m, m_min);
        auto job = std::make_shared<Job>();
        job->spec = spec;
        job->index = static_cast<std::uint64_t>(i);
        job->tag = static_cast<std::uint32_t>(i) & kTagMask;
        job->image = make_load_image(spec.segment, spec.m, job->tag, config);
        job->rtl_header = job->image[0];
        jobs.push_back(GovernedJob{job, random_profile(rng, spec.m, Core::kAxes)});
    }
    return jobs;
}

template <class Core>
class GovernedCoreTest : public ::testing::Test {};
using GovernedCores = ::testing::Types<CoreD3A3, CoreD5A2, CoreD7A3>;
class CoreNames {
public:
    template <class Core>
    static std::string GetName(int) {
        return "d" + std::to_string(Core::kDegree) + "_a" + std::to_string(Core::kAxes) + "_m" + std::to_string(Core::kMMax);
    }
};
TYPED_TEST_SUITE(GovernedCoreTest, GovernedCores, CoreNames);

TYPED_TEST(GovernedCoreTest, RandomSegmentsAndProfilesMatchEveryClock) {
    BenchOptions options;
    options.valid_probability = 0.9;
    GovernedBench<TypeParam> bench(options, 1);
    const bool ok = bench.run(random_jobs<TypeParam>(20261215, 60, 5), 20'000'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_GT(bench.stats().iterations, 0U);
    EXPECT_GT(bench.stats().running_clocks, 0U);
}

TYPED_TEST(GovernedCoreTest, ResetsAndLoadGapsMatchEveryClock) {
    BenchOptions options;
    options.valid_probability = 0.3;
    options.reset_probability = 0.0005;
    GovernedBench<TypeParam> bench(options, 2);
    const bool ok = bench.run(random_jobs<TypeParam>(7, 40, 5), 20'000'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_GT(bench.stats().iterations, 0U);
}

TYPED_TEST(GovernedCoreTest, AnImageWithoutAProfileIsAGovernorFault) {
    BenchOptions options;
    options.send_profiles = false;
    GovernedBench<TypeParam> bench(options, 3);
    const bool ok = bench.run(random_jobs<TypeParam>(11, 2, 5), 200'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_TRUE(bench.governor().fault());
    EXPECT_EQ(bench.stats().fires, 0U);
    EXPECT_GT(bench.stats().clocks, 0U);
}

}  // namespace
}  // namespace decas::tb
