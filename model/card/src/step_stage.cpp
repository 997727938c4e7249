// step_stage.cpp -- the step/dir output stage (step_stage.hpp); the RTL is
// rtl/decas_step_stage.v, statement for statement.
#include "decas/card/step_stage.hpp"

#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"

namespace decas::card {

namespace {

bool bit(std::uint32_t mask, int axis) { return ((mask >> axis) & 1U) != 0; }

}  // namespace

StepStage::StepStage(int axes, int timing_bits, std::vector<AxisTiming> timing) : axes_(axes) {
    if (axes < 1 || axes > kMaxAxes) throw std::invalid_argument("StepStage: axes must be 1.." + std::to_string(kMaxAxes));
    if (timing_bits < 2 || timing_bits > 16) throw std::invalid_argument("StepStage: timing bits must be 2..16");
    age_max_ = (std::uint32_t{1} << timing_bits) - 1;
    set_timing(std::move(timing));
    reset();
}

void StepStage::set_timing(std::vector<AxisTiming> timing) {
    if (static_cast<int>(timing.size()) != axes_) throw std::invalid_argument("StepStage: one AxisTiming per axis");
    for (const AxisTiming& t : timing) {
        for (std::uint32_t v : {t.step_len, t.step_space, t.dir_setup, t.dir_hold}) {
            if (v > age_max_) {
                throw std::invalid_argument("StepStage: a timing setting of " + std::to_string(v) + " cycles exceeds " +
                                            std::to_string(age_max_) + " (its bits)");
            }
        }
    }
    timing_ = std::move(timing);
}

void StepStage::reset() {
    step_ = dir_ = 0;
    step_age_.assign(axes_, age_max_);
    dir_age_.assign(axes_, age_max_);
    const std::uint32_t all = (std::uint32_t{1} << axes_) - 1;  // the age maximum is at least every setting
    space_ok_ = setup_ok_ = hold_ok_ = all;
    waiting_ = false;
    wait_ = {};
    overrun_ = false;
}

bool StepStage::can_start(int a, const Item& it) const {
    return !bit(step_, a) && bit(dir_, a) == bit(it.dir, a) && bit(space_ok_, a) && bit(setup_ok_, a);
}

bool StepStage::may_turn(int a, const Item& it) const {
    return !bit(step_, a) && bit(dir_, a) != bit(it.dir, a) && bit(hold_ok_, a);
}

bool StepStage::fires(const StageInput& in) const {
    if (!item_valid(in) || in.estop) return false;
    const Item it = item(in);
    for (int a = 0; a < axes_; ++a) {
        if (bit(it.step, a) && !can_start(a, it)) return false;
    }
    return true;
}

bool StepStage::ready(const StageInput& in) const { return !in.estop && (!item_valid(in) || fires(in)); }

StageOutputs StepStage::outputs() const {
    StageOutputs out;
    for (int a = 0; a < axes_; ++a) {
        const bool first = bit(step_, a) && step_age_[a] == 1;
        out.step_pin |= static_cast<std::uint32_t>(bit(step_, a) != timing_[a].step_invert) << a;
        out.dir_pin |= static_cast<std::uint32_t>(bit(dir_, a) != timing_[a].dir_invert) << a;
        out.step_event |= static_cast<std::uint32_t>(first) << a;
        out.step_negative |= static_cast<std::uint32_t>(first && bit(dir_, a)) << a;
    }
    out.overrun = overrun_;
    return out;
}

void StepStage::clock(const StageInput& in) {
    const bool fire = fires(in);
    const bool valid = item_valid(in);
    const Item it = item(in);
    std::uint32_t step = step_, dir = dir_;
    for (int a = 0; a < axes_; ++a) {
        const std::uint32_t mask = std::uint32_t{1} << a;
        // from the registers before this edge, as in the RTL
        const bool turn = valid && !in.estop && bit(it.step, a) && may_turn(a, it);
        if (bit(step_, a) && (in.estop || step_age_[a] >= timing_[a].step_len)) {
            step &= ~mask;
            step_age_[a] = 1;
        } else if (fire && bit(it.step, a)) {
            step |= mask;
            step_age_[a] = 1;
        } else if (step_age_[a] != age_max_) {
            ++step_age_[a];
        }
        if (turn) {
            dir = (dir & ~mask) | (it.dir & mask);
            dir_age_[a] = 1;
        } else if (dir_age_[a] != age_max_) {
            ++dir_age_[a];
        }
    }
    std::uint32_t space_ok = 0, setup_ok = 0, hold_ok = 0;
    for (int a = 0; a < axes_; ++a) {
        space_ok |= static_cast<std::uint32_t>(step_age_[a] >= timing_[a].step_space) << a;
        setup_ok |= static_cast<std::uint32_t>(dir_age_[a] >= timing_[a].dir_setup) << a;
        hold_ok |= static_cast<std::uint32_t>(step_age_[a] >= timing_[a].dir_hold) << a;
    }
    space_ok_ = space_ok;
    setup_ok_ = setup_ok;
    hold_ok_ = hold_ok;
    if (in.estop || fire) {
        if (in.valid && waiting_) overrun_ = true;
        waiting_ = false;
    } else if (in.valid && !waiting_) {
        waiting_ = true;
        wait_ = Item{in.step, in.dir};
    } else if (in.valid && waiting_) {
        overrun_ = true;
    }
    step_ = step;
    dir_ = dir;
}

}  // namespace decas::card
