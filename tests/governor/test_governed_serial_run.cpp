// test_governed_serial_run.cpp -- run_governed on the serial datapath (docs/governor.md 3.2):
// the bulk-skipping run against card::GovernedCoreModel (Datapath::Serial, the model the
// lockstep.governed_serial bench compares with the RTL every clock) driven through its load
// ports, step for step and clock for clock; and the host's serial cap keeping the planned time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include "decas/card/core_model.hpp"
#include "decas/governor/governor.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/plan.hpp"
#include "governed_paths.hpp"

namespace decas::governor {
namespace {

using test::bezier;
using test::make_path;

// Corners, a reversal, a point segment, a rapid move; 1, 3 and 6 axes, degrees 1 to 4.
std::vector<Path> serial_test_paths() {
    return test::corner_paths(make_path({"x", "y"}, {bezier({{0, 0}, {300, 0}, {2000, 3000}, {6000, 3000}})}), 11);
}

// The smallest serial core (M_MAX 20) that holds the path, on `axes` axes.
CoreConfig serial_core(const Path& path, int axes) {
    CoreConfig core;
    core.degree = 1;
    core.axes = axes;
    core.m_max = 20;
    for (const Segment& s : path.segments) core.degree = std::max(core.degree, s.degree());
    return core;
}

struct SerialRun {
    std::uint64_t clocks = 0;
    std::vector<std::uint64_t> iteration_clocks;
    std::vector<StepRecord> steps;  // segment left 0: the pin-level model knows only tags
};

// The reference: GovernedCoreModel fed every profile and image through its ports (one word
// per clock whenever a port is ready), clocked until the last iteration. Ticks are counted as
// run_governed counts them: 0 = the clock after the edge that activated the first image, a
// step at the clock whose edge registered it.
SerialRun reference_run(const Path& path, const std::vector<int>& ms, const GovernorPlan& plan, const CoreConfig& core) {
    card::GovernedCoreModel model(core, card::Datapath::Serial);
    std::vector<std::vector<std::uint32_t>> images, profiles;
    std::uint64_t iterations = 0;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        images.push_back(make_load_image(path.segments[i], ms[i], static_cast<std::uint32_t>(i), core));
        profiles.push_back(profile_words(plan.profiles[i]));
        iterations += std::uint64_t{1} << ms[i];
    }
    std::size_t image = 0, image_word = 0, profile = 0, profile_word = 0;
    SerialRun run;
    std::uint64_t activated = 0;
    bool started = false;
    const std::uint64_t limit = 200'000'000;
    for (std::uint64_t clock = 0; clock < limit && run.iteration_clocks.size() < iterations; ++clock) {
        card::GovernedCoreInput in;
        in.enable = true;
        // a segment's image after its profile (an idle core activates a complete image at once)
        if (image < images.size() && profile > image && model.ld_ready(in)) {
            in.ld_valid = true;
            in.ld_data = images[image][image_word];
            in.ld_last = image_word + 1 == images[image].size();
        }
        if (profile < profiles.size() && model.gv_ready(in)) {
            in.gv_valid = true;
            in.gv_data = profiles[profile][profile_word];
            in.gv_last = profile_word + 1 == profiles[profile].size();
        }
        model.clock(in);
        if (in.ld_valid && ++image_word == images[image].size()) image_word = 0, ++image;
        if (in.gv_valid && ++profile_word == profiles[profile].size()) profile_word = 0, ++profile;
        if (!started && model.busy()) {
            started = true;
            activated = clock;
        }
        const card::GovernedCoreOutputs& out = model.outputs();
        if (out.fault || model.governor_fault()) {
            ADD_FAILURE() << "clock " << clock << ": core fault " << out.fault_code << ", governor fault "
                          << model.governor_fault_code();
            break;
        }
        if (!out.tick) continue;
        const std::uint64_t tick = clock - activated - 1;
        run.iteration_clocks.push_back(tick);
        StepVector step{};
        bool any = false;
        for (int a = 0; a < path.axis_count(); ++a) {
            if ((out.step >> a) & 1U) {
                step[static_cast<std::size_t>(a)] = ((out.dir >> a) & 1U) ? -1 : 1;
                any = true;
            }
        }
        if (any) run.steps.push_back(StepRecord{tick, 0, step});
        run.clocks = clock - activated;
    }
    return run;
}

TEST(GovernedSerialRun, BulkSkipEqualsTheGovernedCoreModelClockByClock) {
    int compared = 0;
    for (const Path& path : serial_test_paths()) {
        for (const double feed : {300.0, 30000.0}) {  // below the serial cap, and capped
            const int axes = path.axis_count() == 2 ? 3 : path.axis_count();  // also a path below the core's axes
            const CoreConfig core = serial_core(path, axes);
            const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
            FeedRequest req;
            req.feed = feed;
            req.accel = 30000;
            req.clock_hz = 2e5;
            req.rapid_feed = 2 * feed;
            req.clocks_per_iteration = core.serial_clocks_per_iteration();
            GovernorConfig config;
            config.axes = axes;
            const GovernorPlan plan = plan_governor(path, ms, config, req);
            GovernedRunOptions options;
            options.trace_iterations = true;
            options.serial_core = &core;
            const GovernedRun fast = run_governed(path, ms, plan, options);
            const SerialRun reference = reference_run(path, ms, plan, core);

            ASSERT_FALSE(fast.iteration_clocks.empty());
            EXPECT_EQ(fast.clocks, reference.clocks);
            EXPECT_EQ(fast.iteration_clocks, reference.iteration_clocks);
            ASSERT_EQ(fast.run.steps.size(), reference.steps.size());
            for (std::size_t i = 0; i < fast.run.steps.size(); ++i) {
                ASSERT_EQ(fast.run.steps[i].tick, reference.steps[i].tick) << "step " << i;
                ASSERT_EQ(fast.run.steps[i].step, reference.steps[i].step) << "step " << i;
            }
            // One iteration per P_s clocks at most: the serial core is not ready before.
            for (std::size_t i = 1; i < fast.iteration_clocks.size(); ++i) {
                ASSERT_GE(fast.iteration_clocks[i] - fast.iteration_clocks[i - 1],
                          static_cast<std::uint64_t>(core.serial_clocks_per_iteration()))
                    << "iteration " << i;
            }
            compared += static_cast<int>(fast.iteration_clocks.size());
            std::printf("%d axes, DEGREE %d, P_s %d, feed %g: %s %llu clocks, %zu iterations, %zu steps\n",
                        path.axis_count(), core.degree, core.serial_clocks_per_iteration(), feed,
                        HasFailure() ? "MISMATCH (see above) over" : "matched",
                        static_cast<unsigned long long>(fast.clocks), fast.iteration_clocks.size(), fast.run.steps.size());
        }
    }
    EXPECT_GT(compared, 10000);
}

TEST(GovernedSerialRun, TheSerialCapKeepsThePlannedTime) {
    // At a feed that needs more than one iteration per P_s clocks, the host's serial cap
    // (clocks_per_iteration = P_s) makes the plan one the serial core keeps; planned for the
    // parallel core the same run falls behind.
    const Path path = make_path({"x", "y"}, {bezier({{0, 0}, {2000, 0}, {4000, 3000}, {6000, 3000}})});
    const CoreConfig core = serial_core(path, 3);
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    GovernorConfig config;
    config.axes = 3;
    GovernedRunOptions options;
    options.serial_core = &core;
    double ratio[2] = {0, 0};
    for (int capped = 0; capped < 2; ++capped) {
        FeedRequest req;
        req.feed = 60000;
        req.accel = 1e6;
        req.clock_hz = 1e6;
        req.clocks_per_iteration = capped ? core.serial_clocks_per_iteration() : 1;
        const GovernorPlan plan = plan_governor(path, ms, config, req);
        const GovernedRun run = run_governed(path, ms, plan, options);
        ratio[capped] = static_cast<double>(run.clocks) / req.clock_hz / plan.plan.ideal_time;
        std::printf("planned for %d clocks per iteration: %llu clocks, %.4f of the planned time\n",
                    req.clocks_per_iteration, static_cast<unsigned long long>(run.clocks), ratio[capped]);
    }
    EXPECT_NEAR(ratio[1], 1.0, 0.02);
    EXPECT_GT(ratio[0], 1.1);
}

TEST(GovernedSerialRun, RefusesACoreThatDoesNotHoldThePath) {
    const Path path = make_path({"x", "y"}, {bezier({{0, 0}, {200, 0}, {400, 300}, {600, 300}})});
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    GovernorConfig config;
    config.axes = 2;
    FeedRequest req;
    req.feed = 100;
    req.accel = 1000;
    req.clock_hz = 1e5;
    const GovernorPlan plan = plan_governor(path, ms, config, req);
    CoreConfig quadratic;
    quadratic.degree = 2;
    quadratic.axes = 2;
    GovernedRunOptions options;
    options.serial_core = &quadratic;
    EXPECT_THROW(run_governed(path, ms, plan, options), std::invalid_argument);
    CoreConfig three_axes = quadratic;
    three_axes.degree = 3;
    three_axes.axes = 3;
    options.serial_core = &three_axes;
    EXPECT_THROW(run_governed(path, ms, plan, options), std::invalid_argument);
    CoreConfig cubic = three_axes;
    cubic.axes = 2;
    options.serial_core = &cubic;
    options.bulk_skip = false;
    EXPECT_THROW(run_governed(path, ms, plan, options), std::invalid_argument);
    options.bulk_skip = true;
    EXPECT_FALSE(run_governed(path, ms, plan, options).run.steps.empty());
}

}  // namespace
}  // namespace decas::governor
