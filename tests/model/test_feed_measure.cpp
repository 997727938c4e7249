// tick=clock step files (decas-steps/1 of a feed run) and the feed measurement of
// docs/feed.md "Measuring the feed" on clocks made from a known profile.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "decas/analysis/analyse.hpp"
#include "decas/analysis/feed_measure.hpp"
#include "decas/formats/report.hpp"
#include "decas/formats/steps.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "decas/planner/feed_plan.hpp"

namespace decas {
namespace {

std::string step_error(const std::string& text) {
    try {
        parse_step_file(text, "s.txt");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

const std::string kClockHead = "# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=48000000\n";

TEST(StepFormatClock, RoundTripKeepsTheClockAndItsTicks) {
    StepFile file;
    file.axes = 2;
    file.start = {0, 0};
    file.mode = Mode::Exact;
    file.clock_hz = 48e6;
    file.timings = {{1, 1, 7, 2}, {1, 2, 20, 4}};
    file.steps = {{7, 0, {1, 0}}, {12, 0, {1, 1}}, {21, 1, {0, 1}}, {500, 1, {-1, 0}}};
    const std::string text = format_step_file(file);
    EXPECT_EQ(text.rfind(kClockHead + "# mode=exact\n# segment=0 degree=1 m=1 first_tick=7 iterations=2\n", 0), 0U) << text;
    const StepFile parsed = parse_step_file(text, "s.txt");
    ASSERT_TRUE(parsed.clock_hz);
    EXPECT_EQ(*parsed.clock_hz, 48e6);
    EXPECT_EQ(parsed.steps, file.steps);
    EXPECT_EQ(format_step_file(parsed), text);
    // A fractional clock is written in plain decimals and reads back exactly.
    file.clock_hz = 12345.625;
    EXPECT_NE(format_step_file(file).find("# clock_hz=12345.625\n"), std::string::npos);
    EXPECT_EQ(*parse_step_file(format_step_file(file), "s.txt").clock_hz, 12345.625);
}

TEST(StepFormatClock, ClockRulesAreCheckedNamingTheLine) {
    const std::string timing0 = "# segment=0 degree=1 m=1 first_tick=3 iterations=2\n";
    struct Case { std::string text; std::string expected; };
    const std::vector<Case> cases = {
        {"# decas-steps/1 axes=2 tick=time\n# start=0,0\n", "line 1: expected the header"},
        {"# decas-steps/1 axes=2 tick=clock\n# start=0,0\n", "line 3: a tick=clock file ends before its '# clock_hz=H' line"},
        {"# decas-steps/1 axes=2 tick=clock\n# start=0,0\n0 0 1 0\n", "line 3: expected '# clock_hz=H'"},
        {"# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=0\n", "line 3: clock_hz='0' is not a number > 0"},
        {"# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=-5\n", "clock_hz='-5' is not a number > 0"},
        {"# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=inf\n", "clock_hz='inf' is not a number > 0"},
        {"# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=4x\n", "clock_hz='4x' is not a number > 0"},
        {kClockHead + "# clock_hz=5\n", "line 4: a second '# clock_hz=' line"},
        {"# decas-steps/1 axes=2 tick=iteration\n# start=0,0\n# clock_hz=5\n", "line 3: '# clock_hz=' in a tick=iteration file"},
        // Segment 0 has 2 iterations from clock 3: segment 1 cannot start before clock 5.
        {kClockHead + timing0 + "# segment=1 degree=1 m=1 first_tick=4 iterations=2\n",
         "line 5: segment timing: first_tick=4 leaves segment 0 fewer clocks than its iterations (at least 5 expected"},
        {kClockHead + timing0 + "2 0 1 0\n", "line 5: tick 2 is outside segment 0's clocks 3.."},
        {kClockHead + timing0 + "# segment=1 degree=1 m=1 first_tick=9 iterations=2\n9 0 1 0\n",
         "line 6: tick 9 is outside segment 0's clocks 3..8"},
        {kClockHead + timing0 + "# segment=1 degree=1 m=1 first_tick=9 iterations=2\n4 1 1 0\n",
         "line 6: tick 4 is outside segment 1's clocks 9.."},
        {kClockHead + timing0 + "3 0 1 0\n4 0 1 0\n8 0 1 0\n", "line 7: segment 0 has more step lines than its 2 iterations"},
        {kClockHead + "5 0 1 0\n5 0 1 0\n", "line 5: tick 5 does not increase"},
    };
    for (const Case& c : cases) {
        const std::string message = step_error(c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "input: " << c.text << "\nmessage: " << message;
    }
    // Gaps between segments and idle clocks inside one are fine: the governor waits.
    EXPECT_EQ(step_error(kClockHead + timing0 + "# segment=1 degree=1 m=2 first_tick=40 iterations=4\n3 0 1 0\n30 0 1 0\n"
                                                "41 1 0 1\n1000 1 0 1\n"),
              "");
}

// A line along X of `length` BLU, planned at feed F and acceleration A.
Path line_path(std::int64_t length) {
    Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(Segment{{{0, 0}, {length, 0}}, std::nullopt, false});
    return path;
}

// A cubic whose handles differ in length by a factor of 20: |B'| varies by about 10x.
Path uneven_cubic_path() {
    Path path;
    path.axes = {"X", "Y"};
    path.segments.push_back(Segment{{{0, 0}, {200, 100}, {600, 300}, {20000, 2000}}, std::nullopt, false});
    return path;
}

struct Fixture {
    Path path;
    std::vector<int> ms;
    std::vector<SegmentTiming> timings;
    planner::FeedPlan plan;
};

Fixture plan_of(Path path, double feed, double accel) {
    Fixture f;
    f.path = std::move(path);
    f.ms = plan_path(f.path, Mode::Exact, 0);
    f.timings = segment_timings(f.path, f.ms);
    planner::PlanOptions options;
    options.feed = feed;
    options.accel = accel;
    f.plan = planner::plan_feed(f.path, options);
    return f;
}

// The clocks a perfect governor would give: iteration k of segment i fires at the planned time
// of its end point, rounded to the clock (and kept strictly increasing).
std::vector<std::uint64_t> ideal_clocks(const Fixture& f, double clock_hz) {
    std::vector<std::uint64_t> clocks;
    for (std::size_t i = 0; i < f.timings.size(); ++i) {
        const double n = static_cast<double>(f.timings[i].iterations);
        for (std::uint64_t j = 1; j <= f.timings[i].iterations; ++j) {
            const double s = f.plan.segments[i].start + f.plan.arc_lengths[i].s_at(static_cast<double>(j) / n);
            auto clock = static_cast<std::uint64_t>(std::llround(planner::planned_time_at(f.plan, std::min(s, f.plan.length)) * clock_hz));
            if (!clocks.empty() && clock <= clocks.back()) clock = clocks.back() + 1;
            clocks.push_back(clock);
        }
    }
    return clocks;
}

TEST(FeedMeasure, PerfectClocksMeasureTheFeedTheRampsAndTheTime) {
    const double feed = 4000, accel = 4000, hz = 48e6;
    const Fixture f = plan_of(line_path(20000), feed, accel);
    const std::vector<std::uint64_t> clocks = ideal_clocks(f, hz);
    const FeedReport r = measure_feed(f.plan, f.timings, clocks, hz);
    // 20000 BLU make 78 full windows; the ramps take F^2 / 2A = 2000 BLU at each end, so windows
    // 8 (from 2048 BLU) to 69 (to 17920 BLU) are at cruise. The ramps span whole windows, whose
    // mean speeds then differ by exactly A times their time middles' distance.
    EXPECT_EQ(r.windows_total, 78U);
    EXPECT_EQ(r.windows, 62U);
    ASSERT_TRUE(r.window_max_deviation && r.window_rms_deviation && r.max_path_accel);
    EXPECT_LT(*r.window_max_deviation, 1e-5);
    EXPECT_LT(*r.window_rms_deviation, 1e-5);
    EXPECT_NEAR(*r.max_path_accel, accel, 0.02 * accel);
    EXPECT_DOUBLE_EQ(r.ideal_time_s, f.plan.ideal_time);
    EXPECT_NEAR(r.ideal_time_s, feed / accel + 20000 / feed, 1e-9);
    ASSERT_EQ(r.window_speed.size(), 78U);
    EXPECT_NEAR(r.window_speed[40], feed, 1e-3 * feed);
    EXPECT_EQ(r.profile_s.size(), r.profile_speed.size());
}

TEST(FeedMeasure, SeesASlowStretchAndTheUngovernedParametricSpeed) {
    const double feed = 4000, accel = 40000, hz = 48e6;
    const Fixture f = plan_of(line_path(20000), feed, accel);
    std::vector<std::uint64_t> clocks = ideal_clocks(f, hz);
    // 2 % slower over the iterations of 10240..10496 BLU (window 40): shift every later clock.
    const double n = static_cast<double>(f.timings[0].iterations);
    std::uint64_t delay = 0;
    for (std::size_t k = 0; k < clocks.size(); ++k) {
        const double s = f.plan.arc_lengths[0].s_at(static_cast<double>(k + 1) / n);
        const double step = s - f.plan.arc_lengths[0].s_at(static_cast<double>(k) / n);
        if (s > 10240 && s <= 10496) delay += static_cast<std::uint64_t>(std::llround(0.02 * step / feed * hz));
        clocks[k] += delay;
    }
    const FeedReport slow = measure_feed(f.plan, f.timings, clocks, hz);
    ASSERT_TRUE(slow.window_max_deviation);
    EXPECT_NEAR(*slow.window_max_deviation, 0.02 / 1.02, 2e-4);

    // The core alone: one iteration per clock, so the tool follows |B'(u)|. On a cubic whose
    // parametric speed varies about tenfold, the windows see it.
    const Fixture cubic = plan_of(uneven_cubic_path(), feed, accel);
    const std::uint64_t total = cubic.timings[0].iterations;
    const double clocks_per_iteration = cubic.plan.ideal_time * hz / static_cast<double>(total);
    std::vector<std::uint64_t> ungoverned;
    for (std::uint64_t k = 0; k < total; ++k) {
        ungoverned.push_back(static_cast<std::uint64_t>(std::llround(static_cast<double>(k + 1) * clocks_per_iteration)));
    }
    const FeedReport bad = measure_feed(cubic.plan, cubic.timings, ungoverned, hz);
    ASSERT_TRUE(bad.window_max_deviation);
    EXPECT_GT(*bad.window_max_deviation, 0.3);
    const FeedReport good = measure_feed(cubic.plan, cubic.timings, ideal_clocks(cubic, hz), hz);
    EXPECT_LT(*good.window_max_deviation, 1e-4);
}

TEST(FeedMeasure, InputsThatDoNotBelongTogetherAreRefused) {
    const Fixture f = plan_of(line_path(1000), 4000, 40000);
    std::vector<std::uint64_t> clocks = ideal_clocks(f, 48e6);
    EXPECT_THROW(measure_feed(f.plan, f.timings, std::vector<std::uint64_t>(clocks.begin(), clocks.end() - 1), 48e6),
                 std::invalid_argument);
    EXPECT_THROW(measure_feed(f.plan, {}, clocks, 48e6), std::invalid_argument);
    EXPECT_THROW(measure_feed(f.plan, f.timings, clocks, 0), std::invalid_argument);
    std::swap(clocks[3], clocks[4]);
    EXPECT_THROW(measure_feed(f.plan, f.timings, clocks, 48e6), std::invalid_argument);
    // Shorter than a window: no window, no deviation figure, no acceleration.
    const Fixture tiny = plan_of(line_path(100), 4000, 40000);
    const FeedReport r = measure_feed(tiny.plan, tiny.timings, ideal_clocks(tiny, 48e6), 48e6);
    EXPECT_EQ(r.windows_total, 0U);
    EXPECT_FALSE(r.window_max_deviation);
    EXPECT_FALSE(r.max_path_accel);
}

TEST(FeedReportJson, KeysOfAFeedRun) {
    Report report;
    report.clock_hz = 48e6;
    report.time_s = 1.5;
    FeedReport feed;
    feed.feed = 4000;
    feed.accel = 40000;
    feed.ideal_time_s = 1.49;
    feed.window_max_deviation = 0.004;
    feed.window_rms_deviation = 0.001;
    feed.max_path_accel = 40100;
    feed.windows = 7;
    feed.windows_total = 9;
    feed.window_length = 256;
    feed.caps = {{2, 4000, 3100.5}};
    report.feed = feed;
    const std::string json = report_to_json(report);
    for (const char* key : {"\"clock_hz\": 48000000", "\"time_s\": 1.5", "\"ideal_time_s\": 1.49", "\"feed_window_max_deviation\": 0.004",
                            "\"feed_window_rms_deviation\": 0.001", "\"max_path_accel\": 40100", "\"feed_windows\": 7",
                            "\"feed_windows_total\": 9", "\"feed_window_length\": 256.0", "\"capped\": 3100.5"}) {
        EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
    }
    EXPECT_EQ(report_to_json(Report{}).find("clock_hz"), std::string::npos);
}

TEST(AnalysisClock, ClockStepsGiveTimeAndIterationsAndAxisErrorsThroughTheTrace) {
    // The model's own run, its ticks respaced to clocks: iteration k at clock 3k + 5.
    const Path path = line_path(300);
    RunResult run = run_path(path, RunOptions{});
    std::vector<std::uint64_t> clocks;
    for (std::uint64_t k = 0; k < run.total_iterations; ++k) clocks.push_back(3 * k + 5);
    AnalysisOptions with_run;
    with_run.run = &run;
    const Report iteration_report = analyse(path, make_step_file(path, run), with_run);
    for (auto& t : run.segments) t.first_tick = 3 * t.first_tick + 5;
    for (auto& s : run.steps) s.tick = 3 * s.tick + 5;
    StepFile file = make_step_file(path, run);
    file.clock_hz = 1000;
    AnalysisOptions options;
    options.run = &run;
    options.iteration_clocks = &clocks;
    const Report report = analyse(path, file, options);
    ASSERT_TRUE(report.clock_hz && report.time_s && report.max_axis_error);
    EXPECT_EQ(*report.time_s, static_cast<double>(run.steps.back().tick) / 1000);
    EXPECT_EQ(*report.max_axis_error, *iteration_report.max_axis_error);
    std::vector<std::uint64_t> short_trace(clocks.begin(), clocks.end() - 1);
    options.iteration_clocks = &short_trace;
    EXPECT_THROW(analyse(path, file, options), std::invalid_argument);
    const Report checked = analyse(path, parse_step_file(format_step_file(file), "s.txt"), AnalysisOptions{});
    EXPECT_EQ(checked.iterations, run.total_iterations);
    EXPECT_EQ(checked.max_contour_error, report.max_contour_error);
    EXPECT_FALSE(checked.max_axis_error);
}

}  // namespace
}  // namespace decas
