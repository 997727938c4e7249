// spi_link.hpp -- the card's host link layer on SPI, clock by clock (docs/card.md, "Host
// link"); bit-exact with rtl/decas_spi_link.v, which the lockstep compares every clock.
//
// Use: each clock, set the inputs (LinkInput: the pins as the card sees them before this edge,
// and the command unit's reply answers), read outputs() (what the RTL shows before the edge),
// then clock(). Errors: the constructor throws std::invalid_argument for a max payload
// outside 1..65535.
#pragma once

#include <cstdint>

namespace decas::card {

struct LinkInput {
    bool sclk = false;             // i_sclk (pin, asynchronous)
    bool cs_n = true;              // i_cs_n
    bool mosi = false;             // i_mosi
    std::uint8_t tx_status = 0;    // i_tx_status
    std::uint16_t tx_len = 0;      // i_tx_len
    std::uint8_t tx_byte = 0;      // i_tx_byte: the byte at o_tx_index of the previous clock
};

struct LinkOutputs {
    bool miso = false;
    bool rx_header = false;
    std::uint8_t rx_cmd = 0;
    std::uint8_t rx_seq = 0;
    std::uint16_t rx_len = 0;
    bool rx_byte_valid = false;
    std::uint8_t rx_byte = 0;
    std::uint16_t rx_index = 0;
    bool rx_good = false;
    bool rx_crc_error = false;
    bool rx_abort = false;
    std::uint16_t tx_index = 0;
    std::uint16_t crc_errors = 0;    // saturating
    std::uint16_t frame_errors = 0;  // saturating
    std::uint16_t frames_good = 0;   // wrapping
    bool busy = false;
    bool operator==(const LinkOutputs& other) const = default;
};

class SpiLink {
public:
    explicit SpiLink(int max_payload = 255);

    void reset();
    LinkOutputs outputs() const {
        LinkOutputs out = out_;
        out.busy = active_;  // o_busy is r_active
        return out;
    }
    // The clock edge with these inputs.
    void clock(const LinkInput& in);
    int max_payload() const { return max_payload_; }

private:
    // Where the transaction is (as the RTL's r_phase): in the turnaround and reply phases, the
    // phase names the byte loaded at the next byte end.
    enum class Phase : std::uint8_t { Header, Payload, Crc, Turnaround, ReplyHeader, ReplyPayload, ReplyCrc, Done };
    std::uint8_t tx_load(const LinkInput& in) const;

    int max_payload_;
    // synchronizers
    bool sclk_meta_ = false, sclk_sync_ = false, sclk_last_ = false;
    bool cs_meta_ = true, cs_sync_ = true;
    bool mosi_meta_ = false, mosi_sync_ = false;
    bool active_ = false;
    Phase phase_ = Phase::Done;
    unsigned bit_ = 0;               // 0..7
    std::uint8_t rx_shift_ = 0;      // 7 bits
    std::uint16_t cnt_ = 0;
    std::uint32_t hdr_ = 0;          // 24 bits: CMD, SEQ, LEN_HI
    std::uint16_t rx_crc_ = 0;
    std::uint8_t crc_hi_ = 0;
    bool crc_bad_ = false;
    std::uint8_t tx_shift_ = 0;
    std::uint16_t tx_len_ = 0;
    std::uint16_t tx_crc_ = 0;
    LinkOutputs out_;
};

}  // namespace decas::card
