// frame.hpp -- the host link's frames (docs/card.md, "Host link"): the CRC, the command and
// status codes (from rtl/decas_defs.vh through the generated defs), building a request and
// reading a reply out of the MISO bytes of a transaction. What the host library uses; the card
// side is decas::card::SpiLink (spi_link.hpp) and rtl/decas_spi_link.v.
//
// A transaction: the request (CMD SEQ LEN_HI LEN_LO payload CRC_HI CRC_LO), one turnaround
// byte, then the reply on MISO (RSTATUS SEQ RLEN_HI RLEN_LO payload RCRC_HI RCRC_LO).
// Errors: encode_request throws std::invalid_argument for a payload above 65535 bytes;
// decode_reply throws LinkError naming what is wrong with the reply.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "decas/kernel/defs_generated.hpp"

namespace decas::card {

// CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, MSB first, no final XOR.
constexpr std::uint16_t kCrcPoly = DECAS_CARD_CRC_POLY;
constexpr std::uint16_t kCrcInit = DECAS_CARD_CRC_INIT;
// The CRC of `crc` followed by one byte, computed bit by bit.
std::uint16_t crc16_update(std::uint16_t crc, std::uint8_t byte);
// The CRC of the bytes, starting from `crc` (kCrcInit for a frame).
std::uint16_t crc16_ccitt_false(std::span<const std::uint8_t> bytes, std::uint16_t crc = kCrcInit);

enum class Command : std::uint8_t {
    Nop = DECAS_CARD_CMD_NOP,
    ReadStatus = DECAS_CARD_CMD_READ_STATUS,
    WriteConfig = DECAS_CARD_CMD_WRITE_CONFIG,
    Push = DECAS_CARD_CMD_PUSH,
    Start = DECAS_CARD_CMD_START,
    Hold = DECAS_CARD_CMD_HOLD,
    Resume = DECAS_CARD_CMD_RESUME,
    Override = DECAS_CARD_CMD_OVERRIDE,
    Abort = DECAS_CARD_CMD_ABORT,
    Rearm = DECAS_CARD_CMD_REARM,
    ReadInfo = DECAS_CARD_CMD_READ_INFO,
};

enum class Status : std::uint8_t {
    Ok = DECAS_CARD_STATUS_OK,
    CrcError = DECAS_CARD_STATUS_CRC_ERROR,
    BadCommand = DECAS_CARD_STATUS_BAD_COMMAND,
    QueueFull = DECAS_CARD_STATUS_QUEUE_FULL,
    NotNow = DECAS_CARD_STATUS_NOT_NOW,
};

// Whether a request with command code `code` must not run twice: a repeat of it (the SEQ, CMD
// and LEN of the last request answered) is answered from the card's record (docs/card.md,
// "Repeats"). The others run again when sent again.
constexpr bool once_only(std::uint8_t code) { return code < 16 && ((DECAS_CARD_ONCE_ONLY_MASK >> code) & 1U) != 0; }
constexpr bool once_only(Command command) { return once_only(static_cast<std::uint8_t>(command)); }

// "NOP", "PUSH", ...; "unknown command N" otherwise.
std::string command_name(std::uint8_t code);
// "OK", "CRC_ERROR", ...; "unknown status N" otherwise.
std::string status_name(std::uint8_t code);

constexpr std::size_t kHeaderBytes = 4;      // CMD SEQ LEN_HI LEN_LO, and RSTATUS SEQ RLEN_HI RLEN_LO
constexpr std::size_t kCrcBytes = 2;
constexpr std::size_t kTurnaroundBytes = 1;
constexpr std::size_t kMaxPayload = 65535;  // what 16 bits of LEN hold; the card's MAX_PAYLOAD may be less

// The request's bytes on MOSI: header, payload, CRC.
std::vector<std::uint8_t> encode_request(std::uint8_t cmd, std::uint8_t seq, std::span<const std::uint8_t> payload);
inline std::vector<std::uint8_t> encode_request(Command cmd, std::uint8_t seq, std::span<const std::uint8_t> payload) {
    return encode_request(static_cast<std::uint8_t>(cmd), seq, payload);
}
// The reply's bytes as the card sends them on MISO (after the turnaround byte).
std::vector<std::uint8_t> encode_reply(std::uint8_t status, std::uint8_t seq, std::span<const std::uint8_t> payload);

// Bytes the host clocks for a request of `request_bytes` bytes and a reply payload of
// `reply_payload` bytes: request, turnaround, reply.
constexpr std::size_t transaction_bytes(std::size_t request_bytes, std::size_t reply_payload) {
    return request_bytes + kTurnaroundBytes + kHeaderBytes + reply_payload + kCrcBytes;
}

struct Reply {
    std::uint8_t status = 0;
    std::uint8_t seq = 0;
    std::vector<std::uint8_t> payload;
    bool operator==(const Reply& other) const = default;
};

class LinkError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The reply in the MISO bytes of a whole transaction whose request had `request_bytes` bytes.
// Throws LinkError when the bytes are too few for the header or for RLEN, or the CRC does not
// match (an all-zero reply, the card's silence after an oversize request, fails the CRC).
Reply decode_reply(std::span<const std::uint8_t> miso, std::size_t request_bytes);

}  // namespace decas::card
