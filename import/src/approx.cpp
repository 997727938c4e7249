// approx.cpp -- smooth curves (arcs, ellipses, helices, rational pieces) to cubic Beziers with a
// measured error bound.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "decas/formats/number_format.hpp"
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
    const auto too_many = [&] {
        return InputError("curve needs more than " + std::to_string(curve.max_pieces) +
                          " cubic pieces to stay within " + format_number(tolerance, 6) +
                          " BLU (too many turns, too large, or degenerate): split it");
    };
    // Counted in double first: a span of 10^9 turns must not wrap an int (nor NaN pass).
    int n = 1;
    if (curve.max_piece > 0) {
        const double least = std::ceil(std::fabs(span) / curve.max_piece - 1e-12);
        if (!(least <= curve.max_pieces)) throw too_many();
        n = std::max(1, static_cast<int>(least));
    }
    // Piece k of n, and its measured error. Its start is evaluated where the previous piece
    // ends, so a piece computed alone equals the one computed in sequence.
    const auto piece_of = [&](int k, int n, const DPoint* previous_end) {
        const double h = span / n;
        const double a = curve.t0 + h * k;
        const double b = (k + 1 == n) ? curve.t1 : a + h;
        DPoint start = previous_end ? *previous_end
                                    : curve.at(k == 0 ? curve.t0 : (curve.t0 + h * (k - 1)) + h);
        const DPoint p3 = curve.at(b);
        const DPoint d0 = curve.derivative(a), d1 = curve.derivative(b);
        const double leg = curve.angular ? 4.0 / 3.0 * std::tan((b - a) / 4) : (b - a) / 3;
        DPoint p1 = start, p2 = p3;
        for (std::size_t i = 0; i < start.size(); ++i) {
            p1[i] += leg * d0[i];
            p2[i] -= leg * d1[i];
        }
        std::vector<DPoint> piece{std::move(start), std::move(p1), std::move(p2), p3};
        constexpr int kSamples = 32;
        double err = 0;
        for (int s = 1; s < kSamples; ++s) {
            const DPoint q = bezier_point(piece, static_cast<double>(s) / kSamples);
            err = std::max(err, distance_to_piece(curve, q, std::min(a, b), std::max(a, b)));
        }
        return std::make_pair(std::move(piece), err);
    };
    // Where the last attempt failed: its two halves are tried first, so that an attempt that
    // fails again (the usual case while n doubles) costs two pieces, not all those before.
    int failed_at = -1;
    for (;;) {
        bool fails = false;
        if (failed_at >= 0) {
            for (const int k : {2 * failed_at, 2 * failed_at + 1}) {
                if (piece_of(k, n, nullptr).second > target) {
                    fails = true;
                    failed_at = k;
                    break;
                }
            }
        }
        if (!fails) {
            CubicApproximation result;
            for (int k = 0; k < n; ++k) {
                auto [piece, err] = piece_of(k, n, k == 0 ? nullptr : &result.pieces.back().back());
                result.error = std::max(result.error, err);
                result.pieces.push_back(std::move(piece));
                if (result.error > target) {
                    failed_at = k;
                    break;
                }
            }
            if (result.error <= target) return result;
        }
        if (n > curve.max_pieces / 2) throw too_many();
        n *= 2;
    }
}

}  // namespace decas::import
