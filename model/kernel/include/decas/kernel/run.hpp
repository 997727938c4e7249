// run.hpp -- whole-path helpers over the per-iteration cascades.
//
// Errors: run_path and run_planned throw InputError (a bad m, a paper-mode overflow) and
// std::invalid_argument when `ms` does not have one m per segment; segment_timings and
// step_record_bound throw std::invalid_argument for the same mismatch. Nothing else, barring
// std::bad_alloc.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/progress.hpp"

namespace decas {

struct StepRecord {
    std::uint64_t tick = 0;  // global iteration index, from 0 over the whole path
    int segment = 0;         // 0-based index in the path
    StepVector step{};       // -1, 0, +1 per axis
    bool operator==(const StepRecord& other) const = default;
};

struct SegmentTiming {
    int degree = 0;
    int m = 0;
    std::uint64_t first_tick = 0;
    std::uint64_t iterations = 0;
};


struct RunOptions {
    Mode mode = Mode::Exact;
    int m = 0;             // 0: choose per segment; > 0: use for every segment (checked)
    int scale_degree = 0;  // exact mode: 0 = each segment's own degree
    Progress progress;     // iterations done / total
    // Capacity reserved for RunResult::steps before the run (e.g. step_record_bound), so that
    // a long run does not regrow, and for a moment double, its step vector. 0: none.
    std::size_t reserve_steps = 0;
};

struct RunResult {
    Mode mode = Mode::Exact;
    std::vector<SegmentTiming> segments;
    std::vector<StepRecord> steps;  // only the ticks at which some axis stepped
    std::uint64_t total_iterations = 0;
};

// Timing of every segment from the planned m values.
std::vector<SegmentTiming> segment_timings(const Path& path, const std::vector<int>& ms);

// An upper bound on the step records (ticks at which some axis steps) of a run with these
// timings, saturating at 2^64 - 1. A segment makes at most one record per iteration, 2^m. In
// exact mode the tool is the curve rounded to the lattice, so an axis steps at most
// L + k times, L the control polygon's length along the axis (which bounds the curve's, by
// variation diminishing) and k the number of monotone pieces (sign changes of the legs + 1);
// a record has at least one step. docs/performance.md, "Memory".
std::uint64_t step_record_bound(const Path& path, Mode mode, const std::vector<SegmentTiming>& timings);

// Runs the whole path through the model with the m of every segment given (plan_path's).
// Throws InputError on a paper-mode overflow.
RunResult run_planned(const Path& path, const std::vector<int>& ms, const RunOptions& options);

// plan_path, then run_planned. Throws InputError on a bad m or paper-mode overflow.
RunResult run_path(const Path& path, const RunOptions& options);

}  // namespace decas
