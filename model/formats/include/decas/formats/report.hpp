// report.hpp -- the decas-report/1 JSON report of a run or a check (README, "Report").
// Throws nothing (barring std::bad_alloc).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace decas {

struct SegmentReport {
    int degree = 0;
    std::optional<int> m;
    std::optional<std::uint64_t> iterations;
    std::uint64_t steps = 0;
    double closure = 0;                       // max over axes |end - P_d|
    double contour_error = 0;                 // max Euclidean distance to the exact curve
    std::optional<double> axis_error;         // run only
    bool rapid = false;
    std::optional<double> approximation_error;
    std::string source;
    std::vector<std::string> machine;  // SegmentNote::machine
    std::optional<int> piece_of;       // SegmentNote::piece_of
};

// The planner's exact subdivision (docs/algorithm.md 4.8), when a path was fitted to an M_MAX.
struct SubdivisionReport {
    int m_max = 0;              // the largest m every piece satisfies
    int segments_read = 0;      // segments of the path as read
    int split_segments = 0;     // of them, cut into more than one piece
    double rounding_bound = 0;  // BLU: largest distance of a piece from its original curve
};

// A segment whose feed the host lowered so that one iteration per clock keeps up
// (decas::governor::FeedCap, as the report lists it).
struct FeedCapReport {
    int segment = 0;
    double requested = 0;  // BLU/s
    double capped = 0;     // BLU/s
};

// The feed of a governed run (decas run --feed/--accel), measured as docs/feed.md "Measuring the
// feed" defines it.
struct FeedReport {
    double feed = 0;                 // the commanded F, BLU/s
    double accel = 0;                // A, BLU/s^2
    double ideal_time_s = 0;         // the planned profile's time
    std::string datapath = "parallel";  // the core behind the governor: parallel (decas_core) or serial
    int clocks_per_iteration = 1;       // of that core (docs/governor.md 3.2)
    std::optional<double> window_max_deviation;  // null when no window qualifies
    std::optional<double> window_rms_deviation;
    std::optional<double> max_path_accel;        // null with fewer than two windows
    std::uint64_t windows = 0;       // windows in the deviation figures
    std::uint64_t windows_total = 0; // full windows along the path
    double window_length = 0;        // BLU
    std::vector<FeedCapReport> caps;
    // For the plot: per full window, its centre (BLU of arc length), measured and planned speed.
    std::vector<double> window_centre, window_speed, window_planned;
    std::vector<double> profile_s, profile_speed;  // the planned profile, sampled
};

// A run through the motion card (decas run --card): the host link's figures and what the card's
// status said at the end (docs/card.md, "Host library").
struct CardReport {
    std::uint64_t frames = 0, bytes = 0, crc_errors = 0, retries = 0, refused_pushes = 0;  // the link
    std::uint64_t underruns = 0;              // the queue ran dry while the host still had entries
    std::uint64_t pushes = 0, push_bytes = 0; // PUSH frames taken and their transactions' bytes
    std::vector<std::int64_t> final_positions;  // per axis, read back from the card's status
    std::uint64_t clocks = 0;                 // card clocks simulated (0 on a real card)
    std::uint64_t corrupted_frames = 0;       // requests the simulated link corrupted on purpose
    bool estopped = false;                    // the e-stop latched: the run ended where the card stood
    // the feed override (docs/card.md, "Feed override"): the OVERRIDE, FULL and RAMP the host
    // wrote (or the card's reset values) and E as the card's last status showed it
    int override_percent = 100, override_full = 100, override_ramp = 1, final_override = 100;
};

struct Report {
    std::string command;       // "run" or "check": which command wrote the report
    std::string mode;          // "exact", "paper", "unknown" (check of a foreign file), or
                               // "" (chords: no cascade mode; written as null)
    std::string backend;       // "model", "verilator", or "" (check)
    // "decas" (the cascade), "chords" (the chord baseline) or "unknown" (check of a file that
    // says neither a mode nor an interpolator).
    std::string interpolator = "decas";
    std::optional<double> chord_tolerance;    // chords only
    std::optional<std::uint64_t> chords;      // chords only: lines sent
    int axes = 0;
    std::vector<std::string> axis_names;
    std::uint64_t iterations = 0;
    std::vector<std::int64_t> steps;  // per-axis totals of |d|
    double closure_error = 0;
    double max_contour_error = 0;
    std::optional<double> max_axis_error;
    std::vector<SegmentReport> per_segment;
    // tick=clock step files (run with a feed, or check of such a file): the clock and the
    // time, the last tick / clock_hz.
    std::optional<double> clock_hz;
    std::optional<double> time_s;
    std::optional<FeedReport> feed;   // `run` with a feed only: what needs the plan
    std::optional<SubdivisionReport> subdivision;  // --m-max, or a core with a smaller M_MAX
    std::optional<CardReport> card;   // `run --card` only
    // Per visited lattice point (one per step record): the contour error, for the plot.
    std::vector<float> contour_trace;
};

std::string report_to_json(const Report& report);

// What `decas stream` did (docs/card.md, "decas stream"): the card it found, the program it
// sent, the link's figures and the card's status at the end.
struct StreamReport {
    std::string input, device;
    int degree = 0, axes = 0, m_max = 0, frac_bits = 0, queue_entries = 0, timing_bits = 0, max_payload = 0;  // READ_INFO
    double clock_hz = 0, feed = 0, accel = 0;
    std::size_t segments_read = 0, pieces = 0, entries = 0;  // the path's segments, the pieces sent, their queue entries
    std::vector<std::int64_t> start;                      // the path's start, where the card is taken to stand
    CardReport card;                                      // link figures, underruns, final positions, estopped
    std::uint64_t polls = 0;                              // status reads while waiting for the card
    std::uint8_t final_state = 0;                         // the card's state byte at the end
};
// The decas-stream-report/1 JSON document.
std::string stream_report_to_json(const StreamReport& report);

}  // namespace decas
