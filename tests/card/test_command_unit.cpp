// test_command_unit.cpp -- the command unit's model (decas::card::CommandUnit, docs/card.md,
// "Command unit") behind the link model, driven at the pins by the SPI master: pushes
// committed, refused and discarded; config written only on good frames and only while idle;
// lengths and unknown commands; the e-stop rule; READ_STATUS's bytes.
#include <gtest/gtest.h>

#include "card_link_cmd.hpp"

namespace decas::card {
namespace {

using test::LinkAndUnit;
using test::QueueWrite;

constexpr int kAxes = 2;
constexpr int kTimingBits = 8;
constexpr int kDepthLog2 = 4;

std::uint8_t code(Command c) { return static_cast<std::uint8_t>(c); }
std::uint8_t code(Status s) { return static_cast<std::uint8_t>(s); }

LinkAndUnit make_card() {
    LinkAndUnit card(kAxes, kTimingBits, kDepthLog2);
    card.card.queue_free = 16;
    card.card.idle = true;
    return card;
}

TEST(CardCommandUnitModel, PushIsStagedAndCommittedOnAGoodFrame) {
    LinkAndUnit card = make_card();
    const std::vector<QueueWrite> entries = {{0x12345678, false, false}, {0x9ABCDEF0, false, true}, {0x0BADF00D, true, true}};
    const Reply reply = card.request(code(Command::Push), 7, test::push_payload(entries));
    EXPECT_EQ(reply.status, code(Status::Ok));
    EXPECT_EQ(reply.seq, 7);
    EXPECT_TRUE(reply.payload.empty());
    EXPECT_EQ(card.writes, entries);
    EXPECT_EQ(card.commits, 1);
    EXPECT_EQ(card.discards, 0);
    EXPECT_EQ(card.outputs().refused_pushes, 0);
}

TEST(CardCommandUnitModel, PushBiggerThanTheFreeSpaceIsRefusedAndCounted) {
    LinkAndUnit card = make_card();
    card.card.queue_free = 2;
    const std::vector<QueueWrite> entries(3, QueueWrite{0xFFFFFFFF, false, false});
    EXPECT_EQ(card.request(code(Command::Push), 1, test::push_payload(entries)).status, code(Status::QueueFull));
    EXPECT_TRUE(card.writes.empty());
    EXPECT_EQ(card.commits, 0);
    EXPECT_EQ(card.outputs().refused_pushes, 1);
    // exactly the free space fits
    const std::vector<QueueWrite> two(2, QueueWrite{1, false, false});
    EXPECT_EQ(card.request(code(Command::Push), 2, test::push_payload(two)).status, code(Status::Ok));
    EXPECT_EQ(card.writes.size(), 2U);
    EXPECT_EQ(card.commits, 1);
    EXPECT_EQ(card.outputs().refused_pushes, 1);
}

TEST(CardCommandUnitModel, CorruptedOrCutPushIsDiscarded) {
    LinkAndUnit card = make_card();
    const std::vector<QueueWrite> entries = {{0x11111111, false, false}, {0x22222222, false, true}};
    std::vector<std::uint8_t> request = encode_request(code(Command::Push), 3, test::push_payload(entries));
    request[kHeaderBytes + 3] ^= 0x10;  // a bit of the first word: the CRC no longer matches
    const std::vector<std::uint8_t> miso = card.transact(request, 0);
    EXPECT_EQ(decode_reply(miso, request.size()).status, code(Status::CrcError));
    EXPECT_EQ(card.link().outputs().crc_errors, 1);
    EXPECT_EQ(card.writes.size(), 2U);  // staged as they came ...
    EXPECT_EQ(card.commits, 0);
    EXPECT_EQ(card.discards, 1);        // ... and dropped
    // cut inside the CRC field: aborted, discarded too
    const std::vector<std::uint8_t> good = encode_request(code(Command::Push), 4, test::push_payload(entries));
    card.transact(good, 0, 4, 8 * good.size() - 3, 8);  // CS passes its synchronizer in the idle clocks
    EXPECT_EQ(card.commits, 0);
    EXPECT_EQ(card.discards, 2);
    // a reserved flag bit: BAD_COMMAND, discarded
    std::vector<std::uint8_t> payload = test::push_payload(entries);
    payload[kPushEntryBytes] |= 0x80;
    EXPECT_EQ(card.request(code(Command::Push), 5, payload).status, code(Status::BadCommand));
    EXPECT_EQ(card.commits, 0);
    EXPECT_EQ(card.discards, 3);
}

TEST(CardCommandUnitModel, ConfigIsWrittenOnGoodFramesOnlyAndTimingOnlyWhileIdle) {
    LinkAndUnit card = make_card();
    const std::uint8_t space1 = config_address(1, ConfigField::StepSpace);
    EXPECT_EQ(card.request(code(Command::WriteConfig), 1, test::config_payload(space1, 37)).status, code(Status::Ok));
    EXPECT_EQ(card.outputs().step_space[1], 37U);
    EXPECT_EQ(card.outputs().step_space[0], 0U);
    // a corrupted write changes nothing
    std::vector<std::uint8_t> request = encode_request(code(Command::WriteConfig), 2, test::config_payload(space1, 99));
    request.back() ^= 1;
    card.transact(request, 0);
    EXPECT_EQ(card.outputs().step_space[1], 37U);
    // not idle: NOT_NOW for the timing and polarity, the override is taken
    card.card.idle = false;
    EXPECT_EQ(card.request(code(Command::WriteConfig), 3, test::config_payload(space1, 5)).status, code(Status::NotNow));
    EXPECT_EQ(card.request(code(Command::WriteConfig), 4,
                           test::config_payload(config_address(0, ConfigField::Polarity), kPolarityDirInvert))
                  .status,
              code(Status::NotNow));
    EXPECT_EQ(card.outputs().step_space[1], 37U);
    EXPECT_FALSE(card.outputs().dir_invert[0]);
    EXPECT_EQ(card.request(code(Command::WriteConfig), 5, test::config_payload(kRegOverride, 150)).status, code(Status::Ok));
    EXPECT_EQ(card.outputs().override_percent, 150);
    EXPECT_EQ(card.request(code(Command::Override), 6, {42}).status, code(Status::Ok));
    EXPECT_EQ(card.outputs().override_percent, 42);
    // out of range values and addresses
    EXPECT_EQ(card.request(code(Command::Override), 7, {0}).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::Override), 8, {201}).status, code(Status::BadCommand));
    EXPECT_EQ(card.outputs().override_percent, 42);
    card.card.idle = true;
    EXPECT_EQ(card.request(code(Command::WriteConfig), 9, test::config_payload(space1, 1U << kTimingBits)).status,
              code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::WriteConfig), 10, test::config_payload(config_address(kAxes, ConfigField::StepLen), 1))
                  .status,
              code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::WriteConfig), 11, test::config_payload(config_address(0, ConfigField::Polarity), 4))
                  .status,
              code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::WriteConfig), 12,
                           test::config_payload(config_address(0, ConfigField::Polarity), kPolarityStepInvert | kPolarityDirInvert))
                  .status,
              code(Status::Ok));
    EXPECT_TRUE(card.outputs().step_invert[0]);
    EXPECT_TRUE(card.outputs().dir_invert[0]);
    EXPECT_EQ(card.outputs().step_space[1], 37U);
}

