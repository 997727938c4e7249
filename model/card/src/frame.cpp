// frame.cpp -- the host link's frames (frame.hpp).
#include "decas/card/frame.hpp"

#include <cstdio>

namespace decas::card {

namespace {

std::string hex16(std::uint16_t v) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(v));
    return text;
}

void put_header_and_payload(std::vector<std::uint8_t>& out, std::uint8_t first, std::uint8_t seq,
                            std::span<const std::uint8_t> payload, const char* what) {
    if (payload.size() > kMaxPayload) {
        throw std::invalid_argument(std::string(what) + ": payload of " + std::to_string(payload.size()) +
                                    " bytes exceeds " + std::to_string(kMaxPayload));
    }
    out.reserve(kHeaderBytes + payload.size() + kCrcBytes);
    out.push_back(first);
    out.push_back(seq);
    out.push_back(static_cast<std::uint8_t>(payload.size() >> 8));
    out.push_back(static_cast<std::uint8_t>(payload.size() & 0xFF));
    out.insert(out.end(), payload.begin(), payload.end());
    const std::uint16_t crc = crc16_ccitt_false(out);
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
    out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
}

}  // namespace

std::uint16_t crc16_update(std::uint16_t crc, std::uint8_t byte) {
    for (int bit = 7; bit >= 0; --bit) {
        const bool feedback = (((crc >> 15) ^ (byte >> bit)) & 1U) != 0;
        crc = static_cast<std::uint16_t>(crc << 1);
        if (feedback) crc ^= kCrcPoly;
    }
    return crc;
}

std::uint16_t crc16_ccitt_false(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
    for (std::uint8_t b : bytes) crc = crc16_update(crc, b);
    return crc;
}

std::string command_name(std::uint8_t code) {
    switch (code) {
        case DECAS_CARD_CMD_NOP: return "NOP";
        case DECAS_CARD_CMD_READ_STATUS: return "READ_STATUS";
        case DECAS_CARD_CMD_WRITE_CONFIG: return "WRITE_CONFIG";
        case DECAS_CARD_CMD_PUSH: return "PUSH";
        case DECAS_CARD_CMD_START: return "START";
        case DECAS_CARD_CMD_HOLD: return "HOLD";
        case DECAS_CARD_CMD_RESUME: return "RESUME";
        case DECAS_CARD_CMD_OVERRIDE: return "OVERRIDE";
        case DECAS_CARD_CMD_ABORT: return "ABORT";
        case DECAS_CARD_CMD_REARM: return "REARM";
        case DECAS_CARD_CMD_READ_INFO: return "READ_INFO";
        default: return "unknown command " + std::to_string(code);
    }
}

std::string status_name(std::uint8_t code) {
    switch (code) {
        case DECAS_CARD_STATUS_OK: return "OK";
        case DECAS_CARD_STATUS_CRC_ERROR: return "CRC_ERROR";
        case DECAS_CARD_STATUS_BAD_COMMAND: return "BAD_COMMAND";
        case DECAS_CARD_STATUS_QUEUE_FULL: return "QUEUE_FULL";
        case DECAS_CARD_STATUS_NOT_NOW: return "NOT_NOW";
        default: return "unknown status " + std::to_string(code);
    }
}

std::vector<std::uint8_t> encode_request(std::uint8_t cmd, std::uint8_t seq, std::span<const std::uint8_t> payload) {
    std::vector<std::uint8_t> out;
    put_header_and_payload(out, cmd, seq, payload, "encode_request");
    return out;
}

std::vector<std::uint8_t> encode_reply(std::uint8_t status, std::uint8_t seq, std::span<const std::uint8_t> payload) {
    std::vector<std::uint8_t> out;
    put_header_and_payload(out, status, seq, payload, "encode_reply");
    return out;
}

Reply decode_reply(std::span<const std::uint8_t> miso, std::size_t request_bytes) {
    const std::size_t begin = request_bytes + kTurnaroundBytes;
    if (miso.size() < begin + kHeaderBytes + kCrcBytes) {
        throw LinkError("reply: the transaction has " + std::to_string(miso.size()) + " bytes; a reply after a " +
                        std::to_string(request_bytes) + "-byte request needs at least " +
                        std::to_string(begin + kHeaderBytes + kCrcBytes));
    }
    const std::span<const std::uint8_t> reply = miso.subspan(begin);
    const std::size_t length = (std::size_t{reply[2]} << 8) | reply[3];
    if (reply.size() < kHeaderBytes + length + kCrcBytes) {
        throw LinkError("reply: RLEN is " + std::to_string(length) + " but only " +
                        std::to_string(reply.size() - kHeaderBytes - kCrcBytes) + " payload bytes were clocked");
    }
    const std::uint16_t computed = crc16_ccitt_false(reply.first(kHeaderBytes + length));
    const std::uint16_t received =
        static_cast<std::uint16_t>((reply[kHeaderBytes + length] << 8) | reply[kHeaderBytes + length + 1]);
    if (computed != received) {
        throw LinkError("reply: CRC " + hex16(received) + " received, " + hex16(computed) + " computed (status " +
                        std::to_string(reply[0]) + ", RLEN " + std::to_string(length) + ")");
    }
    Reply out;
    out.status = reply[0];
    out.seq = reply[1];
    out.payload.assign(reply.begin() + kHeaderBytes, reply.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes + length));
    return out;
}

}  // namespace decas::card
