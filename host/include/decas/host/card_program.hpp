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

}  // namespace decas::host