TEST(CardCommandUnitModel, BadLengthsAndUnknownCommandsAreBadCommand) {
    LinkAndUnit card = make_card();
    EXPECT_EQ(card.request(code(Command::Push), 1, {}).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::Push), 2, std::vector<std::uint8_t>(7, 0)).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::WriteConfig), 3, std::vector<std::uint8_t>(4, 0)).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::Start), 4, {0}).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::ReadStatus), 5, {0}).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(11, 6, {}).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(code(Command::ReadInfo), 6, {0}).status, code(Status::BadCommand));
    EXPECT_EQ(card.request(0xFF, 7, {}).status, code(Status::BadCommand));
    EXPECT_EQ(card.commits, 0);
    EXPECT_EQ(card.pulses, 0);
    EXPECT_EQ(card.request(code(Command::Nop), 8, {}).status, code(Status::Ok));
    EXPECT_EQ(card.request(code(Command::Start), 9, {}).status, code(Status::Ok));
    EXPECT_EQ(card.starts, 1);
    EXPECT_EQ(card.pulses, 1);
}

TEST(CardCommandUnitModel, WhileTheEstopIsLatchedOnlyStatusInfoNopAbortAndRearmAreDone) {
    LinkAndUnit card = make_card();
    card.card.estop_latched = true;
    for (Command c : {Command::Start, Command::Hold, Command::Resume})
        EXPECT_EQ(card.request(code(c), 1, {}).status, code(Status::NotNow)) << command_name(code(c));
    EXPECT_EQ(card.request(code(Command::Override), 2, {50}).status, code(Status::NotNow));
    EXPECT_EQ(card.request(code(Command::Push), 3, test::push_payload({{1, false, true}})).status, code(Status::NotNow));
    EXPECT_EQ(card.pulses, 0);
    EXPECT_EQ(card.commits, 0);
    EXPECT_EQ(card.discards, 1);
    EXPECT_EQ(card.request(code(Command::Abort), 4, {}).status, code(Status::Ok));
    EXPECT_EQ(card.request(code(Command::Rearm), 5, {}).status, code(Status::Ok));
    EXPECT_EQ(card.request(code(Command::Nop), 6, {}).status, code(Status::Ok));
    EXPECT_EQ(card.request(code(Command::ReadInfo), 7, {}, kInfoBytes).status, code(Status::Ok));
    EXPECT_EQ(card.pulses, 2);
}

