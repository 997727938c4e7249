// card_session.hpp -- the host's side of a program on the card (docs/card.md, "Host library"):
// re-arm, step timing, PUSH with flow control, START, status polling to the end.
//
// stream() pushes the program's entries in frames as large as the link and the queue take, and when the
// queue refuses one (QUEUE_FULL) it starts the card (if not yet), lets the poll interval pass
// (Transport::idle) and reads the status until the free space takes the next frame. A status
// showing UNDERRUN while entries remain is counted and cleared with START (the card stopped at
// the end of its last queued segment and goes on with the next one). After the last push it
// polls until the core is idle with an empty queue.
//
// An e-stop latched during the program ends it: stream() returns with `estopped` and the status
// read then (the positions are those the card reached). `before_transaction`, when set, is called
// before every transaction of stream() (a scenario's actions: HOLD and RESUME at given clocks).
//
// Errors: decas::card::LinkError from the link client; std::runtime_error when the card answers
// a command with another status than OK (naming the command and the status), reports a fault
// during the program (naming the state), or does not finish within `max_polls`.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "decas/card/card.hpp"
#include "decas/host/card_program.hpp"
#include "decas/host/link_client.hpp"

namespace decas::host {

// READ_STATUS, decoded (docs/card.md, "Command unit": the reply table).
struct CardStatus {
    std::uint8_t state = 0;  // DECAS_CARD_STATE_* bits
    std::uint16_t queue_level = 0, queue_free = 0, crc_errors = 0, frame_errors = 0, refused_pushes = 0, tag = 0;
    std::uint8_t override_effective = 0;  // E, the feed override in effect, percent
    std::vector<std::int64_t> positions;
};
// Throws decas::card::LinkError when the payload is not a status of `axes` axes.
CardStatus decode_status(const std::vector<std::uint8_t>& payload, int axes);

// READ_INFO: what the card at the other end of `client` was built as. Throws
// decas::card::LinkError when it does not answer OK or its reply is not a decas card's.
card::CardConfig read_card_config(LinkClient& client);
// "degree 3, 3 axes, M_MAX 20, FRAC_BITS 8, 512 queue entries, 16 timing bits, payload 255"
std::string describe(const card::CardConfig& card);

struct StreamOptions {
    std::vector<card::AxisTiming> timing;  // per axis (all axes of the card); empty: reset values
    double poll_seconds = 100e-6;          // between status reads while waiting
    std::uint64_t max_polls = 10'000'000;  // then the card is taken to be stuck
    std::function<void()> before_transaction;
    // The feed override (docs/card.md, "Feed override"), written after prepare() when set:
    // FULL and RAMP (the program planned for its feed times FULL / 100), then OVERRIDE.
    std::optional<int> override_full;
    std::optional<int> override_ramp;
    std::optional<int> override_percent;
};

struct StreamResult {
    std::uint64_t underruns = 0;      // the queue ran dry while entries remained
    std::uint64_t polls = 0;          // status reads while waiting
    std::uint64_t pushes = 0;         // PUSH frames taken
    std::uint64_t push_bytes = 0;     // bytes of the PUSH transactions taken (request and reply)
    bool estopped = false;            // the e-stop latched: the program ended there
    CardStatus final_status;          // after the program
};

class CardSession {
public:
    CardSession(LinkClient& client, Transport& transport, const card::CardConfig& card);
    CardStatus status();
    // READ_INFO (std::runtime_error when the card is not built as the program was planned for),
    // then REARM, then the step timing and polarity of every axis.
    void prepare(const std::vector<card::AxisTiming>& timing);
    StreamResult stream(const CardProgram& program, const StreamOptions& options);
    // HOLD and RESUME, for StreamOptions::before_transaction (an e-stop latched meanwhile ends
    // the stream() that called it).
    void hold() { command(card::Command::Hold); }
    void resume() { command(card::Command::Resume); }
    // OVERRIDE: the feed override in percent (1 .. 200, any time).
    void set_override(int percent);

private:
    void command(card::Command command, const std::vector<std::uint8_t>& payload = {});
    template <class Before, class Poll>
    void stream_entries(const std::vector<PushEntry>& all, std::size_t frame_entries, bool& started, std::size_t& next,
                        StreamResult& result, Before& before, Poll& poll);

    LinkClient& client_;
    Transport& transport_;
    card::CardConfig card_;
};

}  // namespace decas::host
