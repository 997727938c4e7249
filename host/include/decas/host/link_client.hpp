// link_client.hpp -- the host side of the card's link (docs/card.md, "Host link" and "Host
// library"): one command per transaction, sequence numbers, replies checked, retries, and the
// figures the report's `link` object gives.
//
// exchange() sends a request and returns the card's reply. It sends the same request again (a
// new transaction, the same sequence number) when
//   * the reply says CRC_ERROR: the request was corrupted on the way and did nothing (whatever
//     SEQ the reply carries: the card echoes the SEQ it got);
//   * MISO stayed 0 after the request: the card answers every frame that passed its header, so
//     the frame was not taken (a corrupted LEN, a cut transaction), or its reply was lost whole;
//   * the reply cannot be read (its CRC fails, or its SEQ is not the request's).
// In the last two cases the request may have run. That is safe because the card does not run a
// repeat: a command that must not run twice (PUSH, START, HOLD, RESUME, OVERRIDE, ABORT, REARM)
// with the SEQ, CMD and LEN of the last request it answered gets that request's status again
// (docs/card.md, "Repeats"); the others (NOP, READ_STATUS, READ_INFO, WRITE_CONFIG) simply run
// again. A client's first request should be one of those (the session's is READ_INFO), so that
// it never matches the last request of an earlier client.
// After `max_attempts` transactions it throws LinkError naming the command and the last
// problem. A reply with another status (OK, BAD_COMMAND, QUEUE_FULL, NOT_NOW) is returned: what
// it means is the caller's business (QUEUE_FULL is counted in refused_pushes).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "decas/card/frame.hpp"
#include "decas/host/transport.hpp"

namespace decas::host {

struct LinkStats {
    std::uint64_t frames = 0;          // transactions made
    std::uint64_t bytes = 0;           // bytes clocked (each direction)
    std::uint64_t crc_errors = 0;      // replies saying CRC_ERROR, and replies that failed their own CRC
    std::uint64_t retries = 0;         // transactions repeated
    std::uint64_t refused_pushes = 0;  // PUSH replies saying QUEUE_FULL
};

class LinkClient {
public:
    explicit LinkClient(Transport& transport, int max_attempts = 8);

    // One command; `reply_payload` is the number of reply payload bytes the host clocks for
    // (READ_STATUS's length; 0 for the others). Throws std::invalid_argument when the
    // transaction is longer than the transport takes.
    card::Reply exchange(card::Command command, std::span<const std::uint8_t> payload, std::size_t reply_payload = 0);

    const LinkStats& stats() const { return stats_; }
    // Whether the card runs `command` again when it is sent again with the same SEQ (true), or
    // answers it from its record of the last request (false: the commands that must not run twice).
    static bool runs_again(card::Command command);

private:
    Transport& transport_;
    int max_attempts_;
    std::uint8_t next_seq_ = 0;
    LinkStats stats_;
};

}  // namespace decas::host
