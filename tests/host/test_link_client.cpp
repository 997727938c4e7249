// The host's link client (host/link_client.hpp): replies, sequence numbers, the retry rules
// (a corrupted request is sent again; a lost reply is retried only for commands safe to
// repeat) and the link figures, against a scripted card and against the card's link model
// (decas::card::SpiLink) at the SPI pins with bits flipped on MOSI.
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "decas/card/frame.hpp"
#include "decas/card/spi_link.hpp"
#include "decas/host/link_client.hpp"
#include "spi_master.hpp"

namespace decas::host {
namespace {

using card::Command;
using card::LinkError;
using card::Reply;
using card::Status;

struct Executed {
    std::uint8_t cmd = 0, seq = 0;
    std::vector<std::uint8_t> payload;
};

// A card in software: checks the request's CRC as the link does, runs it (records it) and
// answers, and answers a repeat of the last request it answered from its record as the card's
// command unit does (docs/card.md, "Repeats"); the counters make the next transactions go wrong
// in one way or another.
class ScriptedCard final : public Transport {
public:
    int corrupt_requests = 0;  // the request arrives with a bad CRC: CRC_ERROR, nothing runs
    int corrupt_seq = 0;       // the request's SEQ byte flips on the way: CRC_ERROR echoing that SEQ
    int corrupt_replies = 0;   // the command runs, a bit of its reply flips on the way back
    int wrong_seq = 0;         // the command runs, the reply carries another SEQ
    int silent = 0;            // MISO stays 0 (the command does not run)
    int silent_after_running = 0;  // the command runs, MISO stays 0 (a reply lost on the wire)
    std::uint8_t status = DECAS_CARD_STATUS_OK;
    std::size_t max_bytes = 4096;
    std::vector<Executed> executed;
    int repeats = 0;  // requests answered from the record, not run

    static bool once_only(std::uint8_t cmd) { return decas::card::once_only(cmd); }

