// card.hpp -- the whole motion card at its pins, clock by clock (docs/card.md, "Card top"):
// the link, command unit, segment queue, governed core, step/dir stage and position counters
// wired as in rtl/decas_card.v, with the card's run / feed-hold / e-stop state. Bit-exact with
// the RTL, which the card lockstep compares pin by pin every clock.
//
// Use: each clock, set the pins (CardPins: as the card sees them before this edge), read
// outputs() (what the RTL shows before the edge: every output is a register), then clock().
// Errors: the constructor throws std::invalid_argument for parameters decas_card does not
// elaborate (the core's, the queue's, the stage's, the link's ranges; MAX_PAYLOAD below
// DECAS_CARD_CONFIG_BYTES).
#pragma once

#include <cstdint>
#include <vector>

#include "decas/card/ahead_length.hpp"
#include "decas/card/command_unit.hpp"
#include "decas/card/core_model.hpp"
#include "decas/card/feed_override.hpp"
#include "decas/card/position_counters.hpp"
#include "decas/card/segment_queue.hpp"
#include "decas/card/spi_link.hpp"
#include "decas/card/step_stage.hpp"
#include "decas/kernel/core_config.hpp"

namespace decas::card {

// decas_card's parameters: exactly what its READ_INFO reports (CardInfo), with what follows
// from them.
struct CardConfig : CardInfo {
    // decas_card's STOP_AHEAD: the governor slows down ahead of the queue's end (docs/governor.md
    // 3.3). Not in READ_INFO; the host plans the same either way.
    bool stop_ahead = true;
    CoreConfig core() const;   // the governed core's (exact mode)
    CardInfo info() const { return *this; }  // what its READ_INFO reports
    static CardConfig from_info(const CardInfo& info) { return CardConfig{info}; }  // the card a READ_INFO reply describes
    void validate() const;     // std::invalid_argument outside what the RTL elaborates
};

// The card state byte (DECAS_CARD_STATE_* masks).
enum CardState : std::uint8_t {
    kStateStarted = DECAS_CARD_STATE_STARTED,
    kStateFeedHold = DECAS_CARD_STATE_FEED_HOLD,
    kStateBusy = DECAS_CARD_STATE_BUSY,
    kStateHeld = DECAS_CARD_STATE_HELD,
    kStateUnderrun = DECAS_CARD_STATE_UNDERRUN,
    kStateEstopLatched = DECAS_CARD_STATE_ESTOP_LATCHED,
    kStateEstopPin = DECAS_CARD_STATE_ESTOP_PIN,
    kStateFault = DECAS_CARD_STATE_FAULT,
};

// The input pins (asynchronous to the card clock; sampled at the edge).
struct CardPins {
    bool sclk = false;
    bool cs_n = true;
    bool mosi = false;
    bool estop = false;  // active high
};

// The output pins and status ports.
struct CardOutputs {
    bool miso = false;
    std::uint32_t step_pin = 0;  // bit per axis, polarity applied
    std::uint32_t dir_pin = 0;
    bool enable = false;         // o_enable: the e-stop is not latched
    std::uint8_t state = 0;      // o_state
    std::vector<std::uint32_t> positions;  // o_positions, per axis (32-bit two's complement)
    std::uint32_t queue_level = 0;
    std::uint32_t tag = 0;       // o_tag: the tag of the core's last iteration
    bool operator==(const CardOutputs&) const = default;
};

// A card at its pins, whatever simulates it (this model, a verilated decas_card): each clock,
// outputs() before the edge, then clock() with the pins of that clock.
class CardDevice {
public:
    virtual ~CardDevice() = default;
    virtual CardOutputs outputs() const = 0;
    virtual void clock(const CardPins& pins) = 0;
};

class Card final : public CardDevice {
public:
    explicit Card(const CardConfig& config);
    void reset();                       // i_reset
    CardOutputs outputs() const override;
    void clock(const CardPins& pins) override;  // one edge

    const CardConfig& config() const { return config_; }
    // The parts, for tests and messages.
    const SpiLink& link() const { return link_; }
    const CommandUnit& command_unit() const { return cmd_; }
    const SegmentQueue& queue() const { return queue_; }
    const GovernedCoreModel& core() const { return core_; }
    const StepStage& stage() const { return stage_; }
    const PositionCounters& counters() const { return counters_; }
    bool latched() const { return latched_; }
    bool started() const { return started_; }
    bool feed_hold() const { return feed_hold_; }
    int effective_override() const { return override_.effective(); }  // E, percent (docs/card.md, "Feed override")

private:
    std::vector<AxisTiming> timing_from_settings() const;
    // The stage's timing inputs are the command unit's setting registers: handed to the stage
    // when they change (after a WRITE_CONFIG), not rebuilt every clock.
    void apply_settings();

    CardConfig config_;
    SpiLink link_;
    CommandUnit cmd_;
    SegmentQueue queue_;
    GovernedCoreModel core_;
    AheadLength ahead_;
    StepStage stage_;
    PositionCounters counters_;
    bool estop_meta_ = false, estop_sync_ = false;  // decas_sync
    bool latched_ = true, started_ = false, feed_hold_ = false, underrun_ = false, fault_ = false;
    bool was_busy_ = false;
    std::uint8_t state_ = 0;
    FeedOverride override_;
    std::vector<AxisTiming> applied_;  // the timing the stage has
};

}  // namespace decas::card
