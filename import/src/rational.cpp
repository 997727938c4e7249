// rational.cpp -- exact rational segments from the importers (docs/import.md, "Arcs"): circular
// and elliptical arcs as rational quadratics, rational NURBS spans as they are, each cut until
// it runs with m <= max_m, weights scaled and rounded, the rounding error measured.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/import/geometry.hpp"

namespace decas::import {
namespace {

using LPoint = std::vector<long double>;

// A rational Bezier at u, in long double: de Casteljau on the homogeneous points.
LPoint rational_at(const std::vector<LPoint>& points, const std::vector<long double>& weights, long double u) {
    const std::size_t dims = points.front().size();
    std::vector<LPoint> work;
    work.reserve(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        LPoint h(dims + 1);
        for (std::size_t a = 0; a < dims; ++a) h[a] = points[k][a] * weights[k];
        h[dims] = weights[k];
        work.push_back(std::move(h));
    }
    for (std::size_t level = work.size() - 1; level > 0; --level)
        for (std::size_t k = 0; k < level; ++k)
            for (std::size_t a = 0; a <= dims; ++a) work[k][a] = (1 - u) * work[k][a] + u * work[k + 1][a];
    LPoint out(dims);
    for (std::size_t a = 0; a < dims; ++a) out[a] = work[0][a] / work[0][dims];
    return out;
}

// Samples of the rounding error (u = k / kErrorSamples).
constexpr int kErrorSamples = 256;

// The largest distance between the rounded segment and the unrounded rational curve at the
// same parameter: the point and weight rounding alone.
double rounding_error(const Segment& rounded, const std::vector<DPoint>& points, const std::vector<double>& weights) {
    std::vector<LPoint> exact_points, rounded_points;
    std::vector<long double> exact_weights, rounded_weights;
    for (std::size_t k = 0; k < points.size(); ++k) {
        exact_points.emplace_back(points[k].begin(), points[k].end());
        exact_weights.push_back(weights[k]);
        LPoint q;
        for (const std::int64_t c : rounded.points[k]) q.push_back(std::ldexp(static_cast<long double>(c), -rounded.fraction_bits));
        rounded_points.push_back(std::move(q));
        rounded_weights.push_back(static_cast<long double>(rounded.weights[k]));
    }
    long double worst = 0;
    for (int s = 0; s <= kErrorSamples; ++s) {
        const long double u = static_cast<long double>(s) / kErrorSamples;
        const LPoint a = rational_at(exact_points, exact_weights, u), b = rational_at(rounded_points, rounded_weights, u);
        long double d2 = 0;
        for (std::size_t i = 0; i < a.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]);
        worst = std::max(worst, std::sqrt(d2));
    }
    return static_cast<double>(worst);
}

// Weights scaled so that the largest is 2^kImportWeightOneLog2, rounded, at least 1.
std::vector<std::int64_t> integer_weights(const std::vector<double>& weights, const std::string& file, const std::string& where) {
    const double largest = *std::max_element(weights.begin(), weights.end());
    std::vector<std::int64_t> out;
    for (const double w : weights) {
        if (!(w > 0) || !std::isfinite(w) || !(largest > 0) || !std::isfinite(largest))
            throw InputError(file + ": " + where + ": rational weight " + std::to_string(w) + " is not a positive number");
        out.push_back(std::max<std::int64_t>(1, std::llround(std::ldexp(w / largest, kImportWeightOneLog2))));
    }
    return out;
}

// Iterations of exact dry runs (smallest_valid_m) one arc or NURBS span may spend deciding its
// pieces: about a second. Beyond it, the derivative bound alone decides (it is rigorous, and
// pessimistic by a level or two: more pieces than needed, never a piece that does not run).
constexpr std::uint64_t kDryRunBudget = std::uint64_t{1} << 23;

// Whether the rounded piece runs with m <= max_m: at once when the derivative bound says so
// (docs/algorithm.md 7.3), else by the exact dry run while `budget` lasts.
bool runs_within(const Segment& segment, int max_m, std::uint64_t& budget) {
    if (rational_bound_m(segment) <= max_m) return true;
    const std::uint64_t worst = std::uint64_t{2} << max_m;  // dry runs of m = 1 .. max_m
    if (budget < worst) return false;
    const std::optional<int> m = smallest_valid_m(segment, Mode::Exact, max_m);
    budget -= m ? std::uint64_t{2} << *m : worst;
    return m.has_value();
}

}  // namespace

