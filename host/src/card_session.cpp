// card_session.cpp -- a program on the card (card_session.hpp).
#include "decas/host/card_session.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace decas::host {

using card::Command;
using card::Status;

CardStatus decode_status(const std::vector<std::uint8_t>& payload, int axes) {
    if (payload.size() != card::status_reply_bytes(axes)) {
        throw card::LinkError("READ_STATUS: " + std::to_string(payload.size()) + " bytes, a card of " + std::to_string(axes) +
                              " axes sends " + std::to_string(card::status_reply_bytes(axes)));
    }
    const auto be16 = [&](std::size_t i) { return static_cast<std::uint16_t>((payload[i] << 8) | payload[i + 1]); };
    CardStatus s;
    s.state = payload[0];
    s.queue_level = be16(1);
    s.queue_free = be16(3);
    s.crc_errors = be16(5);
    s.frame_errors = be16(7);
    s.refused_pushes = be16(9);
    s.tag = be16(11);
    s.override_effective = payload[13];
    for (int a = 0; a < axes; ++a) {
        const std::size_t i = card::kStatusHeadBytes + static_cast<std::size_t>(a) * card::kStatusPositionBytes;
        const std::uint32_t raw = (std::uint32_t{payload[i]} << 24) | (std::uint32_t{payload[i + 1]} << 16) |
                                  (std::uint32_t{payload[i + 2]} << 8) | payload[i + 3];
        s.positions.push_back(static_cast<std::int32_t>(raw));
    }
    return s;
}

card::CardConfig read_card_config(LinkClient& client) {
    const card::Reply reply = client.exchange(Command::ReadInfo, {}, card::kInfoBytes);
    if (reply.status != static_cast<std::uint8_t>(Status::Ok)) {
        throw card::LinkError("READ_INFO: the card answered " + card::status_name(reply.status));
    }
    card::CardInfo info;
    try {
        info = card::decode_info_reply(reply.payload);
    } catch (const std::invalid_argument& error) {
        throw card::LinkError(error.what());
    }
    const card::CardConfig config = card::CardConfig::from_info(info);
    try {
        config.validate();
    } catch (const std::invalid_argument& error) {
        throw card::LinkError("READ_INFO: the card reports " + describe(config) + ", which this host library cannot drive (" +
                              error.what() + ")");
    }
    return config;
}

std::string describe(const card::CardConfig& card) {
    return "degree " + std::to_string(card.degree) + ", " + std::to_string(card.axes) + " axes, M_MAX " +
           std::to_string(card.m_max) + ", FRAC_BITS " + std::to_string(card.frac_bits) + ", " +
           std::to_string(1UL << std::min(card.queue_depth_log2, 30)) + " queue entries, " + std::to_string(card.timing_bits) +
           " timing bits, payload " + std::to_string(card.max_payload);
}

CardSession::CardSession(LinkClient& client, Transport& transport, const card::CardConfig& card)
    : client_(client), transport_(transport), card_(card) {}

namespace {
// A state in which the program cannot go on.
void check_fault(const CardStatus& s) {
    if (s.state & card::kStateFault) throw std::runtime_error("the card reports a fault (state byte " + std::to_string(s.state) + ")");
}
// Thrown inside stream() when the e-stop latched: the program ends with that status.
struct EstopLatched {
    CardStatus status;
};
}  // namespace

void CardSession::command(Command command, const std::vector<std::uint8_t>& payload) {
    const card::Reply reply = client_.exchange(command, payload);
    if (reply.status == static_cast<std::uint8_t>(Status::NotNow) && command != Command::Rearm) {
        const CardStatus s = status();
        if (s.state & card::kStateEstopLatched) throw EstopLatched{s};  // stream() ends there
    }
    if (reply.status != static_cast<std::uint8_t>(Status::Ok)) {
        throw std::runtime_error(card::command_name(static_cast<std::uint8_t>(command)) + ": the card answered " +
                                 card::status_name(reply.status));
    }
}

CardStatus CardSession::status() {
    const card::Reply reply = client_.exchange(Command::ReadStatus, {}, card::status_reply_bytes(card_.axes));
    if (reply.status != static_cast<std::uint8_t>(Status::Ok)) {
        throw std::runtime_error("READ_STATUS: the card answered " + card::status_name(reply.status));
    }
    return decode_status(reply.payload, card_.axes);
}

