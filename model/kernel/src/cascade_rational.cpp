// cascade_rational.cpp -- rational segments: the remainder cascade of docs/algorithm.md section 7.
// Per axis the forward differences T_t of Y - p V, once the differences V_t of V; per iteration
// additions, two sign tests and a subtraction of V'_t chosen by the step. Registers are kept in
// 64 L-bit words, L the smallest with 64 L >= s + weight bits + 27: wide enough that T'_0 is exact
// even in a dry run whose m is too small (|T'_0| <= 2^25 V, coordinates below 2^24 BLU), so that
// the two-step test of 7.3 is exact.
#include <cstring>
#include <stdexcept>

#include "decas/kernel/cascade.hpp"
#include "limbs.hpp"

namespace decas {

namespace {

using limbs::Limbs;
using limbs::negative;
using limbs::is_zero;
using limbs::from_wide;
using limbs::to_wide;

template <int L>
class RationalKernel final : public Cascade {
public:
    explicit RationalKernel(const RationalSetup& setup)
        : Cascade(static_cast<int>(setup.remainder.size()), setup.m), degree_(setup.degree) {
        std::memset(static_cast<void*>(&v_), 0, sizeof(v_));
        std::memset(static_cast<void*>(&t_), 0, sizeof(t_));
        for (int t = 0; t <= degree_; ++t) v_[t] = from_wide<L>(setup.v[t]);
        for (int a = 0; a < axes_; ++a) {
            for (int t = 0; t <= degree_; ++t) t_[a][t] = from_wide<L>(setup.remainder[a][t]);
        }
    }

    StepVector step() override {
        StepVector out{};
        // The fault test of 7.4 first, on T'_0 = T_0 + T_1 and V'_0 = V_0 + V_1: a faulting
        // iteration is not performed, every register keeps its value (as in the RTL).
        const Limbs<L> v0 = degree_ > 0 ? v_[0] + v_[1] : v_[0];
        const Limbs<L> twice_v0 = v0 + v0;
        const bool v_positive = !negative(v0) && !is_zero(v0);
        for (int a = 0; a < axes_; ++a) {
            const Limbs<L> t0 = degree_ > 0 ? t_[a][0] + t_[a][1] : t_[a][0];
            if (!v_positive || negative(t0 + v0) || !negative(t0 - twice_v0)) {
                overflow_ = CascadeOverflowAt{iteration_, a, 0, 0, true};
                return StepVector{};
            }
        }
        // 1. advance at fixed p (parallel update from old values: increasing t reads t+1 first)
        for (int t = 0; t < degree_; ++t) v_[t] = v_[t] + v_[t + 1];
        for (int a = 0; a < axes_; ++a) {
            Limbs<L>* reg = t_[a];
            for (int t = 0; t < degree_; ++t) reg[t] = reg[t] + reg[t + 1];
            // 2. the step: +1 when T'_0 >= V'_0, -1 when T'_0 < 0 (at most one: tested above)
            const bool below = negative(reg[0]);
            const bool above = !negative(reg[0] - v_[0]);
            // 3. move p by the step: every T_t minus e V'_t
            if (above) {
                for (int t = 0; t <= degree_; ++t) reg[t] = reg[t] - v_[t];
                out[a] = 1;
            } else if (below) {
                for (int t = 0; t <= degree_; ++t) reg[t] = reg[t] + v_[t];
                out[a] = -1;
            }
        }
        ++iteration_;
        return out;
    }

    WideInt rational_remainder(int axis, int t) const override {
        if (t > degree_) return WideInt(0);
        return to_wide(t_[axis][t]);
    }
    WideInt rational_weight(int t) const override {
        if (t > degree_) return WideInt(0);
        return to_wide(v_[t]);
    }

private:
    int degree_;
    Limbs<L> v_[kMaxDegree + 1];
    Limbs<L> t_[kMaxAxes][kMaxDegree + 1];
};

}  // namespace

std::unique_ptr<Cascade> make_rational_cascade(const RationalSetup& setup) {
    const int bits = setup.binary_point() + setup.weight_bits + 27;
    switch ((bits + 63) / 64) {
        case 1: return std::make_unique<RationalKernel<1>>(setup);
        case 2: return std::make_unique<RationalKernel<2>>(setup);
        case 3: return std::make_unique<RationalKernel<3>>(setup);
        case 4: return std::make_unique<RationalKernel<4>>(setup);
        case 5: return std::make_unique<RationalKernel<5>>(setup);
        case 6: return std::make_unique<RationalKernel<6>>(setup);
        case 7: return std::make_unique<RationalKernel<7>>(setup);
        case 8: return std::make_unique<RationalKernel<8>>(setup);
        case 9: return std::make_unique<RationalKernel<9>>(setup);
        default: break;
    }
    throw std::invalid_argument("make_rational_cascade: binary point too large");
}

}  // namespace decas
