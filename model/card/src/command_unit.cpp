// command_unit.cpp -- the command unit (command_unit.hpp); the RTL is rtl/decas_card_cmd.v,
// statement for statement.
#include "decas/card/command_unit.hpp"

#include <stdexcept>
#include <string>

#include "decas/card/frame.hpp"

namespace decas::card {
namespace {

constexpr std::uint8_t cmd(Command c) { return static_cast<std::uint8_t>(c); }
constexpr std::uint8_t st(Status s) { return static_cast<std::uint8_t>(s); }

}  // namespace

std::vector<std::uint8_t> info_reply(const CardInfo& info) {
    auto byte = [](int v) { return static_cast<std::uint8_t>(v & 0xFF); };
    return {byte(static_cast<int>(kInfoMagic >> 24)), byte(static_cast<int>(kInfoMagic >> 16)),
            byte(static_cast<int>(kInfoMagic >> 8)), byte(static_cast<int>(kInfoMagic)), kInfoVersion,
            byte(info.degree), byte(info.axes), byte(info.m_max), byte(info.frac_bits), byte(info.queue_depth_log2),
            byte(info.timing_bits), byte(info.max_payload >> 8), byte(info.max_payload)};
}

CardInfo decode_info_reply(const std::vector<std::uint8_t>& payload) {
    if (payload.size() != kInfoBytes) {
        throw std::invalid_argument("READ_INFO reply of " + std::to_string(payload.size()) + " bytes, expected " +
                                    std::to_string(kInfoBytes));
    }
    const std::uint32_t magic = (std::uint32_t{payload[0]} << 24) | (std::uint32_t{payload[1]} << 16) |
                                (std::uint32_t{payload[2]} << 8) | payload[3];
    if (magic != kInfoMagic) throw std::invalid_argument("READ_INFO reply without the decas card's magic \"DCAS\"");
    if (payload[4] != kInfoVersion) {
        throw std::invalid_argument("READ_INFO: the card's version is " + std::to_string(payload[4]) +
                                    ", this host library knows version " + std::to_string(kInfoVersion));
    }
    CardInfo info;
    info.degree = payload[5];
    info.axes = payload[6];
    info.m_max = payload[7];
    info.frac_bits = payload[8];
    info.queue_depth_log2 = payload[9];
    info.timing_bits = payload[10];
    info.max_payload = (payload[11] << 8) | payload[12];
    return info;
}

CommandUnit::CommandUnit(int axes, int timing_bits, int queue_depth_log2)
    : CommandUnit([&] {
          CardInfo info;
          info.axes = axes;
          info.timing_bits = timing_bits;
          info.queue_depth_log2 = queue_depth_log2;
          return info;
      }()) {}

CommandUnit::CommandUnit(const CardInfo& info)
    : info_(info), axes_(info.axes), timing_bits_(info.timing_bits), queue_depth_log2_(info.queue_depth_log2) {
    if (axes_ < 1 || axes_ > DECAS_MAX_AXES) throw std::invalid_argument("CommandUnit: axes must be 1..DECAS_MAX_AXES");
    if (timing_bits_ < 2 || timing_bits_ > 16) throw std::invalid_argument("CommandUnit: timing_bits must be 2..16");
    if (queue_depth_log2_ < 2 || queue_depth_log2_ > 14)
        throw std::invalid_argument("CommandUnit: queue_depth_log2 must be 2..14");
    for (int v : {info.degree, info.m_max, info.frac_bits}) {
        if (v < 0 || v > 255) throw std::invalid_argument("CommandUnit: degree, m_max and frac_bits must fit a byte");
    }
    if (info.max_payload < 0 || info.max_payload > 65535)
        throw std::invalid_argument("CommandUnit: max_payload must fit 16 bits");
    reset();
}

void CommandUnit::reset() {
    bad_len_ = full_ = staging_ = bad_flags_ = false;
    last_valid_ = repeat_ = false;
    last_seq_ = last_cmd_ = last_status_ = 0;
    last_len_ = 0;
    entry_pos_ = 0;
    payload_ = 0;
    address_ = 0;
    snapshot_.assign(status_reply_bytes(axes_), 0);
    out_ = CommandOutputs{};
    const auto n = static_cast<std::size_t>(axes_);
    out_.tx_status = st(Status::Ok);
    out_.step_len.assign(n, 0);
    out_.step_space.assign(n, 0);
    out_.dir_setup.assign(n, 0);
    out_.dir_hold.assign(n, 0);
    out_.step_invert.assign(n, false);
    out_.dir_invert.assign(n, false);
    out_.override_percent = kOverrideReset;
    out_.override_full = kOverrideFullReset;
    out_.override_ramp = kOverrideRampReset;
}

std::uint8_t CommandUnit::config_address_of(const CommandInput& in) const {
    return in.rx_cmd == cmd(Command::Override) ? kRegOverride : address_;
}
std::uint32_t CommandUnit::config_value_of(const CommandInput& in) const {
    return in.rx_cmd == cmd(Command::Override) ? (payload_ & 0xFFU) : payload_;
}
bool CommandUnit::config_is_axis(const CommandInput& in) const {
    const std::uint8_t address = config_address_of(in);
    const unsigned axis = address >> kRegAxisShift;
    const unsigned field = address & ((1U << kRegAxisShift) - 1);
    return address != kRegOverride && axis < static_cast<unsigned>(axes_) &&
           field <= static_cast<unsigned>(ConfigField::Polarity);
}
bool CommandUnit::config_ok(const CommandInput& in) const {
    const std::uint8_t address = config_address_of(in);
    const std::uint32_t value = config_value_of(in);
    if (address == kRegOverride) return value >= kOverrideMin && value <= kOverrideMax;
    if (address == kRegOverrideFull) return value >= kOverrideFullMin && value <= kOverrideFullMax;
    if (address == kRegOverrideRamp) return value >= kOverrideRampMin && value <= kOverrideRampMax;
    const unsigned field = address & ((1U << kRegAxisShift) - 1);
    const bool fits = field == static_cast<unsigned>(ConfigField::Polarity)
                          ? value <= (kPolarityStepInvert | kPolarityDirInvert)
                          : (value >> timing_bits_) == 0;
    return config_is_axis(in) && fits;
}

std::uint8_t CommandUnit::verdict(const CommandInput& in) const {
    if (repeat_) return last_status_;
    const bool is_push = in.rx_cmd == cmd(Command::Push);
    const bool is_config = in.rx_cmd == cmd(Command::WriteConfig) || in.rx_cmd == cmd(Command::Override);
    const bool bad = bad_len_ || (is_push && (bad_flags_ || entry_pos_ != 0)) || (is_config && !config_ok(in));
    const bool exempt = in.rx_cmd == cmd(Command::ReadStatus) || in.rx_cmd == cmd(Command::ReadInfo) ||
                        in.rx_cmd == cmd(Command::Nop) ||
                        in.rx_cmd == cmd(Command::Abort) || in.rx_cmd == cmd(Command::Rearm);
    // the step timing and the override's FULL and RAMP change only while nothing moves
    const std::uint8_t address = config_address_of(in);
    const bool idle_only = config_is_axis(in) || address == kRegOverrideFull || address == kRegOverrideRamp;
    const bool not_now = (in.estop_latched && !exempt) || (is_config && idle_only && !in.idle);
    if (bad) return st(Status::BadCommand);
    if (not_now) return st(Status::NotNow);
    if (is_push && full_) return st(Status::QueueFull);
    return st(Status::Ok);
}

std::vector<std::uint8_t> CommandUnit::status_bytes(const CommandInput& in) const {
    const std::uint32_t count_mask = (2U << queue_depth_log2_) - 1;
    std::vector<std::uint8_t> bytes;
    auto put16 = [&bytes](std::uint32_t v) {
        bytes.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
        bytes.push_back(static_cast<std::uint8_t>(v & 0xFF));
    };
    bytes.push_back(in.state);
    put16(in.queue_level & count_mask);
    put16(in.queue_free & count_mask);
    put16(in.crc_errors);
    put16(in.frame_errors);
    put16(out_.refused_pushes);
    put16(in.tag);
    bytes.push_back(in.override_effective);
    for (int a = 0; a < axes_; ++a) {
        const auto index = static_cast<std::size_t>(a);
        const std::uint32_t p = index < in.positions.size() ? in.positions[index] : 0;
        for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<std::uint8_t>((p >> shift) & 0xFF));
    }
    return bytes;
}

