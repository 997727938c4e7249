// subdivide.cpp -- exact dyadic subdivision (subdivide.hpp, docs/algorithm.md 4.8).
#include "decas/kernel/subdivide.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"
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

}  // namespace

std::vector<Segment> split_dyadic(const Segment& segment, int k) {
    if (k < 0 || k > kMaxSplitLevels) throw std::invalid_argument("split_dyadic: k outside 0 .. " + std::to_string(kMaxSplitLevels));
    if (k == 0) return {segment};
    const int d = segment.degree();
    const int extra = k * d;  // each level's d halvings stay exact on values scaled by 2^(k d)
    Control control;
    for (const Point& p : segment.points) {
        std::vector<WideInt> scaled;
        for (auto c : p) scaled.push_back(WideInt(c).shifted_left(extra));
        control.push_back(std::move(scaled));
    }
    const WideInt half = WideInt::power_of_two(extra - 1);
    std::vector<Segment> out;
    out.reserve(std::size_t{1} << k);
    const auto emit = [&](const Control& piece) {
        Segment s;
        s.feed = segment.feed;
        s.rapid = segment.rapid;
        s.fraction_bits = segment.fraction_bits;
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
        const int need = velocity_m(segment);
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
                pieces = split_dyadic(segment, k);
                bool fits = true;
                for (const Segment& piece : pieces) fits = fits && velocity_m(piece) <= m_max;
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
        fitted.rounding_bound = std::ldexp(std::sqrt(static_cast<double>(path.axis_count())), -(path.fraction_bits() + 1));
    }
    return fitted;
}

}  // namespace decas
