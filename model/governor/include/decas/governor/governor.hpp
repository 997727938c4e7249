// governor.hpp -- the feed governor in the model (docs/governor.md): the host-side rounding of a
// feed plan to the governor's registers, the governor clock by clock (bit-exact with
// rtl/decas_governor.v), and a governed run of a whole path (tick = clock).
//
// Errors: GovernorConfig::validate and the Governor/GovernorControl/NormPipeline constructors
// throw std::invalid_argument for axes outside 1 .. kMaxAxes; Governor::push_profile and
// GovernorControl::push_profile throw std::logic_error when a profile is already pending (the
// RTL's load port is not ready then); norm_of throws std::invalid_argument for a vector of
// 0 or more than kMaxAxes entries or an entry outside 0 .. 2^(CF+1)-1; normalize_d1 throws
// std::invalid_argument for a negative binary point. plan_governor throws decas::InputError for
// bad options (below) and std::invalid_argument for `ms` not one per segment; run_governed throws
// std::invalid_argument when `ms` or the plan does not match the path, and
// decas::InternalError if the governed run does not end (a profile that never fires).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "decas/kernel/core_config.hpp"
#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/wide_int.hpp"
#include "decas/planner/feed_plan.hpp"

namespace decas::governor {

__extension__ typedef __int128 int128;  // GCC/Clang's 128-bit integer (an extension), for the bulk skip
__extension__ typedef unsigned __int128 uint128;  // and unsigned, for the stop ahead's wide registers

// Constants of rtl/decas_defs.vh (docs/governor.md section 1).
inline constexpr int kNormFracBits = DECAS_GOV_NORM_FRAC_BITS;   // CF
inline constexpr int kCordicStages = DECAS_GOV_CORDIC_STAGES;    // n
inline constexpr int kBudgetShift = DECAS_GOV_BUDGET_SHIFT;      // SH
inline constexpr int kProfileWords = DECAS_GOV_PROFILE_WORDS;
inline constexpr int kProfileLenWord = DECAS_GOV_PROFILE_LEN_WORD;  // L: words kProfileLenWord (low) and + 1 (high)
inline constexpr int kStopShift = DECAS_GOV_STOP_SHIFT;            // D's units: 2^-14 norm units
inline constexpr int kStopAheadLog2 = DECAS_GOV_STOP_AHEAD_LOG2;   // R's bits above L's
inline constexpr int kStopFloorLog2 = DECAS_GOV_STOP_FLOOR_LOG2;   // the floor of D, norm units (log2)
// GAIN_Q16_j = round(K^j 2^16), j = 1 .. 4: kGainQ16[j - 1].
inline constexpr std::array<std::int64_t, 4> kGainQ16 = {DECAS_GOV_GAIN_Q16_1, DECAS_GOV_GAIN_Q16_2,
                                                         DECAS_GOV_GAIN_Q16_3, DECAS_GOV_GAIN_Q16_4};
// The governor's o_fault_code.
enum class GovernorFault : int { None = DECAS_GOV_FAULT_NONE, NoProfile = DECAS_GOV_FAULT_NO_PROFILE };

// K = prod_{i < stages} sqrt(1 + 2^-2i), the gain of one vectoring CORDIC. Throws nothing.
double cordic_gain(int stages = kCordicStages);

// The governor's parameters and derived widths (docs/governor.md section 1). Only AXES matters:
// the norm is floor(|displacement| 2^CF) per axis, independent of the scale degree.
struct GovernorConfig {
    int axes = 3;
    // The stop ahead of an underrun (docs/governor.md 3.3, the card's governor: decas_governor
    // STOP_AHEAD = 1), with the core's M_MAX for its widths. Off: section 3 exactly.
    bool stop_ahead = false;
    int m_max = 20;
    int length_width() const;          // LW = M_MAX + CF + A + 1: a segment's length L
    int ahead_width() const;           // RW = LW + kStopAheadLog2: the lengths still to go
    int stop_distance_width() const;   // DW = RW + kStopShift + 1: D
    int norm_width() const;     // NW = CF + A + 2
    int latency() const;        // P = 1 + (axes - 1) * n
    int feed_width() const;     // VW = CF + A + SH
    int budget_width() const;   // BW = CF + A + SH + clog2(P + 2) + 1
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
    // L: the segment's length, the sum of its iterations' norms (what the governor charges
    // them), norm units; the stop ahead of an underrun adds it up (section 3.3).
    std::uint64_t length = 0;
    bool operator==(const SegmentProfile&) const = default;
};
// The 9 load words of a profile (docs/governor.md section 4): Vc, Vx, a low word first, kd, L.
std::vector<std::uint32_t> profile_words(const SegmentProfile& profile);

// Normalized norm input of one axis: floor(|d1| 2^CF / 2^s), s = binary point of the segment;
// precisely bits s-CF .. s of |d1| (CF + 1 bits, what the RTL takes), which is that floor
// whenever |d1| <= 2^s (the velocity rule).
std::int64_t normalize_d1(const WideInt& d1, int binary_point);
// The pipeline's result for one sample (what c holds P clocks later): x has one entry per axis,
// each in 0 .. 2^CF under the velocity rule, up to 2^(CF+1)-1 (stage register 0's CF + 1 bits)
// for a D_1 that breaks it (the serial core's copy while it is rewritten). Units of 2^-CF BLU
// times the gain G.
std::int64_t norm_of(const std::vector<std::int64_t>& x);
std::int64_t norm_of(const std::int64_t* x, int axes);

// The norm pipeline (docs/governor.md section 2) with every stage register: a sample enters
// stage register 0 at a clock edge; P edges later output() holds norm_of(sample). All registers
// are 0 after construction/reset (the norm of a zero sample).
class NormPipeline {
public:
    explicit NormPipeline(const GovernorConfig& config);
    void reset();
    void clock(const std::int64_t* x);       // x: one normalized D_1 per axis
    std::int64_t output() const;             // c
    // Stage registers, for comparison: CORDIC j (1 .. A-1) stage i (0 .. n-1): (x, y) after it.
    std::int64_t cordic_x(int j, int stage) const;
    std::int64_t cordic_y(int j, int stage) const;
    std::int64_t sample(int axis) const;     // stage register 0
private:
    int axes_;
    int stages_;
    std::vector<std::int64_t> x0_;           // stage register 0, one per axis
    std::vector<std::int64_t> cx_, cy_;      // [(j-1) * n + i]
    // delay_[j] holds x_j delayed; delay line of axis j has (j-1) n registers after stage 0.
    std::vector<std::vector<std::int64_t>> delay_;
};

// The governor's registers after the norm pipeline (docs/governor.md section 3): budget, feed,
// ramp, fire history, segment iteration count, warm-up, profile double buffer, fault. The norm
// output c is an input here; Governor adds the pipeline.
class GovernorControl {
public:
    explicit GovernorControl(const GovernorConfig& config);
    void reset();
    void push_profile(const SegmentProfile& profile);  // std::logic_error when one is pending
    bool profile_pending() const { return pending_valid_; }
    // The decision of this clock (o_ce) from the registers, the core's o_busy and o_fault and
    // the norm output c: low unless running (busy, warmed up, a valid profile, no fault) and the
    // core ready for an iteration (iter_ready: the serial core's o_iter_ready, docs/governor.md
    // 3.2; always high for the parallel core).
    bool fire(bool busy, std::int64_t c, bool core_fault = false, bool iter_ready = true) const;
    // One clock edge. core_fault: the core's o_fault (a fault of either freezes the registers);
    // feed_hold: i_feed_hold (the target T is 0, V ramps down by a); iter_ready as for fire().
    // ahead: with stop_ahead, the running sum (mod 2^RW) of the lengths L of the whole segments
    // committed to the card's queue (decas_ahead_length); the governor subtracts those it activates.
    void clock(bool busy, bool activate, std::int64_t c, bool core_fault = false, bool feed_hold = false,
               bool iter_ready = true, uint128 ahead = 0);
    // The stop ahead (section 3.3): Ra, D, the registered stop and whether it ramps down now.
    uint128 active_length() const { return ra_; }
    uint128 stop_distance() const { return dist_; }
    bool stopping() const { return stop_; }
    bool stop_down() const;

