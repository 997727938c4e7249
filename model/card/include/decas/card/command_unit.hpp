// command_unit.hpp -- the card's command unit, clock by clock (docs/card.md, "Command unit");
// bit-exact with rtl/decas_card_cmd.v, which the lockstep compares every clock.
//
// It sits between the host link (SpiLink's rx outputs, its tx inputs) and the card: PUSH writes
// entries staged into the segment queue and commits them on a good frame, WRITE_CONFIG and
// OVERRIDE set the step/dir stage's settings and the feed override, START ... REARM pulse,
// READ_STATUS serves a snapshot of CommandInput's status fields, READ_INFO what the card was built as.
// A repeat of the last request answered (a command that must not run twice, with its SEQ, CMD and
// LEN) gets that request's status and does not run. Every decision is taken at the
// link's outcome pulses, so a bad frame changes nothing.
//
// Use: each clock, set the inputs (CommandInput), read outputs() (what the RTL shows before the
// edge; every output is a register), then clock(). Errors: the constructor throws
// std::invalid_argument for axes outside 1..DECAS_MAX_AXES, timing_bits outside 2..16 or
// queue_depth_log2 outside 2..14, or a READ_INFO field that does not fit its byte(s).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "decas/card/spi_link.hpp"
#include "decas/kernel/defs_generated.hpp"

