// setup.cpp -- load-time set-up of a segment (the host library's part, docs/algorithm.md 4.6):
// exact mode's initial forward differences, paper mode's initial integrands, the velocity rule.
#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "decas/kernel/setup.hpp"
#include "decas/kernel/uint128.hpp"

namespace decas {

namespace {

std::int64_t binomial(int n, int k) {
    std::int64_t result = 1;
    for (int i = 1; i <= k; ++i) result = result * (n - k + i) / i;
    return result;
}

std::int64_t max_leg(const Segment& segment) {
    std::int64_t leg = 0;
    for (std::size_t k = 0; k + 1 < segment.points.size(); ++k) {
        for (std::size_t a = 0; a < segment.points[k].size(); ++a) {
            const std::int64_t diff = segment.points[k + 1][a] - segment.points[k][a];
            leg = std::max(leg, diff < 0 ? -diff : diff);
        }
    }
    return leg;
}

}  // namespace

int velocity_m(const Segment& segment) {
    const std::int64_t need = static_cast<std::int64_t>(segment.degree()) * max_leg(segment);
    int m = kMinM;
    while ((std::int64_t{1} << (m + segment.fraction_bits)) < need) ++m;
    return m;
}

ExactSetup make_exact_setup(const Segment& segment, int m, int scale_degree) {
    const int d = segment.degree();
    if (scale_degree < d) throw std::invalid_argument("make_exact_setup: scale degree below segment degree");
    if (m < kMinM || m > kModelMaxM) throw std::invalid_argument("make_exact_setup: m out of range");
    ExactSetup setup;
    setup.degree = d;
    setup.m = m;
    setup.scale_degree = scale_degree;
    setup.fraction_bits = segment.fraction_bits;
    const int s = setup.binary_point();
    const WideInt half = WideInt::power_of_two(s - 1);
    const std::size_t axes = segment.points.front().size();
    setup.diffs.assign(axes, {});
    for (std::size_t a = 0; a < axes; ++a) {
        // X(i) = 2^(s - F - d m) sum_k C(d,k) i^k (2^m - i)^(d-k) P_k + 2^(s-1), for i = 0..d
        // (P_k in units of 2^-F BLU).
        std::vector<WideInt> values;
        for (int i = 0; i <= d; ++i) {
            WideInt sum;
            for (int k = 0; k <= d; ++k) {
                WideInt term(binomial(d, k) * segment.points[k][a]);
                for (int e = 0; e < k; ++e) term = term * i;
                for (int e = 0; e < d - k; ++e) term = term * ((std::int64_t{1} << m) - i);
                sum += term;
            }
            values.push_back(sum.shifted_left(s - setup.fraction_bits - d * m) + half);
        }
        // D_t(0) = Delta^t X(0): difference the table in place, keeping the first entry each time.
        std::vector<WideInt>& diffs = setup.diffs[a];
        for (int t = 0; t <= d; ++t) {
            diffs.push_back(values[0]);
            for (int i = 0; i + 1 < static_cast<int>(values.size()); ++i) values[i] = values[i + 1] - values[i];
            values.pop_back();
        }
    }
    return setup;
}

int rational_bound_m(const Segment& segment) {
    using u128 = uint128;
    const auto& w = segment.weights;
    std::int64_t w_max = 0, w_min = kMaxWeight, dw_max = 0;
    for (std::size_t k = 0; k < w.size(); ++k) {
        w_max = std::max(w_max, w[k]);
        w_min = std::min(w_min, w[k]);
        if (k + 1 < w.size()) dw_max = std::max(dw_max, std::abs(w[k + 1] - w[k]));
    }
    std::int64_t leg = max_leg(segment), extent = 0;
    for (std::size_t a = 0; a < segment.points.front().size(); ++a) {
        std::int64_t lo = segment.points.front()[a], hi = lo;
        for (const Point& p : segment.points) {
            lo = std::min(lo, p[a]);
            hi = std::max(hi, p[a]);
        }
        extent = std::max(extent, hi - lo);
    }
    // d (w_max leg + dw_max extent) <= 2^(m+F) w_min; every factor below 2^41, the sum below 2^80.
    const u128 need = static_cast<u128>(segment.degree()) *
                      (static_cast<u128>(w_max) * static_cast<u128>(leg) + static_cast<u128>(dw_max) * static_cast<u128>(extent));
    int m = kMinM;
    while ((static_cast<u128>(w_min) << (m + segment.fraction_bits)) < need) ++m;
    return m;
}

RationalSetup make_rational_setup(const Segment& segment, int m, int scale_degree) {
    const int d = segment.degree();
    if (scale_degree < d) throw std::invalid_argument("make_rational_setup: scale degree below segment degree");
    if (m < kMinM || m > kModelMaxM) throw std::invalid_argument("make_rational_setup: m out of range");
    RationalSetup setup;
    setup.degree = d;
    setup.m = m;
    setup.scale_degree = scale_degree;
    setup.fraction_bits = segment.fraction_bits;
    const std::vector<std::int64_t> weights =
        segment.rational() ? segment.weights : std::vector<std::int64_t>(segment.points.size(), 1);
    const std::int64_t w_max = *std::max_element(weights.begin(), weights.end());
    while (setup.weight_bits < 63 && (std::int64_t{1} << setup.weight_bits) <= w_max) ++setup.weight_bits;
    setup.start = nearest_lattice_point(segment.points.front(), segment.fraction_bits);
    const int shift = (scale_degree - d) * m;  // 2^(N m) b_k(i h) = 2^((N-d) m) C(d,k) i^k (2^m - i)^(d-k)
    // sum_k C(d,k) i^k (2^m - i)^(d-k) c_k for i = 0..d, then its forward differences at 0.
    const auto differences = [&](const std::vector<WideInt>& c) {
        std::vector<WideInt> values;
        for (int i = 0; i <= d; ++i) {
            WideInt sum;
            for (int k = 0; k <= d; ++k) {
                WideInt term = c[k] * binomial(d, k);
                for (int e = 0; e < k; ++e) term = term * i;
                for (int e = 0; e < d - k; ++e) term = term * ((std::int64_t{1} << m) - i);
                sum += term;
            }
            values.push_back(sum.shifted_left(shift));
        }
        std::vector<WideInt> diffs;
        for (int t = 0; t <= d; ++t) {
            diffs.push_back(values[0]);
            for (int i = 0; i + 1 < static_cast<int>(values.size()); ++i) values[i] = values[i + 1] - values[i];
            values.pop_back();
        }
        return diffs;
    };
    std::vector<WideInt> w_coeffs;
    for (std::int64_t w : weights) w_coeffs.emplace_back(w);
    const std::vector<WideInt> w_hat = differences(w_coeffs);  // Delta^t W^(0)
    for (const WideInt& value : w_hat) setup.v.push_back(value.shifted_left(setup.fraction_bits + 1));
    const std::size_t axes = segment.points.front().size();
    for (std::size_t a = 0; a < axes; ++a) {
        std::vector<WideInt> h_coeffs;
        for (int k = 0; k <= d; ++k) h_coeffs.push_back(WideInt(segment.points[k][a]) * weights[k]);
        const std::vector<WideInt> h = differences(h_coeffs);
        std::vector<WideInt> remainder;
        for (int t = 0; t <= d; ++t) {
            const WideInt y = h[t].shifted_left(1) + w_hat[t].shifted_left(setup.fraction_bits);
            remainder.push_back(y - setup.v[t] * setup.start[a]);
        }
        setup.remainder.push_back(remainder);
    }
    return setup;
}

PaperSetup make_paper_setup(const Segment& fractional, int m) {
    if (fractional.fraction_bits != 0) return make_paper_setup(with_fraction_bits(fractional, 0), m);
    const Segment& segment = fractional;
    const int d = segment.degree();
    if (m < kMinM || m > kModelMaxM) throw std::invalid_argument("make_paper_setup: m out of range");
    PaperSetup setup;
    setup.degree = d;
    setup.m = m;
    const std::size_t axes = segment.points.front().size();
    setup.integrand.assign(axes, {});
    for (std::size_t a = 0; a < axes; ++a) {
        for (int r = 1; r <= d; ++r) {
            std::vector<std::int64_t> level;
            for (int k = 0; k + r <= d; ++k) level.push_back(r * (segment.points[k + 1][a] - segment.points[k][a]));
            setup.integrand[a].push_back(level);
        }
    }
    return setup;
}

}  // namespace decas
