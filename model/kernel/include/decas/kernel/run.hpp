// run.hpp -- whole-path helpers over the per-iteration cascades.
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
};

struct RunResult {
    Mode mode = Mode::Exact;
    std::vector<SegmentTiming> segments;
    std::vector<StepRecord> steps;  // only the ticks at which some axis stepped
    std::uint64_t total_iterations = 0;
};

// Timing of every segment from the planned m values.
std::vector<SegmentTiming> segment_timings(const Path& path, const std::vector<int>& ms);

// Runs the whole path through the model. Throws InputError on a bad m or paper-mode overflow.
RunResult run_path(const Path& path, const RunOptions& options);

}  // namespace decas
