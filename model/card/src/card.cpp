// card.cpp -- the motion card at its pins (card.hpp); the RTL is rtl/decas_card.v, wire for wire.
#include "decas/card/card.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "decas/kernel/defs.hpp"

namespace decas::card {

CoreConfig CardConfig::core() const {
    CoreConfig core;
    core.degree = degree;
    core.axes = axes;
    core.m_max = m_max;
    core.mode = Mode::Exact;
    core.frac_bits = frac_bits;
    return core;
}

void CardConfig::validate() const {
    core().validate();
    if (queue_depth_log2 < 2 || queue_depth_log2 > 14) throw std::invalid_argument("card: queue depth log2 must be 2 .. 14");
    if (timing_bits < 2 || timing_bits > 16) throw std::invalid_argument("card: timing bits must be 2 .. 16");
    if (max_payload < DECAS_CARD_CONFIG_BYTES || max_payload > 65535) {
        throw std::invalid_argument("card: max payload must be " + std::to_string(DECAS_CARD_CONFIG_BYTES) + " .. 65535");
    }
}

namespace {
const CardConfig& validated(const CardConfig& config) {
    config.validate();
    return config;
}
}  // namespace

Card::Card(const CardConfig& config)
    : config_(validated(config)), link_(config.max_payload), cmd_(config.info()),
      queue_(config.queue_depth_log2), core_(config.core(), Datapath::Parallel, config.stop_ahead),
      ahead_(config.axes, config.m_max),
      stage_(config.axes, config.timing_bits, std::vector<AxisTiming>(static_cast<std::size_t>(config.axes))),
      counters_(config.axes, 32) {
    reset();
}

void Card::reset() {
    link_.reset();
    cmd_.reset();
    queue_.reset();
    core_.reset();
    ahead_.reset();
    applied_.clear();
    apply_settings();
    stage_.reset();
    counters_.reset();
    estop_meta_ = estop_sync_ = false;
    latched_ = true;
    started_ = feed_hold_ = underrun_ = fault_ = was_busy_ = false;
    state_ = 0;
    override_.reset();
}

std::vector<AxisTiming> Card::timing_from_settings() const {
    const CommandOutputs& s = cmd_.outputs();
    std::vector<AxisTiming> timing(static_cast<std::size_t>(config_.axes));
    for (std::size_t a = 0; a < timing.size(); ++a) {
        timing[a].step_len = s.step_len[a];
        timing[a].step_space = s.step_space[a];
        timing[a].dir_setup = s.dir_setup[a];
        timing[a].dir_hold = s.dir_hold[a];
        timing[a].step_invert = s.step_invert[a];
        timing[a].dir_invert = s.dir_invert[a];
    }
    return timing;
}

CardOutputs Card::outputs() const {
    CardOutputs out;
    const StageOutputs stage = stage_.outputs();
    out.miso = link_.outputs().miso;
    out.step_pin = stage.step_pin;
    out.dir_pin = stage.dir_pin;
    out.enable = !latched_;
    out.state = state_;
    out.positions = counters_.outputs();
    out.queue_level = queue_.outputs().level;
    out.tag = core_.outputs().tag;
    return out;
}

void Card::clock(const CardPins& pins) {
    const CommandOutputs cmd = cmd_.outputs();  // registers
    const LinkOutputs link = link_.outputs();
    const QueueOutputs queue = queue_.outputs();
    const GovernedCoreOutputs core = core_.outputs();
    const StageOutputs stage = stage_.outputs();

    // E-stop and faults: the clock that latches already stops the stage and flushes the queue.
    const bool fault_now = core.fault || core_.governor_fault() || stage.overrun;
    const bool latch_set = estop_sync_ || cmd.abort || fault_now;
    const bool stop = latch_set || latched_;

    StageInput sin;
    sin.valid = core.tick;
    sin.step = core.step;
    sin.dir = core.dir;
    sin.estop = stop;
    const bool stage_ready = stage_.ready(sin);

    // The feed override (docs/card.md, "Feed override"): the governor runs on E of every FULL
    // clocks it could run; E goes to min(OVERRIDE, FULL) at once while V = 0, one percent per
    // RAMP cruising clocks while V = T, not while V ramps.
    FeedOverrideInput oin;
    oin.clear = latched_ || !started_;
    oin.run = started_ && !stop && stage_ready;
    oin.standing = core_.feed() == 0;
    oin.at_target = core_.at_target(feed_hold_);
    oin.override_percent = cmd.override_percent;
    oin.full = cmd.override_full;
    oin.ramp = cmd.override_ramp;

    GovernedCoreInput cin;
    cin.reset = latched_;
    cin.enable = override_.tick(oin);
    cin.feed_hold = feed_hold_;
    cin.ld_valid = queue.ld_valid;
    cin.ld_data = queue.ld_data;
    cin.ld_last = queue.ld_last;
    cin.gv_valid = queue.gv_valid;
    cin.gv_data = queue.gv_data;
    cin.gv_last = queue.gv_last;
    cin.ahead = ahead_.ahead();

    QueueInput qin;
    qin.wr_valid = cmd.wr_valid;
    qin.wr_word = cmd.wr_word;
    qin.wr_port = cmd.wr_port;
    qin.wr_last = cmd.wr_last;
    qin.commit = cmd.commit;
    qin.discard = cmd.discard;
    qin.flush = latch_set;
    qin.ld_ready = core_.ld_ready(cin);
    qin.gv_ready = core_.gv_ready(cin);
    AheadInput ain;
    ain.flush = latch_set;
    ain.wr_valid = cmd.wr_valid;
    ain.wr_port = cmd.wr_port;
    ain.wr_word = cmd.wr_word;
    ain.wr_last = cmd.wr_last;
    ain.commit = cmd.commit;
    ain.discard = cmd.discard;

    const LinkInput lin = link_input(pins.sclk, pins.cs_n, pins.mosi, cmd);

    CommandInput kin;
    take_link_outputs(kin, link);
    kin.queue_free = queue.free;
    kin.queue_level = queue.level;
    kin.idle = !started_;
    kin.estop_latched = latched_;
    kin.state = state_;
    kin.tag = static_cast<std::uint16_t>(core.tag);
    kin.override_effective = static_cast<std::uint8_t>(override_.effective());
    kin.positions = counters_.outputs();

    CounterInput pin;
    pin.step_event = stage.step_event;
    pin.step_negative = stage.step_negative;

    // The card's state registers (from the values before the edge).
    const bool busy = core_.busy();
    const bool held = feed_hold_ && oin.standing;
    std::uint8_t state = 0;
    if (started_) state |= kStateStarted;
    if (feed_hold_) state |= kStateFeedHold;
    if (busy) state |= kStateBusy;
    if (held) state |= kStateHeld;
    if (underrun_) state |= kStateUnderrun;
    if (latched_) state |= kStateEstopLatched;
    if (estop_sync_) state |= kStateEstopPin;
    if (fault_) state |= kStateFault;
    const bool rearmed = cmd.rearm && !latch_set;
    const bool underrun = (cmd.start || rearmed) ? false : (started_ && was_busy_ && !busy) ? true : underrun_;
    const bool fault = fault_now ? true : rearmed ? false : fault_;

    // The edge.
    link_.clock(lin);
    cmd_.clock(kin);
    queue_.clock(qin);
    core_.clock(cin);
    ahead_.clock(ain);
    stage_.clock(sin);
    counters_.clock(pin);
    estop_sync_ = estop_meta_;
    estop_meta_ = pins.estop;
    started_ = latch_set ? false : cmd.start ? true : started_;
    feed_hold_ = latch_set ? false : cmd.hold ? true : cmd.resume ? false : feed_hold_;
    latched_ = latch_set ? true : cmd.rearm ? false : latched_;
    underrun_ = underrun;
    fault_ = fault;
    was_busy_ = busy;
    state_ = state;
    override_.clock(oin);
    apply_settings();
}

void Card::apply_settings() {
    const CommandOutputs& s = cmd_.outputs();
    bool same = applied_.size() == static_cast<std::size_t>(config_.axes);
    for (std::size_t a = 0; same && a < applied_.size(); ++a) {
        const AxisTiming& t = applied_[a];
        same = t.step_len == s.step_len[a] && t.step_space == s.step_space[a] && t.dir_setup == s.dir_setup[a] &&
               t.dir_hold == s.dir_hold[a] && t.step_invert == s.step_invert[a] && t.dir_invert == s.dir_invert[a];
    }
    if (same) return;
    applied_ = timing_from_settings();
    stage_.set_timing(applied_);
}

}  // namespace decas::card
