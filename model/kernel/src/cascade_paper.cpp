// cascade_paper.cpp -- paper mode: the published method, one DDA integrator per de Casteljau
// point, parents' pulses correcting their children's integrands (docs/algorithm.md section 3).
#include <vector>

#include "decas/kernel/cascade.hpp"

namespace decas {

namespace {

class PaperKernel final : public Cascade {
public:
    explicit PaperKernel(const PaperSetup& setup)
        : Cascade(static_cast<int>(setup.integrand.size()), setup.m), degree_(setup.degree),
          modulus_(std::int64_t{1} << setup.m) {
        // Flattened per axis: level r (1..d) point k lives at offset_[r] + k.
        offset_.assign(degree_ + 2, 0);
        for (int r = 1; r <= degree_; ++r) offset_[r + 1] = offset_[r] + (degree_ - r + 1);
        count_ = offset_[degree_ + 1];
        integrand_.resize(static_cast<std::size_t>(axes_) * count_);
        accumulator_.assign(integrand_.size(), modulus_ / 2);
        pulse_.assign(count_, 0);
        for (int a = 0; a < axes_; ++a) {
            for (int r = 1; r <= degree_; ++r) {
                for (int k = 0; k + r <= degree_; ++k) integrand_[a * count_ + offset_[r] + k] = setup.integrand[a][r - 1][k];
            }
        }
    }

    StepVector step() override {
        StepVector out{};
        for (int a = 0; a < axes_; ++a) {
            std::int64_t* y = &integrand_[a * count_];
            std::int64_t* acc = &accumulator_[a * count_];
            // 1. Every integrator accumulates its integrand from before the iteration.
            for (int i = 0; i < count_; ++i) {
                const std::int64_t sum = acc[i] + y[i];
                const int q = sum >= modulus_ ? 1 : (sum < 0 ? -1 : 0);
                acc[i] = sum - q * modulus_;
                pulse_[i] = static_cast<std::int8_t>(q);
            }
            // 2. Parents' pulses correct their children's integrands by r, for the next iteration.
            for (int r = 2; r <= degree_; ++r) {
                const int parent = offset_[r - 1];
                for (int k = 0; k + r <= degree_; ++k) {
                    const int delta = pulse_[parent + k + 1] - pulse_[parent + k];
                    if (delta == 0) continue;
                    std::int64_t& value = y[offset_[r] + k];
                    value += r * delta;
                    if (value > modulus_ || value < -modulus_) {
                        // The published method cannot go on: record where, and stop here.
                        overflow_ = CascadeOverflowAt{iteration_, a, r, k};
                        ++iteration_;
                        return out;
                    }
                }
            }
            // 3. The tool is the single point of the top level.
            out[a] = pulse_[offset_[degree_]];
        }
        ++iteration_;
        return out;
    }

    std::int64_t paper_integrand(int axis, int r, int k) const override {
        return integrand_[axis * count_ + offset_[r] + k];
    }
    std::int64_t paper_accumulator(int axis, int r, int k) const override {
        return accumulator_[axis * count_ + offset_[r] + k];
    }

private:
    int degree_;
    std::int64_t modulus_;
    int count_ = 0;
    std::vector<int> offset_;
    std::vector<std::int64_t> integrand_;
    std::vector<std::int64_t> accumulator_;
    std::vector<std::int8_t> pulse_;
};

}  // namespace

std::unique_ptr<Cascade> make_paper_cascade(const PaperSetup& setup) {
    return std::make_unique<PaperKernel>(setup);
}

}  // namespace decas
