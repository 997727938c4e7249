// test_governed_serial.cpp -- the feed governor driving the serial datapath
// (rtl/decas_governed_core.v with DATAPATH = DECAS_DATAPATH_SERIAL: decas_serial_core with its
// D_1 copy and rtl/decas_governor.v, docs/governor.md 3.2), verilated for one set, in lockstep
// with decas::card::GovernedCoreModel (Datapath::Serial) at every clock. Before every edge:
// o_ce (the governor fires only while the core is ready), the ready signals, o_busy, o_pending,
// the feed o_feed, the budget o_budget, the norm o_norm (while running: it samples the core's
// D_1 copy, rewritten chunk by chunk during an iteration) and the governor's fault and error
// count; after every edge: o_tick, o_step, o_dir, o_tag, o_seg_last and the core's fault and
// error count. A mismatch names the clock, the segment, the axis, expected and actual, and keeps
// the VCD trace. Each run prints "matched N clocks, M iterations, K steps" and fails on zero.
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Vdecas_governed_core.h"
#include "decas/card/core_model.hpp"
#include "decas/governor/governor.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/test/verilated_harness.hpp"
#include "governed_jobs.hpp"
#include "lockstep.hpp"

namespace decas::tb {
namespace {

using card::GovernedCoreInput;

constexpr int kDegree = DECAS_GOVERNED_SERIAL_DEGREE;
constexpr int kAxes = DECAS_GOVERNED_SERIAL_AXES;
constexpr int kMMax = DECAS_GOVERNED_SERIAL_M_MAX;

struct Options {
    std::uint64_t seed = 1;
    double valid_share = 0.9;         // a load word is offered at a clock
    double reset_probability = 0.0;   // a reset of 1..3 clocks starts at a clock
    double hold_probability = 0.0;    // i_enable goes low for 1..64 clocks at a clock
    double feed_hold_probability = 0.0;  // i_feed_hold toggles at a clock
    bool send_profiles = true;
    bool trace = true;                // a VCD of the run (kept if it fails)
    std::uint64_t max_clocks = 20'000'000;
};

struct Figures {
    std::uint64_t clocks = 0, fires = 0, iterations = 0, steps = 0, running_clocks = 0, not_ready_wants = 0;
    std::uint64_t resets = 0, feed_holds = 0;
    std::uint64_t first_tick = 0, last_tick = 0;  // clocks of the first and the last o_tick
    std::string summary() const {
        return "matched " + std::to_string(clocks) + " clocks, " + std::to_string(iterations) + " iterations, " +
               std::to_string(steps) + " steps (" + std::to_string(fires) + " fires, " + std::to_string(running_clocks) +
               " running clocks, " + std::to_string(not_ready_wants) + " clocks the budget covered an iteration the core was not ready for, " +
               std::to_string(resets) + " resets, " + std::to_string(feed_holds) + " feed holds)";
    }
};

// A word for one of the two load ports, with the segment it belongs to.
struct PortWord {
    std::uint32_t data = 0;
    bool last = false;
    std::uint64_t segment = 0;
};

class GovernedSerialBench {
public:
    explicit GovernedSerialBench(const Options& options)
        : options_(options), core_(to_config(CoreParams{kDegree, kAxes, kMMax, Mode::Exact, 0})),
          model_(core_, card::Datapath::Serial), rng_(options.seed),
          harness_(options.trace ? "governed_serial_" +
                                       std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".vcd"
                                 : std::string(),
                   "top", 99, /*rand_reset=*/2) {}