void CardSession::prepare(const std::vector<card::AxisTiming>& timing) {
    const card::CardConfig built = read_card_config(client_);
    if (built.info() != card_.info()) {
        throw std::runtime_error("the card is built as " + describe(built) + ", the program was planned for " +
                                 describe(card_));
    }
    command(Command::Rearm);
    if (!timing.empty() && static_cast<int>(timing.size()) != card_.axes) {
        throw std::invalid_argument("CardSession::prepare: one timing per axis of the card");
    }
    for (int a = 0; a < static_cast<int>(timing.size()); ++a) {
        const card::AxisTiming& t = timing[static_cast<std::size_t>(a)];
        const std::pair<card::ConfigField, std::uint32_t> fields[] = {
            {card::ConfigField::StepLen, t.step_len},
            {card::ConfigField::StepSpace, t.step_space},
            {card::ConfigField::DirSetup, t.dir_setup},
            {card::ConfigField::DirHold, t.dir_hold},
            {card::ConfigField::Polarity, (t.step_invert ? card::kPolarityStepInvert : 0U) |
                                              (t.dir_invert ? card::kPolarityDirInvert : 0U)}};
        for (const auto& [field, value] : fields) command(Command::WriteConfig, config_payload(card::config_address(a, field), value));
    }
}


void CardSession::set_override(int percent) {
    if (percent < static_cast<int>(card::kOverrideMin) || percent > static_cast<int>(card::kOverrideMax)) {
        throw std::invalid_argument("CardSession::set_override: the override is 1 .. 200 %");
    }
    command(Command::Override, {static_cast<std::uint8_t>(percent)});
}

StreamResult CardSession::stream(const CardProgram& program, const StreamOptions& options) {
    prepare(options.timing);
    if (options.override_full) {
        command(Command::WriteConfig, config_payload(card::kRegOverrideFull, static_cast<std::uint32_t>(*options.override_full)));
    }
    if (options.override_ramp) {
        command(Command::WriteConfig, config_payload(card::kRegOverrideRamp, static_cast<std::uint32_t>(*options.override_ramp)));
    }
    if (options.override_percent) set_override(*options.override_percent);
    StreamResult result;
    // The entries in order, pushed in frames of at most max_payload / 5 entries.
    std::vector<PushEntry> all;
    all.reserve(program.entry_count());
    for (const auto& e : program.entries) all.insert(all.end(), e.begin(), e.end());
    // frames of at most what the link takes and what the queue holds (a bigger one never fits)
    const std::size_t frame_entries = std::min(static_cast<std::size_t>(card_.max_payload) / card::kPushEntryBytes,
                                               std::size_t{1} << card_.queue_depth_log2);
    bool started = false;
    std::size_t next = 0;
    const auto before = [&] {
        if (options.before_transaction) options.before_transaction();
    };
    const auto poll = [&] {
        if (++result.polls > options.max_polls) throw std::runtime_error("the card did not take the program in time");
        transport_.idle(options.poll_seconds);
        before();
        const CardStatus s = status();
        check_fault(s);
        if (s.state & card::kStateEstopLatched) throw EstopLatched{s};
        return s;
    };
    try {
        stream_entries(all, frame_entries, started, next, result, before, poll);
    } catch (const EstopLatched& e) {
        result.estopped = true;
        result.final_status = e.status;
    }
    return result;
}

template <class Before, class Poll>
void CardSession::stream_entries(const std::vector<PushEntry>& all, std::size_t frame_entries, bool& started,
                                 std::size_t& next, StreamResult& result, Before& before, Poll& poll) {
    while (next < all.size()) {
        const std::size_t count = std::min(frame_entries, all.size() - next);
        const std::span<const PushEntry> chunk(all.data() + next, count);
        before();
        const card::Reply reply = client_.exchange(Command::Push, push_payload(chunk));
        if (reply.status == static_cast<std::uint8_t>(Status::Ok)) {
            next += count;
            ++result.pushes;
            result.push_bytes += card::transaction_bytes(card::kHeaderBytes + count * card::kPushEntryBytes + card::kCrcBytes, 0);
            continue;
        }
        if (reply.status == static_cast<std::uint8_t>(Status::NotNow)) throw EstopLatched{status()};  // latched
        if (reply.status != static_cast<std::uint8_t>(Status::QueueFull)) {
            throw std::runtime_error("PUSH: the card answered " + card::status_name(reply.status));
        }
        if (!started) {
            command(Command::Start);
            started = true;
        }
        for (CardStatus s = poll();; s = poll()) {
            if (s.state & card::kStateUnderrun) {
                ++result.underruns;
                command(Command::Start);  // clears UNDERRUN; the card goes on when segments come
            }
            if (s.queue_free >= count) break;
        }
    }
    if (!started) command(Command::Start);
    for (CardStatus s = poll();; s = poll()) {
        // held: the card stands with its queue; it is not the end
        if (!(s.state & card::kStateBusy) && s.queue_level == 0) {
            result.final_status = s;
            break;
        }
    }
}

}  // namespace decas::host
