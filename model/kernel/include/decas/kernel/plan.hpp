// plan.hpp -- the m of a segment (2^m iterations): the rules of docs/algorithm.md 4.3 (velocity
// rule, both modes) and the paper mode's dry run, as queries and as a checked choice.
//
// Errors: m_problem, m_is_valid and smallest_valid_m throw nothing (they answer); choose_m and
// plan_path throw InputError naming the segment when no valid m exists or a requested one is bad.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"

namespace decas {

// Why `m` does not suit `segment` in `mode` (too large for the model, below the velocity rule,
// or a paper-mode integrand overflow in the dry run), or "" when it does.
std::string m_problem(const Segment& segment, Mode mode, int m);
inline bool m_is_valid(const Segment& segment, Mode mode, int m) { return m_problem(segment, mode, m).empty(); }

// Paper mode: whether a dry run of the segment with this m keeps every integrand within 2^m.
bool paper_runs_clean(const Segment& segment, int m);
// A rational segment: whether the exact run with this m needs at most one step per iteration
// (docs/algorithm.md 7.3). Exact for any m (the run is the exact arithmetic).
bool rational_runs_clean(const Segment& segment, int m);

// The smallest valid m up to `max_m`, or nullopt. A rational segment: the smallest m whose dry
// run is clean, up to the derivative bound's (never in paper mode). Paper mode tries at most `paper_search`
// values of m above the velocity rule (each is a dry run of 2^m iterations).
std::optional<int> smallest_valid_m(const Segment& segment, Mode mode, int max_m = kModelMaxM,
                                    int paper_search = kModelMaxM);

// The m a segment runs with: `requested` (> 0, from --m) after checking it, or the smallest
// valid one. Throws InputError naming `segment_index`.
int choose_m(const Segment& segment, Mode mode, int requested, int segment_index);

// The m of every segment (choose_m applied to each). Throws InputError.
std::vector<int> plan_path(const Path& path, Mode mode, int requested_m);

}  // namespace decas