    std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) override {
        std::vector<std::uint8_t> miso(mosi.size(), 0);
        if (silent > 0) {
            --silent;
            return miso;
        }
        const std::size_t len = (static_cast<std::size_t>(mosi[2]) << 8) | mosi[3];
        const std::size_t request_bytes = card::kHeaderBytes + len + card::kCrcBytes;
        const std::uint16_t crc = card::crc16_ccitt_false(mosi.subspan(0, card::kHeaderBytes + len));
        const bool crc_ok = mosi[request_bytes - 2] == (crc >> 8) && mosi[request_bytes - 1] == (crc & 0xFF);
        std::vector<std::uint8_t> reply;
        if (!crc_ok || corrupt_requests > 0 || corrupt_seq > 0) {
            std::uint8_t seq = mosi[1];
            if (corrupt_requests > 0) {
                --corrupt_requests;
            } else if (corrupt_seq > 0) {
                --corrupt_seq;
                seq ^= 0x04;
            }
            reply = card::encode_reply(DECAS_CARD_STATUS_CRC_ERROR, seq, {});
        } else {
            const bool repeat = last_ && once_only(mosi[0]) && last_->cmd == mosi[0] && last_->seq == mosi[1] &&
                                last_->payload.size() == len;
            if (repeat) {
                ++repeats;
            } else {
                executed.push_back({mosi[0], mosi[1], std::vector<std::uint8_t>(mosi.begin() + 4, mosi.begin() + 4 + len)});
                last_ = executed.back();
            }
            const std::size_t reply_payload = mosi.size() - card::transaction_bytes(request_bytes, 0);
            std::vector<std::uint8_t> payload(reply_payload);
            for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(0x30 + i);
            std::uint8_t seq = mosi[1];
            const bool corrupt = corrupt_replies > 0;
            if (corrupt) {
                --corrupt_replies;
            } else if (wrong_seq > 0) {
                --wrong_seq;
                seq = static_cast<std::uint8_t>(seq + 1);
            }
            reply = card::encode_reply(status, seq, payload);
            if (corrupt) reply[card::kHeaderBytes - 1] ^= 0x10;
            if (silent_after_running > 0) {
                --silent_after_running;
                return miso;
            }
        }
        std::copy(reply.begin(), reply.end(), miso.begin() + static_cast<std::ptrdiff_t>(request_bytes + card::kTurnaroundBytes));
        return miso;
    }
    std::size_t max_transaction_bytes() const override { return max_bytes; }

private:
    std::optional<Executed> last_;  // the last request answered after a good CRC
};

const std::vector<std::uint8_t> kEntry = {0x01, 0xDE, 0xAD, 0xBE, 0xEF};

TEST(LinkClient, AGoodExchangeReturnsTheReplyAndCountsItsBytes) {
    ScriptedCard card;
    LinkClient client(card);
    const Reply reply = client.exchange(Command::ReadStatus, {}, 3);
    EXPECT_EQ(reply.status, DECAS_CARD_STATUS_OK);
    EXPECT_EQ(reply.seq, 0);
    EXPECT_EQ(reply.payload, (std::vector<std::uint8_t>{0x30, 0x31, 0x32}));
    ASSERT_EQ(card.executed.size(), 1U);
    EXPECT_EQ(card.executed[0].cmd, DECAS_CARD_CMD_READ_STATUS);
    EXPECT_EQ(client.stats().frames, 1U);
    EXPECT_EQ(client.stats().bytes, card::transaction_bytes(6, 3));  // 6 request + 1 + 4 + 3 + 2
    EXPECT_EQ(client.stats().retries, 0U);
}

TEST(LinkClient, SequenceNumbersAdvanceAndWrap) {
    ScriptedCard card;
    LinkClient client(card);
    for (int i = 0; i < 300; ++i) client.exchange(Command::Nop, {});
    ASSERT_EQ(card.executed.size(), 300U);
    for (int i = 0; i < 300; ++i) EXPECT_EQ(card.executed[static_cast<std::size_t>(i)].seq, i % 256);
}

TEST(LinkClient, ACorruptedRequestIsSentAgainAndRunsOnce) {
    ScriptedCard card;
    card.corrupt_requests = 2;
    LinkClient client(card);
    const Reply reply = client.exchange(Command::Push, kEntry);
    EXPECT_EQ(reply.status, DECAS_CARD_STATUS_OK);
    ASSERT_EQ(card.executed.size(), 1U);
    EXPECT_EQ(card.executed[0].payload, kEntry);
    EXPECT_EQ(client.stats().retries, 2U);
    EXPECT_EQ(client.stats().crc_errors, 2U);
    EXPECT_EQ(client.stats().frames, 3U);
}

// The card echoes the SEQ it received; a CRC_ERROR reply to a request whose SEQ was hit says
// the request did not run all the same (found by the card lockstep's corrupted frames).
TEST(LinkClient, ACrcErrorReplyWithACorruptedSeqIsSentAgainEvenForAPush) {
    ScriptedCard card;
    card.corrupt_seq = 1;
    LinkClient client(card);
    const Reply reply = client.exchange(Command::Push, kEntry);
    EXPECT_EQ(reply.status, DECAS_CARD_STATUS_OK);
    ASSERT_EQ(card.executed.size(), 1U);
    EXPECT_EQ(client.stats().retries, 1U);
    EXPECT_EQ(client.stats().crc_errors, 1U);
}

TEST(LinkClient, ALostReplyOfAPushIsSentAgainWithItsSeqAndTheCardAnswersItFromItsRecord) {
    ScriptedCard card;
    card.corrupt_replies = 1;
    card.wrong_seq = 1;
    LinkClient client(card);
    const Reply reply = client.exchange(Command::Push, kEntry);
    EXPECT_EQ(reply.status, DECAS_CARD_STATUS_OK);
    EXPECT_EQ(card.executed.size(), 1U) << "the push ran twice";
    EXPECT_EQ(card.repeats, 2);
    EXPECT_EQ(client.stats().retries, 2U);
    EXPECT_EQ(client.stats().crc_errors, 1U);
    // the next push is a new request
    client.exchange(Command::Push, kEntry);
    EXPECT_EQ(card.executed.size(), 2U);
    EXPECT_EQ(card.executed[1].seq, 1);
}

TEST(LinkClient, ALostReplyOfACommandSafeToRepeatIsRetried) {
    ScriptedCard card;
    card.corrupt_replies = 2;
    card.wrong_seq = 1;
    LinkClient client(card);
    const Reply reply = client.exchange(Command::ReadStatus, {}, 4);
    EXPECT_EQ(reply.payload.size(), 4U);
    EXPECT_EQ(card.executed.size(), 4U);
    EXPECT_EQ(client.stats().retries, 3U);
    EXPECT_EQ(client.stats().crc_errors, 2U);
    // the reads, NOP and WRITE_CONFIG run again; the commands that move or change state do not
    for (Command c : {Command::Nop, Command::ReadStatus, Command::ReadInfo, Command::WriteConfig}) {
        EXPECT_TRUE(LinkClient::runs_again(c)) << decas::card::command_name(static_cast<std::uint8_t>(c));
    }
    for (Command c : {Command::Push, Command::Start, Command::Hold, Command::Resume, Command::Override, Command::Abort,
                      Command::Rearm}) {
        EXPECT_FALSE(LinkClient::runs_again(c)) << decas::card::command_name(static_cast<std::uint8_t>(c));
    }
}

TEST(LinkClient, ASilentCardIsAnErrorAfterTheLastAttempt) {
    ScriptedCard card;
    card.silent = 100;
    LinkClient client(card, 5);
    try {
        client.exchange(Command::Nop, {});
        FAIL() << "a silent card answered";
    } catch (const LinkError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("NOP: no good reply after 5 transactions"), std::string::npos) << what;
    }
    EXPECT_EQ(client.stats().frames, 5U);
    EXPECT_TRUE(card.executed.empty());
}

