// steps.hpp -- the decas-steps/1 text format.
//
//   # decas-steps/1 axes=N tick=iteration      (or tick=clock: a governed feed run)
//   # start=X,Y,...
//   # clock_hz=H                       (tick=clock only, and then required: the third line)
//   # mode=exact                       (optional comment lines, written by `decas run`)
//   # interpolator=chords chord_tolerance=T chords=N   (instead of mode and timings, for the
//                                        chord baseline, decas/baseline/chords.hpp)
//   # segment=K degree=D m=M first_tick=T iterations=I
//   <tick> <segment> <d_0> ... <d_{N-1}>
//
// Errors: parse_step_file throws InputError naming the source and the line; the writers throw
// what their sink throws (OutputError for a file) and nothing else, barring std::bad_alloc.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"

namespace decas {

// What '# interpolator=chords chord_tolerance=T chords=N' says: the steps come from the chord
// baseline (lines within T BLU of the curves, N lines sent), not from the cascade.
struct ChordHeader {
    double tolerance = 0;
    std::uint64_t chords = 0;
    bool operator==(const ChordHeader& other) const = default;
};

struct StepFile {
    int axes = 0;
    Point start;
    std::optional<Mode> mode;              // from '# mode=' when present
    std::vector<SegmentTiming> timings;    // from '# segment=' lines when present (all or none)
    std::optional<ChordHeader> chords;     // from '# interpolator=chords ...' when present
    // Set: tick=clock, every tick is the clock cycle (from 0) of the iteration that made the
    // step, at this clock frequency (Hz). Empty: tick=iteration, the global iteration index.
    std::optional<double> clock_hz;
    std::vector<StepRecord> steps;
    bool clock_ticks() const { return clock_hz.has_value(); }
};

// The step file of a model or RTL run: header with start, mode and segment timings, then steps.
StepFile make_step_file(const Path& path, const RunResult& run);
// The same, taking the run's steps instead of copying them (a long run's steps are most of the
// memory it needs): afterwards run.steps is empty, its timings and counts are still there.
StepFile make_step_file(const Path& path, RunResult&& run);

// The text of the step file, handed to `sink` in pieces of about 64 KiB as it is formatted, so
// that a long run is never held as one string.
void write_step_file(const StepFile& file, const std::function<void(std::string_view)>& sink);
// The whole text at once (write_step_file into a string).
std::string format_step_file(const StepFile& file);

// Parses a step file; throws InputError naming `source`, the line and the problem: a malformed
// line, a number out of range, ticks that do not increase or overflow 64 bits, segment timings
// that are out of order, a malformed interpolator line (an interpolator other than decas or
// chords, a tolerance that is not a number > 0), not contiguous from tick 0, or have an m outside kMinM..kModelMaxM
// or iterations other than 2^m, a step outside its segment's ticks. For tick=clock: a missing or
// malformed '# clock_hz=H' third line (H a number > 0), segment timings whose first ticks leave
// fewer clocks than iterations to a segment (at most one iteration per clock), a step outside
// [first_tick of its segment, first_tick of the next), more step lines in a segment than it
// has iterations. A '# clock_hz=' line in a tick=iteration file is an error too.
StepFile parse_step_file(const std::string& text, const std::string& source);

}  // namespace decas
