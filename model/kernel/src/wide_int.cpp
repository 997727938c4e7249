// wide_int.cpp -- fixed-size two's complement arithmetic for the load-time set-up.
#include "decas/kernel/wide_int.hpp"
#include "decas/kernel/uint128.hpp"

#include <algorithm>
#include <stdexcept>

namespace decas {

WideInt::WideInt(std::int64_t value) {
    const std::uint64_t fill = value < 0 ? ~std::uint64_t{0} : 0;
    limbs_.fill(fill);
    limbs_[0] = static_cast<std::uint64_t>(value);
}

WideInt WideInt::power_of_two(int exponent) {
    if (exponent < 0 || exponent >= kLimbs * 64 - 1) throw std::out_of_range("WideInt::power_of_two");
    WideInt result;
    result.limbs_[exponent / 64] = std::uint64_t{1} << (exponent % 64);
    return result;
}

WideInt WideInt::from_words(const std::uint64_t* words, int count) {
    if (count <= 0 || count > kLimbs) throw std::out_of_range("WideInt::from_words");
    WideInt result;
    const std::uint64_t fill = (words[count - 1] >> 63) != 0 ? ~std::uint64_t{0} : 0;
    for (int i = 0; i < kLimbs; ++i) result.limbs_[i] = i < count ? words[i] : fill;
    return result;
}

WideInt WideInt::operator+(const WideInt& other) const {
    WideInt result;
    unsigned carry = 0;
    for (int i = 0; i < kLimbs; ++i) {
        const uint128 sum =
            static_cast<uint128>(limbs_[i]) + other.limbs_[i] + carry;
        result.limbs_[i] = static_cast<std::uint64_t>(sum);
        carry = static_cast<unsigned>(sum >> 64);
    }
    return result;
}

WideInt WideInt::operator-() const {
    WideInt inverted;
    for (int i = 0; i < kLimbs; ++i) inverted.limbs_[i] = ~limbs_[i];
    return inverted + WideInt(1);
}

WideInt WideInt::operator-(const WideInt& other) const { return *this + (-other); }

WideInt WideInt::operator*(std::int64_t factor) const {
    // Multiply magnitudes, then restore the sign; overflow beyond 768 bits is a caller bug.
    const bool negate = negative() != (factor < 0);
    const WideInt magnitude = negative() ? -*this : *this;
    const std::uint64_t f = factor < 0 ? static_cast<std::uint64_t>(-(factor + 1)) + 1
                                       : static_cast<std::uint64_t>(factor);
    WideInt result;
    std::uint64_t carry = 0;
    for (int i = 0; i < kLimbs; ++i) {
        const uint128 product = static_cast<uint128>(magnitude.limbs_[i]) * f + carry;
        result.limbs_[i] = static_cast<std::uint64_t>(product);
        carry = static_cast<std::uint64_t>(product >> 64);
    }
    if (carry != 0 || result.negative()) throw std::out_of_range("WideInt multiplication overflow");
    return negate ? -result : result;
}

WideInt WideInt::shifted_left(int bits) const {
    if (bits < 0) throw std::out_of_range("WideInt::shifted_left");
    WideInt result;
    const int limb_shift = bits / 64;
    const int bit_shift = bits % 64;
    for (int i = kLimbs - 1; i >= limb_shift; --i) {
        std::uint64_t value = limbs_[i - limb_shift] << bit_shift;
        if (bit_shift != 0 && i - limb_shift - 1 >= 0) value |= limbs_[i - limb_shift - 1] >> (64 - bit_shift);
        result.limbs_[i] = value;
    }
    return result;
}

WideInt WideInt::shifted_right(int bits) const {
    if (bits < 0) throw std::out_of_range("WideInt::shifted_right");
    const std::uint64_t fill = negative() ? ~std::uint64_t{0} : 0;
    WideInt result;
    const int limb_shift = bits / 64;
    const int bit_shift = bits % 64;
    for (int i = 0; i < kLimbs; ++i) {
        const int from = i + limb_shift;
        const std::uint64_t low = from < kLimbs ? limbs_[from] : fill;
        const std::uint64_t high = from + 1 < kLimbs ? limbs_[from + 1] : fill;
        result.limbs_[i] = bit_shift == 0 ? low : (low >> bit_shift) | (high << (64 - bit_shift));
    }
    return result;
}

WideInt WideInt::wrapped(int bits) const {
    if (bits <= 0 || bits > kLimbs * 64) throw std::out_of_range("WideInt::wrapped");
    WideInt result = *this;
    const bool sign = bit(bits - 1);
    for (int i = 0; i < kLimbs * 64; i += 64) {
        const int limb = i / 64;
        if (i >= bits) {
            result.limbs_[limb] = sign ? ~std::uint64_t{0} : 0;
        } else if (i + 64 > bits) {
            const int keep = bits - i;
            const std::uint64_t mask = (std::uint64_t{1} << keep) - 1;
            result.limbs_[limb] = (limbs_[limb] & mask) | (sign ? ~mask : 0);
        }
    }
    return result;
}

WideInt WideInt::with_word_from(const WideInt& source, int word) const {
    if (word < 0 || word >= kLimbs * 2) throw std::out_of_range("WideInt::with_word_from");
    WideInt result = *this;
    const std::size_t limb = static_cast<std::size_t>(word / 2);
    const std::uint64_t mask = std::uint64_t{0xFFFFFFFFU} << (32 * (word % 2));
    result.limbs_[limb] = (limbs_[limb] & ~mask) | (source.limbs_[limb] & mask);
    return result;
}

int WideInt::signed_bits() const {
    const bool sign = negative();
    for (int index = kLimbs * 64 - 1; index >= 0; --index) {
        if (bit(index) != sign) return index + 2;
    }
    return 1;
}

std::string WideInt::to_string() const {
    if (negative()) {
        std::string magnitude = (-*this).to_string();
        magnitude.insert(magnitude.begin(), '-');
        return magnitude;
    }
    Limbs value = limbs_;
    std::string digits;
    auto is_zero = [&] { return std::all_of(value.begin(), value.end(), [](std::uint64_t l) { return l == 0; }); };
    if (is_zero()) return "0";
    while (!is_zero()) {
        uint128 remainder = 0;
        for (int i = kLimbs - 1; i >= 0; --i) {
            const uint128 current = (remainder << 64) | value[i];
            value[i] = static_cast<std::uint64_t>(current / 10);
            remainder = current % 10;
        }
        digits.push_back(static_cast<char>('0' + static_cast<int>(remainder)));
    }
    return std::string(digits.rbegin(), digits.rend());
}

std::string WideInt::to_hex(int bits) const {
    static const char* kDigits = "0123456789abcdef";
    std::string text;
    for (int nibble = (bits + 3) / 4 - 1; nibble >= 0; --nibble) {
        int value = 0;
        for (int b = 3; b >= 0; --b) {
            const int index = nibble * 4 + b;
            value = value * 2 + ((index < bits && bit(index)) ? 1 : 0);
        }
        text.push_back(kDigits[value]);
    }
    return text;
}

}  // namespace decas
