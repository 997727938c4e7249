// feed_plan.cpp -- junction speeds, backward and forward passes, trapezoid profiles
// (feed_plan.hpp, docs/feed.md).
#include "decas/planner/feed_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"
#include "number_text.hpp"
#include "decas/kernel/errors.hpp"

namespace decas::planner {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

void require_positive(double value, const char* name, const char* unit) {
    if (!(std::isfinite(value) && value > 0)) {
        throw InputError(std::string("plan option ") + name + ": must be a positive finite number (" + unit +
                         "), got " + number_text(value));
    }
}

void check_options(const PlanOptions& options) {
    require_positive(options.feed, "feed", "BLU/s");
    require_positive(options.accel, "accel", "BLU/s^2");
    if (options.rapid_feed) require_positive(*options.rapid_feed, "rapid feed", "BLU/s");
    if (options.normal_accel) require_positive(*options.normal_accel, "normal accel", "BLU/s^2");
    if (!(std::isfinite(options.junction_deviation) && options.junction_deviation >= 0)) {
        throw InputError("plan option junction deviation: must be a finite number >= 0 (BLU), got " +
                         number_text(options.junction_deviation));
    }
    if (!(options.tangent_tolerance >= 0 && options.tangent_tolerance < std::numbers::pi / 2)) {
        throw InputError("plan option tangent tolerance: must lie in [0, pi/2) radians, got " +
                         number_text(options.tangent_tolerance));
    }
}

void check_path(const Path& path) {
    const auto fail = [](const std::string& what) {
        throw std::invalid_argument("decas::planner::plan_feed: the path breaks the path rules: " + what);
    };
    const int axes = path.axis_count();
    if (axes < 1 || axes > kMaxAxes) fail(std::to_string(axes) + " axes");
    if (path.segments.empty()) fail("no segment");
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& segment = path.segments[i];
        const std::string where = "segment " + std::to_string(i) + ": ";
        if (segment.points.size() < 2 || segment.degree() > kMaxDegree) fail(where + "degree");
        for (const Point& p : segment.points) {
            if (static_cast<int>(p.size()) != axes) fail(where + "point size");
        }
        if (segment.feed && !(*segment.feed > 0)) fail(where + "feed");
        if (i > 0 && segment.points.front() != path.segments[i - 1].points.back()) fail(where + "continuity");
    }
}

// The first non-zero forward difference of the control points at the start, exactly in
// integers: the direction in which B(u) - B(0) leaves, since B(u) - B(0) ~ u^j Delta^j P_0.
std::vector<double> start_direction(const std::vector<Point>& points) {
    const std::size_t axes = points.front().size();
    for (std::size_t order = 1; order < points.size(); ++order) {
        std::vector<std::int64_t> difference(axes, 0);
        std::int64_t binomial = 1;  // C(order, i)
        for (std::size_t i = 0; i <= order; ++i) {
            const std::int64_t sign = ((order - i) % 2 == 0) ? 1 : -1;
            for (std::size_t a = 0; a < axes; ++a) difference[a] += sign * binomial * points[i][a];
            binomial = binomial * static_cast<std::int64_t>(order - i) / static_cast<std::int64_t>(i + 1);
        }
        double norm2 = 0;
        for (auto d : difference) norm2 += static_cast<double>(d) * static_cast<double>(d);
        if (norm2 > 0) {
            std::vector<double> unit(axes);
            const double norm = std::sqrt(norm2);
            for (std::size_t a = 0; a < axes; ++a) unit[a] = static_cast<double>(difference[a]) / norm;
            return unit;
        }
    }
    return {};
}

// The angle between two unit vectors, 2 atan2(|a - b|, |a + b|): accurate near 0 and near pi,
// where acos of the dot product is not.
double angle_between(const std::vector<double>& a, const std::vector<double>& b) {
    double minus = 0, plus = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        minus += (a[k] - b[k]) * (a[k] - b[k]);
        plus += (a[k] + b[k]) * (a[k] + b[k]);
    }
    return 2 * std::atan2(std::sqrt(minus), std::sqrt(plus));
}

double ramp_speed(double from, double accel, double distance) {
    return std::sqrt(from * from + 2 * accel * std::max(distance, 0.0));
}

std::size_t segment_at(const FeedPlan& plan, double s, const char* function) {
    if (!(s >= 0 && s <= plan.length) || plan.segments.empty()) {
        throw std::out_of_range(std::string("decas::planner::") + function + ": s = " + number_text(s) +
                                " is outside [0, " + number_text(plan.length) + "]");
    }
    const auto it = std::upper_bound(plan.segments.begin(), plan.segments.end(), s,
                                     [](double value, const SegmentPlan& segment) { return value < segment.start; });
    return static_cast<std::size_t>(it - plan.segments.begin()) - 1;
}