    // Sends every job (profile to the governor's port, image to the core's) and compares every
    // clock until the model has run everything. Returns false on a mismatch.
    bool run(std::deque<GovernedJob> jobs) {
        jobs_ = std::move(jobs);
        auto& rtl = harness_.rtl();
        rtl.i_clk = 0;
        GovernedCoreInput in;
        in.reset = true;
        for (int i = 0; i < 2; ++i) {
            if (!clock(in)) return false;
        }
        std::bernoulli_distribution valid(options_.valid_share), reset_draw(options_.reset_probability),
            hold_draw(options_.hold_probability), feed_hold_draw(options_.feed_hold_probability);
        int reset_left = 0, hold_left = 0;
        bool feed_hold = false;
        std::uint64_t quiet = 0;  // clocks with nothing left to send and the core idle
        while (figures_.clocks < options_.max_clocks) {
            if (reset_left == 0 && reset_draw(rng_)) {
                reset_left = std::uniform_int_distribution<int>(1, 3)(rng_);
                ++figures_.resets;
                image_words_.clear();
                profile_words_.clear();
            }
            if (hold_left == 0 && hold_draw(rng_)) hold_left = std::uniform_int_distribution<int>(1, 64)(rng_);
            if (feed_hold_draw(rng_)) {
                feed_hold = !feed_hold;
                if (feed_hold) ++figures_.feed_holds;
            }
            refill();
            in = GovernedCoreInput{};
            in.reset = reset_left > 0;
            in.enable = hold_left == 0;
            in.feed_hold = feed_hold;
            if (!image_words_.empty() && valid(rng_)) {
                in.ld_valid = true;
                in.ld_data = image_words_.front().data;
                in.ld_last = image_words_.front().last;
            }
            if (!profile_words_.empty() && valid(rng_)) {
                in.gv_valid = true;
                in.gv_data = profile_words_.front().data;
                in.gv_last = profile_words_.front().last;
            }
            const bool ld_taken = in.ld_valid && model_.ld_ready(in);
            const bool gv_taken = in.gv_valid && model_.gv_ready(in);
            if (!clock(in)) return false;
            if (ld_taken) image_words_.pop_front();
            if (gv_taken) profile_words_.pop_front();
            if (reset_left > 0) --reset_left;
            if (hold_left > 0) --hold_left;
            const bool all_sent = jobs_.empty() && image_words_.empty() && profile_words_.empty();
            quiet = all_sent && !model_.busy() && !model_.pending() ? quiet + 1 : 0;
            if (quiet > 64 || (all_sent && model_.outputs().fault)) break;
            if (model_.governor_fault() && all_sent) break;
        }
        if (!jobs_.empty() || !image_words_.empty()) return harness_.fail("the run did not end in " + std::to_string(options_.max_clocks) + " clocks");
        std::printf("governed serial (%d,%d) M_MAX %d, %d clocks per iteration: %s\n", kDegree, kAxes, kMMax,
                    core_.serial_clocks_per_iteration(), figures_.summary().c_str());
        return !harness_.failed();
    }

    const Figures& figures() const { return figures_; }
    const card::GovernedCoreModel& model() const { return model_; }

private:
    // Keeps one job's frames in the two port queues (the next job once both are sent).
    void refill() {
        if (!image_words_.empty() || !profile_words_.empty() || jobs_.empty()) return;
        const GovernedJob job = jobs_.front();
        jobs_.pop_front();
        const auto& image = job.job->image;
        for (std::size_t i = 0; i < image.size(); ++i) image_words_.push_back({image[i], i + 1 == image.size(), job.job->index});
        if (options_.send_profiles) {
            const auto words = governor::profile_words(job.profile);
            for (std::size_t i = 0; i < words.size(); ++i) profile_words_.push_back({words[i], i + 1 == words.size(), job.job->index});
        }
    }

    // One clock: the inputs, the comparisons before the edge, the edge, those after it.
    bool clock(const GovernedCoreInput& in) {
        auto& rtl = harness_.rtl();
        rtl.i_reset = in.reset;
        rtl.i_enable = in.enable;
        rtl.i_feed_hold = in.feed_hold;
        rtl.i_ld_valid = in.ld_valid;
        rtl.i_ld_data = in.ld_data;
        rtl.i_ld_last = in.ld_last;
        rtl.i_gv_valid = in.gv_valid;
        rtl.i_gv_data = in.gv_data;
        rtl.i_gv_last = in.gv_last;
        rtl.eval();
        decas::test::Where where{figures_.clocks};
        if (!image_words_.empty()) where.frame = static_cast<int>(image_words_.front().segment);
        const governor::GovernorConfig gc{kAxes};
        const std::uint64_t budget_mask = (std::uint64_t{1} << gc.budget_width()) - 1;
        const bool ce = model_.ce(in);
        const bool running = model_.governor().control().running(model_.busy()) && !in.reset;
        // In a reset clock the registers are not reset yet (random after power-up): nothing to compare.
        bool ok = in.reset || (harness_.compare(where, "o_ce", ce, rtl.o_ce) &&
                  harness_.compare(where, "o_ld_ready", model_.ld_ready(in), rtl.o_ld_ready) &&
                  harness_.compare(where, "o_gv_ready", model_.gv_ready(in), rtl.o_gv_ready) &&
                  harness_.compare(where, "o_busy", model_.busy(), rtl.o_busy) &&
                  harness_.compare(where, "o_pending", model_.pending(), rtl.o_pending) &&
                  harness_.compare(where, "o_feed", model_.feed(), rtl.o_feed) &&
                  harness_.compare(where, "o_budget", static_cast<std::uint64_t>(model_.governor().budget()) & budget_mask,
                                   rtl.o_budget) &&
                  harness_.compare(where, "o_gv_fault", model_.governor_fault(), rtl.o_gv_fault) &&
                  harness_.compare(where, "o_gv_fault_code", static_cast<std::uint64_t>(model_.governor_fault_code()),
                                   rtl.o_gv_fault_code) &&
                  harness_.compare(where, "o_gv_ld_errors", static_cast<std::uint64_t>(model_.governor_ld_errors()),
                                   rtl.o_gv_ld_errors));
        if (ok && running) {
            ok = harness_.compare(where, "o_norm", static_cast<std::uint64_t>(model_.governor().norm()), rtl.o_norm);
            ++figures_.running_clocks;
            // The budget covers an iteration but the core is still busy with the last one.
            if (!model_.iter_ready() && model_.governor().control().fire(true, model_.governor().norm())) ++figures_.not_ready_wants;
        }
        if (!ok) return false;
        if (ce) ++figures_.fires;
        harness_.edge();
        model_.clock(in);
        ++figures_.clocks;
        const card::GovernedCoreOutputs& out = model_.outputs();
        for (int a = 0; a < kAxes; ++a) {
            where.axis = a;
            if (!harness_.compare(where, "o_step", (out.step >> a) & 1U, (rtl.o_step >> a) & 1U) ||
                !harness_.compare(where, "o_dir", (out.dir >> a) & 1U, (rtl.o_dir >> a) & 1U))
                return false;
        }
        where.axis = -1;
        if (!(harness_.compare(where, "o_tick", out.tick, rtl.o_tick) && harness_.compare(where, "o_tag", out.tag, rtl.o_tag) &&
              harness_.compare(where, "o_seg_last", out.seg_last, rtl.o_seg_last) &&
              harness_.compare(where, "o_fault", out.fault, rtl.o_fault) &&
              harness_.compare(where, "o_fault_code", static_cast<std::uint64_t>(out.fault_code), rtl.o_fault_code) &&
              harness_.compare(where, "o_ld_errors", static_cast<std::uint64_t>(out.ld_errors), rtl.o_ld_errors)))
            return false;
        if (out.tick) {
            if (figures_.iterations == 0) figures_.first_tick = figures_.clocks;
            figures_.last_tick = figures_.clocks;
            ++figures_.iterations;
            figures_.steps += static_cast<std::uint64_t>(__builtin_popcount(out.step));
        }
        return true;
    }

