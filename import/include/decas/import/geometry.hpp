// geometry.hpp -- what the converters share: building a path from double-precision Bezier
// segments, approximating smooth curves (arcs, ellipses, rational pieces) by cubic Beziers, and
// NURBS-to-Bezier decomposition. Exposed for the tests.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "decas/geometry/bezier.hpp"
#include "decas/import/import.hpp"

namespace decas::import {

// Coordinates in BLU, one per axis, not yet rounded, and their Bezier evaluation: the
// geometry layer's, named here too so that importer code reads alike.
using decas::DPoint;
using decas::bezier_point;

// A rational Bezier piece: homogeneous control points (w*x, w*y, ..., w).
struct RationalBezier {
    std::vector<DPoint> points;   // Cartesian control points
    std::vector<double> weights;
};

// An arc of an ellipse in BLU, c(t) = centre + u cos t + v sin t for t from t0 to t0 + sweep
// (radians): a circle when u and v are orthogonal and of equal length; every affine image of a
// circle (axis scales, SVG transforms) is one.
struct EllipticArc {
    DPoint centre, u, v;
    double t0 = 0, sweep = 0;
    DPoint at(double t) const;
};

// The arc as n rational quadratics of equal angle 2h = sweep / n (|h| < 90 deg): P0 = c(a),
// P1 = centre + (u cos m + v sin m) / cos h (m the middle angle: where the end tangents meet),
// P2 = c(b), weights 1, cos h, 1 -- exactly the arc, for a circle and for its affine images.
std::vector<RationalBezier> rational_arc_pieces(const EllipticArc& arc, int n);

// The two halves of a rational Bezier at u = 1/2 (de Casteljau on the homogeneous points).
std::pair<RationalBezier, RationalBezier> halve_rational(const RationalBezier& piece);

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

    // Appends an exact rational segment (docs/algorithm.md 7); points[0] is replaced by the
    // current position. Its weights are scaled so that the largest is 2^kImportWeightOneLog2 and
    // rounded to integers (at least 1); its note's approximation_error is the measured rounding
    // error: the largest distance, over 257 parameters u, between the rounded segment (integer
    // weights, points on the 2^-F grid) and the unrounded one at the same u (long double).
    void add_rational(const RationalBezier& piece, bool rapid, std::optional<double> feed, const std::string& where);
    // The segment add_rational would append for `piece` (first point: the current position).
    Segment rounded_rational(const RationalBezier& piece, const std::string& where) const;
    // A circular or elliptical arc (t in radians: the true curve) as exact rational quadratics
    // ending at `end`: ceil(|sweep| / 90 deg) equal pieces, doubled until every rounded piece
    // runs with m <= max_m (each piece computed from the arc, not cut from another piece).
    // `feed` gives a piece's feed from its control points. Throws InputError (naming `where`)
    // beyond kMaxCurvePieces pieces.
    void add_arc(const EllipticArc& arc, const DPoint& end,
                 const std::function<std::optional<double>(const std::vector<DPoint>&)>& feed, const std::string& where,
                 int max_m);
    // A rational Bezier piece (a rational NURBS span), halved by homogeneous de Casteljau (the
    // same curve) until every rounded half runs with m <= max_m.
    void add_rational_fitted(const RationalBezier& piece,
                             const std::function<std::optional<double>(const std::vector<DPoint>&)>& feed,
                             const std::string& where, int max_m);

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
