// ahead_length.cpp -- the lengths of the whole segments queued (ahead_length.hpp,
// rtl/decas_ahead_length.v).
#include "decas/card/ahead_length.hpp"

namespace decas::card {

namespace {
constexpr int kLowWord = governor::kProfileLenWord;   // L: profile words kLowWord (low) and + 1 (high)
constexpr int kCountMax = 15;  // the RTL's 4-bit word count saturates
governor::uint128 mask_of(int bits) { return (governor::uint128{1} << bits) - 1; }
}  // namespace

AheadLength::AheadLength(int axes, int m_max) {
    governor::GovernorConfig config;
    config.axes = axes;
    config.stop_ahead = true;
    config.m_max = m_max;
    config.validate();
    length_mask_ = mask_of(config.length_width());
    ahead_mask_ = mask_of(config.ahead_width());
    reset();
}

void AheadLength::reset() {
    ahead_ = staged_ = len_ = len_committed_ = 0;
    count_ = count_committed_ = 0;
    low_ = low_committed_ = 0;
}

void AheadLength::clock(const AheadInput& in) {
    if (in.reset || in.flush) {
        reset();
    } else if (in.commit) {
        ahead_ = (ahead_ + staged_) & ahead_mask_;
        count_committed_ = count_;
        low_committed_ = low_;
        len_committed_ = len_;
        staged_ = 0;
    } else if (in.discard) {
        count_ = count_committed_;
        low_ = low_committed_;
        len_ = len_committed_;
        staged_ = 0;
    } else if (in.wr_valid && in.wr_port) {
        if (count_ == kLowWord) low_ = in.wr_word;
        if (count_ == kLowWord + 1) len_ = (governor::uint128{in.wr_word} << 32 | low_) & length_mask_;
        count_ = in.wr_last ? 0 : count_ == kCountMax ? count_ : count_ + 1;
    } else if (in.wr_valid && in.wr_last) {  // an image's last word: the segment is whole
        staged_ = (staged_ + len_) & ahead_mask_;
    }
}

}  // namespace decas::card
