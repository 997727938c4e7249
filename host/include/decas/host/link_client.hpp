// link_client.hpp -- the host side of the card's link (docs/card.md, "Host link" and "Host
// library"): one command per transaction, sequence numbers, replies checked, retries, and the
// figures the report's `link` object gives.
//
// exchange() sends a request and returns the card's reply. It retries, in a new transaction
// with a new sequence number, when
//   * the reply says CRC_ERROR: the request was corrupted on the way and did nothing, so any
//     command is sent again (whatever SEQ the reply carries: the card echoes the SEQ it got);
//   * MISO stayed 0 after the request (the card answers every frame that passed its header; a
//     corrupted LEN or a cut transaction gives silence, and nothing ran): sent again too;
//   * the reply cannot be read (its CRC fails, or its SEQ is not the request's), for a command
//     that is safe to repeat (NOP, READ_STATUS, READ_INFO, WRITE_CONFIG). Any
//     other command may have run; exchange() throws decas::card::LinkError saying so instead
//     of running it twice.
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
    // Whether exchange() repeats `command` after an unreadable reply.
    static bool safe_to_repeat(card::Command command);

private:
    Transport& transport_;
    int max_attempts_;
    std::uint8_t next_seq_ = 0;
    LinkStats stats_;
};

}  // namespace decas::host
