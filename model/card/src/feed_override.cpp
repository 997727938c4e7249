// feed_override.cpp -- the card's feed override (feed_override.hpp); the RTL is
// rtl/decas_feed_override.v.
#include "decas/card/feed_override.hpp"

#include <algorithm>

namespace decas::card {

void FeedOverride::clock(const FeedOverrideInput& in) {
    const int goal = std::min(in.override_percent, in.full);
    const bool carry = dda_ + effective_ >= in.full;
    int next_effective = effective_, next_ramp_count = 0;
    if (in.standing) {
        next_effective = goal;
    } else if (in.at_target && effective_ != goal) {
        if (ramp_count_ + 1 >= in.ramp) {
            next_effective = effective_ < goal ? effective_ + 1 : effective_ - 1;
        } else {
            next_ramp_count = ramp_count_ + 1;
        }
    }
    if (in.clear) {
        dda_ = 0;
    } else if (in.run) {
        dda_ = carry ? dda_ + effective_ - in.full : dda_ + effective_;
    }
    effective_ = next_effective;
    ramp_count_ = next_ramp_count;
}

}  // namespace decas::card
