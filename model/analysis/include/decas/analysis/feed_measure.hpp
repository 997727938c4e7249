// feed_measure.hpp -- the feed of a governed run measured along the exact curve (docs/feed.md,
// "Measuring the feed"): the speed over every window of 256 BLU of arc length, against the
// planned profile; the path acceleration between neighbouring windows.
//
// Throws std::invalid_argument when the inputs do not belong together (timings not one per
// plan segment, not one clock per iteration, clocks that go back, a clock not > 0, a window
// length not > 0). Nothing else, barring std::bad_alloc.
#pragma once

#include <cstdint>
#include <vector>

#include "decas/formats/report.hpp"
#include "decas/kernel/run.hpp"
#include "decas/planner/feed_plan.hpp"

namespace decas {

inline constexpr double kFeedWindowLength = 256.0;  // BLU of arc length per window

// `iteration_clocks`: the clock of every iteration of the run, in order over all segments
// (GovernedRunOptions::trace_iterations); `timings`: the run's segments (iterations = 2^m);
// `plan`: the feed plan the run followed. Fills everything of FeedReport but the feed, the
// acceleration and the caps, which the caller knows.
FeedReport measure_feed(const planner::FeedPlan& plan, const std::vector<SegmentTiming>& timings,
                        const std::vector<std::uint64_t>& iteration_clocks, double clock_hz,
                        double window_length = kFeedWindowLength);

}  // namespace decas
