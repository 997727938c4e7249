// nurbs.cpp -- NURBS (LinuxCNC G5.2 blocks) to Bezier pieces by knot insertion, in linear time.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "decas/import/geometry.hpp"

namespace decas::import {

std::vector<double> linuxcnc_knots(int control_points, int order) {
    const int n = control_points - 1;
    std::vector<double> knots;
    for (int i = 0; i <= n + order; ++i) {
        if (i < order) knots.push_back(0);
        else if (i <= n) knots.push_back(i - order + 1);
        else knots.push_back(n - order + 2);
    }
    return knots;
}

std::vector<RationalBezier> nurbs_to_bezier(const std::vector<DPoint>& points,
                                            const std::vector<double>& weights,
                                            const std::vector<double>& knots, int degree) {
    if (degree < 1 || points.size() != weights.size() || points.size() < static_cast<std::size_t>(degree) + 1 ||
        knots.size() != points.size() + static_cast<std::size_t>(degree) + 1)
        throw std::invalid_argument("nurbs_to_bezier: inconsistent sizes");
    if (!std::is_sorted(knots.begin(), knots.end())) throw std::invalid_argument("nurbs_to_bezier: knots decrease");
    const std::size_t p = static_cast<std::size_t>(degree);
    const std::size_t dims = points.front().size();
    // Homogeneous control points.
    std::vector<DPoint> original;
    original.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        DPoint h(dims + 1);
        for (std::size_t a = 0; a < dims; ++a) h[a] = points[i][a] * weights[i];
        h[dims] = weights[i];
        original.push_back(std::move(h));
    }
    // Knots are inserted from left to right, so an insertion never touches the points left of
    // its window again, and everything right of it is the original polygon shifted by the
    // insertions made so far. `cw` and `current_knots` hold the control points and knots up to
    // the knot being inserted; beyond them, the original ones stand in (shifted by `inserted`).
    std::vector<DPoint> cw;
    std::vector<double> current_knots;
    std::size_t inserted = 0;
    const auto knot = [&](std::size_t index) {
        return index < current_knots.size() ? current_knots[index] : knots[index - inserted];
    };
    const double lo = knots[p], hi = knots[knots.size() - 1 - p];
    for (std::size_t i = p + 1; i + p + 1 < knots.size();) {
        const double u = knots[i];
        std::size_t multiplicity = 1;
        while (i + multiplicity < knots.size() && knots[i + multiplicity] == u) ++multiplicity;
        const std::size_t last = i + multiplicity - 1;  // original index of the last copy of u
        i += multiplicity;
        if (u <= lo || u >= hi || multiplicity >= p) continue;
        const std::size_t first_span = last + inserted;
        while (current_knots.size() <= first_span) current_knots.push_back(knots[current_knots.size() - inserted]);
        while (cw.size() <= first_span) cw.push_back(original[cw.size() - inserted]);
        // Boehm: inserting u in span k (knots[k] <= u < knots[k+1]) replaces the points k-p+1..k
        // by blends of their neighbours and shifts the rest by one.
        for (std::size_t k = first_span; k < first_span + p - multiplicity; ++k) {
            DPoint shifted = cw[k];
            cw.push_back(std::move(shifted));
            for (std::size_t j = k; j + p > k; --j) {  // downwards: cw[j - 1] is still the old point
                const double alpha = (u - knot(j)) / (knot(j + p) - knot(j));
                for (std::size_t a = 0; a <= dims; ++a) cw[j][a] = (1 - alpha) * cw[j - 1][a] + alpha * cw[j][a];
            }
            current_knots.push_back(u);
            ++inserted;
        }
    }
    while (cw.size() < original.size() + inserted) cw.push_back(original[cw.size() - inserted]);
    std::vector<RationalBezier> pieces;
    for (std::size_t start = 0; start + p < cw.size(); start += p) {
        RationalBezier piece;
        for (std::size_t j = 0; j <= p; ++j) {
            const DPoint& h = cw[start + j];
            DPoint c(dims);
            for (std::size_t a = 0; a < dims; ++a) c[a] = h[a] / h[dims];
            piece.points.push_back(std::move(c));
            piece.weights.push_back(h[dims]);
        }
        pieces.push_back(std::move(piece));
    }
    return pieces;
}

DPoint rational_point(const RationalBezier& piece, double t) {
    // De Casteljau on the homogeneous points, one axis at a time (the same arithmetic as
    // bezier_point on all axes at once, without a vector per point: this runs for every sample
    // of the cubic approximation).
    const std::size_t dims = piece.points.front().size();
    const std::size_t count = piece.points.size();
    std::vector<double> work(count);
    const auto evaluate = [&](std::size_t axis) {
        for (std::size_t i = 0; i < count; ++i)
            work[i] = axis < dims ? piece.points[i][axis] * piece.weights[i] : piece.weights[i];
        return de_casteljau_in_place(work.data(), static_cast<int>(count) - 1, t);
    };
    const double w = evaluate(dims);
    DPoint out(dims);
    for (std::size_t a = 0; a < dims; ++a) out[a] = evaluate(a) / w;
    return out;
}

}  // namespace decas::import
