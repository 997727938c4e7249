// test_spi_link_model.cpp -- the host link in the model (docs/card.md, "Host link"): the frame
// CRC and codec (decas/card/frame.hpp), and decas::card::SpiLink driven at its pins by a
// mode-0 SPI master, with a fake command unit answering the reply port.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "decas/card/frame.hpp"
#include "decas/card/spi_link.hpp"
#include "spi_master.hpp"

namespace decas::card {
namespace {

using test::FakeCommandUnit;
using test::SpiMaster;

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

TEST(CardFrame, CrcHasTheCheckValueOfCcittFalse) {
    EXPECT_EQ(kCrcPoly, 0x1021);
    EXPECT_EQ(kCrcInit, 0xFFFF);
    EXPECT_EQ(crc16_ccitt_false(bytes_of("123456789")), 0x29B1);
    EXPECT_EQ(crc16_ccitt_false(std::vector<std::uint8_t>{}), 0xFFFF);
}

TEST(CardFrame, CodesAreTheOnesOfTheFrameFormat) {
    EXPECT_EQ(static_cast<int>(Status::Ok), 0);
    EXPECT_EQ(static_cast<int>(Status::CrcError), 1);
    EXPECT_EQ(static_cast<int>(Status::BadCommand), 2);
    EXPECT_EQ(static_cast<int>(Status::QueueFull), 3);
    EXPECT_EQ(static_cast<int>(Status::NotNow), 4);
    EXPECT_EQ(static_cast<int>(Command::Nop), 0x00);
    EXPECT_EQ(static_cast<int>(Command::ReadStatus), 0x01);
    EXPECT_EQ(static_cast<int>(Command::Push), 0x03);
    EXPECT_EQ(static_cast<int>(Command::Rearm), 0x09);
    EXPECT_EQ(command_name(0x07), "OVERRIDE");
    EXPECT_EQ(command_name(0x42), "unknown command 66");
    EXPECT_EQ(status_name(3), "QUEUE_FULL");
}

TEST(CardFrame, RequestLayoutIsHeaderPayloadCrc) {
    const std::vector<std::uint8_t> payload = {0xDE, 0xAD, 0xBE};
    const std::vector<std::uint8_t> frame = encode_request(Command::Push, 0x5A, payload);
    ASSERT_EQ(frame.size(), 4U + 3U + 2U);
    EXPECT_EQ(frame[0], 0x03);
    EXPECT_EQ(frame[1], 0x5A);
    EXPECT_EQ(frame[2], 0x00);
    EXPECT_EQ(frame[3], 0x03);
    EXPECT_TRUE(std::equal(payload.begin(), payload.end(), frame.begin() + 4));
    const std::uint16_t crc = crc16_ccitt_false(std::span(frame).first(7));
    EXPECT_EQ(frame[7], crc >> 8);
    EXPECT_EQ(frame[8], crc & 0xFF);
    // big-endian length
    const std::vector<std::uint8_t> long_payload(300, 7);
    const std::vector<std::uint8_t> long_frame = encode_request(Command::WriteConfig, 1, long_payload);
    EXPECT_EQ(long_frame[2], 0x01);
    EXPECT_EQ(long_frame[3], 0x2C);
    EXPECT_THROW(encode_request(Command::Push, 0, std::vector<std::uint8_t>(65536)), std::invalid_argument);
}

// The MISO bytes of a transaction whose request had `request_bytes` bytes and whose reply is `reply`.
std::vector<std::uint8_t> miso_of(std::size_t request_bytes, const std::vector<std::uint8_t>& reply) {
    std::vector<std::uint8_t> miso(request_bytes + kTurnaroundBytes + reply.size(), 0);
    std::copy(reply.begin(), reply.end(), miso.begin() + static_cast<std::ptrdiff_t>(request_bytes + kTurnaroundBytes));
    return miso;
}

TEST(CardFrame, ReplyRoundTrip) {
    for (std::size_t length : {0U, 1U, 17U, 1000U}) {
        std::vector<std::uint8_t> payload(length);
        for (std::size_t i = 0; i < length; ++i) payload[i] = static_cast<std::uint8_t>(i * 37 + 5);
        const std::vector<std::uint8_t> reply = encode_reply(DECAS_CARD_STATUS_NOT_NOW, 0x81, payload);
        std::vector<std::uint8_t> miso = miso_of(9, reply);
        miso.push_back(0);  // bytes clocked after the reply do not matter
        const Reply decoded = decode_reply(miso, 9);
        EXPECT_EQ(decoded.status, DECAS_CARD_STATUS_NOT_NOW);
        EXPECT_EQ(decoded.seq, 0x81);
        EXPECT_EQ(decoded.payload, payload);
    }
}

TEST(CardFrame, DecodeNamesWhatIsWrong) {
    const std::vector<std::uint8_t> reply = encode_reply(0, 3, std::vector<std::uint8_t>{1, 2, 3});
    const std::vector<std::uint8_t> miso = miso_of(6, reply);
    auto message = [](auto&& call) {
        try {
            call();
        } catch (const LinkError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message([&] { decode_reply(std::span(miso).first(10), 6); }).find("needs at least 13"), std::string::npos);
    EXPECT_NE(message([&] { decode_reply(std::span(miso).first(miso.size() - 1), 6); }).find("RLEN is 3"),
              std::string::npos);
    std::vector<std::uint8_t> corrupt = miso;
    corrupt.back() ^= 0x10;
    EXPECT_NE(message([&] { decode_reply(corrupt, 6); }).find("CRC"), std::string::npos);
    // the card's silence (an oversize request) is no reply
    EXPECT_NE(message([&] { decode_reply(std::vector<std::uint8_t>(20, 0), 6); }).find("CRC"), std::string::npos);
}

TEST(CardFrame, EverySingleBitFlipIsDetected) {
    for (std::size_t length : {0U, 3U, 64U}) {
        std::vector<std::uint8_t> payload(length);
        for (std::size_t i = 0; i < length; ++i) payload[i] = static_cast<std::uint8_t>(i * 91 + 13);
        const std::vector<std::uint8_t> frame = encode_request(Command::Push, 0x10, payload);
        const std::vector<std::uint8_t> reply = encode_reply(0, 0x10, payload);
        for (std::size_t bit = 0; bit < 8 * frame.size(); ++bit) {
            std::vector<std::uint8_t> flipped = frame;
            flipped[bit / 8] ^= static_cast<std::uint8_t>(0x80U >> (bit % 8));
            const std::size_t body = flipped.size() - kCrcBytes;
            const std::uint16_t field = static_cast<std::uint16_t>((flipped[body] << 8) | flipped[body + 1]);
            EXPECT_NE(crc16_ccitt_false(std::span(flipped).first(body)), field) << "request bit " << bit;
        }
        for (std::size_t bit = 0; bit < 8 * reply.size(); ++bit) {
            std::vector<std::uint8_t> flipped = reply;
            flipped[bit / 8] ^= static_cast<std::uint8_t>(0x80U >> (bit % 8));
            // a flip in RLEN may make the reply look longer than the bytes clocked: also an error
            EXPECT_THROW(decode_reply(miso_of(6, flipped), 6), LinkError) << "reply bit " << bit;
        }
    }
}

// One transaction through the model link, the fake unit answering.
struct Exchange {
    std::vector<std::uint8_t> miso;
    std::vector<LinkOutputs> trace;  // the outputs every clock
};
Exchange run(SpiLink& link, FakeCommandUnit& unit, SpiMaster& master) {
    Exchange ex;
    while (!master.done()) {
        LinkInput in;
        const test::SpiPins pins = master.pins();
        in.sclk = pins.sclk;
        in.cs_n = pins.cs_n;
        in.mosi = pins.mosi;
        unit.answer(in);
        const LinkOutputs out = link.outputs();
        ex.trace.push_back(out);
        link.clock(in);
        unit.clock(out);
        master.clock(out.miso);
    }
    for (int i = 0; i < 4; ++i) {  // let the last pulses out
        LinkInput in;
        unit.answer(in);
        const LinkOutputs out = link.outputs();
        ex.trace.push_back(out);
        link.clock(in);
        unit.clock(out);
    }
    ex.miso = master.miso_bytes();
    return ex;
}

int count(const Exchange& ex, bool LinkOutputs::*flag) {
    return static_cast<int>(std::count_if(ex.trace.begin(), ex.trace.end(), [&](const LinkOutputs& o) { return o.*flag; }));
}

TEST(CardSpiLinkModel, GoodFramesDeliverTheirBytesAndTheReplyReadsBack) {
    SpiLink link(16);
    FakeCommandUnit unit;
    int frames = 0;
    for (int divider : {4, 5, 8}) {
        for (std::size_t length : {0U, 1U, 7U, 16U}) {
            std::vector<std::uint8_t> payload(length), reply_payload(length + 3);
            for (std::size_t i = 0; i < length; ++i) payload[i] = static_cast<std::uint8_t>(i * 29 + divider);
            for (std::size_t i = 0; i < reply_payload.size(); ++i) reply_payload[i] = static_cast<std::uint8_t>(0xF0 - i);
            const std::uint8_t seq = static_cast<std::uint8_t>(frames * 11);
            const std::vector<std::uint8_t> request = encode_request(Command::WriteConfig, seq, payload);
            // the reply is presented at the last moment (see docs/card.md)
            unit.set_reply(DECAS_CARD_STATUS_QUEUE_FULL, reply_payload, 8 * divider - 2);
            SpiMaster master(request, divider, transaction_bytes(request.size(), reply_payload.size()) + 1);
            const Exchange ex = run(link, unit, master);
            ++frames;
            SCOPED_TRACE("divider " + std::to_string(divider) + ", length " + std::to_string(length));
            EXPECT_EQ(count(ex, &LinkOutputs::rx_header), 1);
            EXPECT_EQ(count(ex, &LinkOutputs::rx_good), 1);
            EXPECT_EQ(count(ex, &LinkOutputs::rx_crc_error) + count(ex, &LinkOutputs::rx_abort), 0);
            ASSERT_EQ(unit.received().size(), static_cast<std::size_t>(frames));
            EXPECT_EQ(unit.received().back(),
                      (FakeCommandUnit::Request{static_cast<std::uint8_t>(Command::WriteConfig), seq, payload}));
            EXPECT_EQ(unit.order_errors(), 0);
            const Reply reply = decode_reply(ex.miso, request.size());
            EXPECT_EQ(reply.status, DECAS_CARD_STATUS_QUEUE_FULL);
            EXPECT_EQ(reply.seq, seq);
            EXPECT_EQ(reply.payload, reply_payload);
            // MISO is 0 during the request and turnaround and after the reply
            const std::size_t reply_end = transaction_bytes(request.size(), reply_payload.size());
            for (std::size_t i = 0; i < ex.miso.size(); ++i) {
                if (i < request.size() + kTurnaroundBytes || i >= reply_end) {
                    EXPECT_EQ(ex.miso[i], 0) << "MISO byte " << i;
                }
            }
            EXPECT_EQ(link.outputs().frames_good, frames);
        }
    }
    EXPECT_EQ(link.outputs().crc_errors, 0);
    EXPECT_EQ(link.outputs().frame_errors, 0);
}

TEST(CardSpiLinkModel, ACorruptedFrameGetsTheCrcErrorReply) {
    SpiLink link(16);
    FakeCommandUnit unit;
    const std::vector<std::uint8_t> payload = {1, 2, 3, 4, 5};
    const std::vector<std::uint8_t> good = encode_request(Command::Push, 9, payload);
    int flips = 0;
    for (std::size_t bit = 0; bit < 8 * good.size(); bit += 3) {
        if (bit >= 16 && bit < 32) continue;  // a flip in LEN changes the frame's length (see the lockstep)
        std::vector<std::uint8_t> request = good;
        request[bit / 8] ^= static_cast<std::uint8_t>(0x80U >> (bit % 8));
        unit.set_reply(DECAS_CARD_STATUS_OK, {0x11, 0x22}, 0);
        SpiMaster master(request, 6, transaction_bytes(request.size(), 0));
        const Exchange ex = run(link, unit, master);
        ++flips;
        SCOPED_TRACE("bit " + std::to_string(bit));
        EXPECT_EQ(count(ex, &LinkOutputs::rx_crc_error), 1);
        EXPECT_EQ(count(ex, &LinkOutputs::rx_good), 0);
        const Reply reply = decode_reply(ex.miso, request.size());
        EXPECT_EQ(reply.status, DECAS_CARD_STATUS_CRC_ERROR);
        EXPECT_EQ(reply.seq, request[1]);  // the SEQ as received
        EXPECT_TRUE(reply.payload.empty());
    }
    EXPECT_EQ(link.outputs().crc_errors, flips);
    EXPECT_EQ(link.outputs().frames_good, 0);
    EXPECT_TRUE(unit.received().empty());
}

TEST(CardSpiLinkModel, ATruncatedFrameAborts) {
    SpiLink link(16);
    FakeCommandUnit unit;
    const std::vector<std::uint8_t> request = encode_request(Command::Push, 4, std::vector<std::uint8_t>{9, 8, 7});
    int aborts = 0;
    for (std::size_t bits : {0U, 3U, 8U, 20U, 32U, 45U, 8U * 9U - 1U}) {
        SpiMaster master(request, bits, 4, 3, 3);
        const Exchange ex = run(link, unit, master);
        ++aborts;
        SCOPED_TRACE("bits " + std::to_string(bits));
        EXPECT_EQ(count(ex, &LinkOutputs::rx_abort), 1);
        EXPECT_EQ(count(ex, &LinkOutputs::rx_good) + count(ex, &LinkOutputs::rx_crc_error), 0);
        EXPECT_EQ(link.outputs().frame_errors, aborts);
    }
    EXPECT_TRUE(unit.received().empty());
    // a whole frame after them is good; CS rising during its reply is no error
    unit.set_reply(DECAS_CARD_STATUS_OK, {1, 2, 3, 4}, 5);
    SpiMaster master(request, 4, request.size() + 4);
    const Exchange ex = run(link, unit, master);
    EXPECT_EQ(count(ex, &LinkOutputs::rx_good), 1);
    EXPECT_EQ(count(ex, &LinkOutputs::rx_abort), 0);
    EXPECT_EQ(link.outputs().frame_errors, aborts);
    EXPECT_EQ(ex.miso[request.size() + 1], DECAS_CARD_STATUS_OK);
    EXPECT_EQ(ex.miso[request.size() + 2], 4);  // SEQ
}

TEST(CardSpiLinkModel, ATooLongLengthIsCountedAndNotAnswered) {
    SpiLink link(16);
    FakeCommandUnit unit;
    const std::vector<std::uint8_t> request = encode_request(Command::Push, 1, std::vector<std::uint8_t>(17, 0x55));
    unit.set_reply(DECAS_CARD_STATUS_OK, {}, 0);
    SpiMaster master(request, 5, transaction_bytes(request.size(), 0));
    const Exchange ex = run(link, unit, master);
    EXPECT_EQ(count(ex, &LinkOutputs::rx_header), 0);
    EXPECT_EQ(count(ex, &LinkOutputs::rx_good) + count(ex, &LinkOutputs::rx_crc_error) + count(ex, &LinkOutputs::rx_abort), 0);
    EXPECT_EQ(link.outputs().frame_errors, 1);
    EXPECT_TRUE(std::all_of(ex.miso.begin(), ex.miso.end(), [](std::uint8_t b) { return b == 0; }));
    EXPECT_THROW(decode_reply(ex.miso, request.size()), LinkError);
    // the largest length is taken
    const std::vector<std::uint8_t> largest = encode_request(Command::Push, 2, std::vector<std::uint8_t>(16, 0xAA));
    SpiMaster again(largest, 5, transaction_bytes(largest.size(), 0));
    const Exchange ok = run(link, unit, again);
    EXPECT_EQ(count(ok, &LinkOutputs::rx_good), 1);
    EXPECT_EQ(decode_reply(ok.miso, largest.size()).status, DECAS_CARD_STATUS_OK);
}

TEST(CardSpiLinkModel, ErrorCountersSaturateAndTheGoodCountWraps) {
    SpiLink link(4);
    FakeCommandUnit unit;
    unit.set_reply(DECAS_CARD_STATUS_OK, {}, 0);
    const std::vector<std::uint8_t> good = encode_request(Command::Nop, 0, std::vector<std::uint8_t>{});
    std::vector<std::uint8_t> bad = good;
    bad.back() ^= 1;
    // CS rising in the turnaround byte ends the transaction without an error
    for (int i = 0; i < 65536; ++i) {
        SpiMaster cut(good, 0, 4, 1, 1);  // CS low without a clock: a frame error
        run(link, unit, cut);
        SpiMaster corrupt(bad, 4, bad.size(), 1);
        run(link, unit, corrupt);
        SpiMaster ok(good, 4, good.size(), 1);
        run(link, unit, ok);
        if (i == 65533) {
            EXPECT_EQ(link.outputs().frame_errors, 65534);
            EXPECT_EQ(link.outputs().crc_errors, 65534);
            EXPECT_EQ(link.outputs().frames_good, 65534);
        }
    }
    EXPECT_EQ(link.outputs().frame_errors, 65535);
    EXPECT_EQ(link.outputs().crc_errors, 65535);
    EXPECT_EQ(link.outputs().frames_good, 0);  // 65536 good frames
    EXPECT_EQ(unit.goods(), 65536);
}

TEST(CardSpiLinkModel, RejectsAnIllegalMaxPayload) {
    EXPECT_THROW(SpiLink(0), std::invalid_argument);
    EXPECT_THROW(SpiLink(65536), std::invalid_argument);
    EXPECT_NO_THROW(SpiLink(65535));
}

}  // namespace
}  // namespace decas::card
