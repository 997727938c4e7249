// steps.hpp -- the decas-steps/1 text format.
//
//   # decas-steps/1 axes=N tick=iteration
//   # start=X,Y,...
//   # mode=exact                       (optional comment lines, written by `decas run`)
//   # segment=K degree=D m=M first_tick=T iterations=I
//   <tick> <segment> <d_0> ... <d_{N-1}>
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"

namespace decas {

struct StepFile {
    int axes = 0;
    Point start;
    std::optional<Mode> mode;              // from '# mode=' when present
    std::vector<SegmentTiming> timings;    // from '# segment=' lines when present (all or none)
    std::vector<StepRecord> steps;
};

// The step file of a model or RTL run: header with start, mode and segment timings, then steps.
StepFile make_step_file(const Path& path, const RunResult& run);
std::string format_step_file(const StepFile& file);
// Parses a step file; throws InputError naming `source`, the line and the problem.
StepFile parse_step_file(const std::string& text, const std::string& source);

}  // namespace decas
