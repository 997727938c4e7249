// consumer.cpp -- runs a line through the installed kernel and prints its step file; plans it
// with the installed planner.
#include <cstdio>

#include "decas/formats/steps.hpp"
#include "decas/kernel/run.hpp"
#include "decas/planner/feed_plan.hpp"

int main() {
    decas::Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(decas::Segment{{{0, 0}, {10, 4}}});
    decas::validate_path(path, "consumer");
    const decas::RunResult run = decas::run_path(path, decas::RunOptions{});
    std::fputs(decas::format_step_file(decas::make_step_file(path, run)).c_str(), stdout);
    int x = 0, y = 0;
    for (const decas::StepRecord& record : run.steps) x += record.step[0], y += record.step[1];
    decas::planner::PlanOptions options;
    options.feed = 10;
    options.accel = 100;
    const decas::planner::FeedPlan plan = decas::planner::plan_feed(path, options);
    std::printf("planned %.6f BLU in %.6f s\n", plan.length, plan.ideal_time);
    return x == 10 && y == 4 && plan.ideal_time > 0 ? 0 : 1;  // exact landing on (10, 4)
}