// Arc length from the segment's start; the path's end is the last segment's end exactly (the
// sum of the lengths may differ from start + length in the last bit, and near a stop the speed
// is sqrt(2 A d), sensitive to such a difference).
double offset_in(const FeedPlan& plan, const SegmentPlan& segment, double s) {
    if (s == plan.length && &segment == &plan.segments.back()) return segment.length;
    return std::clamp(s - segment.start, 0.0, segment.length);
}

}  // namespace

double junction_speed(double turn_angle, double accel, double deviation) {
    // sin(theta/2) = cos(turn/2); 1 - cos(turn/2) = 2 sin^2(turn/4) without cancellation.
    if (turn_angle >= std::numbers::pi) return 0;
    const double sin_half = std::cos(0.5 * turn_angle);
    const double one_minus = 2 * std::pow(std::sin(0.25 * turn_angle), 2);
    if (one_minus <= 0) return kInfinity;
    if (sin_half <= 0) return 0;
    return std::sqrt(accel * deviation * sin_half / one_minus);
}

std::vector<double> end_tangent(const Segment& segment, bool at_end) {
    if (segment.points.size() < 2) return {};
    if (!at_end) return start_direction(segment.points);
    // Arriving at the end is leaving the reversed curve's start, backwards.
    std::vector<Point> reversed(segment.points.rbegin(), segment.points.rend());
    std::vector<double> direction = start_direction(reversed);
    for (double& d : direction) d = -d;
    return direction;
}

FeedPlan plan_feed(const Path& path, const PlanOptions& options) {
    check_options(options);
    check_path(path);
    // The arc length, the governor's norm and its hardware work on polynomial segments.
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        if (path.segments[i].rational()) {
            throw InputError("segment " + std::to_string(i) +
                             " is rational (it has weights): the feed planner and governor take polynomial segments "
                             "only; import arcs as cubics (--arcs cubic) to run with a feed");
        }
    }
    const std::size_t n = path.segments.size();
    const double accel = options.accel;
    FeedPlan plan;
    plan.segments.resize(n);
    plan.junctions.resize(n + 1);
    plan.arc_lengths.reserve(n);

    for (std::size_t i = 0; i < n; ++i) {
        const Segment& segment = path.segments[i];
        plan.arc_lengths.emplace_back(segment);
        SegmentPlan& sp = plan.segments[i];
        sp.start = plan.length;
        sp.length = plan.arc_lengths[i].length();
        plan.length += sp.length;
        sp.accel = accel;
        sp.feed_cap = segment.rapid ? options.rapid_feed.value_or(options.feed) : options.feed;
        sp.limited_by = segment.rapid ? FeedLimit::Rapid : FeedLimit::Feed;
        if (segment.feed && *segment.feed < sp.feed_cap) {
            sp.feed_cap = *segment.feed;
            sp.limited_by = FeedLimit::SegmentFeed;
        }
        if (options.normal_accel && !plan.arc_lengths[i].is_point()) {
            const double curve_cap = std::sqrt(*options.normal_accel * plan.arc_lengths[i].min_radius_of_curvature());
            if (curve_cap < sp.feed_cap) {
                sp.feed_cap = curve_cap;
                sp.limited_by = FeedLimit::NormalAccel;
            }
        }
    }

    // Speed limit of every join: the junction rule between the nearest segments that move on
    // either side (segments of equal points do not turn the tool), and both segments' caps.
    std::vector<double> node_limit(n + 1, 0.0);
    std::vector<std::size_t> previous_moving(n + 1, n);  // n: none before join i
    for (std::size_t i = 1; i <= n; ++i) {
        previous_moving[i] = plan.arc_lengths[i - 1].is_point() ? previous_moving[i - 1] : i - 1;
    }
    std::size_t next_moving = n;  // n: none from segment i on
    for (std::size_t i = n; i-- > 1;) {
        if (!plan.arc_lengths[i].is_point()) next_moving = i;
        const std::size_t p = previous_moving[i], q = next_moving;
        Junction& junction = plan.junctions[i];
        if (p == n || q == n) continue;  // only points before or after: a path end, speed 0
        junction.turn_angle =
            angle_between(end_tangent(path.segments[p], true), end_tangent(path.segments[q], false));
        if (junction.turn_angle <= options.tangent_tolerance) {
            junction.limit = kInfinity;
        } else if (junction.turn_angle >= std::numbers::pi - options.tangent_tolerance) {
            junction.limit = 0;
        } else {
            junction.limit = junction_speed(junction.turn_angle, accel, options.junction_deviation);
        }
        node_limit[i] = std::min({junction.limit, plan.segments[p].feed_cap, plan.segments[q].feed_cap});
    }

    // Backward pass: every join may be left no faster than the rest of the path can still stop
    // and slow for each join ahead. Forward pass: no join is reached faster than the tool can
    // accelerate to from the one before.
    std::vector<double> v = node_limit;
    for (std::size_t i = n; i-- > 0;) v[i] = std::min(v[i], ramp_speed(v[i + 1], accel, plan.segments[i].length));
    for (std::size_t i = 0; i < n; ++i) v[i + 1] = std::min(v[i + 1], ramp_speed(v[i], accel, plan.segments[i].length));
    for (std::size_t i = 0; i <= n; ++i) plan.junctions[i].feed = v[i];

    for (std::size_t i = 0; i < n; ++i) {
        SegmentPlan& sp = plan.segments[i];
        const double entry = v[i], exit = v[i + 1], length = sp.length;
        sp.entry_feed = entry;
        sp.exit_feed = exit;
        sp.start_time = plan.ideal_time;
        if (length == 0) {
            sp.cruise_feed = entry;
            continue;
        }
        // The peak of a profile that accelerates from `entry` and decelerates to `exit` over the
        // whole length: peak^2 - entry^2 + peak^2 - exit^2 = 2 A L.
        const double peak2 = accel * length + 0.5 * (entry * entry + exit * exit);
        if (peak2 >= sp.feed_cap * sp.feed_cap) {
            sp.cruise_feed = sp.feed_cap;
            const double cruise2 = sp.cruise_feed * sp.cruise_feed;
            sp.accel_end = std::clamp((cruise2 - entry * entry) / (2 * accel), 0.0, length);
            sp.decel_start = std::clamp(length - (cruise2 - exit * exit) / (2 * accel), sp.accel_end, length);
        } else {
            sp.triangle = true;
            sp.cruise_feed = std::sqrt(peak2);
            sp.accel_end = std::clamp((peak2 - entry * entry) / (2 * accel), 0.0, length);
            sp.decel_start = sp.accel_end;
        }
        sp.time = (sp.cruise_feed - entry) / accel + (sp.decel_start - sp.accel_end) / sp.cruise_feed +
                  (sp.cruise_feed - exit) / accel;
        plan.ideal_time += sp.time;
    }
    return plan;
}