TEST(CardCommandUnitModel, ARepeatedRequestIsAnsweredWithItsStatusAndDoesNotRunTwice) {
    LinkAndUnit card = make_card();
    const std::vector<std::uint8_t> push = test::push_payload({{7, false, true}});
    EXPECT_EQ(card.request(code(Command::Push), 1, push).status, code(Status::Ok));
    EXPECT_EQ(card.commits, 1);
    // the same SEQ, CMD and LEN again (a host that could not read the reply): OK, nothing staged
    const std::size_t writes = card.writes.size();
    EXPECT_EQ(card.request(code(Command::Push), 1, push).status, code(Status::Ok));
    EXPECT_EQ(card.commits, 1);
    EXPECT_EQ(card.writes.size(), writes);
    // a new SEQ runs
    EXPECT_EQ(card.request(code(Command::Push), 2, push).status, code(Status::Ok));
    EXPECT_EQ(card.commits, 2);
    // a START repeated pulses once; a repeat is answered even when the card would say NOT_NOW now
    EXPECT_EQ(card.request(code(Command::Start), 3, {}).status, code(Status::Ok));
    card.card.estop_latched = true;
    EXPECT_EQ(card.request(code(Command::Start), 3, {}).status, code(Status::Ok));
    EXPECT_EQ(card.starts, 1);
    EXPECT_EQ(card.request(code(Command::Start), 4, {}).status, code(Status::NotNow));
    card.card.estop_latched = false;
    // a refused push repeated is answered QUEUE_FULL again and counted once
    card.card.queue_free = 0;
    EXPECT_EQ(card.request(code(Command::Push), 5, push).status, code(Status::QueueFull));
    EXPECT_EQ(card.request(code(Command::Push), 5, push).status, code(Status::QueueFull));
    EXPECT_EQ(card.outputs().refused_pushes, 1U);
    // status reads are never repeats: each is a fresh snapshot
    card.card.queue_free = 16;
    card.card.tag = 11;
    EXPECT_EQ(card.request(code(Command::ReadStatus), 6, {}, status_reply_bytes(kAxes)).payload.at(12), 11);
    card.card.tag = 12;
    EXPECT_EQ(card.request(code(Command::ReadStatus), 6, {}, status_reply_bytes(kAxes)).payload.at(12), 12);
    // a request with a CRC error in between is not "the last answered": the repeat is still one
    EXPECT_EQ(card.request(code(Command::Hold), 7, {}).status, code(Status::Ok));
    std::vector<std::uint8_t> bad = encode_request(code(Command::Hold), 7, {});
    bad[2] ^= 1;  // LEN_HI: the link drops the frame at its header
    card.transact(bad, 0);
    EXPECT_EQ(card.request(code(Command::Hold), 7, {}).status, code(Status::Ok));
    EXPECT_EQ(card.pulses, 2);  // the START and the HOLD
}

