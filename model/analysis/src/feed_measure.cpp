// feed_measure.cpp -- the speed along the exact curve of a governed run, window by window
// (docs/feed.md, "Measuring the feed").
#include "decas/analysis/feed_measure.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace decas {

namespace {

// The time (s) at which the tool passes arc length x of the path: position j of segment i (u =
// j / 2^m, after j of its iterations) is reached at the clock of that iteration; between two
// positions the time is interpolated linearly in arc length.
class PassingTime {
public:
    PassingTime(const planner::FeedPlan& plan, const std::vector<SegmentTiming>& timings,
                const std::vector<std::uint64_t>& clocks, double clock_hz)
        : plan_(plan), timings_(timings), clocks_(clocks), clock_hz_(clock_hz) {
        std::uint64_t base = 0;
        for (const SegmentTiming& t : timings) {
            first_iteration_.push_back(base);
            base += t.iterations;
        }
        if (base != clocks.size()) {
            throw std::invalid_argument("measure_feed: " + std::to_string(clocks.size()) + " iteration clocks for " +
                                        std::to_string(base) + " iterations");
        }
    }

    double at(double x) const {
        const planner::PathLocation where = planner::locate(plan_, std::min(x, plan_.length));
        const std::size_t i = where.segment;
        const double n = static_cast<double>(timings_[i].iterations);
        const double q = std::floor(where.u * n);
        const std::uint64_t j = static_cast<std::uint64_t>(std::clamp(q, 0.0, n - 1));
        const planner::ArcLength& arc = plan_.arc_lengths[i];
        const double s0 = arc.s_at(static_cast<double>(j) / n);
        const double s1 = arc.s_at(static_cast<double>(j + 1) / n);
        const double t0 = position_time(first_iteration_[i] + j);
        const double t1 = position_time(first_iteration_[i] + j + 1);
        if (!(s1 > s0)) return t1;
        const double f = std::clamp((where.offset - s0) / (s1 - s0), 0.0, 1.0);
        return t0 + (t1 - t0) * f;
    }

private:
    // The time of the position after `k` iterations of the whole run (k = 0: the start, taken
    // one clock before the first iteration).
    double position_time(std::uint64_t k) const {
        if (k == 0) return (static_cast<double>(clocks_.front()) - 1.0) / clock_hz_;
        return static_cast<double>(clocks_[k - 1]) / clock_hz_;
    }

    const planner::FeedPlan& plan_;
    const std::vector<SegmentTiming>& timings_;
    const std::vector<std::uint64_t>& clocks_;
    double clock_hz_;
    std::vector<std::uint64_t> first_iteration_;
};

// Whether the planned speed is one cruise feed over all of [a, b] (no ramp, no junction
// slow-down): every segment of positive length that [a, b] overlaps is in its cruise part there,
// all at the same cruise feed. Sets `cruise`. `segment` is a hint, the first segment that may
// overlap, moved on as windows advance.
bool cruise_throughout(const planner::FeedPlan& plan, double a, double b, std::size_t& segment, double& cruise) {
    while (segment < plan.segments.size() && plan.segments[segment].start + plan.segments[segment].length <= a) ++segment;
    bool found = false;
    for (std::size_t i = segment; i < plan.segments.size() && plan.segments[i].start < b; ++i) {
        const planner::SegmentPlan& p = plan.segments[i];
        if (p.length <= 0) continue;
        const double lo = std::max(a, p.start) - p.start;
        const double hi = std::min(b, p.start + p.length) - p.start;
        if (hi <= lo) continue;
        const double slack = 1e-9 * std::max(1.0, p.length);  // the ramp ends are rounded doubles
        if (p.triangle || lo < p.accel_end - slack || hi > p.decel_start + slack) return false;
        if (found && std::fabs(p.cruise_feed - cruise) > 1e-12 * cruise) return false;
        cruise = p.cruise_feed;
        found = true;
    }
    return found;
}

}  // namespace

FeedReport measure_feed(const planner::FeedPlan& plan, const std::vector<SegmentTiming>& timings,
                        const std::vector<std::uint64_t>& iteration_clocks, double clock_hz, double window_length) {
    if (timings.size() != plan.segments.size()) {
        throw std::invalid_argument("measure_feed: " + std::to_string(timings.size()) + " segment timings for " +
                                    std::to_string(plan.segments.size()) + " planned segments");
    }
    if (!(clock_hz > 0) || !(window_length > 0)) throw std::invalid_argument("measure_feed: clock and window must be > 0");
    if (!std::is_sorted(iteration_clocks.begin(), iteration_clocks.end()) ||
        std::adjacent_find(iteration_clocks.begin(), iteration_clocks.end()) != iteration_clocks.end()) {
        throw std::invalid_argument("measure_feed: the iteration clocks do not increase");
    }
    FeedReport report;
    report.ideal_time_s = plan.ideal_time;
    report.window_length = window_length;

    constexpr int kProfileSamples = 2000;
    for (int k = 0; k <= kProfileSamples; ++k) {
        const double s = plan.length * k / kProfileSamples;
        report.profile_s.push_back(s);
        report.profile_speed.push_back(planner::planned_speed(plan, s));
    }
    if (iteration_clocks.empty()) return report;

    const PassingTime passing(plan, timings, iteration_clocks, clock_hz);
    const std::uint64_t windows = static_cast<std::uint64_t>(std::floor(plan.length / window_length));
    report.windows_total = windows;
    std::vector<double> times;  // passing time of every window boundary
    for (std::uint64_t w = 0; w <= windows && windows > 0; ++w) times.push_back(passing.at(static_cast<double>(w) * window_length));

    double max_deviation = 0, sum_squares = 0;
    std::size_t segment_hint = 0;
    for (std::uint64_t w = 0; w < windows; ++w) {
        const double a = static_cast<double>(w) * window_length, b = a + window_length;
        const double speed = window_length / (times[w + 1] - times[w]);
        report.window_centre.push_back(0.5 * (a + b));
        report.window_speed.push_back(speed);
        report.window_planned.push_back(window_length / (planner::planned_time_at(plan, b) - planner::planned_time_at(plan, a)));
        double cruise = 0;
        if (cruise_throughout(plan, a, b, segment_hint, cruise)) {
            const double deviation = speed / cruise - 1.0;
            max_deviation = std::max(max_deviation, std::fabs(deviation));
            sum_squares += deviation * deviation;
            ++report.windows;
        }
    }
    if (report.windows > 0) {
        report.window_max_deviation = max_deviation;
        report.window_rms_deviation = std::sqrt(sum_squares / static_cast<double>(report.windows));
    }
    // A window's mean speed is the speed at the middle of its time span under a constant
    // acceleration, so the difference quotient between neighbouring windows' time middles
    // measures the acceleration without a bias on the ramps.
    if (windows >= 2) {
        double max_accel = 0;
        for (std::uint64_t w = 0; w + 1 < windows; ++w) {
            const double dv = report.window_speed[w + 1] - report.window_speed[w];
            const double dt = 0.5 * (times[w + 2] - times[w]);
            max_accel = std::max(max_accel, std::fabs(dv / dt));
        }
        report.max_path_accel = max_accel;
    }
    return report;
}

}  // namespace decas
