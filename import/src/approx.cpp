// approx.cpp -- smooth curves (arcs, ellipses, helices, rational pieces) to cubic Beziers with a
// measured error bound.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "decas/kernel/errors.hpp"
#include "decas/import/geometry.hpp"

namespace decas::import {
namespace {

// Distance from p to the curve restricted to [a, b]: coarse scan, then golden-section search
// around the best sample.
double distance_to_piece(const SmoothCurve& c, const DPoint& p, double a, double b) {
    constexpr int kScan = 12;
    int best = 0;
    double best_d = squared_distance(c.at(a), p);
    for (int i = 1; i <= kScan; ++i) {
        const double d = squared_distance(c.at(a + (b - a) * i / kScan), p);
        if (d < best_d) best_d = d, best = i;
    }
    double lo = a + (b - a) * std::max(0, best - 1) / kScan;
    double hi = a + (b - a) * std::min(kScan, best + 1) / kScan;
    const double g = (std::sqrt(5.0) - 1) / 2;
    double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    double f1 = squared_distance(c.at(x1), p), f2 = squared_distance(c.at(x2), p);
    for (int it = 0; it < 48 && hi - lo > 1e-12 * (1 + std::fabs(hi)); ++it) {
        if (f1 < f2) {
            hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = squared_distance(c.at(x1), p);
        } else {
            lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = squared_distance(c.at(x2), p);
        }
    }
    return std::sqrt(std::min({best_d, f1, f2}));
}

}  // namespace

CubicApproximation approximate_by_cubics(const SmoothCurve& curve, double tolerance) {
    // Target a little below the tolerance: the error is measured at samples.
    const double target = tolerance * 0.9;
    const double span = curve.t1 - curve.t0;
    int n = 1;
    if (curve.max_piece > 0) n = std::max(1, static_cast<int>(std::ceil(std::fabs(span) / curve.max_piece - 1e-12)));
    for (;;) {
        CubicApproximation result;
        const double h = span / n;
        DPoint start = curve.at(curve.t0);
        for (int k = 0; k < n; ++k) {
            const double a = curve.t0 + h * k;
            const double b = (k + 1 == n) ? curve.t1 : a + h;
            const DPoint p3 = curve.at(b);
            const DPoint d0 = curve.derivative(a), d1 = curve.derivative(b);
            const double leg = curve.angular ? 4.0 / 3.0 * std::tan((b - a) / 4) : (b - a) / 3;
            DPoint p1 = start, p2 = p3;
            for (std::size_t i = 0; i < start.size(); ++i) {
                p1[i] += leg * d0[i];
                p2[i] -= leg * d1[i];
            }
            std::vector<DPoint> piece{start, p1, p2, p3};
            constexpr int kSamples = 32;
            double err = 0;
            for (int s = 1; s < kSamples; ++s) {
                const DPoint q = bezier_point(piece, static_cast<double>(s) / kSamples);
                err = std::max(err, distance_to_piece(curve, q, std::min(a, b), std::max(a, b)));
            }
            result.error = std::max(result.error, err);
            result.pieces.push_back(std::move(piece));
            start = p3;
            if (result.error > target) break;
        }
        if (result.error <= target) return result;
        if (n >= (1 << 16))
            throw InputError("curve cannot be approximated within " + std::to_string(tolerance) +
                             " BLU (degenerate or too large)");
        n *= 2;
    }
}

}  // namespace decas::import