TEST(CardCommandUnitModel, ReadInfoReportsTheParametersAndDecodesBack) {
    const CardInfo info{7, 2, 13, 8, 5, 12, 300};
    LinkAndUnit card(info);
    card.card.queue_free = 16;
    const Reply reply = card.request(code(Command::ReadInfo), 1, {}, kInfoBytes);
    ASSERT_EQ(reply.status, code(Status::Ok));
    const std::vector<std::uint8_t> want{'D', 'C', 'A', 'S', kInfoVersion, 7, 2, 13, 8, 5, 12, 300 >> 8, 300 & 0xFF};
    EXPECT_EQ(reply.payload, want);
    EXPECT_EQ(decode_info_reply(reply.payload), info);
    EXPECT_EQ(card.pulses, 0);
    // a READ_STATUS after it reads the status again, not the info
    EXPECT_EQ(card.request(code(Command::ReadStatus), 2, {}, status_reply_bytes(2)).payload.size(), status_reply_bytes(2));
    std::vector<std::uint8_t> bad = want;
    bad[0] = 'X';
    EXPECT_THROW(decode_info_reply(bad), std::invalid_argument);
    bad = want;
    bad[4] = kInfoVersion + 1;
    EXPECT_THROW(decode_info_reply(bad), std::invalid_argument);
    bad = want;
    bad.pop_back();
    EXPECT_THROW(decode_info_reply(bad), std::invalid_argument);
}

TEST(CardCommandUnitModel, ReadStatusBytesDecodeToTheInputs) {
    LinkAndUnit card = make_card();
    card.card.queue_free = 0;
    EXPECT_EQ(card.request(code(Command::Push), 1, test::push_payload({{1, false, true}})).status, code(Status::QueueFull));
    card.card.state = 0xA7;
    card.card.queue_level = 13;
    card.card.queue_free = 3;
    card.card.tag = 0xBEEF;
    card.card.positions = {0x80000001U, 0x00FF7F01U};
    std::vector<std::uint8_t> bad = encode_request(code(Command::Nop), 9, {});
    bad[1] ^= 4;
    card.transact(bad, 0);  // one CRC error for the link's counter
    const Reply reply = card.request(code(Command::ReadStatus), 2, {}, status_reply_bytes(kAxes));
    EXPECT_EQ(reply.status, code(Status::Ok));
    ASSERT_EQ(reply.payload.size(), status_reply_bytes(kAxes));
    const auto& p = reply.payload;
    auto u16 = [&p](std::size_t i) { return static_cast<unsigned>(p[i] << 8 | p[i + 1]); };
    auto u32 = [&p](std::size_t i) {
        return static_cast<std::uint32_t>(p[i]) << 24 | static_cast<std::uint32_t>(p[i + 1]) << 16 |
               static_cast<std::uint32_t>(p[i + 2]) << 8 | p[i + 3];
    };
    EXPECT_EQ(p[0], 0xA7);
    EXPECT_EQ(u16(1), 13U);
    EXPECT_EQ(u16(3), 3U);
    EXPECT_EQ(u16(5), 1U);  // crc errors
    EXPECT_EQ(u16(7), 0U);  // frame errors
    EXPECT_EQ(u16(9), 1U);  // refused pushes
    EXPECT_EQ(u16(11), 0xBEEFU);
    EXPECT_EQ(u32(kStatusHeadBytes), 0x80000001U);
    EXPECT_EQ(u32(kStatusHeadBytes + kStatusPositionBytes), 0x00FF7F01U);
}

TEST(CardCommandUnitModel, IllegalParametersAreRejected) {
    EXPECT_THROW(CommandUnit(0, 8, 4), std::invalid_argument);
    EXPECT_THROW(CommandUnit(DECAS_MAX_AXES + 1, 8, 4), std::invalid_argument);
    EXPECT_THROW(CommandUnit(1, 1, 4), std::invalid_argument);
    EXPECT_THROW(CommandUnit(1, 17, 4), std::invalid_argument);
    EXPECT_THROW(CommandUnit(1, 8, 1), std::invalid_argument);
    EXPECT_THROW(CommandUnit(1, 8, 15), std::invalid_argument);
}

}  // namespace
}  // namespace decas::card
