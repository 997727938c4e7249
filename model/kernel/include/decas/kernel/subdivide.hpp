// subdivide.hpp -- exact host subdivision (docs/algorithm.md 4.8): a segment cut at the dyadic
// parameters i / 2^k by de Casteljau in exact integers, each piece's control points rounded
// once to the segment's own fraction bits (nearest, halves up), so that a piece ends exactly
// where the next begins and the pieces together end where the segment does. The planner uses
// it to run a segment whose m exceeds a core's M_MAX.
//
// Errors: split_dyadic throws std::invalid_argument for k outside 0 .. kMaxSplitLevels;
// fit_to_m_max throws InputError naming the segment when 2^kMaxSplitLevels pieces do not
// suffice, std::invalid_argument for m_max outside kMinM .. kModelMaxM.
#pragma once

#include <vector>

#include "decas/kernel/path.hpp"

namespace decas {

constexpr int kMaxSplitLevels = 16;  // at most 2^16 pieces per segment

// The 2^k pieces of `segment` on [i / 2^k, (i+1) / 2^k], i = 0 .. 2^k - 1.
// A rational segment splits in homogeneous coordinates (exact); each piece's points are the exact
// quotients rounded to 2^-F, its weights rescaled below 2^30 and rounded, which moves the piece
// by at most *weight_bound BLU per axis (set when not null; 0 for polynomial segments).
std::vector<Segment> split_dyadic(const Segment& segment, int k, double* weight_bound = nullptr);

struct FittedPath {
    Path path;                        // the pieces, in order (a segment that fits is one piece)
    std::vector<int> source;          // per piece: its segment in the original path
    std::vector<int> pieces;          // per original segment: how many pieces it became
    int split_segments = 0;           // original segments cut into more than one piece
    // Largest distance of a piece from the original curve, BLU: the rounding of the new control
    // points, at most 2^-(F+1) per axis (a convex combination), 2^-(F+1) sqrt(axes) in all; 0
    // when nothing was split.
    double rounding_bound = 0;
    // Rational pieces: the per-axis part of rounding_bound due to the rescaled weights.
    double weight_bound = 0;
};

// Splits every segment whose velocity m (velocity_m) exceeds `m_max` into the fewest 2^k pieces
// that each satisfy it. Feeds and the rapid flag carry over to the pieces.
FittedPath fit_to_m_max(const Path& path, int m_max);

}  // namespace decas