DPoint EllipticArc::at(double t) const {
    const double c = std::cos(t), s = std::sin(t);
    DPoint p = centre;
    for (std::size_t a = 0; a < p.size(); ++a) p[a] += u[a] * c + v[a] * s;
    return p;
}

std::vector<RationalBezier> rational_arc_pieces(const EllipticArc& arc, int n) {
    if (n < 1) throw std::invalid_argument("rational_arc_pieces: n < 1");
    const double h = arc.sweep / n / 2;  // half the angle of one piece
    if (!(std::fabs(h) < 1.5)) throw std::invalid_argument("rational_arc_pieces: a piece of 172 degrees or more");
    std::vector<RationalBezier> pieces;
    DPoint start = arc.at(arc.t0);
    for (int k = 0; k < n; ++k) {
        const double a = arc.t0 + arc.sweep * k / n;
        const double middle = a + h;
        DPoint end = arc.at(k + 1 == n ? arc.t0 + arc.sweep : a + 2 * h);
        DPoint corner = arc.centre;
        const double c = std::cos(middle) / std::cos(h), s = std::sin(middle) / std::cos(h);
        for (std::size_t i = 0; i < corner.size(); ++i) corner[i] += arc.u[i] * c + arc.v[i] * s;
        RationalBezier piece;
        piece.points = {start, std::move(corner), end};
        piece.weights = {1.0, std::cos(h), 1.0};
        pieces.push_back(std::move(piece));
        start = std::move(end);
    }
    return pieces;
}

std::pair<RationalBezier, RationalBezier> halve_rational(const RationalBezier& piece) {
    const std::size_t dims = piece.points.front().size();
    std::vector<DPoint> work;
    for (std::size_t k = 0; k < piece.points.size(); ++k) {
        DPoint h(dims + 1);
        for (std::size_t a = 0; a < dims; ++a) h[a] = piece.points[k][a] * piece.weights[k];
        h[dims] = piece.weights[k];
        work.push_back(std::move(h));
    }
    const std::size_t degree = work.size() - 1;
    std::vector<DPoint> left{work.front()}, right{work.back()};
    for (std::size_t level = degree; level > 0; --level) {
        for (std::size_t k = 0; k < level; ++k)
            for (std::size_t a = 0; a <= dims; ++a) work[k][a] = (work[k][a] + work[k + 1][a]) / 2;
        left.push_back(work.front());
        right.push_back(work[level - 1]);
    }
    std::reverse(right.begin(), right.end());
    const auto cartesian = [dims](const std::vector<DPoint>& homogeneous) {
        RationalBezier out;
        for (const DPoint& h : homogeneous) {
            DPoint c(dims);
            for (std::size_t a = 0; a < dims; ++a) c[a] = h[a] / h[dims];
            out.points.push_back(std::move(c));
            out.weights.push_back(h[dims]);
        }
        return out;
    };
    RationalBezier first = cartesian(left), second = cartesian(right);
    second.points.front() = first.points.back();  // one shared point, one rounding
    return {std::move(first), std::move(second)};
}

Segment PathBuilder::rounded_rational(const RationalBezier& piece, const std::string& where) const {
    Segment segment;
    segment.fraction_bits = fraction_bits_;
    segment.points.push_back(has_position_ ? position_int_ : round_point(piece.points.front(), file_, where, fraction_bits_));
    for (std::size_t i = 1; i < piece.points.size(); ++i)
        segment.points.push_back(round_point(piece.points[i], file_, where, fraction_bits_));
    segment.weights = integer_weights(piece.weights, file_, where);
    return segment;
}

