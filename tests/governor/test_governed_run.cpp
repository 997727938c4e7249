// test_governed_run.cpp -- the host rounding (plan_governor) and governed runs (run_governed):
// uniform feed along the exact curve, ramps, time, exact landing, the bulk skip against the
// clock-by-clock reference, bad options (docs/governor.md, issue 7).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <vector>

#include "decas/governor/governor.hpp"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/test/random_segments.hpp"
#include "governed_paths.hpp"

namespace decas::governor {
namespace {

using test::bezier;
using test::make_path;

// A cubic whose parametric speed goes from 600 to 48 000 BLU per unit u (80x).
Path uneven_cubic(std::int64_t scale = 1) {
    return make_path({"x", "y"}, {bezier({{0, 0}, {200 * scale, 0}, {4000 * scale, 6000 * scale}, {20000 * scale, 6000 * scale}})});
}

FeedRequest request(double feed, double accel, double clock_hz) {
    FeedRequest r;
    r.feed = feed;
    r.accel = accel;
    r.clock_hz = clock_hz;
    return r;
}

struct Governed {
    std::vector<int> ms;
    GovernorPlan plan;
    GovernedRun run;
};

Governed govern(const Path& path, const FeedRequest& req, int axes, bool skip = true) {
    Governed g;
    g.ms = plan_path(path, Mode::Exact, 0);
    GovernorConfig config;
    config.axes = axes;
    g.plan = plan_governor(path, g.ms, config, req);
    GovernedRunOptions options;
    options.trace_iterations = true;
    options.bulk_skip = skip;
    g.run = run_governed(path, g.ms, g.plan, options);
    return g;
}

// Where the tool is after every iteration (arc length along the exact curve) and when (s).
struct Trajectory {
    std::vector<double> s, t;
    // The time at which the tool passes arc length x (linear between iterations).
    double time_at(double x) const {
        const auto it = std::lower_bound(s.begin(), s.end(), x);
        if (it == s.begin()) return t.front();
        if (it == s.end()) return t.back();
        const std::size_t j = static_cast<std::size_t>(it - s.begin());
        const double ds = s[j] - s[j - 1];
        return ds <= 0 ? t[j] : t[j - 1] + (t[j] - t[j - 1]) * (x - s[j - 1]) / ds;
    }
};

Trajectory trajectory(const Governed& g) {
    Trajectory tr;
    tr.s.push_back(0);
    tr.t.push_back(0);
    std::size_t j = 0;
    for (std::size_t i = 0; i < g.ms.size(); ++i) {
        const auto& arc = g.plan.plan.arc_lengths[i];
        const std::uint64_t n = std::uint64_t{1} << g.ms[i];
        for (std::uint64_t k = 0; k < n; ++k, ++j) {
            tr.s.push_back(g.plan.plan.segments[i].start + arc.s_at(static_cast<double>(k + 1) / static_cast<double>(n)));
            tr.t.push_back(static_cast<double>(g.run.iteration_clocks.at(j)) / g.plan.request.clock_hz);
        }
    }
    EXPECT_EQ(j, g.run.iteration_clocks.size());
    return tr;
}

struct WindowFigures {
    int windows = 0;
    double max_deviation = 0, rms_deviation = 0;
};

// The speed over windows of 256 BLU (starting every 32 BLU) where the plan cruises, against the
// planned cruise feed.
WindowFigures window_figures(const Governed& g, const Trajectory& tr) {
    constexpr double kWindow = 256, kStride = 32;
    WindowFigures f;
    double sum2 = 0;
    const auto& plan = g.plan.plan;
    for (double a = 0; a + kWindow <= plan.length; a += kStride) {
        const double cruise = planner::planned_speed(plan, a);
        bool cruising = true;
        for (int q = 0; q <= 16 && cruising; ++q) {
            const double x = a + kWindow * q / 16;
            const auto& sp = plan.segments[planner::locate(plan, x).segment];
            cruising = planner::planned_speed(plan, x) == cruise && cruise == sp.cruise_feed;
        }
        if (!cruising) continue;
        const double speed = kWindow / (tr.time_at(a + kWindow) - tr.time_at(a));
        const double deviation = speed / cruise - 1;
        f.max_deviation = std::max(f.max_deviation, std::abs(deviation));
        sum2 += deviation * deviation;
        ++f.windows;
    }
    f.rms_deviation = f.windows > 0 ? std::sqrt(sum2 / f.windows) : 0;
    return f;
}

void expect_exact_landing(const Path& path, const GovernedRun& run) {
    std::vector<std::int64_t> sum(path.axis_count(), 0);
    for (const auto& record : run.run.steps) {
        for (int a = 0; a < path.axis_count(); ++a) sum[a] += record.step[a];
    }
    for (int a = 0; a < path.axis_count(); ++a) {
        EXPECT_EQ(path.start()[a] + sum[a], path.segments.back().points.back()[a]) << "axis " << a;
    }
    // Ticks strictly increase: at most one iteration per clock.
    for (std::size_t j = 1; j < run.iteration_clocks.size(); ++j) {
        ASSERT_LT(run.iteration_clocks[j - 1], run.iteration_clocks[j]);
    }
}

TEST(GovernedRun, UniformFeedAlongAnUnevenCubic) {
    const Path path = uneven_cubic();
    const double feed = 5000, accel = 50000, clock_hz = 48e6;
    const Governed g = govern(path, request(feed, accel, clock_hz), 2);
    ASSERT_TRUE(g.plan.caps.empty());
    const Trajectory tr = trajectory(g);
    const WindowFigures f = window_figures(g, tr);
    std::printf("uneven cubic at %g BLU/s, %g BLU/s^2, %g Hz: %d windows, max deviation %.4f %%, rms %.4f %%, "
                "time %.6f s against %.6f s planned, %llu clocks\n",
                feed, accel, clock_hz, f.windows, 100 * f.max_deviation, 100 * f.rms_deviation,
                static_cast<double>(g.run.clocks) / clock_hz, g.plan.plan.ideal_time,
                static_cast<unsigned long long>(g.run.clocks));
    EXPECT_GT(f.windows, 500);
    EXPECT_LE(f.max_deviation, 0.01);
    EXPECT_LE(f.rms_deviation, 0.003);
    EXPECT_NEAR(static_cast<double>(g.run.clocks) / clock_hz / g.plan.plan.ideal_time, 1.0, 0.005);
    expect_exact_landing(path, g.run);

    // The ungoverned core on the same path (one iteration per clock): the speed varies 80x.
    const auto& arc = g.plan.plan.arc_lengths[0];
    EXPECT_GT(arc.speed_at(1.0) / arc.speed_at(0.0), 10.0);

    // Ramps: the tool passes F^2 / 2A (the end of the ideal ramp from rest) at F / A, and runs at
    // F right after it.
    const double ramp_length = feed * feed / (2 * accel);
    const double ramp_time = tr.time_at(ramp_length);
    std::printf("ramp: F^2/2A = %g BLU passed at %.6f s, F/A = %.6f s\n", ramp_length, ramp_time, feed / accel);
    EXPECT_NEAR(ramp_time / (feed / accel), 1.0, 0.02);
    const double after = 256 / (tr.time_at(ramp_length + 256) - ramp_time);
    EXPECT_NEAR(after / feed, 1.0, 0.01);
    // The same at the end: the deceleration starts F^2 / 2A before the end and takes F / A.
    const double end = g.plan.plan.length;
    const double decel_time = tr.t.back() - tr.time_at(end - ramp_length);
    std::printf("deceleration: last %g BLU in %.6f s, F/A = %.6f s\n", ramp_length, decel_time, feed / accel);
    EXPECT_NEAR(decel_time / (feed / accel), 1.0, 0.02);
}

TEST(GovernedRun, UniformFeedAlongATangentContinuousChainOfCubicsAndAQuintic) {
    // Joins where the tangents agree exactly; inside the segments the parametric speed varies
    // 30x to 60x, and it jumps at the joins.
    const Path path = make_path({"x", "y"}, {bezier({{0, 0}, {200, 0}, {4000, 3000}, {10000, 3000}}),
                                             bezier({{10000, 3000}, {16000, 3000}, {16000, 9000}, {16000, 12000}}),
                                             bezier({{16000, 12000}, {16000, 12100}, {10000, 20000}, {4000, 20000}}),
                                             bezier({{4000, 20000}, {3000, 20000}, {0, 19000}, {-2000, 15000}, {-2000, 10000}, {-2000, 9900}})});
    const double feed = 5000, clock_hz = 48e6;
    const Governed g = govern(path, request(feed, 50000, clock_hz), 2);
    for (std::size_t j = 1; j < path.segments.size(); ++j) {
        ASSERT_EQ(g.plan.plan.junctions[j].feed, feed) << "join " << j << " is tangent-continuous";
    }
    const WindowFigures f = window_figures(g, trajectory(g));
    std::printf("chain of 3 cubics and a quintic: %d windows, max deviation %.4f %%, rms %.4f %%, time %.6f s "
                "against %.6f s planned\n",
                f.windows, 100 * f.max_deviation, 100 * f.rms_deviation, static_cast<double>(g.run.clocks) / clock_hz,
                g.plan.plan.ideal_time);
    EXPECT_GT(f.windows, 1000);
    EXPECT_LE(f.max_deviation, 0.01);
    EXPECT_LE(f.rms_deviation, 0.003);
    EXPECT_NEAR(static_cast<double>(g.run.clocks) / clock_hz / g.plan.plan.ideal_time, 1.0, 0.005);
    expect_exact_landing(path, g.run);
}

TEST(GovernedRun, FeedCappedAtOneIterationPerClock) {
    // 1 BLU per clock asked: the planner caps the segment at the slowest iteration per clock.
    const Path path = uneven_cubic();
    const double clock_hz = 1e6;
    const Governed g = govern(path, request(clock_hz, 1e7, clock_hz), 2);
    ASSERT_EQ(g.plan.caps.size(), 1U);
    const FeedCap& cap = g.plan.caps[0];
    EXPECT_EQ(cap.segment, 0);
    EXPECT_EQ(cap.requested, clock_hz);
    // The speed rises from u = 0, so the slowest slice is the first: its mean iteration length
    // s(1/256) 256 2^-m per clock, less the margin.
    const auto& arc = g.plan.plan.arc_lengths[0];
    const double first_slice = arc.s_at(1.0 / 256) * 256 * std::ldexp(1.0, -g.ms[0]) * clock_hz;
    EXPECT_NEAR(cap.capped / (first_slice * (1 - kClockCapMargin)), 1.0, 1e-4);  // Simpson
    EXPECT_GT(cap.capped, arc.speed_at(0) * std::ldexp(1.0, -g.ms[0]) * clock_hz);
    EXPECT_DOUBLE_EQ(cap.capped, clock_feed_cap(path.segments[0], g.ms[0], clock_hz));
    EXPECT_EQ(g.plan.plan.segments[0].cruise_feed, cap.capped);
    const Trajectory tr = trajectory(g);
    const WindowFigures f = window_figures(g, tr);
    std::printf("capped at %.1f BLU/s (%.5f BLU per clock): %d windows, max deviation %.4f %%, rms %.4f %%\n",
                cap.capped, cap.capped / clock_hz, f.windows, 100 * f.max_deviation, 100 * f.rms_deviation);
    EXPECT_GT(f.windows, 500);
    EXPECT_LE(f.max_deviation, 0.01);
    EXPECT_LE(f.rms_deviation, 0.003);
    EXPECT_NEAR(static_cast<double>(g.run.clocks) / clock_hz / g.plan.plan.ideal_time, 1.0, 0.005);
    expect_exact_landing(path, g.run);
}

TEST(GovernedRun, SlowFeedOfATenThousandthBluPerClock) {
    const Path path = uneven_cubic();
    const double clock_hz = 48e6, feed = 1e-4 * clock_hz;
    const Governed g = govern(path, request(feed, 20000, clock_hz), 2);
    const WindowFigures f = window_figures(g, trajectory(g));
    std::printf("1e-4 BLU per clock: %d windows, max deviation %.4f %%, rms %.4f %%\n", f.windows,
                100 * f.max_deviation, 100 * f.rms_deviation);
    EXPECT_GT(f.windows, 500);
    EXPECT_LE(f.max_deviation, 0.01);
    EXPECT_LE(f.rms_deviation, 0.003);
}

// Paths for the skip test: corners, a reversal, a point segment, a rapid move, 1 to 6 axes.
std::vector<Path> skip_test_paths() { return test::corner_paths(uneven_cubic(), 5); }

TEST(GovernedRun, BulkSkipEqualsClockByClock) {
    int compared = 0;
    for (const Path& path : skip_test_paths()) {
        for (const double feed : {400.0, 20000.0}) {
            FeedRequest req = request(feed, 30000, 2e5);
            req.rapid_feed = 2 * feed;
            const int axes = path.axis_count() == 2 ? 3 : path.axis_count();  // also a path below the core's axes
            const Governed fast = govern(path, req, axes, true);
            const Governed reference = govern(path, req, axes, false);
            EXPECT_EQ(fast.run.clocks, reference.run.clocks);
            EXPECT_EQ(fast.run.iteration_clocks, reference.run.iteration_clocks);
            EXPECT_EQ(fast.run.run.steps, reference.run.run.steps);
            ASSERT_EQ(fast.run.run.segments.size(), reference.run.run.segments.size());
            for (std::size_t i = 0; i < fast.run.run.segments.size(); ++i) {
                EXPECT_EQ(fast.run.run.segments[i].first_tick, reference.run.run.segments[i].first_tick);
            }
            EXPECT_EQ(fast.run.run.total_iterations, reference.run.run.total_iterations);
            expect_exact_landing(path, fast.run);
            compared += static_cast<int>(fast.run.iteration_clocks.size());
            std::printf("%d axes, feed %g: %llu clocks, %zu iterations, identical: %s\n", path.axis_count(), feed,
                        static_cast<unsigned long long>(fast.run.clocks), fast.run.iteration_clocks.size(),
                        fast.run.iteration_clocks == reference.run.iteration_clocks ? "yes" : "no");
        }
    }
    EXPECT_GT(compared, 10000);
}

TEST(GovernedRun, SegmentsFollowWithoutAGap) {
    // A smooth join keeps the feed: the first iteration of the second segment follows the last of
    // the first within the iteration spacing of the cruise.
    const Path path = make_path({"x", "y"}, {bezier({{0, 0}, {4000, 0}}), bezier({{4000, 0}, {8000, 0}, {8000, 4000}})});
    const Governed g = govern(path, request(3000, 30000, 1e6), 2);
    const auto& segs = g.run.run.segments;
    ASSERT_EQ(segs.size(), 2U);
    const std::uint64_t n0 = std::uint64_t{1} << g.ms[0];
    const std::uint64_t last_of_first = g.run.iteration_clocks[n0 - 1];
    EXPECT_EQ(segs[0].first_tick, g.run.iteration_clocks[0]);
    EXPECT_EQ(segs[1].first_tick, g.run.iteration_clocks[n0]);
    const double spacing = static_cast<double>(g.run.iteration_clocks[n0 - 1] - g.run.iteration_clocks[n0 - 2]);
    EXPECT_LE(static_cast<double>(segs[1].first_tick - last_of_first), 3 * spacing + 2);
    const WindowFigures f = window_figures(g, trajectory(g));
    EXPECT_LE(f.max_deviation, 0.01);
}

TEST(NormalizeD1, DoesNotDependOnTheScaleDegree) {
    // run_governed runs each segment at its own degree; the RTL at DEGREE = N.
    std::mt19937_64 rng(9);
    int compared = 0;
    for (int trial = 0; trial < 20; ++trial) {
        const int degree = 1 + trial % 4;
        const Segment segment = random_segment(rng, degree, 3, 200);
        const int m = plan_path(make_path({"x", "y", "z"}, {segment}), Mode::Exact, 0)[0];
        const int scale = 7;
        auto own = make_cascade(segment, Mode::Exact, m, 0);
        auto wide = make_cascade(segment, Mode::Exact, m, scale);
        while (!own->done()) {
            for (int a = 0; a < 3; ++a) {
                ASSERT_EQ(normalize_d1(own->exact_register(a, 1), degree * m),
                          normalize_d1(wide->exact_register(a, 1), scale * m));
                ++compared;
            }
            own->step();
            wide->step();
        }
    }
    EXPECT_GT(compared, 1000);
}

TEST(PlanGovernor, RegistersFollowTheHostRounding) {
    const Path path = make_path({"x", "y"}, {bezier({{0, 0}, {10000, 0}}), bezier({{10000, 0}, {10000, 10000}})});
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    GovernorConfig config;
    config.axes = 2;
    const FeedRequest req = request(2000, 10000, 1e6);
    const GovernorPlan plan = plan_governor(path, ms, config, req);
    ASSERT_EQ(plan.profiles.size(), 2U);
    const double units = config.gain() * std::ldexp(1.0, kNormFracBits + kBudgetShift) / req.clock_hz;
    const auto& sp = plan.plan.segments[0];
    EXPECT_EQ(plan.profiles[0].cruise, static_cast<std::uint64_t>(std::llround(2000 * units)));
    // A corner: the exit is the junction speed (above v_floor = sqrt(A) = 100 BLU/s).
    EXPECT_EQ(plan.profiles[0].exit, static_cast<std::uint64_t>(std::llround(sp.exit_feed * units)));
    EXPECT_EQ(plan.profiles[0].accel, static_cast<std::uint64_t>(std::llround(10000 * units / 1e6)));
    EXPECT_EQ(plan.profiles[0].decel_iteration,
              static_cast<std::uint32_t>(std::floor(plan.plan.arc_lengths[0].u_at(sp.decel_start) * std::ldexp(1.0, ms[0]))));
    // The path end: the exit is v_floor.
    EXPECT_EQ(plan.profiles[1].exit, static_cast<std::uint64_t>(std::llround(100 * units)));
}

TEST(PlanGovernor, BadOptionsAreInputErrors) {
    const Path path = uneven_cubic();
    const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
    GovernorConfig config;
    config.axes = 2;
    const auto fails = [&](const FeedRequest& r, const char* needle) {
        try {
            plan_governor(path, ms, config, r);
            ADD_FAILURE() << "no error for " << needle;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    for (double bad : {0.0, -5.0, nan, inf}) {
        fails(request(bad, 1000, 1e6), "feed");
        fails(request(1000, bad, 1e6), "accel");
        fails(request(1000, 1000, bad), "clock rate");
        FeedRequest r = request(1000, 1000, 1e6);
        r.rapid_feed = bad;
        fails(r, "rapid feed");
    }
    fails(request(2e6, 1000, 1e6), "above one BLU per clock");
    FeedRequest r = request(1000, 1000, 1e6);
    r.rapid_feed = 1.5e6;
    fails(r, "rapid feed");
    fails(request(1000, 1e30, 1e6), "accel");           // a does not fit its register
    fails(request(1e-20, 1e-20, 1e6), "feed");          // Vc rounds to 0
    EXPECT_THROW(plan_governor(path, {ms[0], ms[0]}, config, request(1000, 1000, 1e6)), std::invalid_argument);
    config.axes = 1;
    EXPECT_THROW(plan_governor(path, ms, config, request(1000, 1000, 1e6)), std::invalid_argument);
}

}  // namespace
}  // namespace decas::governor
