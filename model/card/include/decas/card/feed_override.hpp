// feed_override.hpp -- the card's feed override, clock by clock (docs/card.md, "Feed
// override"); bit-exact with rtl/decas_feed_override.v, which the card lockstep compares at the
// pins every clock (and the formal job feed_override proves against the same rules).
//
// A DDA enables the governor on E of every FULL clocks it could run: tick = run, not clear, and
// dda + E >= FULL. E goes to G = min(OVERRIDE, FULL) at once while standing (V = 0), by one
// percent after RAMP consecutive clocks at target (V = T), not while V ramps. Use: set the
// inputs, read tick() / effective() (before the edge), then clock().
#pragma once

#include <cstdint>

#include "decas/card/command_unit.hpp"

namespace decas::card {

struct FeedOverrideInput {
    bool clear = false;       // i_clear: the DDA to 0, no tick
    bool run = false;         // i_run: the governor could run in this clock
    bool standing = false;    // i_standing: V = 0
    bool at_target = false;   // i_at_target: V = T
    int override_percent = kOverrideReset;  // i_override
    int full = kOverrideFullReset;          // i_full
    int ramp = kOverrideRampReset;          // i_ramp
};

class FeedOverride {
public:
    void reset() { *this = FeedOverride{}; }  // i_reset
    bool tick(const FeedOverrideInput& in) const { return in.run && !in.clear && dda_ + effective_ >= in.full; }  // o_tick
    int effective() const { return effective_; }  // o_effective: E, percent
    void clock(const FeedOverrideInput& in);      // one edge

private:
    int effective_ = kOverrideReset;  // E
    int ramp_count_ = 0;              // cruising clocks towards E's next step
    int dda_ = 0;                     // < FULL while not cleared
};

}  // namespace decas::card
