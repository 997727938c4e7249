// pin_timing.cpp -- the independent step/dir timing check (pin_timing.hpp).
#include "decas/card/pin_timing.hpp"

#include <algorithm>

namespace decas::card {

PinTimingChecker::PinTimingChecker(std::vector<AxisTiming> timing) : timing_(std::move(timing)), axes_(timing_.size()) {
    for (std::size_t a = 0; a < axes_.size(); ++a) axes_[a].dir = timing_[a].dir_invert;  // wire level of "positive"
}

void PinTimingChecker::fail(int axis, const std::string& what) {
    if (!violation_) violation_ = "cycle " + std::to_string(cycle_) + ", axis " + std::to_string(axis) + ": " + what;
}

void PinTimingChecker::cycle(std::uint32_t step_pins, std::uint32_t dir_pins, bool estop_before) {
    for (std::size_t i = 0; i < axes_.size(); ++i) {
        const int a = static_cast<int>(i);
        Axis& axis = axes_[i];
        const AxisTiming& t = timing_[i];
        const bool active = (((step_pins >> a) & 1U) != 0) != t.step_invert;
        const bool dir = ((dir_pins >> a) & 1U) != 0;
        const std::uint64_t held = cycle_ - axis.step_since;  // cycles the step pin had its value
        if (active && !axis.step) {  // a pulse starts in this cycle
            ++pulses_;
            if (axis.ever_stepped && held < std::max<std::uint32_t>(t.step_space, 1)) {
                fail(a, "step space " + std::to_string(held) + " cycles, setting " + std::to_string(t.step_space));
            }
            if (dir != axis.dir) {
                fail(a, "dir changed at the edge that starts a pulse");
            } else if (axis.ever_turned && cycle_ - axis.dir_since < std::max<std::uint32_t>(t.dir_setup, 1)) {
                fail(a, "dir setup " + std::to_string(cycle_ - axis.dir_since) + " cycles, setting " +
                            std::to_string(t.dir_setup));
            }
        }
        if (!active && axis.step && !estop_before && held != std::max<std::uint32_t>(t.step_len, 1)) {
            fail(a, "pulse of " + std::to_string(held) + " cycles, setting " + std::to_string(t.step_len));
        }
        if (dir != axis.dir) {
            if (axis.step || active) fail(a, "dir changed during a pulse");
            else if (axis.ever_stepped && held < t.dir_hold) {
                fail(a, "dir hold " + std::to_string(held) + " cycles, setting " + std::to_string(t.dir_hold));
            }
            axis.dir = dir;
            axis.dir_since = cycle_;
            axis.ever_turned = true;
        }
        if (active != axis.step) {
            if (active) axis.ever_stepped = true;
            axis.step = active;
            axis.step_since = cycle_;
        }
    }
    ++cycle_;
}

}  // namespace decas::card