    Options options_;
    CoreConfig core_;
    card::GovernedCoreModel model_;
    std::mt19937_64 rng_;
    decas::test::VerilatedHarness<Vdecas_governed_core> harness_;
    std::deque<GovernedJob> jobs_;
    std::deque<PortWord> image_words_, profile_words_;
    Figures figures_;
};

CoreParams params() { return CoreParams{kDegree, kAxes, kMMax, Mode::Exact, 0}; }

// Feeds from 2^-9 to 1 BLU per clock: from well below the serial core's rate (one iteration per
// serial_clocks_per_iteration() clocks) to far above it, where the budget saturates.
constexpr FeedRange kFeeds{-9, 0};

TEST(GovernedSerialCore, RandomSegmentsAndProfilesMatchEveryClock) {
    GovernedSerialBench bench(Options{});
    EXPECT_TRUE(bench.run(random_jobs(params(), 20261224, 120, 5, kFeeds)));
    EXPECT_GT(bench.figures().iterations, 0U);
    EXPECT_GT(bench.figures().running_clocks, 0U);
    // The governor waited for the core at least once (the case the ready signal exists for).
    EXPECT_GT(bench.figures().not_ready_wants, 0U);
}

TEST(GovernedSerialCore, ResetsHoldsFeedHoldsAndLoadGapsMatchEveryClock) {
    Options options;
    options.seed = 2;
    options.valid_share = 0.3;
    options.reset_probability = 0.0003;
    options.hold_probability = 0.002;
    options.feed_hold_probability = 0.0004;
    GovernedSerialBench bench(options);
    EXPECT_TRUE(bench.run(random_jobs(params(), 7, 80, 5, kFeeds)));
    EXPECT_GT(bench.figures().iterations, 0U);
    EXPECT_GT(bench.figures().resets, 0U);
    EXPECT_GT(bench.figures().feed_holds, 0U);
}

TEST(GovernedSerialCore, AnImageWithoutAProfileIsAGovernorFault) {
    Options options;
    options.send_profiles = false;
    options.max_clocks = 20'000;
    GovernedSerialBench bench(options);
    EXPECT_TRUE(bench.run(random_jobs(params(), 11, 2, 5, kFeeds)));
    EXPECT_TRUE(bench.model().governor_fault());
    EXPECT_EQ(bench.figures().fires, 0U);
    EXPECT_GT(bench.figures().clocks, 0U);
}

// A header with m above M_MAX: the core faults at the activation and the governor holds.
TEST(GovernedSerialCore, ABadHeaderFaultsTheCoreAndHoldsTheGovernor) {
    auto jobs = random_jobs(params(), 13, 3, 5, kFeeds);
    auto& image = jobs[1].job->image;
    image[0] = (image[0] & ~(((1U << DECAS_HDR_M_BITS) - 1) << DECAS_HDR_M_LSB)) |
               (static_cast<std::uint32_t>(kMMax + 1) << DECAS_HDR_M_LSB);
    GovernedSerialBench bench(Options{});
    EXPECT_TRUE(bench.run(jobs));
    EXPECT_TRUE(bench.model().outputs().fault);
    EXPECT_EQ(bench.model().outputs().fault_code, DECAS_FAULT_BAD_M);
    EXPECT_GT(bench.figures().iterations, 0U);  // the first segment ran
}

// The soak (not in CTest): DECAS_GOVERNED_SERIAL_SOAK_SEED and _SEGMENTS, no trace, with the
// gaps, holds, feed holds and resets of the case above, e.g. (one command line)
//   DECAS_GOVERNED_SERIAL_SOAK_SEED=5 DECAS_GOVERNED_SERIAL_SOAK_SEGMENTS=20000
//   build/tests/lockstep/decas_governed_serial_tests --gtest_also_run_disabled_tests --gtest_filter='*Soak*'
TEST(GovernedSerialCore, DISABLED_Soak) {
    const char* seed = std::getenv("DECAS_GOVERNED_SERIAL_SOAK_SEED");
    const char* segments = std::getenv("DECAS_GOVERNED_SERIAL_SOAK_SEGMENTS");
    Options options;
    options.seed = seed ? std::strtoull(seed, nullptr, 0) : 1;
    options.valid_share = 0.7;
    options.reset_probability = 0.00002;
    options.hold_probability = 0.001;
    options.feed_hold_probability = 0.0001;
    options.trace = false;
    options.max_clocks = ~std::uint64_t{0};
    GovernedSerialBench bench(options);
    EXPECT_TRUE(bench.run(random_jobs(params(), options.seed, segments ? std::atoi(segments) : 2000, 5, kFeeds)));
    EXPECT_GT(bench.figures().iterations, 0U);
}

// A planned path: the host caps every segment's feed at one iteration per
// serial_clocks_per_iteration() clocks (FeedRequest::clocks_per_iteration), so the governor
// keeps the plan on the serial core; capped at one iteration per clock instead, as for
// decas_core, the core cannot keep up and the path takes longer than planned.
struct PlannedRun {
    double clocks_over_plan = 0;  // (last tick - first tick) / (the plan's time in clocks)
    std::size_t caps = 0;         // segments the host capped
};

PlannedRun run_planned(int clocks_per_iteration) {
    // A cubic whose parametric speed goes from 20 to 1500 BLU per unit u, and a line of 2000 BLU.
    Path path;
    path.axes = {"x", "y"};
    Segment curve;
    curve.points = {{0, 0}, {7, 0}, {125, 190}, {620, 190}};
    Segment line;
    line.points = {{620, 190}, {-1300, -400}};
    path.segments = {curve, line};
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    const CoreConfig core = to_config(params());
    governor::FeedRequest request;
    request.clock_hz = 1e6;
    request.feed = 2e5;  // 0.2 BLU per clock: above what the serial core can iterate
    request.accel = 1e9;
    request.clocks_per_iteration = clocks_per_iteration;
    const governor::GovernorPlan plan = plan_governor(path, ms, governor::GovernorConfig{kAxes}, request);
    std::deque<GovernedJob> jobs;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        EXPECT_LE(ms[i], kMMax) << "segment " << i;
        auto job = std::make_shared<Job>();
        job->index = i;
        job->tag = static_cast<std::uint32_t>(i);
        job->image = make_load_image(path.segments[i], ms[i], job->tag, core);
        jobs.push_back(GovernedJob{job, plan.profiles[i]});
    }
    GovernedSerialBench bench(Options{});
    EXPECT_TRUE(bench.run(jobs));
    const double clocks = static_cast<double>(bench.figures().last_tick - bench.figures().first_tick);
    PlannedRun result{clocks / (plan.plan.ideal_time * request.clock_hz), plan.caps.size()};
    std::printf("clocks_per_iteration %d: %zu segments capped, the run took %.4f of the plan's time\n",
                clocks_per_iteration, result.caps, result.clocks_over_plan);
    return result;
}

TEST(GovernedSerialCore, APlannedPathKeepsItsPlannedTimeWhenCappedForTheSerialRate) {
    const PlannedRun serial_cap = run_planned(to_config(params()).serial_clocks_per_iteration());
    EXPECT_GT(serial_cap.caps, 0U);
    EXPECT_NEAR(serial_cap.clocks_over_plan, 1.0, 0.02);
    const PlannedRun clock_cap = run_planned(1);
    EXPECT_GT(clock_cap.clocks_over_plan, 1.1);  // the line needs 12 clocks per iteration, planned at 5
}

}  // namespace
}  // namespace decas::tb
