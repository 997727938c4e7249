// governor.hpp -- the feed governor in the model (docs/governor.md): the host-side rounding of a
// feed plan to the governor's registers, the governor clock by clock (bit-exact with
// rtl/decas_governor.v), and a governed run of a whole path (tick = clock).
//
// API CONTRACT (written before the implementation; the CLI, the lockstep and the RTL build on
// it). Keep names and meanings; add what is missing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/wide_int.hpp"
#include "decas/planner/feed_plan.hpp"

namespace decas::governor {

// The governor's parameters and derived widths (docs/governor.md section 1). Only AXES matters:
// the norm is floor(|displacement| 2^CF) per axis, independent of the scale degree.
struct GovernorConfig {
    int axes = 3;
    int norm_width() const;     // NW
    int latency() const;        // P = 1 + (axes - 1) * n
    int feed_width() const;     // VW
    int budget_width() const;   // BW
    std::int64_t budget_cap() const;  // 2^(BW-1) - 1
    double gain() const;        // G = K^(axes-1), what the host scales feeds by
    void validate() const;      // std::invalid_argument outside 1 .. kMaxAxes
};

// One segment's profile, as the registers hold it (docs/governor.md sections 3-5).
struct SegmentProfile {
    std::uint64_t cruise = 0;          // Vc
    std::uint64_t exit = 0;            // Vx
    std::uint64_t accel = 0;           // a
    std::uint32_t decel_iteration = 0; // kd
    bool operator==(const SegmentProfile&) const = default;
};
// The 7 load words of a profile (docs/governor.md section 4).
std::vector<std::uint32_t> profile_words(const SegmentProfile& profile);

// Normalized norm input of one axis: floor(|d1| 2^CF / 2^s), s = binary point of the segment.
std::int64_t normalize_d1(const WideInt& d1, int binary_point);
// The pipeline's result for one sample (what c holds P clocks later): x has one entry per axis.
std::int64_t norm_of(const std::vector<std::int64_t>& x);

// What the host asks for (decas run --feed --accel --clock-hz --rapid-feed).
struct FeedRequest {
    double feed = 0;        // F, BLU/s
    double accel = 0;       // A, BLU/s^2
    double clock_hz = 48e6; // H
    std::optional<double> rapid_feed;
    double junction_deviation = 1.0;
};

// A segment whose feed the host lowered because one iteration per clock could not keep up at
// its slowest iteration (the report lists them).
struct FeedCap {
    int segment = 0;
    double requested = 0;   // BLU/s
    double capped = 0;      // BLU/s, = clock_hz * the segment's shortest iteration
};

struct GovernorPlan {
    GovernorConfig config;
    FeedRequest request;
    planner::FeedPlan plan;                 // with the caps applied
    std::vector<SegmentProfile> profiles;   // one per segment
    std::vector<FeedCap> caps;
};

// Plans the feed of `path` (m of every segment in `ms`) and rounds it to registers.
// Throws decas::InputError (exit status 2) for a feed, acceleration or clock that is not a
// positive finite number, a feed above clock_hz BLU/s (one BLU per clock), a register that
// does not fit; the message names the option.
GovernorPlan plan_governor(const Path& path, const std::vector<int>& ms, const GovernorConfig& config,
                           const FeedRequest& request);

// A governed run: every step with the clock of the iteration that made it (tick = clock,
// counted from 0 = the first clock with the first segment active), segment timings whose
// first_tick is the clock of the segment's first iteration. The queue never runs dry (every
// next segment is pending when the one before ends).
struct GovernedRun {
    RunResult run;                  // run.steps[i].tick = clock; run.total_iterations as usual
    std::uint64_t clocks = 0;       // last fire clock + 1
    std::vector<std::uint64_t> iteration_clocks;  // optional trace: the clock of every iteration (when asked)
};
struct GovernedRunOptions {
    bool trace_iterations = false;  // fill iteration_clocks
};
GovernedRun run_governed(const Path& path, const std::vector<int>& ms, const GovernorPlan& plan,
                         const GovernedRunOptions& options = {});

// The governor clock by clock (what the lockstep compares with the RTL every clock).
// The caller feeds the core's view every clock and reads fire().
class Governor {
public:
    explicit Governor(const GovernorConfig& config);
    // Queue a profile (the RTL's shadow buffer: at most one pending).
    void push_profile(const SegmentProfile& profile);
    bool profile_pending() const;
    // The decision of this clock, from the registers (o_ce).
    bool fire() const;
    // One clock edge. busy/activate: the core's o_busy and o_activate this clock; x: the
    // normalized D_1 of every axis this clock (normalize_d1 of the core's registers).
    void clock(bool busy, bool activate, const std::vector<std::int64_t>& x);
    // Registers, for debugging and comparison.
    std::uint64_t feed() const;          // V
    std::int64_t budget() const;         // B
    std::int64_t norm() const;           // c
    bool fault() const;
private:
    struct State;
    std::vector<std::int64_t> pipeline_;  // implementation detail (the model helper decides)
    GovernorConfig config_;
    // ... (helper adds the rest)
};

}  // namespace decas::governor
