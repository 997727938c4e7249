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

#include "decas/governor/governor.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/sim/governed.hpp"
#include "governed_jobs.hpp"
#include "lockstep.hpp"

namespace decas::tb {
namespace {

using governor::Governor;
using governor::GovernorConfig;
using governor::SegmentProfile;

constexpr std::size_t kTraceClocks = 24;  // clocks kept for the message of a mismatch


struct BenchOptions {
    double valid_probability = 1.0;  // a word is offered at a clock
    double reset_probability = 0.0;  // a reset of 1..3 clocks starts at a clock
    bool send_profiles = true;       // false: the core runs without profiles (a governor fault)
    double hold_probability = 0.0;   // i_enable goes low for 1..64 clocks at a clock
    double feed_hold_probability = 0.0;  // i_feed_hold toggles at a clock
};

struct BenchStats {
    std::uint64_t clocks = 0, fires = 0, iterations = 0, steps = 0, segments = 0, resets = 0;
    std::uint64_t running_clocks = 0;  // clocks with the governor running (norm compared)
    std::uint64_t underruns = 0;       // the core went idle with segments still to come
    std::uint64_t saturations = 0;     // clocks with the budget at its cap
    std::uint64_t holds = 0;           // runs of i_enable low
    std::uint64_t feed_holds = 0;      // runs of i_feed_hold high
    std::uint64_t held_stops = 0;      // clocks in a feed hold with V = 0 while busy (stopped mid-path)
    std::string summary() const {
        return "matched " + std::to_string(clocks) + " clocks, " + std::to_string(iterations) + " iterations, " +
               std::to_string(steps) + " steps (" + std::to_string(fires) + " fires, " + std::to_string(segments) +
               " segments, " + std::to_string(running_clocks) + " running clocks, " + std::to_string(underruns) +
               " underruns, " + std::to_string(saturations) + " saturated clocks, " + std::to_string(holds) +
               " holds, " + std::to_string(feed_holds) + " feed holds, " +
               std::to_string(held_stops) + " stopped clocks, " + std::to_string(resets) + " resets)";
    }
};

class GovernedBench {
public:
    GovernedBench(sim::GovernedDut& dut, const BenchOptions& options, std::uint64_t seed)
        : dut_(dut), kAxes(dut.params().axes), options_(options), rng_(seed), model_(dut.params()),
          governor_(GovernorConfig{kAxes}) {}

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
        std::printf("[%s] %s\n", dut_.name().c_str(), stats_.summary().c_str());
        if (stats_.clocks >= max_clocks) return fail("the run did not finish in " + std::to_string(max_clocks) + " clocks");
        if (options_.reset_probability == 0 && !governor_.fault() && stats_.segments < total)
            return fail(std::to_string(total - stats_.segments) + " segments did not run");
        return true;
    }

    const BenchStats& stats() const { return stats_; }
    const std::string& failure() const { return failure_; }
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
        sim::GovernedInputs gin;
        gin.reset = reset;
        gin.ld_valid = word && !word->to_governor;
        gin.ld_data = gin.ld_valid ? word->data : 0;
        gin.ld_last = gin.ld_valid && word->last;
        gin.gv_valid = word && word->to_governor;
        gin.gv_data = gin.gv_valid ? word->data : 0;
        gin.gv_last = gin.gv_valid && word->last;
        // i_enable low (a hold) and the core's registered o_fault both hold the governor.
        if (enable_low_left_ > 0) {
            --enable_low_left_;
        } else if (std::bernoulli_distribution(options_.hold_probability)(rng_)) {
            enable_low_left_ = std::uniform_int_distribution<int>(1, 64)(rng_);
            ++stats_.holds;
        }
        gin.enable = enable_low_left_ == 0;
        if (std::bernoulli_distribution(options_.feed_hold_probability)(rng_)) {
            feed_hold_ = !feed_hold_;
            if (feed_hold_) ++stats_.feed_holds;
        }
        gin.feed_hold = feed_hold_;
        dut_.set_inputs(gin);
        dut_.eval();
        const sim::GovernedOutputs before = dut_.outputs();
        in.ld_valid = gin.ld_valid;
        in.ld_data = gin.ld_data;
        in.ld_last = gin.ld_last;

