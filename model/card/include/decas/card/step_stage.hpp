// step_stage.hpp -- the card's step/dir output stage, cycle by cycle (docs/card.md, "Step/dir
// output stage"); bit-exact with rtl/decas_step_stage.v, which the lockstep compares every clock.
//
// Use: each cycle, set the inputs (StageInput), read ready() and outputs() (what the RTL shows
// before the clock edge), then clock() (the edge). Errors: the constructor throws
// std::invalid_argument for axes outside 1..kMaxAxes, timing bits outside 2..16 or a setting
// that does not fit its bits.
#pragma once

#include <cstdint>
#include <vector>

namespace decas::card {

// One axis's settings, in clock cycles (0 behaves as 1 for the length, space and setup).
struct AxisTiming {
    std::uint32_t step_len = 1;
    std::uint32_t step_space = 1;
    std::uint32_t dir_setup = 1;
    std::uint32_t dir_hold = 1;
    bool step_invert = false;  // the step pin is active low
    bool dir_invert = false;   // the dir pin is high for the positive direction
};

// Axis a is bit a of each mask.
struct StageInput {
    bool valid = false;      // i_valid: an iteration's steps are presented
    std::uint32_t step = 0;  // i_step
    std::uint32_t dir = 0;   // i_dir: 1 = negative
    bool estop = false;      // i_estop
};

struct StageOutputs {
    std::uint32_t step_pin = 0;       // o_step_pin (polarity applied)
    std::uint32_t dir_pin = 0;        // o_dir_pin
    std::uint32_t step_event = 0;     // o_step_event: first active cycle of a pulse
    std::uint32_t step_negative = 0;  // o_step_negative
    bool overrun = false;             // o_overrun (sticky)
    bool operator==(const StageOutputs& other) const = default;
};

class StepStage {
public:
    StepStage(int axes, int timing_bits, std::vector<AxisTiming> timing);

    void reset();
    // The timing inputs (wires in the RTL: the card sets them from the command unit's registers
    // every clock). Throws std::invalid_argument as the constructor.
    void set_timing(std::vector<AxisTiming> timing);
    // o_ready for these inputs in the present cycle (combinational, as in the RTL).
    bool ready(const StageInput& in) const;
    StageOutputs outputs() const;
    // The clock edge with these inputs.
    void clock(const StageInput& in);

    int axes() const { return axes_; }
    const std::vector<AxisTiming>& timing() const { return timing_; }

private:
    struct Item {
        std::uint32_t step = 0, dir = 0;
    };
    bool fires(const StageInput& in) const;
    Item item(const StageInput& in) const { return waiting_ ? wait_ : Item{in.step, in.dir}; }
    bool item_valid(const StageInput& in) const { return waiting_ || in.valid; }
    bool can_start(int axis, const Item& item) const;
    bool may_turn(int axis, const Item& item) const;

    int axes_;
    std::uint32_t age_max_;
    std::vector<AxisTiming> timing_;
    std::uint32_t step_ = 0, dir_ = 0;  // logical pins, bit per axis
    std::vector<std::uint32_t> step_age_, dir_age_;
    // The registered compares (the RTL's r_space_ok, r_setup_ok, r_hold_ok): step age >= step
    // space, dir age >= dir setup, step age >= dir hold, taken at each edge from the ages after it
    // and the timing before it.
    std::uint32_t space_ok_ = 0, setup_ok_ = 0, hold_ok_ = 0;
    bool waiting_ = false;
    Item wait_;
    bool overrun_ = false;
};

}  // namespace decas::card