void CommandUnit::clock(const CommandInput& in) {
    if (in.reset) {
        reset();
        return;
    }
    const std::uint8_t push = cmd(Command::Push);
    const bool is_push = in.rx_cmd == push;
    const bool is_config = in.rx_cmd == cmd(Command::WriteConfig) || in.rx_cmd == cmd(Command::Override);
    const std::uint32_t count_mask = (2U << queue_depth_log2_) - 1;
    const std::uint32_t free_bytes = (in.queue_free & count_mask) * static_cast<std::uint32_t>(kPushEntryBytes);
    const bool push_fits = in.rx_len <= free_bytes;
    const auto last_pos = static_cast<unsigned>(kPushEntryBytes - 1);
    const bool entry_done = in.rx_byte_valid && entry_pos_ == last_pos;
    const auto entry_flags = static_cast<std::uint8_t>(payload_ >> 24);
    const std::uint8_t the_verdict = verdict(in);
    const bool done = in.rx_good && the_verdict == st(Status::Ok) && !repeat_;
    const bool is_repeat = once_only(in.rx_cmd) && last_valid_ && in.rx_seq == last_seq_ && in.rx_cmd == last_cmd_ &&
                           in.rx_len == last_len_;
    const std::uint8_t address = config_address_of(in);
    const std::uint32_t value = config_value_of(in);
    const bool axis_register = config_is_axis(in);

    // registered outputs: everything below reads the state before this edge
    CommandOutputs next = out_;
    next.tx_byte = in.tx_index < snapshot_.size() ? snapshot_[in.tx_index] : 0;
    next.wr_valid = false;
    next.commit = next.discard = false;
    next.start = next.hold = next.resume = next.abort = next.rearm = false;
    bool bad_len = bad_len_, full = full_, staging = staging_, bad_flags = bad_flags_, repeat = repeat_;
    bool last_valid = last_valid_;
    std::uint8_t last_seq = last_seq_, last_cmd = last_cmd_, last_status = last_status_;
    std::uint16_t last_len = last_len_;
    unsigned entry_pos = entry_pos_;
    std::uint32_t payload = payload_;
    std::uint8_t address_reg = address_;

    if (in.rx_header) {
        std::uint16_t right_len = 0;
        if (in.rx_cmd == cmd(Command::WriteConfig)) right_len = static_cast<std::uint16_t>(kConfigBytes);
        if (in.rx_cmd == cmd(Command::Override)) right_len = static_cast<std::uint16_t>(kOverrideBytes);
        bad_len = in.rx_cmd > cmd(Command::ReadInfo) || (is_push ? in.rx_len == 0 : in.rx_len != right_len);
        full = !push_fits;
        repeat = is_repeat;
        staging = is_push && in.rx_len != 0 && push_fits && !is_repeat;
        bad_flags = false;
        entry_pos = 0;
    }
    if (in.rx_byte_valid) {
        payload = (payload_ << 8) | in.rx_byte;
        address_reg = static_cast<std::uint8_t>(payload_ >> 24);
        entry_pos = entry_pos_ == last_pos ? 0 : entry_pos_ + 1;
    }
    if (entry_done) {
        if ((entry_flags & ~(kPushFlagPort | kPushFlagLast) & 0xFF) != 0) bad_flags = true;
        next.wr_valid = staging_;
        next.wr_word = (payload_ << 8) | in.rx_byte;
        next.wr_port = (entry_flags & kPushFlagPort) != 0;
        next.wr_last = (entry_flags & kPushFlagLast) != 0;
    }
    if ((in.rx_good || in.rx_crc_error || in.rx_abort) && staging_) {
        staging = false;
        next.commit = done;
        next.discard = !done;
    }
    if (in.rx_good) {
        next.tx_status = the_verdict;
        if (!repeat_) {  // the request answered; a repeat keeps the one it repeats
            last_valid = true;
            last_seq = in.rx_seq;
            last_cmd = in.rx_cmd;
            last_len = in.rx_len;
            last_status = the_verdict;
        }
        next.tx_len = 0;
        if (done && in.rx_cmd == cmd(Command::ReadStatus)) next.tx_len = static_cast<std::uint16_t>(snapshot_.size());
        if (done && in.rx_cmd == cmd(Command::ReadInfo)) next.tx_len = static_cast<std::uint16_t>(kInfoBytes);
        if (is_push && the_verdict == st(Status::QueueFull) && !repeat_ && out_.refused_pushes != 0xFFFF) ++next.refused_pushes;
    }
    if (done) {
        if (in.rx_cmd == cmd(Command::ReadStatus)) snapshot_ = status_bytes(in);
        if (in.rx_cmd == cmd(Command::ReadInfo)) {  // the same register: the info, then zeros
            std::vector<std::uint8_t> info = info_reply(info_);
            info.resize(status_reply_bytes(axes_), 0);
            snapshot_ = std::move(info);
        }
        next.start = in.rx_cmd == cmd(Command::Start);
        next.hold = in.rx_cmd == cmd(Command::Hold);
        next.resume = in.rx_cmd == cmd(Command::Resume);
        next.abort = in.rx_cmd == cmd(Command::Abort);
        next.rearm = in.rx_cmd == cmd(Command::Rearm);
        if (is_config && address == kRegOverride) next.override_percent = static_cast<std::uint8_t>(value);
        if (is_config && address == kRegOverrideFull) next.override_full = static_cast<std::uint8_t>(value);
        if (is_config && address == kRegOverrideRamp) next.override_ramp = static_cast<std::uint16_t>(value);
        if (is_config && axis_register) {
            const auto axis = static_cast<std::size_t>(address >> kRegAxisShift);
            const auto field = static_cast<ConfigField>(address & ((1U << kRegAxisShift) - 1));
            const std::uint32_t timing = value & ((1U << timing_bits_) - 1);
            switch (field) {
                case ConfigField::StepLen: next.step_len[axis] = timing; break;
                case ConfigField::StepSpace: next.step_space[axis] = timing; break;
                case ConfigField::DirSetup: next.dir_setup[axis] = timing; break;
                case ConfigField::DirHold: next.dir_hold[axis] = timing; break;
                case ConfigField::Polarity:
                    next.step_invert[axis] = (value & kPolarityStepInvert) != 0;
                    next.dir_invert[axis] = (value & kPolarityDirInvert) != 0;
                    break;
            }
        }
    }
    bad_len_ = bad_len;
    full_ = full;
    staging_ = staging;
    bad_flags_ = bad_flags;
    repeat_ = repeat;
    last_valid_ = last_valid;
    last_seq_ = last_seq;
    last_cmd_ = last_cmd;
    last_status_ = last_status;
    last_len_ = last_len;
    entry_pos_ = entry_pos;
    payload_ = payload;
    address_ = address_reg;
    out_ = std::move(next);
}

void take_link_outputs(CommandInput& in, const LinkOutputs& link) {
    in.rx_header = link.rx_header;
    in.rx_cmd = link.rx_cmd;
    in.rx_seq = link.rx_seq;
    in.rx_len = link.rx_len;
    in.rx_byte_valid = link.rx_byte_valid;
    in.rx_byte = link.rx_byte;
    in.rx_good = link.rx_good;
    in.rx_crc_error = link.rx_crc_error;
    in.rx_abort = link.rx_abort;
    in.tx_index = link.tx_index;
    in.crc_errors = link.crc_errors;
    in.frame_errors = link.frame_errors;
}

LinkInput link_input(bool sclk, bool cs_n, bool mosi, const CommandOutputs& unit) {
    LinkInput lin;
    lin.sclk = sclk;
    lin.cs_n = cs_n;
    lin.mosi = mosi;
    lin.tx_status = unit.tx_status;
    lin.tx_len = unit.tx_len;
    lin.tx_byte = unit.tx_byte;
    return lin;
}

}  // namespace decas::card
