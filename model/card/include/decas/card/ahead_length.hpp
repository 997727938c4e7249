// ahead_length.hpp -- the running sum of the lengths L of the whole segments committed to the
// card's queue, cycle by cycle (docs/governor.md 3.3); bit-exact with rtl/decas_ahead_length.v,
// which the card lockstep compares at the pins every clock (it sets when the governor's stop
// ahead ramps down).
//
// Words 7-8 of a profile (port 1) are its L; the segment is whole at its image's last word
// (port 0, last), and its L joins the sum at the PUSH's commit; a discard returns to the state of
// the last commit. Flush clears everything. The governor subtracts what it activates.
//
// Use: set the inputs, read ahead() (a register), then clock(). Errors: the constructor throws
// std::invalid_argument for axes or m_max outside the governor's range.
#pragma once

#include <cstdint>

#include "decas/governor/governor.hpp"

namespace decas::card {

struct AheadInput {
    bool reset = false, flush = false;
    bool wr_valid = false, wr_port = false, wr_last = false, commit = false, discard = false;
    std::uint32_t wr_word = 0;
};

class AheadLength {
public:
    AheadLength(int axes, int m_max);
    void reset();
    governor::uint128 ahead() const { return ahead_; }  // o_ahead
    void clock(const AheadInput& in);

private:
    governor::uint128 length_mask_, ahead_mask_;
    governor::uint128 ahead_ = 0, staged_ = 0;
    governor::uint128 len_ = 0, len_committed_ = 0;
    int count_ = 0, count_committed_ = 0;
    std::uint32_t low_ = 0, low_committed_ = 0;
};

}  // namespace decas::card
