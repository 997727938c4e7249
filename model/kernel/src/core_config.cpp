// core_config.cpp -- RTL core parameters, derived widths, and the segment image.
#include "decas/kernel/core_config.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "decas/kernel/cascade.hpp"

namespace decas {

namespace {

// floor(log2 R_t) for R_t = 2^((N-t+1)M + t-1) * (N-1)!/(N-t)! * (1 + (t-1) 2^(1-M))^(N-t), the
// bound of docs/algorithm.md 4.5.1 on |D_t(j)|. R_t is carried as mant * 2^exp with mant < 2^32,
// every rounding upwards, so the result is never below floor(log2 R_t). rtl/decas_core.v
// (function exact_bound_log2) computes the same thing the same way; the lockstep compares them.
int exact_bound_log2(int n, int m_max, int t) {
    std::uint64_t mant = 1;
    int exp = (n - t + 1) * m_max + t - 1;
    const auto normalize = [&] {
        while (mant >= (std::uint64_t{1} << 32)) {
            mant = (mant + 1) >> 1;  // ceil(mant / 2)
            ++exp;
        }
    };
    for (int i = n - t + 1; i <= n - 1; ++i) {
        mant *= static_cast<std::uint64_t>(i);
        normalize();
    }
    for (int k = 0; k < n - t; ++k) {  // (2^(M-1) + t - 1) / 2^(M-1), N - t times
        mant *= (std::uint64_t{1} << (m_max - 1)) + static_cast<std::uint64_t>(t - 1);
        exp -= m_max - 1;
        normalize();
    }
    int top = 0;
    while ((mant >> (top + 1)) != 0) ++top;
    return exp + top;
}

}  // namespace

int CoreConfig::diff_width(int t) const {
    if (t < 1 || t > degree) throw std::logic_error("diff_width: t outside 1 .. degree");
    // With F fraction bits every D_t is 2^F times the whole-BLU bound (the legs are, 4.7).
    int width = binary_point_max() + 2;
    for (int k = 2; k <= t; ++k) width = std::min(width, exact_bound_log2(degree, m_max, k) + frac_bits + 2);
    return width;
}

int CoreConfig::words_per_segment() const {
    if (mode == Mode::Rational) return 1 + (axes + 1) * (degree + 1) * words_for(rational_register_width());
    if (mode == Mode::Exact) {
        int words = 0;
        for (int t = 0; t <= degree; ++t) words += words_of_register(t);
        return 1 + axes * words;
    }
    return 1 + axes * integrators_per_axis() * words_for(paper_integrand_width());
}

void CoreConfig::validate() const {
    if (degree < 1 || degree > kMaxDegree) throw std::invalid_argument("core DEGREE must be 1.." + std::to_string(kMaxDegree));
    if (axes < 1 || axes > kMaxAxes) throw std::invalid_argument("core AXES must be 1.." + std::to_string(kMaxAxes));
    if (m_max < kMinM || m_max > kCoreMaxM) throw std::invalid_argument("core M_MAX must be 1.." + std::to_string(kCoreMaxM));
    if (frac_bits < 0 || frac_bits > kMaxFractionBits)
        throw std::invalid_argument("core FRAC_BITS must be 0.." + std::to_string(kMaxFractionBits));
    if (mode == Mode::Paper && frac_bits != 0) throw std::invalid_argument("core FRAC_BITS must be 0 in paper mode");
    if (weight_bits < 1 || weight_bits > kMaxWeightBits)
        throw std::invalid_argument("core WEIGHT_BITS must be 1.." + std::to_string(kMaxWeightBits));
}

bool CoreConfig::takes_weights(const Segment& segment) const {
    if (!segment.rational()) return true;
    if (mode != Mode::Rational) return false;
    for (std::int64_t w : segment.weights) {
        if (w >= (std::int64_t{1} << weight_bits)) return false;
    }
    return true;
}

bool CoreConfig::exact_d1_within_velocity_rule(const WideInt& d1, int m) const {
    if (m < kMinM || m > m_max) throw std::logic_error("exact_d1_within_velocity_rule: m outside 1 .. M_MAX");
    const WideInt held = d1.wrapped(diff_width(1));
    const WideInt unit = WideInt::power_of_two(degree * m + frac_bits);
    // -2^s <= held <= 2^s, with the comparisons as signed differences (no wrap at these widths)
    return !(unit - held).negative() && !(held + unit).negative();
}

std::uint32_t image_header(int m, int degree, std::uint32_t tag) {
    const auto field = [](std::uint32_t value, int lsb, int bits) {
        return (value & ((std::uint32_t{1} << bits) - 1)) << lsb;
    };
    return field(static_cast<std::uint32_t>(m), DECAS_HDR_M_LSB, DECAS_HDR_M_BITS) |
           field(static_cast<std::uint32_t>(degree), DECAS_HDR_DEGREE_LSB, DECAS_HDR_DEGREE_BITS) |
           field(tag, DECAS_HDR_TAG_LSB, DECAS_HDR_TAG_BITS);
}

namespace {

// Appends `value` modulo 2^(32 * count) as `count` little-endian 32-bit words.
void append_words(std::vector<std::uint32_t>& image, const WideInt& value, int count) {
    const auto& limbs = value.limbs();
    for (int w = 0; w < count; ++w) {
        const std::uint64_t limb = limbs[w / 2];
        image.push_back(static_cast<std::uint32_t>(w % 2 == 0 ? limb : limb >> 32));
    }
}

}  // namespace

std::vector<std::uint32_t> make_load_image(const Segment& segment, int m, std::uint32_t tag,
                                           const CoreConfig& core) {
    core.validate();
    const int d = segment.degree();
    const int segment_axes = static_cast<int>(segment.points.front().size());
    const bool exact = lands_exactly(core.mode);
    if (d > core.degree || segment_axes > core.axes || m > core.m_max || m < kMinM ||
        (exact && segment.fraction_bits > core.frac_bits) || !core.takes_weights(segment)) {
        throw std::invalid_argument("segment (degree " + std::to_string(d) + ", " + std::to_string(segment_axes) +
                                    " axes, m " + std::to_string(m) + ", " + std::to_string(segment.fraction_bits) +
                                    " fraction bits" + (segment.rational() ? ", rational" : "") +
                                    ") does not fit the core");
    }
    std::vector<std::uint32_t> image;
    image.reserve(static_cast<std::size_t>(core.words_per_segment()));
    image.push_back(image_header(m, d, tag));
    if (core.mode == Mode::Rational) {
        const RationalSetup setup = make_rational_setup(with_fraction_bits(segment, core.frac_bits), m, core.degree);
        const int words = CoreConfig::words_for(core.rational_register_width());
        for (int t = 0; t <= core.degree; ++t) append_words(image, t <= d ? setup.v[t] : WideInt(0), words);
        for (int a = 0; a < core.axes; ++a) {
            for (int t = 0; t <= core.degree; ++t) {
                const WideInt value = (a < segment_axes && t <= d) ? setup.remainder[a][t] : WideInt(0);
                append_words(image, value, words);
            }
        }
    } else if (core.mode == Mode::Exact) {
        const ExactSetup setup = make_exact_setup(with_fraction_bits(segment, core.frac_bits), m, core.degree);
        for (int a = 0; a < core.axes; ++a) {
            for (int t = 0; t <= core.degree; ++t) {
                const WideInt value = (a < segment_axes && t <= d) ? setup.diffs[a][t] : WideInt(0);
                append_words(image, value, core.words_of_register(t));
            }
        }
    } else {
        const PaperSetup setup = make_paper_setup(segment, m);
        const int words = CoreConfig::words_for(core.paper_integrand_width());
        for (int a = 0; a < core.axes; ++a) {
            for (int r = 1; r <= core.degree; ++r) {
                for (int k = 0; k + r <= core.degree; ++k) {
                    const bool used = a < segment_axes && r <= d && k + r <= d;
                    append_words(image, WideInt(used ? setup.integrand[a][r - 1][k] : 0), words);
                }
            }
        }
    }
    return image;
}

}  // namespace decas
