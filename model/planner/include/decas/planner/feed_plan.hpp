// feed_plan.hpp -- the host-side path planner of the feed governor (docs/feed.md): for a whole
// path, the arc length of every segment, the speed limit of every join (junction deviation),
// and per segment a trapezoid (or triangle) speed profile over its arc length: entry, cruise and
// exit feed, the path acceleration and the arc length at which deceleration starts. Floating
// point; the governor rounds these values to its registers.
//
// Throws: plan_feed throws decas::InputError for bad options (a feed, acceleration, rapid feed or
// normal acceleration that is not a positive finite number, a junction deviation that is
// negative or not finite, a tangent tolerance outside [0, pi/2)): they come from the user. It
// throws std::invalid_argument for a path that breaks the path rules (validate_path; no segment,
// no axis, a bad segment, a non-positive segment feed): the caller validates paths when it
// reads them, so that is a bug. planned_speed, planned_time_at and locate throw
// std::out_of_range for an arc length outside [0, length] (NaN included). junction_speed and
// end_tangent throw nothing.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/planner/arc_length.hpp"

namespace decas::planner {

struct PlanOptions {
    double feed = 0;                    // F, BLU/s: the path speed of every non-rapid segment
    double accel = 0;                   // A, BLU/s^2: the path (tangential) acceleration limit
    std::optional<double> rapid_feed;   // BLU/s for rapid segments; default: feed
    // delta of the junction rule, BLU: the junction speed is the one at which a circle tangent
    // to both segments, delta from the corner, is run at centripetal acceleration A. 1 BLU:
    // grbl's 0.01 mm default at 100 BLU/mm, and of the order of the lattice bound (docs/feed.md,
    // "Junctions").
    double junction_deviation = 1.0;
    // Joins whose tangents turn by at most this (radians) are tangent-continuous and keep the
    // full feed; a turn within this of pi is a reversal and stops. 0.01 rad (0.57 degrees): the
    // kink that rounding the control points to BLU can put into a smooth join of 2-axis handles
    // about 300 BLU long (docs/feed.md, "Junctions").
    double tangent_tolerance = 0.01;
    // a_n, BLU/s^2: caps a segment at sqrt(a_n * r), r its smallest radius of curvature. Off
    // when empty.
    std::optional<double> normal_accel;
};

// Why a segment's cruise feed limit is what it is.
enum class FeedLimit { Feed, SegmentFeed, Rapid, NormalAccel };

struct SegmentPlan {
    double start = 0;        // arc length of the path at the segment's start, BLU
    double start_time = 0;   // planned time at the segment's start, s
    double length = 0;       // BLU
    double feed_cap = 0;     // the most this segment may run at, BLU/s
    FeedLimit limited_by = FeedLimit::Feed;
    double entry_feed = 0;   // BLU/s at s = 0 of the segment
    double cruise_feed = 0;  // BLU/s; for a triangle the peak, below feed_cap
    double exit_feed = 0;    // BLU/s at s = length
    double accel = 0;        // BLU/s^2, both ramps
    double accel_end = 0;    // arc length from the segment start where cruise begins, BLU
    double decel_start = 0;  // arc length from the segment start where deceleration begins, BLU
    bool triangle = false;   // the segment is too short to reach feed_cap
    double time = 0;         // s, the profile's duration
};

// The join before segment i (i = 0: the path start; i = segments: the path end).
struct Junction {
    double turn_angle = 0;  // radians between the tangents, 0 straight on, pi a reversal
    double limit = 0;       // the junction rule's speed (infinite for tangent-continuous joins)
    double feed = 0;        // the planned speed there, BLU/s
};

struct FeedPlan {
    std::vector<SegmentPlan> segments;  // one per path segment
    std::vector<Junction> junctions;    // segments.size() + 1
    std::vector<ArcLength> arc_lengths; // one per path segment: s(u), u(s)
    double length = 0;                  // BLU
    double ideal_time = 0;              // s, the sum of the segment times
};

// Plans `path` with `options` (docs/feed.md, "Passes").
FeedPlan plan_feed(const Path& path, const PlanOptions& options);

// The junction rule: the speed at a join whose tangents turn by `turn_angle` radians,
// sqrt(accel * deviation * sin(theta/2) / (1 - sin(theta/2))) with theta = pi - turn_angle the
// angle between the two segments at the corner. Infinite for turn_angle 0, 0 for pi. Throws
// nothing.
double junction_speed(double turn_angle, double accel, double deviation);

// The unit tangent of a segment leaving its start (at_end false) or arriving at its end: the
// direction of the first non-zero derivative there. Empty for a segment of equal points.
std::vector<double> end_tangent(const Segment& segment, bool at_end);

// The planned speed at arc length s of the path (0 <= s <= plan.length), BLU/s; at a join the
// speed there.
double planned_speed(const FeedPlan& plan, double s);

// The planned time at which the tool passes arc length s, seconds from the start.
double planned_time_at(const FeedPlan& plan, double s);

// Where arc length s of the path lies: the segment (at a join, the later one) and the
// parameter u in it, u = arc_lengths[segment].u_at(offset).
struct PathLocation {
    std::size_t segment = 0;
    double offset = 0;  // arc length from the segment's start, BLU
    double u = 0;
};
PathLocation locate(const FeedPlan& plan, double s);

}  // namespace decas::planner
