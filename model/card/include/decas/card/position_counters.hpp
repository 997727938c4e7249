// position_counters.hpp -- the card's position counters, cycle by cycle (docs/card.md,
// "Position counters"); bit-exact with rtl/decas_position_counters.v, which the lockstep
// compares every clock.
//
// One counter per axis of position_bits bits, two's complement, wrapping at 2^position_bits:
// +1 per step event, -1 when the event is negative; a load sets it (and wins over an event in
// the same clock). Use: set the inputs (CounterInput), read position() / outputs() (before the
// edge), then clock(). Errors: the constructor throws std::invalid_argument for axes outside
// 1..kMaxAxes or position bits outside 8..32.
#pragma once

#include <cstdint>
#include <vector>

namespace decas::card {

// Axis a is bit a of each mask.
struct CounterInput {
    bool reset = false;                     // i_reset
    std::uint32_t step_event = 0;           // i_step_event
    std::uint32_t step_negative = 0;        // i_step_negative
    std::uint32_t load = 0;                 // i_load
    std::vector<std::uint32_t> load_value;  // i_load_value per axis (low position_bits bits used); empty: all 0
};

class PositionCounters {
public:
    PositionCounters(int axes, int position_bits);

    void reset();
    // o_position of each axis as the RTL shows it (the low position_bits bits).
    const std::vector<std::uint32_t>& outputs() const { return raw_; }
    // Axis a's position as a signed number.
    std::int64_t position(int axis) const;
    void clock(const CounterInput& in);

    int axes() const { return axes_; }
    int position_bits() const { return bits_; }

private:
    int axes_;
    int bits_;
    std::uint32_t mask_;
    std::vector<std::uint32_t> raw_;
};

}  // namespace decas::card
