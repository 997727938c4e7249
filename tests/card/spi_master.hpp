// spi_master.hpp -- test helpers for the host link (docs/card.md, "Host link"): a pin-level SPI
// mode-0 master that clocks a transaction out clock by clock, and a fake command unit that
// stages the request the link delivers and answers the reply port like the real one will (a
// synchronous-read payload port, the status presented some clocks after o_rx_good).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "decas/card/spi_link.hpp"

namespace decas::card::test {

struct SpiPins {
    bool sclk = false;
    bool cs_n = true;
    bool mosi = false;
};

// One transaction: `bits` bits of `mosi` (zeros past its end), MSB first. SCLK has a period of
// `divider` card clocks (>= 4): low for divider/2 clocks (MOSI changes at its start, the first
// low phase is the CS setup), then high. After the last bit one more low phase, then CS high.
// `idle_before` / `idle_after` clocks with CS high around it.
class SpiMaster {
public:
    SpiMaster(const std::vector<std::uint8_t>& mosi, std::size_t bits, int divider, int idle_before = 2, int idle_after = 2) {
        if (divider < 4) throw std::invalid_argument("SpiMaster: divider must be >= 4");
        const int low = divider / 2, high = divider - low;
        for (int i = 0; i < idle_before; ++i) schedule_.push_back({});
        for (std::size_t b = 0; b < bits; ++b) {
            const std::size_t byte = b / 8;
            const bool value = byte < mosi.size() && ((mosi[byte] >> (7 - b % 8)) & 1U) != 0;
            for (int i = 0; i < low; ++i) schedule_.push_back({false, false, value});
            for (int i = 0; i < high; ++i) schedule_.push_back({true, false, value});
        }
        for (int i = 0; i < low; ++i) schedule_.push_back({false, false, schedule_.empty() ? false : schedule_.back().mosi});
        for (int i = 0; i < idle_after; ++i) schedule_.push_back({});
    }
    // A whole transaction of `bytes` bytes.
    SpiMaster(const std::vector<std::uint8_t>& mosi, int divider, std::size_t bytes, int idle = 2)
        : SpiMaster(mosi, 8 * bytes, divider, idle, idle) {}

    bool done() const { return clock_ >= schedule_.size(); }
    // The pins during the present clock.
    SpiPins pins() const { return done() ? SpiPins{} : schedule_[clock_]; }
    // The end of the present clock; `miso` is the card's MISO during it, sampled when SCLK rose
    // at its start.
    void clock(bool miso) {
        if (done()) return;
        const bool rose = schedule_[clock_].sclk && (clock_ == 0 || !schedule_[clock_ - 1].sclk);
        if (rose) {
            if (sampled_ % 8 == 0) miso_.push_back(0);
            if (miso) miso_.back() = static_cast<std::uint8_t>(miso_.back() | (0x80U >> (sampled_ % 8)));
            ++sampled_;
        }
        ++clock_;
    }
    // The MISO bits sampled, MSB first (a partial last byte padded with zeros).
    const std::vector<std::uint8_t>& miso_bytes() const { return miso_; }
    std::size_t clocks() const { return schedule_.size(); }

private:
    std::vector<SpiPins> schedule_;
    std::size_t clock_ = 0;
    std::vector<std::uint8_t> miso_;
    std::size_t sampled_ = 0;
};

// What the command unit would do: stage the payload bytes in index order, keep the request on
// o_rx_good, drop it on o_rx_crc_error / o_rx_abort; present the reply `delay` clocks after it
// saw o_rx_good (other values before), and read payload bytes one clock after o_tx_index.
class FakeCommandUnit {
public:
    struct Request {
        std::uint8_t cmd = 0, seq = 0;
        std::vector<std::uint8_t> payload;
        bool operator==(const Request& other) const = default;
    };

    void set_reply(std::uint8_t status, std::vector<std::uint8_t> payload, int delay) {
        status_ = status;
        payload_ = std::move(payload);
        delay_ = delay;
    }
    // The reply inputs for the present clock.
    void answer(LinkInput& in) const {
        in.tx_status = presenting_ ? status_ : 0xEE;
        in.tx_len = presenting_ ? static_cast<std::uint16_t>(payload_.size()) : 0xBEEF;
        in.tx_byte = tx_byte_;
    }
    // The clock edge, seeing the link's outputs of the present clock.
    void clock(const LinkOutputs& out) {
        tx_byte_ = out.tx_index < payload_.size() ? payload_[out.tx_index] : 0xA5;  // synchronous read
        if (out.rx_header) {
            staging_ = Request{out.rx_cmd, out.rx_seq, {}};
            staged_len_ = out.rx_len;
            presenting_ = false;
            ++headers_;
        }
        if (out.rx_byte_valid) {
            if (out.rx_index != staging_.payload.size()) ++order_errors_;
            staging_.payload.push_back(out.rx_byte);
        }
        if (out.rx_good) {
            if (staging_.payload.size() != staged_len_) ++order_errors_;
            received_.push_back(staging_);
            countdown_ = delay_;
            ++goods_;
        }
        // presented in the clock `delay` + 1 after the one with o_rx_good
        if (countdown_) {
            if (*countdown_ == 0) {
                presenting_ = true;
                countdown_.reset();
            } else {
                --*countdown_;
            }
        }
        if (out.rx_crc_error) ++crc_errors_;
        if (out.rx_abort) ++aborts_;
    }

    const std::vector<Request>& received() const { return received_; }
    int headers() const { return headers_; }
    int goods() const { return goods_; }
    int crc_errors() const { return crc_errors_; }
    int aborts() const { return aborts_; }
    int order_errors() const { return order_errors_; }  // a payload byte out of index order, or too few

private:
    std::uint8_t status_ = 0;
    std::vector<std::uint8_t> payload_;
    int delay_ = 0;
    std::optional<int> countdown_;
    bool presenting_ = false;
    std::uint8_t tx_byte_ = 0;
    Request staging_;
    std::size_t staged_len_ = 0;
    std::vector<Request> received_;
    int headers_ = 0, goods_ = 0, crc_errors_ = 0, aborts_ = 0, order_errors_ = 0;
};

}  // namespace decas::card::test
