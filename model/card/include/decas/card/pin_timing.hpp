// pin_timing.hpp -- an independent check of step/dir pin timing (docs/card.md, "Step/dir output
// stage"): fed the pins cycle by cycle (from a simulation or a VCD), it measures every pulse's
// length, the space between pulses, the dir setup before and the dir hold after every pulse on
// its own counters, and keeps the first violation. It shares no code with StepStage.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "decas/card/step_stage.hpp"

namespace decas::card {

class PinTimingChecker {
public:
    explicit PinTimingChecker(std::vector<AxisTiming> timing);
    // The pins during one cycle (polarity as on the wire; the checker removes it). `estop`: an
    // e-stop was active in the previous cycle (a pulse it cuts short is not a violation).
    void cycle(std::uint32_t step_pins, std::uint32_t dir_pins, bool estop_before = false);
    const std::optional<std::string>& violation() const { return violation_; }
    std::uint64_t cycles() const { return cycle_; }
    std::uint64_t pulses() const { return pulses_; }

private:
    struct Axis {
        bool step = false, dir = false;
        std::uint64_t step_since = 0;  // cycle at which the step pin took its present value
        std::uint64_t dir_since = 0;
        bool ever_stepped = false, ever_turned = false;
    };
    void fail(int axis, const std::string& what);
    std::vector<AxisTiming> timing_;
    std::vector<Axis> axes_;
    std::uint64_t cycle_ = 0;
    std::uint64_t pulses_ = 0;
    std::optional<std::string> violation_;
};

}  // namespace decas::card