void PathBuilder::add_rational(const RationalBezier& piece, bool rapid, std::optional<double> feed, const std::string& where) {
    if (piece.points.size() < 2 || piece.points.size() != piece.weights.size())
        throw std::logic_error("rational Bezier with fewer than two points or a weight per point missing");
    if (static_cast<int>(piece.points.size()) - 1 > kMaxDegree)
        throw InputError(file_ + ": " + where + ": Bezier of degree " + std::to_string(piece.points.size() - 1) +
                         " exceeds the limit " + std::to_string(kMaxDegree));
    if (!has_position_) set_position(piece.points.front());
    std::vector<DPoint> points = piece.points;
    points.front() = position_;
    Segment segment = rounded_rational(piece, where);
    position_ = points.back();
    if (std::all_of(segment.points.begin(), segment.points.end(), [&](const Point& p) { return p == position_int_; }))
        return;  // no motion on the lattice: dropped, the path stays continuous
    position_int_ = segment.points.back();
    segment.rapid = rapid;
    if (!rapid) segment.feed = feed;
    SegmentNote note;
    note.source = where;
    note.approximation_error = rounding_error(segment, points, piece.weights);
    result_.path.segments.push_back(std::move(segment));
    result_.notes.push_back(std::move(note));
    result_.unrounded.push_back(std::move(points));
    result_.unrounded_weights.push_back(piece.weights);
}

void PathBuilder::add_arc(const EllipticArc& arc, const DPoint& end,
                          const std::function<std::optional<double>(const std::vector<DPoint>&)>& feed,
                          const std::string& where, int max_m) {
    // Quarter turns at most: the weight cos h stays >= cos 45 deg.
    const double quarters = std::ceil(std::fabs(arc.sweep) / (std::acos(-1.0) / 2) - 1e-12);
    if (!(quarters <= kMaxCurvePieces))
        throw InputError(file_ + ": " + where + ": arc of more than " + std::to_string(kMaxCurvePieces) + " quarter turns");
    std::uint64_t budget = kDryRunBudget;
    for (int n = std::max(1, static_cast<int>(quarters));; n *= 2) {
        std::vector<RationalBezier> pieces = rational_arc_pieces(arc, n);
        pieces.back().points.back() = end;  // the programmed end, exactly
        // Every piece rounded as add_rational will: the first from the current position, the
        // others from the previous piece's end (the same double, the same rounding).
        bool fits = true;
        for (std::size_t k = 0; k < pieces.size() && fits; ++k) {
            Segment segment = rounded_rational(pieces[k], where);
            if (k > 0) segment.points.front() = round_point(pieces[k].points.front(), file_, where, fraction_bits_);
            const bool moves = std::any_of(segment.points.begin(), segment.points.end(),
                                           [&](const Point& p) { return p != segment.points.front(); });
            fits = !moves || runs_within(segment, max_m, budget);
        }
        if (fits) {
            for (const RationalBezier& piece : pieces) add_rational(piece, false, feed(piece.points), where);
            return;
        }
        if (n > kMaxCurvePieces / 2)
            throw InputError(file_ + ": " + where + ": arc needs more than " + std::to_string(kMaxCurvePieces) +
                             " rational pieces to run with m <= " + std::to_string(max_m));
    }
}

void PathBuilder::add_rational_fitted(const RationalBezier& piece,
                                      const std::function<std::optional<double>(const std::vector<DPoint>&)>& feed,
                                      const std::string& where, int max_m) {
    // Depth-first halving, in order; 2^13 pieces at most (kMaxCurvePieces).
    std::vector<std::pair<RationalBezier, int>> stack{{piece, 0}};
    std::uint64_t budget = kDryRunBudget;
    while (!stack.empty()) {
        auto [current, depth] = std::move(stack.back());
        stack.pop_back();
        const Segment segment = rounded_rational(current, where);
        const bool moves = std::any_of(segment.points.begin(), segment.points.end(),
                                       [&](const Point& p) { return p != segment.points.front(); });
        if (!moves || runs_within(segment, max_m, budget)) {
            add_rational(current, false, feed(current.points), where);
            continue;
        }
        if (depth >= 13)
            throw InputError(file_ + ": " + where + ": rational piece needs more than 2^13 pieces to run with m <= " +
                             std::to_string(max_m));
        auto [left, right] = halve_rational(current);
        stack.emplace_back(std::move(right), depth + 1);
        stack.emplace_back(std::move(left), depth + 1);
    }
}

}  // namespace decas::import