TEST(LinkClient, SilenceIsSentAgainAndAReplyLostWholeDoesNotRunThePushTwice) {
    ScriptedCard card;
    card.silent = 2;  // the frame not taken: the push runs at the third attempt
    LinkClient client(card);
    EXPECT_EQ(client.exchange(Command::Push, kEntry).status, DECAS_CARD_STATUS_OK);
    EXPECT_EQ(card.executed.size(), 1U);
    EXPECT_EQ(client.stats().retries, 2U);
    card.silent_after_running = 1;  // it runs, and its reply is lost whole
    EXPECT_EQ(client.exchange(Command::Push, kEntry).status, DECAS_CARD_STATUS_OK);
    EXPECT_EQ(card.executed.size(), 2U) << "a push whose whole reply was lost ran twice";
    EXPECT_EQ(card.repeats, 1);
}

TEST(LinkClient, QueueFullIsReturnedAndCounted) {
    ScriptedCard card;
    card.status = DECAS_CARD_STATUS_QUEUE_FULL;
    LinkClient client(card);
    EXPECT_EQ(client.exchange(Command::Push, kEntry).status, DECAS_CARD_STATUS_QUEUE_FULL);
    EXPECT_EQ(client.stats().refused_pushes, 1U);
}

TEST(LinkClient, ATransactionAboveWhatTheTransportTakesIsRefused) {
    ScriptedCard card;
    card.max_bytes = 64;
    LinkClient client(card);
    const std::vector<std::uint8_t> big(60, 0);
    EXPECT_THROW(client.exchange(Command::Push, big), std::invalid_argument);
    EXPECT_TRUE(card.executed.empty());
    EXPECT_THROW(LinkClient(card, 0), std::invalid_argument);
}

