// geometry.hpp -- what the converters share: building a path from double-precision Bezier
// segments, approximating smooth curves (arcs, ellipses, rational pieces) by cubic Beziers, and
// NURBS-to-Bezier decomposition. Exposed for the tests.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "decas/geometry/bezier.hpp"
#include "decas/import/import.hpp"

namespace decas::import {

// Coordinates in BLU, one per axis, not yet rounded, and their Bezier evaluation: the
// geometry layer's, named here too so that importer code reads alike.
using decas::DPoint;
using decas::bezier_point;

// Collects segments in BLU (double), rounds control points to the nearest multiple of 2^-F BLU
// (F = `fraction_bits`, the path's; 0: whole BLU), keeps the path continuous (each segment
// starts at the previous segment's rounded end) and drops pieces with no motion after rounding.
class PathBuilder {
public:
    PathBuilder(std::vector<std::string> axes, std::string file, int fraction_bits);

    bool has_position() const { return has_position_; }
    const DPoint& position() const { return position_; }
    // Sets the position without a segment (a drawing's first point). Only before the first segment.
    void set_position(const DPoint& p);

    // Appends a Bezier; points[0] is replaced by the current position. `where` is the note
    // source ("line 12"); `approximation_error` is set when the Bezier approximates the source.
    void add(std::vector<DPoint> points, bool rapid, std::optional<double> feed,
             const std::string& where, std::optional<double> approximation_error = std::nullopt);
    void line_to(const DPoint& p, bool rapid, std::optional<double> feed, const std::string& where);

    std::size_t segment_count() const { return result_.path.segments.size(); }
    // Throws InputError (naming the file) when the input had no motion at all.
    Imported finish();

private:
    Imported result_;
    std::string file_;
    DPoint position_;
    Point position_int_;
    int fraction_bits_ = 0;
    bool has_position_ = false;
};

// The path speed in BLU/s of a motion programmed at `mm_per_s` along the control polygon `blu`
// (BLU; axis a scaled by blu_per_mm[a]): mm/s times the polygon's length in BLU over its length
// in mm (exact for lines, and it follows the direction when the axis scales differ;
// docs/import.md, "F"). nullopt for a polygon of no length.
std::optional<double> feed_along(const std::vector<DPoint>& blu, const std::array<double, 3>& blu_per_mm, double mm_per_s);

// p (BLU) in units of 2^-F BLU, rounded to the nearest. Throws InputError (naming file and
// where) for a coordinate that is not finite or beyond |c| <= 2^23 BLU.
Point round_point(const DPoint& p, const std::string& file, const std::string& where, int fraction_bits);

// A smooth parametric curve c(t), t in [t0, t1], in BLU, with its derivative.
struct SmoothCurve {
    std::function<DPoint(double)> at;
    std::function<DPoint(double)> derivative;
    double t0 = 0, t1 = 1;
    // True when t is an angle of a circle or ellipse (possibly affinely mapped, with a linear
    // extra axis): legs use the 4/3 tan(h/4) rule instead of Hermite's h/3.
    bool angular = false;
    double max_piece = 0;  // optional upper bound on the parameter span of one piece (0: none)
    int max_pieces = kMaxCurvePieces;  // more pieces than this are refused
};

struct CubicApproximation {
    std::vector<std::vector<DPoint>> pieces;  // each 4 points, continuous, in order
    double error = 0;                          // measured max distance to the curve, BLU
};

// Splits c into pieces (doubling) until every cubic is within `tolerance` of c (measured by
// dense sampling and nearest-point search on the true curve, with a safety margin). Throws
// InputError (without a place: the caller adds it) when that takes more than curve.max_pieces
// pieces, before computing them where the span and max_piece already say so.
CubicApproximation approximate_by_cubics(const SmoothCurve& curve, double tolerance);

// ---- NURBS ---------------------------------------------------------------------------------
// LinuxCNC's knot vector for n+1 control points and order k: k zeros, 1, 2, ..., n-k+1, then
// n-k+2 repeated k times (uniform, clamped).
std::vector<double> linuxcnc_knots(int control_points, int order);

// A rational Bezier piece: homogeneous control points (w*x, w*y, ..., w).
struct RationalBezier {
    std::vector<DPoint> points;   // Cartesian control points
    std::vector<double> weights;
};

// Decomposes a NURBS (Cartesian control points, weights, knots, degree) into Bezier pieces by
// knot insertion (Boehm) until every interior knot has multiplicity `degree`: knots from left to
// right, each insertion touching only its window of `degree` + 1 points, so the work is
// O(points * degree^2). Throws std::invalid_argument for inconsistent sizes or knots that
// decrease.
std::vector<RationalBezier> nurbs_to_bezier(const std::vector<DPoint>& points,
                                            const std::vector<double>& weights,
                                            const std::vector<double>& knots, int degree);

DPoint rational_point(const RationalBezier& piece, double t);

}  // namespace decas::import
