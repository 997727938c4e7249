// subdivide.cpp -- exact dyadic subdivision (subdivide.hpp, docs/algorithm.md 4.8).
#include "decas/kernel/subdivide.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/kernel/wide_int.hpp"

namespace decas {

namespace {

using Control = std::vector<std::vector<WideInt>>;  // [point][axis]

// de Casteljau at u = 1/2. Every value is a multiple of 2^d on entry (the caller scales), so
// each of the d halvings is exact.
void halve(const Control& control, Control& left, Control& right) {
    const std::size_t n = control.size();
    Control work = control;
    left.assign(n, {});
    right.assign(n, {});
    for (std::size_t level = 0; level < n; ++level) {
        left[level] = work.front();
        right[n - 1 - level] = work[n - 1 - level];
        for (std::size_t k = 0; k + level + 1 < n; ++k) {
            for (std::size_t a = 0; a < work[k].size(); ++a) work[k][a] = (work[k][a] + work[k + 1][a]).shifted_right(1);
        }
    }
}

int bit_length(const WideInt& positive) {
    int bits = 0;
    while (bits < 760 && !(positive.shifted_right(bits) == WideInt(0))) ++bits;
    return bits;
}

// floor(h / w + 1/2) for w > 0, exactly: a long double estimate corrected by the remainder.
std::int64_t nearest_quotient(const WideInt& h, const WideInt& w) {
    const auto approx = [](const WideInt& v) {
        const int shift = std::max(0, bit_length(v.negative() ? -v : v) - 62);
        return std::ldexp(static_cast<long double>(static_cast<std::int64_t>(v.shifted_right(shift).low64())), shift);
    };
    std::int64_t q = std::llround(approx(h) / approx(w));
    // r = 2h + w - 2wq must lie in [0, 2w)
    const WideInt twice_w = w.shifted_left(1);
    WideInt r = h.shifted_left(1) + w - twice_w * q;
    while (r.negative()) { --q; r += twice_w; }
    while (!(r - twice_w).negative()) { ++q; r -= twice_w; }
    return q;
}

}  // namespace

std::vector<Segment> split_dyadic(const Segment& segment, int k, double* weight_bound) {
    if (weight_bound) *weight_bound = 0;
    if (k < 0 || k > kMaxSplitLevels) throw std::invalid_argument("split_dyadic: k outside 0 .. " + std::to_string(kMaxSplitLevels));
    if (k == 0) return {segment};
    const int d = segment.degree();
    const int extra = k * d;  // each level's d halvings stay exact on values scaled by 2^(k d)
    // A rational segment splits in homogeneous coordinates (w P, w), the weight last.
    const bool rational = segment.rational();
    Control control;
    for (std::size_t j = 0; j < segment.points.size(); ++j) {
        const Point& p = segment.points[j];
        std::vector<WideInt> scaled;
        for (auto c : p) scaled.push_back((rational ? WideInt(c) * segment.weights[j] : WideInt(c)).shifted_left(extra));
        if (rational) scaled.push_back(WideInt(segment.weights[j]).shifted_left(extra));
        control.push_back(std::move(scaled));
    }
    const std::size_t axes = segment.points.front().size();
    const WideInt half = WideInt::power_of_two(extra - 1);
    std::vector<Segment> out;
    out.reserve(std::size_t{1} << k);
    const auto emit = [&](const Control& piece) {
        Segment s;
        s.feed = segment.feed;
        s.rapid = segment.rapid;
        s.fraction_bits = segment.fraction_bits;
        if (rational) {
            // Points: the exact quotients rounded to 2^-F; the ends of the segment are its own.
            // Weights: scaled to below 2^30 + 1 and rounded; each moves by a relative delta,
            // which moves the curve by at most delta E / (1 - delta) per axis (E its extent).
            WideInt largest(0);
            for (const auto& point : piece) {
                if ((largest - point[axes]).negative()) largest = point[axes];
            }
            const int shift = std::max(0, bit_length(largest) - kImportWeightOneLog2);
            long double delta = 0;
            std::int64_t lo = 0, hi = 0;
            for (std::size_t j = 0; j < piece.size(); ++j) {
                const WideInt& w = piece[j][axes];
                const WideInt rounded = shift == 0 ? w : (w + WideInt::power_of_two(shift - 1)).shifted_right(shift);
                const std::int64_t weight = static_cast<std::int64_t>(rounded.low64());
                if (weight < 1) throw InputError("split_dyadic: a piece's weights span more than 2^30 (weight ratio too large)");
                s.weights.push_back(weight);
                const long double exact = std::ldexp(static_cast<long double>(bit_length(w) > 62
                                                                                    ? static_cast<std::int64_t>(w.shifted_right(bit_length(w) - 62).low64())
                                                                                    : static_cast<std::int64_t>(w.low64())),
                                                     std::max(0, bit_length(w) - 62));
                delta = std::max(delta, std::fabs(std::ldexp(static_cast<long double>(weight), shift) - exact) / exact);
                Point point;
                for (std::size_t a = 0; a < axes; ++a) point.push_back(nearest_quotient(piece[j][a], w));
                s.points.push_back(std::move(point));
            }
            for (std::size_t a = 0; a < axes; ++a) {
                lo = hi = s.points.front()[a];
                for (const Point& point : s.points) { lo = std::min(lo, point[a]); hi = std::max(hi, point[a]); }
                // E in BLU, plus the rounding that moved the points (1 unit)
                const long double extent = std::ldexp(static_cast<long double>(hi - lo + 1), -segment.fraction_bits);
                if (weight_bound) *weight_bound = std::max(*weight_bound, static_cast<double>(delta * extent / (1 - delta)));
            }
            if (out.empty()) s.points.front() = segment.points.front();
            if (out.size() + 1 == (std::size_t{1} << k)) s.points.back() = segment.points.back();
            out.push_back(std::move(s));
            return;
        }
        for (const auto& point : piece) {
            Point rounded;
            // floor(v / 2^extra + 1/2): the nearest multiple of 2^-F BLU, halves up
            for (const WideInt& v : point) rounded.push_back(static_cast<std::int64_t>((v + half).shifted_right(extra).low64()));
            s.points.push_back(std::move(rounded));
        }
        out.push_back(std::move(s));
    };
    // Depth first, left before right: the pieces in order, memory for k levels only.
    const auto split = [&](const auto& self, const Control& piece, int levels) -> void {
        if (levels == 0) return emit(piece);
        Control left, right;
        halve(piece, left, right);
        self(self, left, levels - 1);
        self(self, right, levels - 1);
    };
    split(split, control, k);
    return out;
}

FittedPath fit_to_m_max(const Path& path, int m_max) {
    if (m_max < kMinM || m_max > kModelMaxM) throw std::invalid_argument("fit_to_m_max: m_max out of range");
    FittedPath fitted;
    fitted.path.axes = path.axes;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& segment = path.segments[i];
        // A rational segment: its smallest m by the exact dry run (docs/algorithm.md 7.3).
        const auto m_of = [](const Segment& s, int limit) -> int {
            if (!s.rational()) return velocity_m(s);
            const std::optional<int> m = smallest_valid_m(s, Mode::Exact, limit);
            return m ? *m : limit + 1;
        };
        const int need = m_of(segment, kModelMaxM);
        std::vector<Segment> pieces{segment};
        if (need > m_max) {
            // Halving the parameter interval halves every leg; the rounding of the new points can
            // lengthen a leg by up to 2^-F BLU, so one more level is sometimes needed.
            for (int k = need - m_max;; ++k) {
                if (k > kMaxSplitLevels) {
                    throw InputError("segment " + std::to_string(i) + ": needs m = " + std::to_string(need) +
                                     " and does not fit m <= " + std::to_string(m_max) + " in 2^" +
                                     std::to_string(kMaxSplitLevels) + " pieces");
                }
                double weight_bound = 0;
                pieces = split_dyadic(segment, k, &weight_bound);
                bool fits = true;
                for (const Segment& piece : pieces) fits = fits && m_of(piece, m_max) <= m_max;
                fitted.weight_bound = std::max(fitted.weight_bound, weight_bound);
                if (fits) break;
            }
            ++fitted.split_segments;
        }
        fitted.pieces.push_back(static_cast<int>(pieces.size()));
        for (Segment& piece : pieces) {
            fitted.source.push_back(static_cast<int>(i));
            fitted.path.segments.push_back(std::move(piece));
        }
    }
    if (fitted.split_segments > 0) {
        fitted.rounding_bound = std::sqrt(static_cast<double>(path.axis_count())) *
                                (std::ldexp(1.0, -(path.fraction_bits() + 1)) + fitted.weight_bound);
    }
    return fitted;
}

}  // namespace decas