double planned_speed(const FeedPlan& plan, double s) {
    const SegmentPlan& sp = plan.segments[segment_at(plan, s, "planned_speed")];
    const double x = offset_in(plan, sp, s);
    if (sp.length == 0) return sp.entry_feed;
    if (x <= sp.accel_end) return std::min(sp.cruise_feed, ramp_speed(sp.entry_feed, sp.accel, x));
    if (x <= sp.decel_start) return sp.cruise_feed;
    return std::min(sp.cruise_feed, ramp_speed(sp.exit_feed, sp.accel, sp.length - x));
}

double planned_time_at(const FeedPlan& plan, double s) {
    const SegmentPlan& sp = plan.segments[segment_at(plan, s, "planned_time_at")];
    const double x = offset_in(plan, sp, s);
    if (sp.length == 0) return sp.start_time;
    const double speed = planned_speed(plan, s);
    if (x <= sp.accel_end) return sp.start_time + (speed - sp.entry_feed) / sp.accel;
    const double ramp_up = (sp.cruise_feed - sp.entry_feed) / sp.accel;
    if (x <= sp.decel_start) return sp.start_time + ramp_up + (x - sp.accel_end) / sp.cruise_feed;
    return sp.start_time + ramp_up + (sp.decel_start - sp.accel_end) / sp.cruise_feed +
           (sp.cruise_feed - speed) / sp.accel;
}

PathLocation locate(const FeedPlan& plan, double s) {
    PathLocation location;
    location.segment = segment_at(plan, s, "locate");
    const SegmentPlan& sp = plan.segments[location.segment];
    location.offset = offset_in(plan, sp, s);
    location.u = plan.arc_lengths[location.segment].u_at(std::min(location.offset, plan.arc_lengths[location.segment].length()));
    return location;
}

}  // namespace decas::planner
