// setup.hpp -- the load-time set-up of a segment (the host library's part, docs/algorithm.md
// 4.3 and 4.6): the velocity rule, exact mode's initial forward differences, paper mode's
// initial integrands.
//
// Errors: make_exact_setup and make_paper_setup throw std::invalid_argument when m or the scale
// degree is outside its range (a bug of the caller). velocity_m throws nothing.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/wide_int.hpp"

namespace decas {

using StepVector = std::array<std::int8_t, kMaxAxes>;  // -1, 0 or +1 per axis

// Smallest m >= 1 that satisfies the velocity rule d * max|P_{k+1} - P_k| <= 2^m on every axis
// (docs/algorithm.md 4.3; legs in BLU, so with F fraction bits d * max leg <= 2^(m + F) in the
// segment's units, 4.7). Sufficient for both modes' one-step-per-iteration guarantee in exact
// mode; paper mode starts its search from it.
int velocity_m(const Segment& segment);

// Exact-mode set-up values (host library): D_t(0) for t = 0..degree, per axis.
struct ExactSetup {
    int degree = 0;
    int m = 0;
    int scale_degree = 0;   // N >= degree
    int fraction_bits = 0;  // F of the segment's points; binary point s = N * m + F (4.7)
    std::vector<std::vector<WideInt>> diffs;  // [axis][t], t = 0..degree
    int binary_point() const { return scale_degree * m + fraction_bits; }
};
ExactSetup make_exact_setup(const Segment& segment, int m, int scale_degree);

// Rational set-up (docs/algorithm.md 7.1): the shared V_t(0) = Delta^t V(0) and per axis
// T_t(0) = Delta^t Y(0) - p(0) Delta^t V(0), t = 0..degree, with Y = 2 H + 2^F W^, V = 2^(F+1) W^
// (H, W^ the homogeneous curve scaled by 2^(N m)). A polynomial segment gets equal weights.
struct RationalSetup {
    int degree = 0;
    int m = 0;
    int scale_degree = 0;   // N >= degree
    int fraction_bits = 0;  // F
    int weight_bits = 1;    // bits of the largest weight (1 for equal weights)
    Point start;            // p(0), the lattice point nearest the first control point
    std::vector<WideInt> v;                       // [t], t = 0..degree
    std::vector<std::vector<WideInt>> remainder;  // [axis][t]: T_t(0)
    int binary_point() const { return scale_degree * m + fraction_bits; }
};
RationalSetup make_rational_setup(const Segment& segment, int m, int scale_degree);

// Rational segments: the smallest m >= 1 for which the derivative bound of docs/algorithm.md 7.3,
// d (max w * max|P_{k+1} - P_k| + max|w_{k+1} - w_k| * extent) / min w <= 2^m on every axis,
// holds (legs and extent in BLU). Every m from it up runs with one step per iteration.
int rational_bound_m(const Segment& segment);

// Paper-mode initial integrands Y_k^r(0) = r (P_{k+1} - P_k), per axis. The published method
// works on whole BLU: a segment with fraction bits runs with its points rounded to the nearest
// lattice points (with_fraction_bits(segment, 0)), as make_cascade and the planner do.
struct PaperSetup {
    int degree = 0;
    int m = 0;
    // integrand[axis][r-1][k], r = 1..degree, k = 0..degree-r
    std::vector<std::vector<std::vector<std::int64_t>>> integrand;
};
PaperSetup make_paper_setup(const Segment& segment, int m);

}  // namespace decas
