// test_governed_backend.cpp -- decas::verilator_backend::run_governed (a feed run on a
// verilated governed core, loaded back to back) against decas::governor::run_governed (the
// model), in process: the same steps at the same clocks, the same segment timings.
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "decas/governor/governor.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/sim/governed.hpp"
#include "decas/sim/verilator_backend.hpp"
#include "test_util.hpp"

namespace decas::tb {
namespace {

struct Compared {
    std::uint64_t clocks = 0, steps = 0;
};

Compared expect_same_governed(const Path& path, const governor::FeedRequest& request, const std::string& what) {
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    const governor::GovernorPlan plan = governor::plan_governor(path, ms, governor::GovernorConfig{path.axis_count()}, request);
    const governor::GovernedRun model = governor::run_governed(path, ms, plan);
    const governor::GovernedRun rtl = verilator_backend::run_governed(path, ms, plan);
    EXPECT_EQ(rtl.clocks, model.clocks) << what;
    EXPECT_EQ(rtl.run.total_iterations, model.run.total_iterations) << what;
    EXPECT_EQ(rtl.run.segments.size(), model.run.segments.size()) << what;
    for (std::size_t i = 0; i < model.run.segments.size() && i < rtl.run.segments.size(); ++i) {
        EXPECT_EQ(rtl.run.segments[i].first_tick, model.run.segments[i].first_tick) << what << " segment " << i;
        EXPECT_EQ(rtl.run.segments[i].iterations, model.run.segments[i].iterations) << what << " segment " << i;
        EXPECT_EQ(rtl.run.segments[i].m, model.run.segments[i].m) << what << " segment " << i;
    }
    EXPECT_EQ(rtl.run.steps.size(), model.run.steps.size()) << what;
    for (std::size_t i = 0; i < model.run.steps.size() && i < rtl.run.steps.size(); ++i) {
        if (rtl.run.steps[i] == model.run.steps[i]) continue;
        ADD_FAILURE() << what << ": step record " << i << ": model clock " << model.run.steps[i].tick << " segment "
                      << model.run.steps[i].segment << ", verilated clock " << rtl.run.steps[i].tick << " segment "
                      << rtl.run.steps[i].segment;
        break;
    }
    return Compared{model.clocks, model.run.steps.size()};
}

TEST(GovernedBackend, RandomPathsEqualTheModel) {
    std::mt19937_64 rng(20261215);
    Compared total;
    Compared fractional;
    for (const sim::GovernedCoreInfo& core : sim::governed_cores()) {
        // Whole-BLU points, and on a core with FRAC_BITS > 0 points with that many fraction bits.
        for (int fraction_bits : {0, core.params.frac_bits}) {
            for (int degree = 1; degree <= core.params.degree; degree += 2) {
                const Path path =
                    test::random_path(rng, degree, core.params.axes, 5, Mode::Exact, 9, 20, degree, fraction_bits);
                governor::FeedRequest request;
                request.clock_hz = 1e6;  // short runs: 0.1 BLU per clock at the feed
                request.feed = 1e5;
                request.accel = 1e8;
                const Compared c = expect_same_governed(path, request, core.name + " degree " + std::to_string(degree) +
                                                                          " F " + std::to_string(fraction_bits));
                Compared& sum = fraction_bits > 0 ? fractional : total;
                sum.clocks += c.clocks;
                sum.steps += c.steps;
            }
            if (core.params.frac_bits == 0) break;  // {0, 0}: once
        }
    }
    std::printf("governed backend: matched %llu clocks, %llu step records (F = 0) and %llu clocks, %llu step records "
                "(fractional points) against the model\n",
                static_cast<unsigned long long>(total.clocks), static_cast<unsigned long long>(total.steps),
                static_cast<unsigned long long>(fractional.clocks), static_cast<unsigned long long>(fractional.steps));
    EXPECT_GT(total.steps, 0U);
    for (const sim::GovernedCoreInfo& core : sim::governed_cores()) {
        if (core.params.frac_bits > 0) {
            EXPECT_GT(fractional.steps, 0U) << "no fractional path on " << core.name;
        }
    }
}

TEST(GovernedBackend, APathWithoutAGovernedCoreOfItsAxesIsAnInputError) {
    std::mt19937_64 rng(5);
    const Path path = test::random_path(rng, 2, 1, 2, Mode::Exact, 6, 20, 2);  // one axis
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    governor::FeedRequest request;
    request.feed = 1000;
    request.accel = 1e5;
    const auto plan = governor::plan_governor(path, ms, governor::GovernorConfig{1}, request);
    try {
        verilator_backend::run_governed(path, ms, plan);
        FAIL() << "a one-axis path ran";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("no verilated governed core has 1 axes"), std::string::npos) << message;
        EXPECT_NE(message.find("available: (DEGREE, AXES, M_MAX, FRAC_BITS) = "), std::string::npos) << message;
    }
}

}  // namespace
}  // namespace decas::tb
