// link_client.cpp -- LinkClient: requests, replies, retries (link_client.hpp).
#include "decas/host/link_client.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace decas::host {

using card::Command;
using card::LinkError;
using card::Status;

LinkClient::LinkClient(Transport& transport, int max_attempts) : transport_(transport), max_attempts_(max_attempts) {
    if (max_attempts < 1) throw std::invalid_argument("LinkClient: max_attempts must be at least 1");
}

bool LinkClient::runs_again(Command command) { return !card::once_only(command); }

card::Reply LinkClient::exchange(Command command, std::span<const std::uint8_t> payload, std::size_t reply_payload) {
    const std::string name = card::command_name(static_cast<std::uint8_t>(command));
    std::string problem;
    // one SEQ for every attempt: the card knows a request sent again (docs/card.md, "Repeats")
    const std::uint8_t seq = next_seq_++;
    for (int attempt = 0; attempt < max_attempts_; ++attempt) {
        if (attempt > 0) ++stats_.retries;
        std::vector<std::uint8_t> mosi = card::encode_request(command, seq, payload);
        const std::size_t request_bytes = mosi.size();
        mosi.resize(card::transaction_bytes(request_bytes, reply_payload), 0);
        if (mosi.size() > transport_.max_transaction_bytes()) {
            throw std::invalid_argument(name + ": a transaction of " + std::to_string(mosi.size()) + " bytes is above the " +
                                        std::to_string(transport_.max_transaction_bytes()) + " the transport takes");
        }
        const std::vector<std::uint8_t> miso = transport_.transfer(mosi);
        ++stats_.frames;
        stats_.bytes += mosi.size();
        // Silence (MISO 0 after the request): the link took no frame (a corrupted LEN, or a cut
        // transaction), or the reply was lost whole; either way the request may be sent again.
        bool silent = true;
        for (std::size_t i = request_bytes; i < miso.size(); ++i) silent = silent && miso[i] == 0;
        if (silent) {
            problem = "the card did not answer";
            continue;
        }
        card::Reply reply;
        try {
            reply = card::decode_reply(miso, request_bytes);
        } catch (const LinkError& e) {
            ++stats_.crc_errors;
            problem = e.what();
            continue;  // it may have run: the card answers the repeat from its record
        }
        // CRC_ERROR first: the card rejected the request, which did not run. Its SEQ is the one the
        // card received, so a bit flipped in the request's SEQ byte shows here as another SEQ.
        if (reply.status == static_cast<std::uint8_t>(Status::CrcError)) {
            ++stats_.crc_errors;
            problem = "the card saw a CRC error in the request";
            continue;
        }
        if (reply.seq != seq) {
            problem = "the reply is for seq " + std::to_string(reply.seq) + ", not " + std::to_string(seq);
            continue;
        }
        if (command == Command::Push && reply.status == static_cast<std::uint8_t>(Status::QueueFull)) ++stats_.refused_pushes;
        return reply;
    }
    throw LinkError(name + ": no good reply after " + std::to_string(max_attempts_) + " transactions; last: " + problem);
}

}  // namespace decas::host