// The card's link model at the pins (SPI divider 4), a fake command unit answering OK with a
// reply of the length asked; the first `flips` transactions get one MOSI bit flipped inside
// the request, which the link must reject by its CRC.
class ModelLinkTransport final : public Transport {
public:
    explicit ModelLinkTransport(int flips) : link_(256), flips_(flips) {}
    std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) override {
        std::vector<std::uint8_t> bytes(mosi.begin(), mosi.end());
        const std::size_t len = (static_cast<std::size_t>(bytes[2]) << 8) | bytes[3];
        const std::size_t request_bytes = card::kHeaderBytes + len + card::kCrcBytes;
        if (flips_ > 0) {
            --flips_;
            const std::size_t bit = rng_() % (8 * request_bytes);
            bytes[bit / 8] ^= static_cast<std::uint8_t>(0x80U >> (bit % 8));
        }
        const std::size_t reply_payload = bytes.size() - card::transaction_bytes(request_bytes, 0);
        std::vector<std::uint8_t> payload(reply_payload);
        for (std::size_t i = 0; i < payload.size(); ++i) payload[i] = static_cast<std::uint8_t>(rng_());
        unit_.set_reply(DECAS_CARD_STATUS_OK, payload, 3);
        card::test::SpiMaster master(bytes, 4, bytes.size());
        while (!master.done()) {
            card::LinkInput in;
            const card::test::SpiPins pins = master.pins();
            in.sclk = pins.sclk;
            in.cs_n = pins.cs_n;
            in.mosi = pins.mosi;
            unit_.answer(in);
            const card::LinkOutputs out = link_.outputs();
            link_.clock(in);
            unit_.clock(out);
            master.clock(out.miso);
            clocks_ += 1;
        }
        std::vector<std::uint8_t> miso = master.miso_bytes();
        miso.resize(bytes.size(), 0);
        return miso;
    }
    std::size_t max_transaction_bytes() const override { return 4096; }
    const card::test::FakeCommandUnit& unit() const { return unit_; }
    const card::SpiLink& link() const { return link_; }
    std::uint64_t clocks() const { return clocks_; }

private:
    card::SpiLink link_;
    card::test::FakeCommandUnit unit_;
    int flips_;
    std::mt19937_64 rng_{5};
    std::uint64_t clocks_ = 0;
};

TEST(LinkClient, ThroughTheLinkModelCorruptedRequestsAreRetriedUntilTheyLand) {
    ModelLinkTransport transport(3);
    LinkClient client(transport);
    const Reply push = client.exchange(Command::Push, kEntry);
    EXPECT_EQ(push.status, DECAS_CARD_STATUS_OK);
    EXPECT_EQ(client.stats().retries, 3U);
    ASSERT_EQ(transport.unit().received().size(), 1U) << "the link delivered a corrupted request";
    EXPECT_EQ(transport.unit().received()[0].payload, kEntry);
    // Each flip was caught: by the CRC (a CRC_ERROR reply), or, in LEN, as a frame error
    // (silence: an oversize or cut frame).
    EXPECT_EQ(client.stats().crc_errors, static_cast<std::uint64_t>(transport.unit().crc_errors()));
    EXPECT_EQ(transport.unit().crc_errors() + transport.link().outputs().frame_errors, 3);
    const Reply status = client.exchange(Command::ReadStatus, {}, 20);
    EXPECT_EQ(status.payload.size(), 20U);
    EXPECT_EQ(transport.unit().received().size(), 2U);
    std::printf("through the link model: %llu frames, %llu bytes, %llu clocks, %llu retries\n",
                static_cast<unsigned long long>(client.stats().frames), static_cast<unsigned long long>(client.stats().bytes),
                static_cast<unsigned long long>(transport.clocks()), static_cast<unsigned long long>(client.stats().retries));
}

}  // namespace
}  // namespace decas::host
