// Whole-path runs: the bound on step records the command checks before a run, and a run with a
// given m plan.
#include <random>

#include <gtest/gtest.h>

#include "decas/kernel/path.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "test_support.hpp"

namespace decas {
namespace {

Path one_segment_path(const Segment& segment) {
    Path path;
    for (int a = 0; a < static_cast<int>(segment.points.front().size()); ++a) path.axes.push_back(std::string(1, static_cast<char>('A' + a)));
    path.segments.push_back(segment);
    return path;
}

std::uint64_t bound_of(const Path& path, Mode mode, int m = 0) {
    return step_record_bound(path, mode, segment_timings(path, plan_path(path, mode, m)));
}

TEST(StepRecordBound, HoldsForRandomSegmentsInBothModes) {
    std::mt19937_64 rng(20261214);
    for (int trial = 0; trial < 300; ++trial) {
        const int degree = 1 + trial % 7;
        const int axes = 1 + trial % 3;
        const Segment segment = random_segment(rng, degree, axes, trial % 2 ? 40 : 400);
        const Path path = one_segment_path(segment);
        for (Mode mode : {Mode::Exact, Mode::Paper}) {
            RunOptions options;
            options.mode = mode;
            const RunResult run = run_path(path, options);
            const std::uint64_t bound = step_record_bound(path, mode, run.segments);
            EXPECT_GE(bound, run.steps.size()) << "trial " << trial << " mode " << mode_name(mode);
            EXPECT_LE(bound, run.total_iterations);
        }
    }
}

TEST(StepRecordBound, IsExactForAFullRangeLineAndTightForShortOnes) {
    // -2^23 .. 2^23 on one axis: m = 24, a step every iteration.
    Segment line;
    line.points = {{-(std::int64_t{1} << 23)}, {std::int64_t{1} << 23}};
    EXPECT_EQ(bound_of(one_segment_path(line), Mode::Exact), std::uint64_t{1} << 24);
    // 0 .. 100: 2^7 iterations, at most 100 + 1 records in exact mode, 128 in paper mode.
    Segment short_line;
    short_line.points = {{0}, {100}};
    EXPECT_EQ(bound_of(one_segment_path(short_line), Mode::Exact), 101U);
    EXPECT_EQ(bound_of(one_segment_path(short_line), Mode::Paper), 128U);
    // A large --m does not inflate the exact bound: it follows the curve, not the iterations.
    EXPECT_EQ(bound_of(one_segment_path(short_line), Mode::Exact, 30), 101U);
    // No motion: no step.
    Segment still;
    still.points = {{5, 5}, {5, 5}, {5, 5}};
    EXPECT_EQ(bound_of(one_segment_path(still), Mode::Exact), 0U);
}

TEST(StepRecordBound, SumsOverSegmentsAndChecksItsArguments) {
    Path path;
    path.axes = {"X"};
    path.segments.push_back(Segment{{{0}, {100}}, {}, false});
    path.segments.push_back(Segment{{{100}, {0}}, {}, false});
    EXPECT_EQ(bound_of(path, Mode::Exact), 202U);
    EXPECT_THROW(step_record_bound(path, Mode::Exact, {}), std::invalid_argument);
    EXPECT_THROW(segment_timings(path, {7}), std::invalid_argument);
}

TEST(RunPlanned, IsRunPathWithItsOwnPlanAndReservesWhatItIsTold) {
    std::mt19937_64 rng(7);
    Path path = one_segment_path(random_segment(rng, 3, 2, 300));
    RunOptions options;
    const RunResult planned_by_run = run_path(path, options);
    const std::vector<int> ms = plan_path(path, options.mode, 0);
    options.reserve_steps = 5000;
    const RunResult planned_here = run_planned(path, ms, options);
    EXPECT_EQ(planned_here.steps, planned_by_run.steps);
    EXPECT_EQ(planned_here.total_iterations, planned_by_run.total_iterations);
    EXPECT_GE(planned_here.steps.capacity(), 5000U);
}

}  // namespace
}  // namespace decas
