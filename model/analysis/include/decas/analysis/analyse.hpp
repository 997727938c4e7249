// analyse.hpp -- measuring a step stream against its path: closure, contour and axis errors.
//
// Errors: throws InputError when the step file does not belong to the path (axis count, start,
// segment indices), std::invalid_argument when `iteration_clocks` does not have one clock per
// iteration of `run` (a caller's bug). Nothing else, barring std::bad_alloc.
#pragma once

#include <cstdint>
#include <vector>

#include "decas/formats/notes.hpp"
#include "decas/formats/report.hpp"
#include "decas/formats/steps.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"

namespace decas {

struct AnalysisOptions {
    const RunResult* run = nullptr;                // gives u per step: enables axis errors
    // tick=clock steps: the clock of every iteration of `run`, in order (run_governed's trace),
    // which maps a step's clock back to its iteration. Without it a clock run has no axis error.
    const std::vector<std::uint64_t>* iteration_clocks = nullptr;
    const std::vector<SegmentNote>* notes = nullptr;
    Progress progress;                             // step records measured / total
};

// Replays the steps from the path's start and measures them. The report's `command` and
// `backend` are left empty for the caller to fill.
Report analyse(const Path& path, const StepFile& steps, const AnalysisOptions& options);

}  // namespace decas
