// card_link_cmd.hpp -- test helpers for the command unit (docs/card.md, "Command unit"): the
// link model (decas::card::SpiLink) and the command unit model wired together as on the card,
// driven at the pins by the SPI master, with the card's side of the command unit (queue free
// space, idle, e-stop, the status fields) set by the test. Every clock it records what the
// command unit did (queue writes, commits, discards, command pulses).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "decas/card/command_unit.hpp"
#include "decas/card/frame.hpp"
#include "decas/card/spi_link.hpp"
#include "spi_master.hpp"

namespace decas::card::test {

struct QueueWrite {
    std::uint32_t word = 0;
    bool port = false;
    bool last = false;
    bool operator==(const QueueWrite& other) const = default;
};

class LinkAndUnit {
public:
    LinkAndUnit(int axes, int timing_bits, int queue_depth_log2, int max_payload = 255)
        : LinkAndUnit(CardInfo{3, axes, 20, 0, queue_depth_log2, timing_bits, max_payload}) {}
    // The unit reporting `info` in READ_INFO, behind a link of info.max_payload.
    explicit LinkAndUnit(const CardInfo& info) : link_(info.max_payload), unit_(info) {}

    // The card's side of the command unit's inputs (the rx fields are filled in from the link).
    CommandInput card;
    // Called every clock with the inputs both models see and the unit's outputs before the edge
    // (the lockstep compares the RTL there).
    std::function<void(const CommandInput&, const CommandOutputs&)> on_clock;
    // Called at the start of every clock: may change the card's side (e.g. e-stop mid-frame).
    std::function<void(CommandInput&)> perturb;

    // One transaction of `bits` bits (whole request + turnaround + reply of `reply_len` bytes
    // when 0) at SCLK divider `divider`; returns the MISO bytes.
    std::vector<std::uint8_t> transact(const std::vector<std::uint8_t>& request, std::size_t reply_len, int divider = 4,
                                       std::size_t bits = 0, int gap = 2) {
        if (bits == 0) bits = 8 * transaction_bytes(request.size(), reply_len);
        SpiMaster master(request, bits, divider, gap, gap);
        while (!master.done()) {
            if (perturb) perturb(card);
            const LinkOutputs link_out = link_.outputs();
            const CommandOutputs& unit_out = unit_.outputs();
            const SpiPins pins = master.pins();
            const LinkInput link_in = link_input(pins.sclk, pins.cs_n, pins.mosi, unit_out);
            CommandInput in = card;
            take_link_outputs(in, link_out);
            if (unit_out.wr_valid) writes.push_back({unit_out.wr_word, unit_out.wr_port, unit_out.wr_last});
            commits += unit_out.commit ? 1 : 0;
            discards += unit_out.discard ? 1 : 0;
            pulses += (unit_out.start ? 1 : 0) + (unit_out.hold ? 1 : 0) + (unit_out.resume ? 1 : 0) +
                      (unit_out.abort ? 1 : 0) + (unit_out.rearm ? 1 : 0);
            starts += unit_out.start ? 1 : 0;
            if (on_clock) on_clock(in, unit_out);
            link_.clock(link_in);
            unit_.clock(in);
            master.clock(link_out.miso);
            ++clocks;
        }
        return master.miso_bytes();
    }
    // A whole transaction; the reply decoded (throws LinkError when it does not decode).
    Reply request(std::uint8_t cmd, std::uint8_t seq, const std::vector<std::uint8_t>& payload, std::size_t reply_len = 0) {
        const std::vector<std::uint8_t> bytes = encode_request(cmd, seq, payload);
        return decode_reply(transact(bytes, reply_len), bytes.size());
    }
    const CommandOutputs& outputs() const { return unit_.outputs(); }
    const SpiLink& link() const { return link_; }

    std::vector<QueueWrite> writes;
    int commits = 0, discards = 0, pulses = 0, starts = 0;
    std::uint64_t clocks = 0;

private:
    SpiLink link_;
    CommandUnit unit_;
};

// The queue entries of one segment: its profile words on the governor's port, then its image
// on the core's, each frame's last word marked.
inline std::vector<QueueWrite> segment_entries(const std::vector<std::uint32_t>& profile,
                                               const std::vector<std::uint32_t>& image) {
    std::vector<QueueWrite> entries;
    for (std::size_t i = 0; i < profile.size(); ++i) entries.push_back({profile[i], true, i + 1 == profile.size()});
    for (std::size_t i = 0; i < image.size(); ++i) entries.push_back({image[i], false, i + 1 == image.size()});
    return entries;
}

// PUSH payload bytes of these entries.
inline std::vector<std::uint8_t> push_payload(const std::vector<QueueWrite>& entries) {
    std::vector<std::uint8_t> out;
    for (const QueueWrite& e : entries) {
        out.push_back(static_cast<std::uint8_t>((e.port ? kPushFlagPort : 0) | (e.last ? kPushFlagLast : 0)));
        for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>((e.word >> shift) & 0xFF));
    }
    return out;
}
// WRITE_CONFIG payload.
inline std::vector<std::uint8_t> config_payload(std::uint8_t address, std::uint32_t value) {
    return {address, static_cast<std::uint8_t>(value >> 24), static_cast<std::uint8_t>(value >> 16),
            static_cast<std::uint8_t>(value >> 8), static_cast<std::uint8_t>(value)};
}

}  // namespace decas::card::test
