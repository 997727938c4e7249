// limbs.hpp -- fixed-width two's-complement registers of L 64-bit limbs, the register type of
// the exact and rational cascades (cascade_exact.cpp, cascade_rational.cpp) when a segment's
// registers are wider than 128 bits. Internal to the kernel; additions only (the RTL's adders).
#pragma once

#include <cstdint>
#include <cstring>

#include "decas/kernel/uint128.hpp"
#include "decas/kernel/wide_int.hpp"

namespace decas::limbs {

template <int L>
struct Limbs {
    std::uint64_t w[L];
};

template <int L>
inline Limbs<L> operator+(const Limbs<L>& a, const Limbs<L>& b) {
    Limbs<L> r;
    unsigned char carry = 0;
    for (int i = 0; i < L; ++i) {
        const uint128 sum = static_cast<uint128>(a.w[i]) + b.w[i] + carry;
        r.w[i] = static_cast<std::uint64_t>(sum);
        carry = static_cast<unsigned char>(sum >> 64);
    }
    return r;
}

template <int L>
inline Limbs<L> operator-(const Limbs<L>& a, const Limbs<L>& b) {
    Limbs<L> r;
    unsigned char borrow = 0;
    for (int i = 0; i < L; ++i) {
        const uint128 diff = static_cast<uint128>(a.w[i]) - b.w[i] - borrow;
        r.w[i] = static_cast<std::uint64_t>(diff);
        borrow = static_cast<unsigned char>((diff >> 64) != 0);
    }
    return r;
}

template <int L>
inline bool negative(const Limbs<L>& a) { return (a.w[L - 1] >> 63) != 0; }

template <int L>
inline bool is_zero(const Limbs<L>& a) {
    for (int i = 0; i < L; ++i) if (a.w[i] != 0) return false;
    return true;
}

// The low L limbs of a WideInt (two's complement), and back.
template <int L>
inline Limbs<L> from_wide(const WideInt& value) {
    Limbs<L> result;
    std::memcpy(result.w, value.limbs().data(), sizeof(result.w));
    return result;
}

template <int L>
inline WideInt to_wide(const Limbs<L>& value) { return WideInt::from_words(value.w, L); }

}  // namespace decas::limbs
