// cascade_exact.cpp -- exact mode: integer forward differencing with the binary point at bit
// s = N m + F (docs/algorithm.md sections 4 and 4.7). Registers are kept in 64 L-bit words, the smallest L
// with 64 L >= s + 2, chosen once per segment; the per-iteration loop is additions only.
#include <cstring>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/uint128.hpp"
#include "limbs.hpp"

namespace decas {

namespace {

// Register words: native 64- and 128-bit integers, or an array of limbs for wider segments.
using limbs::Limbs;

template <int L>
inline Limbs<L> add(const Limbs<L>& a, const Limbs<L>& b) { return limbs::operator+(a, b); }
inline std::uint64_t add(std::uint64_t a, std::uint64_t b) { return a + b; }
inline uint128 add(uint128 a, uint128 b) { return a + b; }

template <int L>
inline bool toggled(const Limbs<L>& a, const Limbs<L>& b, int limb, int shift) {
    return (((a.w[limb] ^ b.w[limb]) >> shift) & 1U) != 0;
}
inline bool toggled(std::uint64_t a, std::uint64_t b, int, int shift) { return (((a ^ b) >> shift) & 1U) != 0; }
inline bool toggled(uint128 a, uint128 b, int limb, int shift) {
    return static_cast<bool>(((a ^ b) >> (64 * limb + shift)) & 1U);
}

using limbs::negative;
inline bool negative(std::uint64_t a) { return (a >> 63) != 0; }
inline bool negative(uint128 a) { return static_cast<bool>(a >> 127); }

template <class T>
constexpr int limb_count() {
    return static_cast<int>(sizeof(T) / sizeof(std::uint64_t));
}

template <class T>
T from_wide(const WideInt& value) {
    T result;
    std::memcpy(&result, value.limbs().data(), sizeof(T));
    return result;
}

template <class T>
WideInt to_wide(const T& value) {
    std::uint64_t words[limb_count<T>()];
    std::memcpy(words, &value, sizeof(T));
    return WideInt::from_words(words, limb_count<T>());
}

template <class T>
class ExactKernel final : public Cascade {
public:
    explicit ExactKernel(const ExactSetup& setup)
        : Cascade(static_cast<int>(setup.diffs.size()), setup.m), degree_(setup.degree) {
        const int s = setup.binary_point();
        bit_limb_ = s / 64;
        bit_shift_ = s % 64;
        std::memset(static_cast<void*>(&registers_), 0, sizeof(registers_));
        for (int a = 0; a < axes_; ++a) {
            for (int t = 0; t <= degree_; ++t) registers_[a][t] = from_wide<T>(setup.diffs[a][t]);
        }
    }

    StepVector step() override {
        StepVector out{};
        for (int a = 0; a < axes_; ++a) {
            T* reg = registers_[a];
            const T x_new = add(reg[0], reg[1]);
            if (toggled(reg[0], x_new, bit_limb_, bit_shift_)) out[a] = negative(reg[1]) ? -1 : 1;
            reg[0] = x_new;
            // Parallel update from old values: D_t += D_{t+1} in increasing t reads D_{t+1}
            // before it changes.
            for (int t = 1; t < degree_; ++t) reg[t] = add(reg[t], reg[t + 1]);
        }
        ++iteration_;
        return out;
    }

    WideInt exact_register(int axis, int t) const override {
        if (t > degree_) return WideInt(0);
        return to_wide(registers_[axis][t]);
    }

private:
    int degree_;
    int bit_limb_ = 0;
    int bit_shift_ = 0;
    T registers_[kMaxAxes][kMaxDegree + 1];
};

}  // namespace

std::unique_ptr<Cascade> make_exact_cascade(const ExactSetup& setup) {
    const int bits = setup.binary_point() + 2;
    const int limbs = (bits + 63) / 64;
    switch (limbs) {
        case 1: return std::make_unique<ExactKernel<std::uint64_t>>(setup);
        case 2: return std::make_unique<ExactKernel<uint128>>(setup);
        case 3: return std::make_unique<ExactKernel<Limbs<3>>>(setup);
        case 4: return std::make_unique<ExactKernel<Limbs<4>>>(setup);
        case 5: return std::make_unique<ExactKernel<Limbs<5>>>(setup);
        case 6: return std::make_unique<ExactKernel<Limbs<6>>>(setup);
        case 7: return std::make_unique<ExactKernel<Limbs<7>>>(setup);
        case 8: return std::make_unique<ExactKernel<Limbs<8>>>(setup);
        default: break;
    }
    throw std::invalid_argument("make_exact_cascade: binary point too large");
}

}  // namespace decas
