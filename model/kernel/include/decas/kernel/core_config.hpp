// core_config.hpp -- the parameters of an RTL core (decas_core), the register widths they imply,
// and the segment image (load stream) the host sends to it. docs/algorithm.md, sections 4.5, 6.
#pragma once

#include <cstdint>
#include <vector>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/wide_int.hpp"

namespace decas {

struct CoreConfig {
    int degree = 3;   // DEGREE: highest segment degree; also the exact mode's scale degree N
    int axes = 3;     // AXES
    int m_max = 20;   // M_MAX: largest m of a segment
    Mode mode = Mode::Exact;
    int frac_bits = 0;  // FRAC_BITS: fraction bits F of the control points (exact mode; 0 in paper mode)
    int weight_bits = kDefaultWeightBits;  // WEIGHT_BITS (rational mode): weights below 2^WEIGHT_BITS
    int binary_point_max() const { return degree * m_max + frac_bits; }  // S = N * M_MAX + F
    int x_width() const { return binary_point_max() + 1; }           // X register
    // Width of the exact-mode register D_t, t = 1 .. degree (docs/algorithm.md 4.5.1): D_1 is
    // S+2 bits (its sign and the velocity check are read); D_t, t >= 2, is the smallest width
    // that provably holds every value D_t takes under the velocity rule, capped at W_{t-1}.
    // Throws std::logic_error for t outside 1 .. degree.
    int diff_width(int t) const;
    // Words of register t of the image (t = 0 is X, which takes the words of D_1).
    int words_of_register(int t) const { return words_for(diff_width(t == 0 ? 1 : t)); }
    // Rational mode: every T_t and V_t register, S + WEIGHT_BITS + 3 bits (docs/algorithm.md 7.4).
    int rational_register_width() const { return binary_point_max() + weight_bits + 3; }
    int paper_accumulator_width() const { return m_max; }
    int paper_integrand_width() const { return m_max + 2; }  // in the image
    // The integrand register (RTL PAPER_INTEGRAND_REG_WIDTH): the smallest width >= M_MAX+2 that
    // holds 2^M_MAX + 2*DEGREE, so that the update of a checked integrand cannot wrap.
    int paper_integrand_register_width() const {
        int width = m_max + 2;
        while ((std::int64_t{1} << (width - 1)) - 1 < (std::int64_t{1} << m_max) + 2 * degree) ++width;
        return width;
    }
    static int words_for(int bits) { return (bits + kLoadWordBits - 1) / kLoadWordBits; }
    int integrators_per_axis() const { return degree * (degree + 1) / 2; }
    // The serial datapath (decas_serial_core, docs/rtl.md "Serial datapath"): the read slots of
    // one iteration, (DEGREE+1) per word of D_1 (slot k reads register k mod (DEGREE+1), word
    // k div (DEGREE+1), at the edge k after the start edge and writes back its sum at the edge
    // k + kSerialStagesAfterRead); the clocks of one iteration, its results registered one
    // edge after the last slot's write-back.
    static constexpr int kSerialStagesAfterRead = 4;  // stages S, B, C and the result register
    int serial_slots() const { return (degree + 1) * words_for(diff_width(1)); }
    int serial_clocks_per_iteration() const { return serial_slots() + kSerialStagesAfterRead; }
    // Words of one segment image, header included.
    int words_per_segment() const;

    // Throws std::invalid_argument when a parameter is outside what the RTL elaborates.
    void validate() const;
    // Whether a segment (degree, m) runs on this core.
    bool holds(int segment_degree, int m) const { return segment_degree <= degree && m <= m_max; }
    // Whether the core takes this segment's weights: a polynomial segment always (a rational core
    // runs it with equal weights); a rational one only on a rational core, weights below 2^WEIGHT_BITS.
    bool takes_weights(const Segment& segment) const;
    // The exact-mode velocity check of the core (docs/rtl.md, "Faults"): the D_1 register as the
    // RTL holds it (d1 modulo 2^diff_width(1), read as a signed number) lies in [-2^s, 2^s],
    // s = degree * m + frac_bits. False means the core raises DECAS_FAULT_VELOCITY instead of iterating.
    // Precondition: 1 <= m <= m_max (std::logic_error otherwise).
    bool exact_d1_within_velocity_rule(const WideInt& d1, int m) const;
};

// The header word of a segment image.
std::uint32_t image_header(int m, int degree, std::uint32_t tag);

// The segment image of `segment` with the given m for `core` (tag: the segment's index; the
// low 16 bits go in the header). Exact mode computes the set-up with scale degree core.degree
// and the core's F: a segment with fewer fraction bits is shifted up (exact, the same steps).
// A rational core gets the image of docs/algorithm.md 7.5 (V_t, then T_t per axis).
// Throws std::invalid_argument if the segment does not fit the core (more fraction bits than
// FRAC_BITS, or weights it does not take, included).
std::vector<std::uint32_t> make_load_image(const Segment& segment, int m, std::uint32_t tag,
                                           const CoreConfig& core);

}  // namespace decas
