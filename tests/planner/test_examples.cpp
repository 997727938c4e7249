// test_examples.cpp -- the planner on every bundled example (imported as the command imports
// them for a feed run, arcs as cubics): finite plans, feeds within their caps, continuity, and the kinks at joins, printed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "decas/import/import.hpp"
#include "decas/planner/feed_plan.hpp"

namespace {

using namespace decas::planner;

class PlanExample : public ::testing::TestWithParam<const char*> {};

TEST_P(PlanExample, PlansFinitelyWithinCaps) {
    const std::string file = std::string(DECAS_EXAMPLES_DIR) + "/" + GetParam();
    // Arcs as cubics, as the command imports them for a feed run (the planner takes no weights).
    decas::import::ImportOptions import;
    import.gcode.arcs = decas::import::ArcForm::Cubic;
    import.svg.arcs = decas::import::ArcForm::Cubic;
    const decas::Path path = decas::import::import_file(file, import).path;
    PlanOptions options;
    options.feed = 5000;    // 50 mm/s at 100 BLU/mm
    options.accel = 50000;  // 500 mm/s^2
    options.rapid_feed = 20000;
    const FeedPlan plan = plan_feed(path, options);
    ASSERT_GT(plan.length, 0);
    EXPECT_TRUE(std::isfinite(plan.ideal_time));
    EXPECT_GE(plan.ideal_time, plan.length / 20000);
    // Joins by turn angle: exactly smooth, within the tangent tolerance, small kinks, corners.
    int exact = 0, tolerated = 0, small = 0, corners = 0;
    double slowest_kink = std::numeric_limits<double>::infinity(), largest_tolerated = 0;
    for (std::size_t i = 1; i + 1 < plan.junctions.size(); ++i) {
        const Junction& j = plan.junctions[i];
        ASSERT_TRUE(std::isfinite(j.feed)) << "join " << i;
        ASSERT_TRUE(std::isfinite(j.turn_angle)) << "join " << i;
        if (j.turn_angle < 1e-9) {
            ++exact;
        } else if (j.turn_angle <= options.tangent_tolerance) {
            ++tolerated;
            largest_tolerated = std::max(largest_tolerated, j.turn_angle);
        } else if (j.turn_angle <= 0.1) {
            ++small;
            slowest_kink = std::min(slowest_kink, j.limit);
        } else {
            ++corners;
        }
    }
    for (std::size_t i = 0; i < plan.segments.size(); ++i) {
        const SegmentPlan& s = plan.segments[i];
        EXPECT_LE(s.cruise_feed, s.feed_cap * (1 + 1e-12)) << "segment " << i;
        EXPECT_TRUE(std::isfinite(s.decel_start)) << "segment " << i;
        if (i + 1 < plan.segments.size()) {
            EXPECT_EQ(s.exit_feed, plan.segments[i + 1].entry_feed);
        }
    }
    std::printf("%s: %zu segments, %.0f BLU, ideal time %.3f s at F=5000 A=50000; joins: %d smooth, %d within "
                "0.01 rad (largest %.4f), %d kinks of 0.01 to 0.1 rad (slowest junction limit %.0f BLU/s), %d "
                "corners\n",
                GetParam(), plan.segments.size(), plan.length, plan.ideal_time, exact, tolerated, largest_tolerated,
                small, slowest_kink, corners);
}

INSTANTIATE_TEST_SUITE_P(Bundled, PlanExample,
                         ::testing::Values("paths/degree7.json", "paths/flower.json", "paths/helix3d.json",
                                           "gcode/shapes.ngc", "svg/drawing.svg", "text/hello.json"));

}  // namespace
