// pin_transport.hpp -- a simulated card behind the host's SPI adapter (docs/card.md, "Host
// library"): each transaction is clocked out at the card's pins (SPI mode 0, SCLK = the card
// clock / divider), and every clock the card's step and dir pins are read back into step
// records. The card is a decas::card::CardDevice: the card model, or a verilated decas_card.
//
// Step records: a step is the clock at which an axis's step pin becomes active (tick = that
// clock, counted from 0 at the first clock whose state byte shows STARTED: what the link did
// before the start, retries included, does not move the steps), its direction the dir pin
// then, its segment the card's o_tag in the clock before (the tag of the iteration whose step it
// is: docs/card.md, "Card top"), unwrapped from 16 bits. Steps of one clock are one record.
//
// corrupt_frames(K, seed): K of the following requests, picked at random (seed), get one bit
// flipped in CMD, SEQ, the payload or the CRC (not in LEN: the card must see a CRC error, not a
// frame of another length).
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>
#include <optional>
#include <random>
#include <vector>

#include "decas/card/card.hpp"
#include "decas/host/transport.hpp"
#include "decas/kernel/run.hpp"

namespace decas::host {

// A change of the card's drive pins (as on the wire, polarity applied) at a clock.
struct PinChange {
    std::uint64_t clock = 0;  // since the card's reset
    std::uint32_t step = 0, dir = 0;  // bit per axis
    bool enable = false;
};

// The pin changes as a VCD any waveform viewer reads: one wire per step and dir pin and the
// enable, the time in picoseconds (a clock is round(1e12 / clock_hz) ps, stated in a $comment
// with clock_hz), handed to `sink` in pieces.
void write_pins_vcd(const std::vector<PinChange>& changes, int axes, double clock_hz,
                    const std::function<void(std::string_view)>& sink);

class PinTransport final : public Transport {
public:
    // Throws std::invalid_argument for a divider below 4 (the link needs 4 card clocks per SCLK)
    // or axes outside 1 .. kMaxAxes.
    PinTransport(card::CardDevice& card, int axes, double clock_hz, int sclk_divider = 4);

    std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) override;
    std::size_t max_transaction_bytes() const override { return 65536 + 16; }
    void idle(double seconds) override;
    void idle_clocks(std::uint64_t clocks);

    // The polarity the card was given (bit per axis), to read the pins' logical levels.
    void set_polarity(std::uint32_t step_invert, std::uint32_t dir_invert);
    void corrupt_frames(int count, std::uint64_t seed);
    // The e-stop pin goes active this many clocks after the card's start (the steps' tick 0) and
    // stays so.
    void estop_at(std::uint64_t tick) { estop_at_ = tick; }
    // Clocks since the card's start (the steps' tick), if it started.
    std::optional<std::uint64_t> tick() const {
        if (!started_at_) return std::nullopt;
        return clocks_ - *started_at_;
    }
    // Keep every change of the step, dir and enable pins from now on (pin_changes()).
    void record_pins();
    const std::vector<PinChange>& pin_changes() const { return pins_; }

    const std::vector<StepRecord>& steps() const { return steps_; }
    std::vector<StepRecord>&& take_steps() { return std::move(steps_); }
    std::uint64_t clocks() const { return clocks_; }
    // The clock (since the card's reset) whose state byte first showed STARTED, if any.
    std::optional<std::uint64_t> started_at() const { return started_at_; }
    int corrupted() const { return corrupted_; }

private:
    void clock(bool sclk, bool cs_n, bool mosi);

    card::CardDevice& card_;
    int axes_;
    double clock_hz_;
    int divider_;
    std::uint32_t step_invert_ = 0, dir_invert_ = 0;
    std::uint64_t clocks_ = 0;
    std::optional<std::uint64_t> started_at_;
    std::vector<StepRecord> steps_;
    std::uint32_t last_step_ = 0;  // logical step pins after the last edge
    std::uint32_t last_tag_ = 0;   // o_tag before the last edge
    std::int64_t segment_base_ = 0;
    int last_segment_ = 0;
    int corrupt_left_ = 0, corrupted_ = 0;
    std::optional<std::uint64_t> estop_at_;
    bool record_pins_ = false;
    std::vector<PinChange> pins_;
    std::mt19937_64 rng_;
};

}  // namespace decas::host
