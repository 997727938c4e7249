// arc_length.hpp -- the arc length of one Bezier segment in floating point: its length, the
// cumulative arc length s(u) and the inverse u(s), to better than 1e-6 relative (docs/feed.md).
//
// The length is the integral of the speed |B'(u)| over [0, 1], by adaptive Gauss-Legendre
// quadrature: a piece is accepted when its 16-point rule and the sum of the 16-point rules on its
// two halves differ by at most 1e-9 of the length times the piece's share of [0, 1]; the halves'
// sum is kept and the sum of those differences over all pieces is error_estimate(). Interior
// points where B' vanishes (cusps) only make the pieces around them smaller. A segment whose
// control points are all equal has length 0 and s(u) = 0.
//
// Throws: the constructor throws std::invalid_argument for a segment outside the path rules
// (fewer than 2 or more than 16 points, no axis or more than 6, points of unequal size); s_at,
// u_at, speed_at throw std::out_of_range for an argument outside [0, 1] (s_at, speed_at) or
// [0, length()] (u_at), NaN included.
#pragma once

#include <cstddef>
#include <vector>

#include "decas/kernel/path.hpp"

namespace decas::planner {

// What the planner promises for length(), s_at and u_at, relative to the length.
inline constexpr double kArcLengthTolerance = 1e-6;

class ArcLength {
public:
    explicit ArcLength(const Segment& segment);

    double length() const { return breaks_s_.back(); }
    // Sum over the accepted pieces of |one 16-point rule - two 16-point rules|, in BLU: an upper
    // estimate of the quadrature error of length().
    double error_estimate() const { return error_estimate_; }
    // Number of accepted quadrature pieces (the table s_at and u_at interpolate in).
    std::size_t pieces() const { return breaks_u_.size() - 1; }
    bool is_point() const { return zero_length_; }

    // s(u) = integral of |B'| over [0, u], BLU; s_at(0) = 0, s_at(1) = length().
    double s_at(double u) const;
    // The u in [0, 1] with s(u) = s, |s(u_at(s)) - s| <= 1e-10 * length(); where s(u) is flat
    // (a point segment) the smallest such u.
    double u_at(double s) const;
    // |B'(u)|, BLU per unit of u.
    double speed_at(double u) const;
    // The smallest radius of curvature |B'|^3 / |B' x B''|, BLU; +infinity for a straight
    // segment and for a point. Sampled at the piece ends and the quadrature nodes (32 per piece,
    // denser where the curve turns fast), then refined by golden-section search between the
    // neighbours of the smallest sample: the true minimum unless a second, narrower dip hides
    // between two samples.
    double min_radius_of_curvature() const;

private:
    void derivative(double u, double* first) const;
    double piece_integral(double a, double b) const;

    int degree_ = 0;
    int axes_ = 0;
    bool zero_length_ = false;
    std::vector<double> hodograph_;  // axes_ rows of degree_: degree * (P[i+1] - P[i])
    std::vector<double> breaks_u_;   // piece ends in u, from 0 to 1
    std::vector<double> breaks_s_;   // s at those ends
    double error_estimate_ = 0;
};

}  // namespace decas::planner
