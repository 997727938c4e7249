// spi_link.cpp -- the host link layer (spi_link.hpp); the RTL is rtl/decas_spi_link.v,
// statement for statement. The CRC is frame.hpp's bit-serial one (the RTL folds a byte at once).
#include "decas/card/spi_link.hpp"

#include <stdexcept>

#include "decas/card/frame.hpp"

namespace decas::card {

namespace {

constexpr std::uint16_t kCountMax = 0xFFFF;

}  // namespace

SpiLink::SpiLink(int max_payload) : max_payload_(max_payload) {
    if (max_payload < 1 || max_payload > 65535) throw std::invalid_argument("SpiLink: max payload must be 1..65535");
    reset();
}

void SpiLink::reset() {
    sclk_meta_ = sclk_sync_ = sclk_last_ = false;
    cs_meta_ = cs_sync_ = true;
    mosi_meta_ = mosi_sync_ = false;
    active_ = false;
    phase_ = Phase::Done;
    bit_ = 0;
    rx_shift_ = 0;
    cnt_ = 0;
    hdr_ = 0;
    rx_crc_ = kCrcInit;
    crc_hi_ = 0;
    crc_bad_ = false;
    tx_shift_ = 0;
    tx_len_ = 0;
    tx_crc_ = kCrcInit;
    out_ = LinkOutputs{};
}

std::uint8_t SpiLink::tx_load(const LinkInput& in) const {
    switch (phase_) {
        case Phase::Turnaround: return crc_bad_ ? DECAS_CARD_STATUS_CRC_ERROR : in.tx_status;
        case Phase::ReplyHeader:
            if ((cnt_ & 3U) == 1) return out_.rx_seq;
            return (cnt_ & 3U) == 2 ? static_cast<std::uint8_t>(tx_len_ >> 8) : static_cast<std::uint8_t>(tx_len_ & 0xFF);
        case Phase::ReplyPayload: return in.tx_byte;
        case Phase::ReplyCrc: return (cnt_ & 1U) != 0 ? static_cast<std::uint8_t>(tx_crc_ & 0xFF) : static_cast<std::uint8_t>(tx_crc_ >> 8);
        default: return 0;
    }
}

void SpiLink::clock(const LinkInput& in) {
    // Everything below reads the registers before the edge, as the RTL's nonblocking assignments.
    const bool cs_low = !cs_sync_;
    const bool start = cs_low && !active_;
    const bool stop = !cs_low && active_;
    const bool rise = cs_low && active_ && sclk_sync_ && !sclk_last_;
    const bool byte_done = rise && bit_ == 7;
    const std::uint8_t rx_byte = static_cast<std::uint8_t>((rx_shift_ << 1) | (mosi_sync_ ? 1U : 0U));
    const bool request_open = phase_ == Phase::Header || phase_ == Phase::Payload || phase_ == Phase::Crc;
    const std::uint16_t header_len = static_cast<std::uint16_t>(((hdr_ & 0xFFU) << 8) | rx_byte);
    const bool oversize = header_len > max_payload_;
    const bool crc_match = static_cast<std::uint16_t>((crc_hi_ << 8) | rx_byte) == rx_crc_;
    const std::uint8_t load = tx_load(in);
    const std::uint16_t tx_crc_next = crc16_update(phase_ == Phase::Turnaround ? kCrcInit : tx_crc_, load);
    const bool frame_error = (stop && request_open) || (byte_done && phase_ == Phase::Header && (cnt_ & 3U) == 3 && oversize);
    const LinkOutputs before = out_;

    // synchronizers
    sclk_last_ = sclk_sync_;
    sclk_sync_ = sclk_meta_;
    sclk_meta_ = in.sclk;
    cs_sync_ = cs_meta_;
    cs_meta_ = in.cs_n;
    mosi_sync_ = mosi_meta_;
    mosi_meta_ = in.mosi;

    out_.rx_header = out_.rx_byte_valid = out_.rx_good = out_.rx_crc_error = out_.rx_abort = false;
    if (frame_error && before.frame_errors != kCountMax) ++out_.frame_errors;
    if (start) {
        active_ = true;
        phase_ = Phase::Header;
        bit_ = 0;
        cnt_ = 0;
        rx_crc_ = kCrcInit;
        crc_bad_ = false;
        tx_shift_ = 0;
        out_.miso = false;
        out_.tx_index = 0;
    }
    if (stop) {
        active_ = false;
        out_.miso = false;
        if (request_open) out_.rx_abort = true;
    }
    const std::uint8_t tx_shift = tx_shift_;
    if (rise) {
        bit_ = (bit_ + 1) & 7U;
        rx_shift_ = rx_byte & 0x7FU;
        if (byte_done) {
            out_.miso = (load & 0x80U) != 0;
            tx_shift_ = static_cast<std::uint8_t>(load << 1);
        } else {
            out_.miso = (tx_shift & 0x80U) != 0;
            tx_shift_ = static_cast<std::uint8_t>(tx_shift << 1);
        }
    }
    if (!byte_done) return;
    switch (phase_) {
        case Phase::Header: {
            const std::uint32_t hdr = hdr_;
            rx_crc_ = crc16_update(rx_crc_, rx_byte);
            hdr_ = ((hdr << 8) | rx_byte) & 0xFFFFFFU;
            const bool last = (cnt_ & 3U) == 3;
            ++cnt_;
            if (last) {
                cnt_ = 0;
                if (oversize) {
                    phase_ = Phase::Done;
                } else {
                    out_.rx_header = true;
                    out_.rx_cmd = static_cast<std::uint8_t>((hdr >> 16) & 0xFFU);
                    out_.rx_seq = static_cast<std::uint8_t>((hdr >> 8) & 0xFFU);
                    out_.rx_len = header_len;
                    phase_ = header_len == 0 ? Phase::Crc : Phase::Payload;
                }
            }
            break;
        }
        case Phase::Payload:
            rx_crc_ = crc16_update(rx_crc_, rx_byte);
            out_.rx_byte_valid = true;
            out_.rx_byte = rx_byte;
            out_.rx_index = cnt_;
            if (std::uint32_t{cnt_} + 1 == before.rx_len) {
                cnt_ = 0;
                phase_ = Phase::Crc;
            } else {
                ++cnt_;
            }
            break;
        case Phase::Crc:
            if ((cnt_ & 1U) == 0) {
                crc_hi_ = rx_byte;
                cnt_ = 1;
            } else {
                cnt_ = 0;
                phase_ = Phase::Turnaround;
                if (crc_match) {
                    out_.rx_good = true;
                    ++out_.frames_good;
                } else {
                    out_.rx_crc_error = true;
                    crc_bad_ = true;
                    if (before.crc_errors != kCountMax) ++out_.crc_errors;
                }
            }
            break;
        case Phase::Turnaround:
            tx_len_ = crc_bad_ ? 0 : in.tx_len;
            tx_crc_ = tx_crc_next;
            cnt_ = 1;
            phase_ = Phase::ReplyHeader;
            break;
        case Phase::ReplyHeader:
            tx_crc_ = tx_crc_next;
            if ((cnt_ & 3U) == 3) {
                cnt_ = 0;
                phase_ = tx_len_ == 0 ? Phase::ReplyCrc : Phase::ReplyPayload;
            } else {
                ++cnt_;
            }
            break;
        case Phase::ReplyPayload:
            tx_crc_ = tx_crc_next;
            ++out_.tx_index;
            if (std::uint32_t{before.tx_index} + 1 == tx_len_) {
                cnt_ = 0;
                phase_ = Phase::ReplyCrc;
            }
            break;
        case Phase::ReplyCrc:
            if ((cnt_ & 1U) == 0) cnt_ = 1;
            else phase_ = Phase::Done;
            break;
        case Phase::Done: break;
    }
}

}  // namespace decas::card