namespace decas::card {

constexpr std::size_t kPushEntryBytes = DECAS_CARD_PUSH_ENTRY_BYTES;
constexpr std::uint8_t kPushFlagPort = DECAS_CARD_PUSH_FLAG_PORT;
constexpr std::uint8_t kPushFlagLast = DECAS_CARD_PUSH_FLAG_LAST;
constexpr std::size_t kConfigBytes = DECAS_CARD_CONFIG_BYTES;
constexpr std::size_t kOverrideBytes = DECAS_CARD_OVERRIDE_BYTES;
constexpr int kRegAxisShift = DECAS_CARD_REG_AXIS_SHIFT;
enum class ConfigField : std::uint8_t {
    StepLen = DECAS_CARD_REG_STEP_LEN,
    StepSpace = DECAS_CARD_REG_STEP_SPACE,
    DirSetup = DECAS_CARD_REG_DIR_SETUP,
    DirHold = DECAS_CARD_REG_DIR_HOLD,
    Polarity = DECAS_CARD_REG_POLARITY,
};
constexpr std::uint32_t kPolarityStepInvert = DECAS_CARD_POLARITY_STEP_INVERT;
constexpr std::uint32_t kPolarityDirInvert = DECAS_CARD_POLARITY_DIR_INVERT;
constexpr std::uint8_t kRegOverride = DECAS_CARD_REG_OVERRIDE;
constexpr std::uint32_t kOverrideMin = DECAS_CARD_OVERRIDE_MIN;
constexpr std::uint32_t kOverrideMax = DECAS_CARD_OVERRIDE_MAX;
constexpr std::uint8_t kOverrideReset = DECAS_CARD_OVERRIDE_RESET;
constexpr std::uint8_t kRegOverrideFull = DECAS_CARD_REG_OVERRIDE_FULL;
constexpr std::uint32_t kOverrideFullMin = DECAS_CARD_OVERRIDE_FULL_MIN;
constexpr std::uint32_t kOverrideFullMax = DECAS_CARD_OVERRIDE_FULL_MAX;
constexpr std::uint8_t kOverrideFullReset = DECAS_CARD_OVERRIDE_FULL_RESET;
constexpr std::uint8_t kRegOverrideRamp = DECAS_CARD_REG_OVERRIDE_RAMP;
constexpr std::uint32_t kOverrideRampMin = DECAS_CARD_OVERRIDE_RAMP_MIN;
constexpr std::uint32_t kOverrideRampMax = DECAS_CARD_OVERRIDE_RAMP_MAX;
constexpr std::uint16_t kOverrideRampReset = DECAS_CARD_OVERRIDE_RAMP_RESET;
constexpr std::size_t kStatusHeadBytes = DECAS_CARD_STATUS_HEAD_BYTES;
constexpr std::size_t kStatusPositionBytes = DECAS_CARD_STATUS_POSITION_BYTES;

// The WRITE_CONFIG address of an axis register.
constexpr std::uint8_t config_address(int axis, ConfigField field) {
    return static_cast<std::uint8_t>((axis << kRegAxisShift) + static_cast<int>(field));
}
constexpr std::size_t kInfoBytes = DECAS_CARD_INFO_BYTES;
constexpr std::uint32_t kInfoMagic = DECAS_CARD_INFO_MAGIC;
constexpr std::uint8_t kInfoVersion = DECAS_CARD_INFO_VERSION;

// What READ_INFO reports (docs/card.md, "Command unit"): the card's parameters. The defaults are
// decas_card_cmd's.
struct CardInfo {
    int degree = 3;            // DEGREE
    int axes = 3;              // AXES
    int m_max = 20;            // M_MAX
    int frac_bits = 0;         // FRAC_BITS
    int queue_depth_log2 = 9;  // QUEUE_DEPTH_LOG2
    int timing_bits = 16;      // TIMING_BITS
    int max_payload = 255;     // MAX_PAYLOAD
    bool operator==(const CardInfo& other) const = default;
};
// The READ_INFO reply (kInfoBytes) of a card with these parameters.
std::vector<std::uint8_t> info_reply(const CardInfo& info);
// A READ_INFO reply decoded; std::invalid_argument naming what is wrong when `payload` is not
// one (its length, the magic, a version this library does not know).
CardInfo decode_info_reply(const std::vector<std::uint8_t>& payload);

// READ_STATUS reply length for `axes` axes.
constexpr std::size_t status_reply_bytes(int axes) {
    return kStatusHeadBytes + static_cast<std::size_t>(axes) * kStatusPositionBytes;
}

struct CommandInput {
    bool reset = false;              // i_reset
    // the link's request outputs (LinkOutputs)
    bool rx_header = false;
    std::uint8_t rx_cmd = 0;
    std::uint8_t rx_seq = 0;
    std::uint16_t rx_len = 0;
    bool rx_byte_valid = false;
    std::uint8_t rx_byte = 0;
    bool rx_good = false;
    bool rx_crc_error = false;
    bool rx_abort = false;
    std::uint16_t tx_index = 0;      // the link's o_tx_index
    // the card
    std::uint32_t queue_free = 0;    // i_queue_free
    std::uint32_t queue_level = 0;   // i_queue_level
    bool idle = false;               // i_idle
    bool estop_latched = false;      // i_estop_latched
    std::uint8_t state = 0;          // i_state
    std::uint16_t crc_errors = 0;    // i_crc_errors
    std::uint16_t frame_errors = 0;  // i_frame_errors
    std::uint16_t tag = 0;           // i_tag
    std::uint8_t override_effective = 0;  // i_override_effective (E)
    std::vector<std::uint32_t> positions;  // i_positions, one per axis (missing ones are 0)
};

struct CommandOutputs {
    std::uint8_t tx_status = 0;
    std::uint16_t tx_len = 0;
    std::uint8_t tx_byte = 0;
    bool wr_valid = false;
    std::uint32_t wr_word = 0;
    bool wr_port = false;
    bool wr_last = false;
    bool commit = false;
    bool discard = false;
    std::uint16_t refused_pushes = 0;
    bool start = false, hold = false, resume = false, abort = false, rearm = false;
    std::vector<std::uint32_t> step_len, step_space, dir_setup, dir_hold;  // per axis
    std::vector<bool> step_invert, dir_invert;
    std::uint8_t override_percent = kOverrideReset;
    std::uint8_t override_full = kOverrideFullReset;    // o_override_full
    std::uint16_t override_ramp = kOverrideRampReset;   // o_override_ramp
    bool operator==(const CommandOutputs& other) const = default;
};

// How decas_card wires the link to the unit (every bench that joins them does the same): the
// unit takes the link's request outputs, o_tx_index and its error counters ...
void take_link_outputs(CommandInput& in, const LinkOutputs& link);
// ... and the link takes the unit's reply (tx_status, tx_len, tx_byte) beside the SPI pins.
LinkInput link_input(bool sclk, bool cs_n, bool mosi, const CommandOutputs& unit);

class CommandUnit {
public:
    CommandUnit(int axes, int timing_bits, int queue_depth_log2);
    // With the fields READ_INFO reports (its axes, timing_bits and queue_depth_log2 are the unit's).
    explicit CommandUnit(const CardInfo& info);

    void reset();
    const CommandOutputs& outputs() const { return out_; }
    // The clock edge with these inputs.
    void clock(const CommandInput& in);
    int axes() const { return axes_; }

private:
    std::uint8_t verdict(const CommandInput& in) const;
    std::vector<std::uint8_t> status_bytes(const CommandInput& in) const;
    bool config_is_axis(const CommandInput& in) const;
    std::uint8_t config_address_of(const CommandInput& in) const;
    std::uint32_t config_value_of(const CommandInput& in) const;
    bool config_ok(const CommandInput& in) const;

    CardInfo info_;
    int axes_, timing_bits_, queue_depth_log2_;
    bool bad_len_ = false, full_ = false, staging_ = false, bad_flags_ = false;
    // the last request answered after a good CRC, and whether this frame repeats it
    bool last_valid_ = false, repeat_ = false;
    std::uint8_t last_seq_ = 0, last_cmd_ = 0, last_status_ = 0;
    std::uint16_t last_len_ = 0;
    unsigned entry_pos_ = 0;
    std::uint32_t payload_ = 0;
    std::uint8_t address_ = 0;
    std::vector<std::uint8_t> snapshot_;
    CommandOutputs out_;
};

}  // namespace decas::card
