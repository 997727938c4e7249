// wide_int.hpp -- a small fixed-size signed integer (two's complement, 768 bits) for the
// load-time set-up of a segment, where products of binomials, powers of 2^m and coordinates
// exceed 64 bits. Not used per iteration (the kernels keep their own limb arrays).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace decas {

class WideInt {
public:
    static constexpr int kLimbs = 12;  // 768 bits: > 15 * 32 + 30 + headroom for differences
    using Limbs = std::array<std::uint64_t, kLimbs>;

    WideInt() : limbs_{} {}
    WideInt(std::int64_t value);  // NOLINT(google-explicit-constructor): integers convert freely

    static WideInt power_of_two(int exponent);
    // The two's complement integer held in `count` 64-bit words (least significant first),
    // sign-extended from the top bit of the last word.
    static WideInt from_words(const std::uint64_t* words, int count);

    WideInt operator+(const WideInt& other) const;
    WideInt operator-(const WideInt& other) const;
    WideInt operator-() const;
    WideInt operator*(std::int64_t factor) const;
    WideInt shifted_left(int bits) const;
    WideInt shifted_right(int bits) const;  // arithmetic: floor(value / 2^bits)
    WideInt& operator+=(const WideInt& other) { return *this = *this + other; }
    WideInt& operator-=(const WideInt& other) { return *this = *this - other; }
    bool operator==(const WideInt& other) const { return limbs_ == other.limbs_; }

    bool negative() const { return (limbs_[kLimbs - 1] >> 63) != 0; }
    bool bit(int index) const { return ((limbs_[index / 64] >> (index % 64)) & 1U) != 0; }
    // The value modulo 2^bits, sign-extended from bit (bits-1): what a `bits`-wide register holds.
    WideInt wrapped(int bits) const;
    // This value with its 32-bit word `word` (bits 32 word .. 32 word + 31) taken from `source`:
    // a register that the serial core rewrites one load word at a time.
    WideInt with_word_from(const WideInt& source, int word) const;
    // Least significant 64 bits.
    std::uint64_t low64() const { return limbs_[0]; }
    // Number of bits of the two's complement representation, sign bit included.
    int signed_bits() const;
    const Limbs& limbs() const { return limbs_; }
    std::string to_string() const;  // decimal
    std::string to_hex(int bits) const;  // the low `bits` bits, as hexadecimal digits

private:
    Limbs limbs_;
};

}  // namespace decas
