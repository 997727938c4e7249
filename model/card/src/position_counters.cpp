// position_counters.cpp -- the position counters (position_counters.hpp); the RTL is
// rtl/decas_position_counters.v.
#include "decas/card/position_counters.hpp"

#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"

namespace decas::card {

PositionCounters::PositionCounters(int axes, int position_bits) : axes_(axes), bits_(position_bits) {
    if (axes < 1 || axes > kMaxAxes) {
        throw std::invalid_argument("PositionCounters: axes must be 1.." + std::to_string(kMaxAxes));
    }
    if (position_bits < 8 || position_bits > 32) throw std::invalid_argument("PositionCounters: position bits must be 8..32");
    mask_ = position_bits == 32 ? ~std::uint32_t{0} : (std::uint32_t{1} << position_bits) - 1;
    reset();
}

void PositionCounters::reset() { raw_.assign(axes_, 0); }

std::int64_t PositionCounters::position(int axis) const {
    const std::uint32_t raw = raw_.at(axis);
    const std::uint32_t sign = std::uint32_t{1} << (bits_ - 1);
    return (raw & sign) != 0 ? static_cast<std::int64_t>(raw) - (std::int64_t{1} << bits_) : static_cast<std::int64_t>(raw);
}

void PositionCounters::clock(const CounterInput& in) {
    if (!in.load_value.empty() && static_cast<int>(in.load_value.size()) != axes_) {
        throw std::invalid_argument("PositionCounters: one load value per axis");
    }
    for (int a = 0; a < axes_; ++a) {
        const bool load = ((in.load >> a) & 1U) != 0;
        const bool event = ((in.step_event >> a) & 1U) != 0;
        const bool negative = ((in.step_negative >> a) & 1U) != 0;
        if (in.reset) {
            raw_[a] = 0;
        } else if (load) {
            raw_[a] = (in.load_value.empty() ? 0 : in.load_value[a]) & mask_;
        } else if (event) {
            raw_[a] = (negative ? raw_[a] - 1 : raw_[a] + 1) & mask_;
        }
    }
}

}  // namespace decas::card
