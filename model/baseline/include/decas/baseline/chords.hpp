// chords.hpp -- the baseline decas is measured against: the host cuts every Bezier segment into
// chords within a chord tolerance, rounds the chord ends to the lattice and sends them as lines;
// a Bresenham/DDA line interpolator steps each line (docs/performance.md, "decas against
// chords").
//
// Segmentation: each chord is the longest (to 1/64 of its parameter length) whose certified
// deviation from the curve is within the tolerance, found by bisection of its end parameter
// from where the previous chord ended. The deviation is certified by a bound, never sampled:
// the curve over the chord's parameter interval is cut into kDeviationPieces pieces and the
// largest distance of their control points from the chord (the segment between the chord's
// exact end points) bounds the curve's distance from it (convex hull; distance to a segment is
// convex). The bound is within a few parts per thousand of the true deviation.
//
// Rounding: a chord end B(u) is rounded per axis to the nearest lattice point, halves away
// from zero (std::llround), as a host converting millimetres to whole steps does; the
// segment's own end is an integer and stays exact. Chords whose rounded ends coincide are not
// sent.
//
// Errors: every function taking a tolerance throws std::invalid_argument when it is not a
// finite number >= kMinChordTolerance (the command checks it first and reports an InputError);
// chord_deviation_bound throws it unless 0 <= u0 < u1 <= 1, step_line when its points differ
// in axes or have more than kMaxAxes. Nothing else,
// barring std::bad_alloc.
#pragma once

#include <cstdint>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"

namespace decas {

constexpr double kDefaultChordTolerance = 0.1;  // BLU
// The finest tolerance taken: a thousandth of a step, 100 times finer than the default and
// still far above the double rounding of coordinates up to 2^23 (below it the chord count,
// which grows as 1 / sqrt(tolerance), makes runs of no use that never end).
constexpr double kMinChordTolerance = 0.001;  // BLU
constexpr int kDeviationPieces = 16;

// The chords of one segment.
struct SegmentChords {
    std::vector<double> parameters;  // u_0 = 0 < u_1 < ... < u_n = 1: the exact chord ends
    std::vector<Point> ends;         // the lines sent: ends[0] the segment's start, then each
                                     // rounded chord end that differs from the one before
};

// A bound (from above) on the largest distance of the curve `control` (degree + 1 points over
// [0, 1]) restricted to [u0, u1] from the segment between B(u0) and B(u1).
double chord_deviation_bound(const std::vector<std::vector<double>>& control, double u0, double u1);

// The chords of `segment` within `tolerance` BLU (certified deviation <= tolerance).
SegmentChords segment_chords(const Segment& segment, double tolerance);

// Nearest lattice point, halves away from zero, per axis.
Point round_to_lattice(const std::vector<double>& point);

// One Bresenham/DDA line from `from` to `to`: n = max |to_a - from_a| iterations, each stepping
// the longest axis and every other axis at most once, landing on `to` after the n-th. Appends
// one record per iteration (tick, then tick + 1, ...; `segment` as given) and advances `tick`.
void step_line(const Point& from, const Point& to, int segment, std::uint64_t& tick, std::vector<StepRecord>& out);

struct ChordLine {
    int segment = 0;            // the path segment the line belongs to
    Point end;                  // its rounded end point (the start is the previous line's end)
    std::uint64_t end_tick = 0; // the tick of its last iteration: the tool is at `end` after it
};

struct ChordRun {
    double tolerance = kDefaultChordTolerance;
    std::vector<ChordLine> lines;           // every line sent, in order
    std::vector<StepRecord> steps;          // one record per iteration (each steps some axis)
    std::uint64_t total_iterations = 0;
};

// Segments the whole path (segment_chords), then steps every line. The step records name
// the path segment of their line, so the step file measures like the cascade's.
ChordRun run_chords(const Path& path, double tolerance);

// The lines of the whole path without stepping them, and the step records stepping them would
// make (the sum of their Chebyshev lengths), for a limit checked before the run.
std::vector<ChordLine> path_chord_lines(const Path& path, double tolerance);
std::uint64_t chord_step_records(const Path& path, const std::vector<ChordLine>& lines);

// Steps lines made by path_chord_lines (fills end_tick) into a ChordRun.
ChordRun step_chord_lines(const Path& path, std::vector<ChordLine> lines, double tolerance,
                          std::size_t reserve_steps = 0);

}  // namespace decas
