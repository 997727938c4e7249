// card_program.hpp -- a path made ready for the card (docs/card.md, "Host library"): split by de
// Casteljau where a segment needs a larger m than the card's M_MAX, planned by the feed governor,
// and encoded as the PUSH entries of each piece (its 7-word profile on the governor's port, then
// its image on the core's).
//
// Errors: plan_card_program throws decas::InputError (exit status 2) for a path the card cannot
// run (more axes or a higher degree than the card, rational segments, more fraction bits than
// its FRAC_BITS) and passes on plan_governor's InputErrors (feed, acceleration, clock).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "decas/card/card.hpp"
#include "decas/governor/governor.hpp"
#include "decas/kernel/path.hpp"

namespace decas::host {

// One PUSH entry (docs/card.md, "Command unit"): a load word for the core's image port or the
// governor's profile port, and whether it ends its frame.
struct PushEntry {
    std::uint32_t word = 0;
    bool profile = false;
    bool last = false;
    bool operator==(const PushEntry&) const = default;
};

// The PUSH payload of these entries: flags byte, then the word big-endian, per entry.
std::vector<std::uint8_t> push_payload(std::span<const PushEntry> entries);
// The WRITE_CONFIG payload: the address, then the value big-endian.
std::vector<std::uint8_t> config_payload(std::uint8_t address, std::uint32_t value);

struct CardProgram {
    Path path;                    // the pieces the card runs, in order
    std::vector<int> source;      // per piece: its segment in the path given
    int split_segments = 0;       // segments cut into more than one piece
    double rounding_bound = 0;    // BLU: the split's rounding of new control points (fit_to_m_max)
    std::vector<int> ms;          // per piece: its m (the velocity rule's smallest)
    governor::GovernorPlan plan;  // the feed plan of the pieces
    std::vector<std::vector<PushEntry>> entries;  // per piece: profile, then image
    std::size_t entry_count() const;
};

CardProgram plan_card_program(const Path& path, const card::CardConfig& card, const governor::FeedRequest& request);

// A program for overrides up to `full` percent (100 .. 200; docs/card.md, "Feed override"):
// the feed, the rapid feed and every segment's programmed feed times full / 100, the
// acceleration as it is. The card runs that plan at E / FULL of its speed. InputError for a
// `full` outside 100 .. 200.
void plan_for_override(Path& path, governor::FeedRequest& request, int full);

// RAMP of the card's feed override (docs/card.md, "Feed override"): the fewest clocks per
// percent step of the effective override that keep the override's own ramp within `accel`
// (BLU/s^2), for a program whose largest planned feed is `planned_feed` (BLU/s, planned for
// FULL = `full` percent) on a card clocked at `clock_hz`: ceil(planned_feed clock_hz / (full
// accel)), at least 1. decas::InputError when a value is not positive and finite, `full` is
// outside 100 .. 200, or the result does not fit the 16-bit register.
std::uint16_t override_ramp_clocks(double planned_feed, double clock_hz, int full, double accel);

}  // namespace decas::host
