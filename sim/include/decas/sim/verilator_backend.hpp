// verilator_backend.hpp -- `decas run --backend verilator`: the whole path through a Verilated
// decas_core (library decas_sim, sim/).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decas/card/card.hpp"
#include "decas/governor/governor.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"

namespace decas::verilator_backend {

// Runs `path` on the smallest verilated parameter set (by DEGREE, then AXES, then FRAC_BITS) of
// the mode that holds the path's degree and axes with M_MAX >= every segment's m (the m plan is
// decas::plan_path's) and, in exact mode, FRAC_BITS >= the path's fraction bits F (the points
// are shifted up to the core's F, exactly; paper mode runs the rounded points on any core). A
// path with weighted segments (Path::has_rational()) or options.mode == Mode::Rational runs on a
// rational core (MODE = DECAS_MODE_RATIONAL) that takes its weights (CoreConfig::takes_weights),
// every segment through the rational cascade (polynomial ones with equal weights: exact mode's
// steps, docs/algorithm.md 7.2). i_ce is high every clock and the images are loaded back to back.
// The result (segments, steps, ticks = iterations = o_tick pulses) equals decas::run_path's
// for the same options. Throws InputError when no verilated core fits (the message lists the
// available ones; a path whose F exceeds the FRAC_BITS of every core that holds it otherwise
// gets a message naming F and those FRAC_BITS) or the m plan fails, std::runtime_error if the core misbehaves (o_fault,
// wrong tag, a stall). With DECAS_TRACE=<file> in the environment the run is traced.
RunResult run_path(const Path& path, const RunOptions& options);

// run_path with the m of every segment given (decas::plan_path's for options.mode and
// options.m, or the command's plan_within_limit): the path is planned once. Throws like
// run_path, and std::invalid_argument when `ms` does not have one m per segment.
RunResult run_planned(const Path& path, const std::vector<int>& ms, const RunOptions& options);

// `decas run --feed --backend verilator`: runs `path` (m of every segment in `ms`) on the
// smallest verilated governed core (decas_governed_core, by DEGREE) with exactly the path's
// axes (the governor's norm is bit-exact only then, docs/governor.md), M_MAX >= every m and
// FRAC_BITS >= the path's F (the fewest such fraction bits among equal degrees),
// streaming each segment's governor profile (plan.profiles) and image as soon as the core
// takes them. The result equals decas::governor::run_governed(path, ms, plan): ticks are
// clocks from the first clock with the first segment active. Throws InputError when no
// governed core fits (the message lists them) or when the load stream cannot keep up (an
// underrun: the core went idle before the last segment; lower the feed or raise --clock-hz),
// std::runtime_error if the core misbehaves (a fault, a wrong tag, no progress).
// With options.trace_iterations the clock of every iteration is kept (iteration_clocks), as
// the model keeps it; options.bulk_skip does not apply.
governor::GovernedRun run_governed(const Path& path, const std::vector<int>& ms, const governor::GovernorPlan& plan,
                                   const governor::GovernedRunOptions& options = {});

// The governed cores: "(DEGREE, AXES, M_MAX, FRAC_BITS) = (3, 3, 20, 8), ...".
std::string available_governed_cores();

// Exact host subdivision for the verilated cores (docs/algorithm.md 4.8): 0 when a core runs
// `path` as it is (run_path would not refuse it for its m); otherwise, in exact mode, the largest
// M_MAX among the cores that hold the path's degree, axes and fraction bits, to which
// decas::fit_to_m_max cuts it so that a core runs every piece. Throws like run_path when no core
// holds the path's degree, axes and fraction bits at all (or, in paper mode, its m).
int m_max_to_fit(const Path& path, const RunOptions& options);
// The same for run_governed and the governed cores (their AXES equal to the path's).
int governed_m_max_to_fit(const Path& path);

// The name of the core run_path would use (e.g. "d3_a3_exact"); throws like run_path.
std::string select_core(const Path& path, const RunOptions& options);

// "(DEGREE, AXES) = (1, 2), (3, 3), ...; M_MAX 20; FRAC_BITS 0 8; modes exact paper".
std::string available_cores();

// The verilated motion card (decas_card with the parameters of `decas run --card`, docs/card.md)
// at its pins, after its reset: the same interface as the card model.
std::unique_ptr<card::CardDevice> make_card();

}  // namespace decas::verilator_backend