    std::uint64_t feed() const { return feed_; }                // V
    std::int64_t budget() const { return budget_; }             // B
    std::uint64_t fired_history() const { return fired_; }      // bit i-1 = F[i]
    int in_flight() const { return in_flight_; }                // n
    std::uint64_t segment_iterations() const { return k_; }     // k
    int warm() const { return warm_; }
    bool fault() const { return fault_code_ != 0; }
    int fault_code() const { return fault_code_; }
    std::optional<SegmentProfile> active_profile() const;
    bool running(bool busy) const { return busy && warm_ == 0 && active_valid_ && fault_code_ == 0; }
    std::uint64_t target_feed(bool feed_hold = false) const;    // T (0 in a feed hold)

    // Bulk clocks (run_governed's skip). quiet_clocks(c): how many clocks from now can pass with
    // nothing but B and V changing in closed form (running with busy high, no fire, no charge,
    // V at its target or on a ramp that does not reach it before the last of them), assuming c
    // stays as it is; 2^64-1 for ever. skip_quiet_clocks(count) performs them: exactly `count`
    // clock() calls with busy high, activate low, no feed hold and this c. Precondition (std::logic_error):
    // count <= quiet_clocks(c). With stop_ahead no clock is quiet (quiet_clocks is 0).
    std::uint64_t quiet_clocks(std::int64_t c) const;
    void skip_quiet_clocks(std::uint64_t count, std::int64_t c);

private:
    int128 budget_after(std::uint64_t count) const;  // B after count quiet clocks, unsaturated
    std::uint64_t ramp_clocks() const;                  // clocks until V reaches T (2^64-1: it is there)
    int latency_;
    std::uint64_t history_mask_;
    std::int64_t cap_;
    std::uint64_t feed_ = 0;
    std::int64_t budget_ = 0;
    std::uint64_t fired_ = 0;
    int in_flight_ = 0;
    std::uint64_t k_ = 0;
    int warm_ = 0;
    SegmentProfile active_{}, pending_{};
    bool active_valid_ = false, pending_valid_ = false;
    int fault_code_ = 0;
    // the stop ahead (section 3.3)
    bool stop_ahead_ = false;
    uint128 length_mask_ = 0, ahead_mask_ = 0, dist_max_ = 0;
    uint128 ra_ = 0, sa_ = 0, dist_ = 0;
    bool stop_ = false;
};

// What the host asks for (decas run --feed --accel --clock-hz --rapid-feed).
struct FeedRequest {
    double feed = 0;        // F, BLU/s
    double accel = 0;       // A, BLU/s^2
    double clock_hz = 48e6; // H
    // Clocks of one iteration: 1 for decas_core; CoreConfig::serial_clocks_per_iteration() for
    // the serial datapath (docs/governor.md 3.2), whose feed cap is that of a clock this many
    // times slower.
    int clocks_per_iteration = 1;
    std::optional<double> rapid_feed;
    double junction_deviation = 1.0;     // delta of the junction rule, BLU (docs/feed.md)
    std::optional<double> normal_accel;  // a_n, BLU/s^2: caps a segment at sqrt(a_n r); off when empty
};

// A segment whose feed the host lowered because one iteration per clock (per
// clocks_per_iteration clocks) could not keep up at its slowest iteration (the report lists them).
struct FeedCap {
    int segment = 0;
    double requested = 0;   // BLU/s
    double capped = 0;      // BLU/s, = clock_hz / clocks_per_iteration * the segment's shortest iteration (with margin)
};

// The margin below the shortest iteration per clock at which the host caps a segment's feed.
inline constexpr double kClockCapMargin = 0.02;

// The feed that one iteration per clock sustains on `segment` run with 2^m iterations, BLU/s:
// clock_hz * (1 - kClockCapMargin) * the smallest mean iteration length over 256 equal slices of
// u (each slice's mean parametric speed by Simpson's rule, times 2^-m). 0 for a point segment.
double clock_feed_cap(const Segment& segment, int m, double clock_hz);

struct GovernorPlan {
    GovernorConfig config;
    FeedRequest request;
    planner::FeedPlan plan;                 // with the caps applied
    std::vector<SegmentProfile> profiles;   // one per segment
    std::vector<FeedCap> caps;
};

// The length L of `segment` run with 2^m iterations (docs/governor.md 3.3): the sum over its
// iterations of norm_of the normalized D_1 they start from, on a governor of `axes` axes (the
// path's missing axes 0): exactly what the governor charges them. Throws std::invalid_argument
// for axes outside 1 .. kMaxAxes or fewer than the segment's. Takes one cascade run (2^m steps).
std::uint64_t segment_length(const Segment& segment, int m, int axes);
// Plans the feed of `path` (m of every segment in `ms`) and rounds it to registers (and the
// segments' lengths L).
// Throws decas::InputError (exit status 2) for a feed, acceleration or clock that is not a
// positive finite number, clocks_per_iteration below 1, a feed above clock_hz BLU/s (one BLU per
// clock), a register that does not fit; the message names the option.
GovernorPlan plan_governor(const Path& path, const std::vector<int>& ms, const GovernorConfig& config,
                           const FeedRequest& request);

// A governed run: every step with the clock of the iteration that made it (tick = clock,
// counted from 0 = the first clock with the first segment active; the clock whose edge
// registers the iteration's steps: its fire's on decas_core, the last of its P_s clocks on the
// serial core), segment timings whose first_tick is the clock of the segment's first
// iteration. The queue never runs dry (every next segment is pending when the one before ends).
struct GovernedRun {
    RunResult run;                  // run.steps[i].tick = clock; run.total_iterations as usual
    std::uint64_t clocks = 0;       // last fire clock + 1
    std::vector<std::uint64_t> iteration_clocks;  // optional trace: the clock of every iteration (when asked)
};
struct GovernedRunOptions {
    bool trace_iterations = false;  // fill iteration_clocks
    // true: skip runs of clocks in which only B changes, in one go (same result). false: the
    // reference, Governor (with its norm pipeline) clocked one clock at a time.
    bool bulk_skip = true;
    // The serial datapath (docs/governor.md 3.2): decas_serial_core of this configuration
    // (exact mode; it must hold every segment) behind the governor, which fires only while the
    // core is ready; the norm samples the core's D_1 copy, rewritten word by word. Null: decas_core.
    // With bulk_skip false it throws std::invalid_argument (the clock-by-clock reference of the
    // serial datapath is decas::card::GovernedCoreModel).
    const CoreConfig* serial_core = nullptr;
};
GovernedRun run_governed(const Path& path, const std::vector<int>& ms, const GovernorPlan& plan,
                         const GovernedRunOptions& options = {});

// The governor clock by clock (what the lockstep compares with the RTL every clock).
// The caller feeds the core's view every clock and reads fire().
class Governor {
public:
    explicit Governor(const GovernorConfig& config);
    void reset();
    // Queue a profile (the RTL's shadow buffer: at most one pending).
    void push_profile(const SegmentProfile& profile);
    bool profile_pending() const;
    // The decision of this clock (o_ce), from the registers and the core's o_busy, o_fault and
    // o_iter_ready of this clock (o_ce is low while the core is not busy, faulted or not ready;
    // the parallel core is always ready).
    bool fire(bool busy, bool core_fault = false, bool iter_ready = true) const;
    // One clock edge. busy/activate/core_fault: the core's o_busy, o_activate and o_fault this
    // clock; x: the normalized D_1 of every axis this clock (normalize_d1 of the core's
    // registers); core_fault: the core's o_fault or a low i_enable (both freeze the registers);
    // feed_hold: i_feed_hold; iter_ready: the serial core's o_iter_ready.
    void clock(bool busy, bool activate, const std::vector<std::int64_t>& x, bool core_fault = false,
               bool feed_hold = false, bool iter_ready = true, uint128 ahead = 0);
    // Registers, for debugging and comparison.
    std::uint64_t feed() const;          // V
    std::int64_t budget() const;         // B
    std::int64_t norm() const;           // c
    bool fault() const;
    int fault_code() const;              // GovernorFault
    const GovernorControl& control() const { return control_; }
    const NormPipeline& pipeline() const { return pipeline_; }
private:
    GovernorConfig config_;
    NormPipeline pipeline_;
    GovernorControl control_;
};

}  // namespace decas::governor