        // The model governor's view of the core before the edge.
        const bool busy = model_.busy();
        std::vector<std::int64_t> x(static_cast<std::size_t>(kAxes), 0);
        if (const Cascade* c = model_.d1_cascade()) {
            for (int a = 0; a < kAxes && a < c->axes(); ++a) {
                // binary point s = DEGREE m + FRAC_BITS (the model cascade runs at the core's F)
                x[static_cast<std::size_t>(a)] = governor::normalize_d1(
                    c->exact_register(a, 1), dut_.params().degree * c->m() + dut_.params().frac_bits);
            }
        }
        const bool hold = !gin.enable || model_.faulted();
        const bool fire = !reset && governor_.fire(busy, hold);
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
            if (before.ce != fire)
                return fail(std::string("o_ce: expected ") + (fire ? "1" : "0") + ", actual " +
                            (before.ce ? "1" : "0") + "; " + where());
            if (before.feed != governor_.feed())
                return fail("o_feed (V): expected " + std::to_string(governor_.feed()) + ", actual " +
                            std::to_string(before.feed) + "; " + where());
            const std::int64_t rtl_budget = sign_extend(before.budget, GovernorConfig{kAxes}.budget_width());
            if (rtl_budget != governor_.budget())
                return fail("o_budget (B): expected " + std::to_string(governor_.budget()) + ", actual " +
                            std::to_string(rtl_budget) + "; " + where());
            if (governor_.control().running(busy)) {
                ++stats_.running_clocks;
                if (static_cast<std::int64_t>(before.norm) != governor_.norm())
                    return fail("o_norm (c): expected " + std::to_string(governor_.norm()) + ", actual " +
                                std::to_string(before.norm) + "; " + where());
            }
            if (before.gv_ready != gv_ready) return fail(std::string("o_gv_ready: expected ") + (gv_ready ? "1" : "0"));
            const std::string handshake = check_before_edge(model_, in, before.core);
            if (!handshake.empty()) return fail(handshake + "; " + where());
            if (governor_.budget() == GovernorConfig{kAxes}.budget_cap()) ++stats_.saturations;
        }
        const bool gv_accept = word && word->to_governor && before.gv_ready && !reset;
        const bool ld_accept = word && !word->to_governor && before.core.ld_ready && !reset;
        if (ld_accept && word->job) model_.push_job(word->job);

        // The edge.
        dut_.tick();
        const Expected& exp = model_.edge(in);
        if (reset) {
            governor_ = Governor(GovernorConfig{kAxes});
            sending_.clear();
        } else {
            if (feed_hold_ && busy && governor_.feed() == 0) ++stats_.held_stops;
            governor_.clock(busy, model_.events().activated, x, hold, feed_hold_);
            if (gv_accept && word->last) governor_.push_profile(*word->profile);
        }
        if (fire) ++stats_.fires;
        if (!reset && (gv_accept || ld_accept)) sending_.pop_front();
        if (model_.events().last_iteration && !model_.busy() && !sending_.empty()) ++stats_.underruns;

        // After the edge: the core's registered outputs.
        const sim::GovernedOutputs after = dut_.outputs();
        int steps = 0;
        const std::string diff = check_after_edge(kAxes, exp, after.core, &steps);
        if (!diff.empty()) return fail(diff + "; " + where());
        if (after.gv_fault != governor_.fault())
            return fail(std::string("o_gv_fault: expected ") + (governor_.fault() ? "1" : "0"));
        if (exp.tick) {
            ++stats_.iterations;
            stats_.steps += static_cast<std::uint64_t>(steps);
            if (exp.seg_last) ++stats_.segments;
        }
        ++stats_.clocks;
        return true;
    }

    static std::int64_t sign_extend(std::uint64_t value, int bits) {
        const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
        value &= (sign << 1) - 1;
        return static_cast<std::int64_t>(value ^ sign) - static_cast<std::int64_t>(sign);
    }

    sim::GovernedDut& dut_;
    const int kAxes;
    BenchOptions options_;
    std::mt19937_64 rng_;
    InterfaceModel model_;
    Governor governor_;
    std::deque<Word> sending_;
    std::deque<std::string> trace_;
    BenchStats stats_;
    std::string failure_;
    int reset_left_ = 0;
    int enable_low_left_ = 0;
    bool feed_hold_ = false;
};

