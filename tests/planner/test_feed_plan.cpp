// test_feed_plan.cpp -- decas::planner::plan_feed: junction speeds, the backward and forward
// passes, trapezoid and triangle profiles, the ideal time, the caps, bad options.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "decas/kernel/errors.hpp"
#include "decas/planner/feed_plan.hpp"
#include "planner_test_support.hpp"

namespace {

using decas::Path;
using decas::Point;
using decas::Segment;
using namespace decas::planner;
using decas::planner::test::bezier;

constexpr double kPi = std::numbers::pi;

Path polyline(const std::vector<Point>& points) {
    Path path;
    for (std::size_t a = 0; a < points.front().size(); ++a) path.axes.push_back(std::string(1, char('X' + a)));
    for (std::size_t i = 0; i + 1 < points.size(); ++i) path.segments.push_back(bezier({points[i], points[i + 1]}));
    return path;
}

PlanOptions options(double feed, double accel) {
    PlanOptions o;
    o.feed = feed;
    o.accel = accel;
    return o;
}

// Random continuous paths of lines and curves of degree 1..5 on 2 or 3 axes, with some
// corners, some tangent-continuous joins (collinear handles), some tiny segments.
Path random_path(std::mt19937_64& rng, int segments) {
    const int axes = 2 + static_cast<int>(rng() % 2);
    Path path;
    for (int a = 0; a < axes; ++a) path.axes.push_back(std::string(1, char('X' + a)));
    Point at(axes, 0);
    for (int i = 0; i < segments; ++i) {
        const int degree = 1 + static_cast<int>(rng() % 5);
        const std::int64_t spread = (rng() % 4 == 0) ? 3 : 3000;
        Segment s;
        s.points.push_back(at);
        const bool smooth = i > 0 && rng() % 3 == 0;
        for (int k = 1; k <= degree; ++k) {
            Point p(axes);
            for (int a = 0; a < axes; ++a) {
                if (smooth && k == 1) {
                    // The first handle continues the previous segment's last leg.
                    const Point& q = path.segments.back().points[path.segments.back().points.size() - 2];
                    p[a] = at[a] + (at[a] - q[a]);
                } else {
                    p[a] = s.points.back()[a] + decas::uniform_int(rng, -spread, spread);
                }
            }
            s.points.push_back(p);
        }
        if (rng() % 7 == 0) s.feed = 100 + static_cast<double>(rng() % 2000);
        at = s.points.back();
        path.segments.push_back(s);
    }
    return path;
}

TEST(JunctionSpeed, KnownAngles) {
    const double a = 1000, delta = 2;
    // 90 degrees: sin(45)/(1 - sin(45)) = 1 + sqrt 2.
    EXPECT_NEAR(junction_speed(kPi / 2, a, delta), std::sqrt(a * delta * (1 + std::sqrt(2.0))), 1e-9);
    // A 60-degree turn, 120 degrees between the segments: sin(60)/(1 - sin(60)) = 3 + 2 sqrt 3.
    EXPECT_NEAR(junction_speed(kPi / 3, a, delta), std::sqrt(a * delta * (3 + 2 * std::sqrt(3.0))), 1e-9);
    // 135-degree turn: sin(22.5)/(1 - sin(22.5)).
    const double s = std::sin(kPi / 8);
    EXPECT_NEAR(junction_speed(3 * kPi / 4, a, delta), std::sqrt(a * delta * s / (1 - s)), 1e-9);
    EXPECT_TRUE(std::isinf(junction_speed(0, a, delta)));
    EXPECT_EQ(junction_speed(kPi, a, delta), 0.0);
    // Small turns: v ~ sqrt(8 a delta) / turn, no cancellation.
    EXPECT_NEAR(junction_speed(1e-6, a, delta) * 1e-6, std::sqrt(8 * a * delta), 1e-6);
}

TEST(EndTangent, FirstNonZeroDerivative) {
    const Segment s = bezier({{0, 0}, {0, 0}, {30, 40}, {100, 100}, {100, 100}});
    const auto start = end_tangent(s, false), end = end_tangent(s, true);
    ASSERT_EQ(start.size(), 2u);
    EXPECT_NEAR(start[0], 0.6, 1e-15);  // along P2 - P0
    EXPECT_NEAR(start[1], 0.8, 1e-15);
    // Arriving at (100, 100) from (30, 40): along (70, 60).
    EXPECT_NEAR(end[0], 70 / std::hypot(70.0, 60.0), 1e-15);
    EXPECT_NEAR(end[1], 60 / std::hypot(70.0, 60.0), 1e-15);
    // A 1-D segment that arrives with B' = 0 after coming back: arrives moving backwards.
    const auto back = end_tangent(bezier({{0}, {10}, {10}}), true);
    EXPECT_EQ(back, std::vector<double>{1.0});
    EXPECT_TRUE(end_tangent(bezier({{3, 3}, {3, 3}}), false).empty());
}

TEST(PlanFeed, RightAngleCornerSlowsToTheRule) {
    const PlanOptions o = options(1000, 500);
    const FeedPlan plan = plan_feed(polyline({{0, 0}, {20000, 0}, {20000, 20000}}), o);
    ASSERT_EQ(plan.junctions.size(), 3u);
    const double expected = std::sqrt(500 * 1.0 * (1 + std::sqrt(2.0)));
    EXPECT_NEAR(plan.junctions[1].turn_angle, kPi / 2, 1e-12);
    EXPECT_NEAR(plan.junctions[1].feed, expected, 1e-9);
    EXPECT_EQ(plan.segments[0].exit_feed, plan.junctions[1].feed);
    EXPECT_EQ(plan.segments[1].entry_feed, plan.junctions[1].feed);
    EXPECT_NEAR(planned_speed(plan, 20000), expected, 1e-9);
    EXPECT_EQ(plan.segments[0].cruise_feed, 1000);
    // Deceleration into the corner starts (F^2 - v^2) / 2A before it.
    EXPECT_NEAR(plan.segments[0].decel_start, 20000 - (1000.0 * 1000 - expected * expected) / 1000, 1e-9);
}

TEST(PlanFeed, PathEndsAtRest) {
    const FeedPlan plan = plan_feed(polyline({{0, 0}, {5000, 0}, {9000, 3000}}), options(800, 2000));
    EXPECT_EQ(plan.junctions.front().feed, 0.0);
    EXPECT_EQ(plan.junctions.back().feed, 0.0);
    EXPECT_EQ(plan.segments.front().entry_feed, 0.0);
    EXPECT_EQ(plan.segments.back().exit_feed, 0.0);
    EXPECT_EQ(planned_speed(plan, 0), 0.0);
    EXPECT_EQ(planned_speed(plan, plan.length), 0.0);
}

TEST(PlanFeed, ReversalStops) {
    const FeedPlan plan = plan_feed(polyline({{0, 0}, {5000, 0}, {1000, 0}}), options(800, 2000));
    EXPECT_NEAR(plan.junctions[1].turn_angle, kPi, 1e-12);
    EXPECT_EQ(plan.junctions[1].feed, 0.0);
}

TEST(PlanFeed, SingleLongLineTimeIsClosedForm) {
    const double feed = 1000, accel = 500, length = 100000;
    const FeedPlan plan = plan_feed(polyline({{0, 0}, {60000, 80000}}), options(feed, accel));
    EXPECT_NEAR(plan.length, length, 1e-9);
    EXPECT_NEAR(plan.ideal_time, feed / accel + length / feed, 1e-9);
    const SegmentPlan& s = plan.segments[0];
    EXPECT_FALSE(s.triangle);
    EXPECT_NEAR(s.accel_end, feed * feed / (2 * accel), 1e-9);
    EXPECT_NEAR(s.decel_start, length - feed * feed / (2 * accel), 1e-9);
    EXPECT_NEAR(planned_time_at(plan, plan.length), plan.ideal_time, 1e-9);
    EXPECT_NEAR(planned_time_at(plan, 500), 1.0 * std::sqrt(2 * 500 / accel), 1e-9);  // x = a t^2 / 2
    EXPECT_NEAR(planned_speed(plan, 250), std::sqrt(2 * accel * 250), 1e-9);
    EXPECT_EQ(planned_speed(plan, 50000), feed);
}

TEST(PlanFeed, ShortSegmentIsATriangle) {
    const double accel = 1000;
    const FeedPlan plan = plan_feed(polyline({{0, 0}, {100, 0}}), options(1000, accel));
    const SegmentPlan& s = plan.segments[0];
    EXPECT_TRUE(s.triangle);
    EXPECT_NEAR(s.cruise_feed, std::sqrt(accel * 100), 1e-9);  // peak^2 = 2 A (L/2)
    EXPECT_NEAR(s.accel_end, 50, 1e-9);
    EXPECT_EQ(s.decel_start, s.accel_end);
    EXPECT_NEAR(plan.ideal_time, 2 * std::sqrt(accel * 100) / accel, 1e-12);
}

TEST(PlanFeed, StraightChainOfTinySegmentsKeepsTheFeed) {
    // 2000 collinear lines of 5 BLU: the joins are tangent-continuous; only the ramps at the two
    // ends, 500 BLU = 100 segments each, are below the feed.
    std::vector<Point> points;
    for (int k = 0; k <= 2000; ++k) points.push_back({3 * k, 4 * k});
    const double feed = 1000, accel = 1000;
    const FeedPlan plan = plan_feed(polyline(points), options(feed, accel));
    const double length = 10000;
    ASSERT_NEAR(plan.length, length, 1e-7);
    for (std::size_t i = 0; i < plan.junctions.size(); ++i) {
        const double s = 5.0 * static_cast<double>(i);
        const double expected = std::min(feed, std::sqrt(2 * accel * std::min(s, length - s)));
        EXPECT_NEAR(plan.junctions[i].feed, expected, 1e-9 * feed) << "join " << i;
    }
    EXPECT_NEAR(plan.ideal_time, feed / accel + length / feed, 1e-9);
}

TEST(PlanFeed, TangentContinuousCurvesKeepTheFeed) {
    // Two cubics meeting with collinear handles (an S), then a line continuing the last leg.
    Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(bezier({{0, 0}, {10000, 0}, {10000, 10000}, {20000, 10000}}));
    path.segments.push_back(bezier({{20000, 10000}, {30000, 10000}, {30000, 20000}, {40000, 20000}}));
    path.segments.push_back(bezier({{40000, 20000}, {50000, 20000}}));
    const FeedPlan plan = plan_feed(path, options(1000, 1000));
    for (int j : {1, 2}) {
        EXPECT_LT(plan.junctions[j].turn_angle, 1e-12);
        EXPECT_TRUE(std::isinf(plan.junctions[j].limit));
        EXPECT_EQ(plan.junctions[j].feed, 1000.0);
    }
}

TEST(PlanFeed, PointSegmentDoesNotStopTheTool) {
    Path path = polyline({{0, 0}, {10000, 0}, {20000, 0}});
    path.segments.insert(path.segments.begin() + 1, bezier({{10000, 0}, {10000, 0}}));
    const FeedPlan plan = plan_feed(path, options(1000, 1000));
    EXPECT_EQ(plan.segments[1].length, 0.0);
    EXPECT_EQ(plan.segments[1].entry_feed, 1000.0);
    EXPECT_EQ(plan.segments[1].exit_feed, 1000.0);
    EXPECT_EQ(plan.segments[1].time, 0.0);
    EXPECT_NEAR(plan.ideal_time, 1.0 + 20000 / 1000.0, 1e-9);
    // A path of a point alone: nothing moves, no NaN.
    const FeedPlan still = plan_feed(polyline({{5, 5}, {5, 5}}), options(1000, 1000));
    EXPECT_EQ(still.ideal_time, 0.0);
    EXPECT_EQ(planned_speed(still, 0), 0.0);
}

TEST(PlanFeed, CuspInsideASegmentIsFinite) {
    Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(bezier({{0, 0}, {1000, 1000}, {0, 1000}, {1000, 0}}));
    PlanOptions o = options(1000, 1000);
    for (bool normal : {false, true}) {
        if (normal) o.normal_accel = 1000;
        const FeedPlan plan = plan_feed(path, o);
        EXPECT_TRUE(std::isfinite(plan.ideal_time));
        EXPECT_GT(plan.ideal_time, 0);
        EXPECT_TRUE(std::isfinite(planned_speed(plan, plan.length / 2)));
    }
}

TEST(PlanFeed, SegmentFeedRapidFeedAndNormalAccelCap) {
    Path path = polyline({{0, 0}, {100000, 0}, {200000, 0}, {300000, 0}});
    path.segments[0].feed = 400;      // lowers
    path.segments[1].feed = 5000;     // above F: no effect
    path.segments[2].rapid = true;
    PlanOptions o = options(1000, 1000);
    o.rapid_feed = 3000;
    const FeedPlan plan = plan_feed(path, o);
    EXPECT_EQ(plan.segments[0].cruise_feed, 400);
    EXPECT_EQ(plan.segments[0].limited_by, FeedLimit::SegmentFeed);
    EXPECT_EQ(plan.segments[1].cruise_feed, 1000);
    EXPECT_EQ(plan.segments[1].limited_by, FeedLimit::Feed);
    EXPECT_EQ(plan.segments[2].cruise_feed, 3000);
    EXPECT_EQ(plan.segments[2].limited_by, FeedLimit::Rapid);
    EXPECT_EQ(plan.junctions[1].feed, 400);  // the slower side decides

    Path arc;
    arc.axes = {"X", "Y"};
    arc.segments.push_back(test::quarter_circle(100000));
    PlanOptions curved = options(1000, 1000);
    curved.normal_accel = 5;  // sqrt(5 * 1e5) = 707 BLU/s
    const FeedPlan slowed = plan_feed(arc, curved);
    EXPECT_EQ(slowed.segments[0].limited_by, FeedLimit::NormalAccel);
    EXPECT_NEAR(slowed.segments[0].feed_cap, std::sqrt(5 * 1e5), 0.005 * std::sqrt(5 * 1e5));
    EXPECT_EQ(plan_feed(arc, options(1000, 1000)).segments[0].cruise_feed, 1000);  // off by default
}

// The relations the passes promise, on random paths.
TEST(PlanFeed, RandomPathsObeyTheAccelerationAndStoppingRelations) {
    std::mt19937_64 rng(77);
    for (int trial = 0; trial < 40; ++trial) {
        const Path path = random_path(rng, 30);
        PlanOptions o = options(200 + static_cast<double>(rng() % 5000), 100 + static_cast<double>(rng() % 20000));
        o.junction_deviation = 0.1 * static_cast<double>(rng() % 50);
        const FeedPlan plan = plan_feed(path, o);
        const double a = o.accel;
        const std::size_t n = plan.segments.size();
        const double slack = 1e-9;
        for (std::size_t i = 0; i < n; ++i) {
            const SegmentPlan& s = plan.segments[i];
            const double l = s.length;
            SCOPED_TRACE("trial " + std::to_string(trial) + " segment " + std::to_string(i));
            EXPECT_LE(s.entry_feed, s.feed_cap * (1 + slack));
            EXPECT_LE(s.cruise_feed, s.feed_cap * (1 + slack));
            EXPECT_LE(s.exit_feed, s.feed_cap * (1 + slack));
            EXPECT_GE(s.cruise_feed, std::max(s.entry_feed, s.exit_feed) * (1 - slack));
            // Backward: from the entry the segment can still slow to its exit; forward: from the
            // entry it can reach its exit.
            EXPECT_LE(s.entry_feed * s.entry_feed, s.exit_feed * s.exit_feed + 2 * a * l * (1 + slack) + 1e-9);
            EXPECT_LE(s.exit_feed * s.exit_feed, s.entry_feed * s.entry_feed + 2 * a * l * (1 + slack) + 1e-9);
            if (i + 1 < n) {
                EXPECT_EQ(s.exit_feed, plan.segments[i + 1].entry_feed);
            }
            EXPECT_LE(plan.junctions[i].feed, plan.junctions[i].limit);
            // The profile: v^2 - 2 a d at both ramps, ramps inside the segment.
            EXPECT_LE(0.0, s.accel_end);
            EXPECT_LE(s.accel_end, s.decel_start);
            EXPECT_LE(s.decel_start, l);
            const double c2 = s.cruise_feed * s.cruise_feed, scale = c2 + 1;
            if (l > 0) {
                EXPECT_NEAR(c2 - 2 * a * s.accel_end, s.entry_feed * s.entry_feed, 1e-9 * scale);
                EXPECT_NEAR(c2 - 2 * a * (l - s.decel_start), s.exit_feed * s.exit_feed, 1e-9 * scale);
            }
        }
        // Every join can still stop at the path end, and slow for every join ahead.
        for (std::size_t i = 0; i <= n; ++i) {
            const double si = i < n ? plan.segments[i].start : plan.length;
            const double vi = plan.junctions[i].feed;
            EXPECT_LE(vi * vi, 2 * a * (plan.length - si) * (1 + slack) + 1e-9) << "join " << i;
            for (std::size_t j = i + 1; j <= n; ++j) {
                const double sj = j < n ? plan.segments[j].start : plan.length;
                const double vj = plan.junctions[j].feed;
                EXPECT_LE(vi * vi, vj * vj + 2 * a * (sj - si) * (1 + slack) + 1e-6) << "joins " << i << ", " << j;
                EXPECT_LE(vj * vj, vi * vi + 2 * a * (sj - si) * (1 + slack) + 1e-6) << "joins " << i << ", " << j;
            }
        }
        // Sampled along the path, the speed never changes faster than A: |d(v^2)/ds| <= 2A.
        const int samples = 4000;
        double previous_s = 0, previous_v = planned_speed(plan, 0), previous_t = 0;
        for (int k = 1; k <= samples; ++k) {
            const double s = plan.length * k / samples;
            const double v = planned_speed(plan, s), t = planned_time_at(plan, s);
            EXPECT_LE(std::abs(v * v - previous_v * previous_v), 2 * a * (s - previous_s) * (1 + 1e-7) + 1e-6)
                << "trial " << trial << " s " << s;
            EXPECT_GE(t, previous_t - 1e-12);
            previous_s = s, previous_v = v, previous_t = t;
        }
        EXPECT_NEAR(planned_time_at(plan, plan.length), plan.ideal_time, 1e-9 * plan.ideal_time);
    }
}

TEST(PlanFeed, LocateFindsSegmentAndParameter) {
    Path path = polyline({{0, 0}, {3000, 4000}});
    path.segments.push_back(bezier({{3000, 4000}, {3000, 4000}}));  // a point at the join
    path.segments.push_back(bezier({{3000, 4000}, {9000, 4000}, {9000, 9000}}));
    const FeedPlan plan = plan_feed(path, options(1000, 1000));
    const PathLocation early = locate(plan, 1000);
    EXPECT_EQ(early.segment, 0u);
    EXPECT_NEAR(early.u, 0.2, 1e-12);
    const PathLocation join = locate(plan, plan.segments[2].start);
    EXPECT_EQ(join.segment, 2u);  // the later segment; the point segment is passed over
    EXPECT_EQ(join.u, 0.0);
    const double s = plan.segments[2].start + 0.4 * plan.segments[2].length;
    const PathLocation late = locate(plan, s);
    EXPECT_EQ(late.segment, 2u);
    EXPECT_NEAR(plan.arc_lengths[2].s_at(late.u), 0.4 * plan.segments[2].length, 1e-9 * plan.length);
    EXPECT_EQ(locate(plan, plan.length).u, 1.0);
    EXPECT_THROW((void)locate(plan, plan.length * 1.01), std::out_of_range);
}

TEST(PlanFeed, BadOptionsAreInputErrors) {
    const Path path = polyline({{0, 0}, {100, 0}});
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (double bad : {0.0, -1.0, nan, inf}) {
        EXPECT_THROW(plan_feed(path, options(bad, 1000)), decas::InputError);
        EXPECT_THROW(plan_feed(path, options(1000, bad)), decas::InputError);
        PlanOptions o = options(1000, 1000);
        o.rapid_feed = bad;
        EXPECT_THROW(plan_feed(path, o), decas::InputError);
        o = options(1000, 1000);
        o.normal_accel = bad;
        EXPECT_THROW(plan_feed(path, o), decas::InputError);
    }
    PlanOptions o = options(1000, 1000);
    o.junction_deviation = -1;
    EXPECT_THROW(plan_feed(path, o), decas::InputError);
    o = options(1000, 1000);
    o.tangent_tolerance = 2;
    EXPECT_THROW(plan_feed(path, o), decas::InputError);
    const auto message = [&](const PlanOptions& bad) {
        try {
            plan_feed(path, bad);
        } catch (const decas::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    EXPECT_EQ(message(options(-5, 1000)), "plan option feed: must be a positive finite number (BLU/s), got -5");
    EXPECT_EQ(message(options(1000, -1e-30)), "plan option accel: must be a positive finite number (BLU/s^2), got -1e-30");
    EXPECT_EQ(message(options(nan, 1000)), "plan option feed: must be a positive finite number (BLU/s), got nan");
    o = options(1000, 1000);
    o.junction_deviation = 0;  // allowed: every corner stops
    EXPECT_EQ(plan_feed(polyline({{0, 0}, {100, 0}, {100, 100}}), o).junctions[1].feed, 0.0);
}

TEST(PlanFeed, BrokenPathsAreLogicErrors) {
    Path empty;
    empty.axes = {"X"};
    EXPECT_THROW(plan_feed(empty, options(1, 1)), std::invalid_argument);
    Path gap = polyline({{0, 0}, {100, 0}});
    gap.segments.push_back(bezier({{5, 5}, {6, 6}}));
    EXPECT_THROW(plan_feed(gap, options(1, 1)), std::invalid_argument);
    const FeedPlan plan = plan_feed(polyline({{0, 0}, {100, 0}}), options(1, 1));
    EXPECT_THROW((void)planned_speed(plan, 101), std::out_of_range);
    EXPECT_THROW((void)planned_time_at(plan, -1), std::out_of_range);
}

}  // namespace