class GovernedCoreTest : public ::testing::TestWithParam<const sim::GovernedCoreInfo*> {
protected:
    std::unique_ptr<sim::GovernedDut> make() const { return GetParam()->make(); }
    CoreParams params() const { return GetParam()->params; }
};

TEST_P(GovernedCoreTest, RandomSegmentsAndProfilesMatchEveryClock) {
    BenchOptions options;
    options.valid_probability = 0.9;
    auto dut = make();
    GovernedBench bench(*dut, options, 1);
    const bool ok = bench.run(random_jobs(params(), 20261215, 400, 5), 50'000'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_GT(bench.stats().iterations, 0U);
    EXPECT_GT(bench.stats().running_clocks, 0U);
}

TEST_P(GovernedCoreTest, ResetsHoldsAndLoadGapsMatchEveryClock) {
    BenchOptions options;
    options.valid_probability = 0.3;
    options.reset_probability = 0.0005;
    options.hold_probability = 0.002;
    auto dut = make();
    GovernedBench bench(*dut, options, 2);
    const bool ok = bench.run(random_jobs(params(), 7, 200, 5), 50'000'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_GT(bench.stats().iterations, 0U);
}

// The card's feed hold (i_feed_hold): the target feed is 0, so V ramps down at the profile's a
// and the governor stops mid-segment; released, it ramps up again. Compared every clock.
TEST_P(GovernedCoreTest, FeedHoldsRampDownStopAndResumeMatchEveryClock) {
    BenchOptions options;
    options.valid_probability = 0.9;
    options.feed_hold_probability = 0.0004;
    auto dut = make();
    GovernedBench bench(*dut, options, 4);
    const bool ok = bench.run(random_jobs(params(), 29, 100, 5), 50'000'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_GT(bench.stats().iterations, 0U);
    EXPECT_GT(bench.stats().feed_holds, 0U);
    EXPECT_GT(bench.stats().held_stops, 0U);  // some hold reached V = 0 with the segment unfinished
}

TEST_P(GovernedCoreTest, AnImageWithoutAProfileIsAGovernorFault) {
    BenchOptions options;
    options.send_profiles = false;
    auto dut = make();
    GovernedBench bench(*dut, options, 3);
    const bool ok = bench.run(random_jobs(params(), 11, 2, 5), 200'000);
    EXPECT_TRUE(ok) << bench.failure();
    EXPECT_TRUE(bench.governor().fault());
    EXPECT_EQ(bench.stats().fires, 0U);
    EXPECT_GT(bench.stats().clocks, 0U);
}

std::vector<const sim::GovernedCoreInfo*> all_governed_cores() {
    std::vector<const sim::GovernedCoreInfo*> cores;
    for (const auto& info : sim::governed_cores()) cores.push_back(&info);
    return cores;
}
INSTANTIATE_TEST_SUITE_P(Governed, GovernedCoreTest, ::testing::ValuesIn(all_governed_cores()),
                         [](const ::testing::TestParamInfo<const sim::GovernedCoreInfo*>& info) { return info.param->name; });

// An empty registry would make the suite above vacuous: every set of DECAS_GOVERNED_SETS is in it.
TEST(GovernedCores, EveryConfiguredSetIsVerilated) {
    EXPECT_GE(sim::governed_cores().size(), 1U);
    EXPECT_EQ(sim::governed_cores().size(), static_cast<std::size_t>(DECAS_GOVERNED_SET_COUNT));
}

}  // namespace
}  // namespace decas::tb
