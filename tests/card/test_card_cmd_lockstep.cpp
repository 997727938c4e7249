// test_card_cmd_lockstep.cpp -- rtl/decas_card_cmd.v, verilated, in lockstep with the model
// (decas::card::CommandUnit) at every clock, every output. Both are fed by the link model
// (decas::card::SpiLink, itself held equal to rtl/decas_spi_link.v by its own lockstep) driven
// at its pins by the SPI master, and the link reads its reply from the model. Random frames of
// every command (valid and invalid lengths, flags, addresses and values; good, with a bit
// flipped, truncated), random queue free space, idle and e-stop inputs (changing mid-frame too),
// random status fields. On a mismatch: the clock, the frame, the signal, expected and actual,
// and the VCD trace is kept. Prints "matched N clocks, M frames" and fails on zero.
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "Vdecas_card_cmd.h"
#include "card_link_cmd.hpp"
#include "decas/test/verilated_harness.hpp"

namespace decas::card {
namespace {

constexpr int kAxes = DECAS_CARD_CMD_AXES;
constexpr int kTimingBits = DECAS_CARD_CMD_TIMING_BITS;
constexpr int kDepthLog2 = DECAS_CARD_CMD_QUEUE_DEPTH_LOG2;
// What READ_INFO reports: the bench's parameters, the link's MAX_PAYLOAD 64
constexpr CardInfo kInfo{DECAS_CARD_CMD_DEGREE, kAxes, DECAS_CARD_CMD_M_MAX, DECAS_CARD_CMD_FRAC_BITS, kDepthLog2, kTimingBits,
                         DECAS_CARD_CMD_MAX_PAYLOAD};
static_assert(kInfo.max_payload == 64, "the bench's link is built with MAX_PAYLOAD 64");

class CmdBench {
public:
    explicit CmdBench(const std::string& trace_path) : harness_(trace_path, "cmd") {
        Vdecas_card_cmd& r = harness_.rtl();
        r.i_reset = 1;
        r.i_clk = 0;
        r.eval();
        harness_.edge();
        r.i_reset = 0;
    }
    // The inputs of this clock, the model's outputs before its edge: compare, then the edge.
    bool cycle(const CommandInput& in, const CommandOutputs& want, int frame) {
        Vdecas_card_cmd& r = harness_.rtl();
        r.i_rx_header = in.rx_header;
        r.i_rx_cmd = in.rx_cmd;
        r.i_rx_seq = in.rx_seq;
        r.i_rx_len = in.rx_len;
        r.i_rx_byte_valid = in.rx_byte_valid;
        r.i_rx_byte = in.rx_byte;
        r.i_rx_good = in.rx_good;
        r.i_rx_crc_error = in.rx_crc_error;
        r.i_rx_abort = in.rx_abort;
        r.i_tx_index = in.tx_index;
        r.i_queue_free = in.queue_free;
        r.i_queue_level = in.queue_level;
        r.i_idle = in.idle;
        r.i_estop_latched = in.estop_latched;
        r.i_state = in.state;
        r.i_crc_errors = in.crc_errors;
        r.i_frame_errors = in.frame_errors;
        r.i_tag = in.tag;
        r.i_override_effective = in.override_effective;
        for (int a = 0; a < kAxes; ++a) r.i_positions[a] = in.positions.at(static_cast<std::size_t>(a));
        r.eval();
        const decas::test::Where c{clocks_, frame};
        const auto compare = [&](const char* signal, std::uint64_t expected, std::uint64_t actual) {
            return harness_.compare(c, signal, expected, actual);
        };
        std::uint64_t step_len = 0, step_space = 0, dir_setup = 0, dir_hold = 0, step_invert = 0, dir_invert = 0;
        for (int a = kAxes - 1; a >= 0; --a) {
            const auto i = static_cast<std::size_t>(a);
            step_len = step_len << kTimingBits | want.step_len[i];
            step_space = step_space << kTimingBits | want.step_space[i];
            dir_setup = dir_setup << kTimingBits | want.dir_setup[i];
            dir_hold = dir_hold << kTimingBits | want.dir_hold[i];
            step_invert = step_invert << 1 | (want.step_invert[i] ? 1U : 0U);
            dir_invert = dir_invert << 1 | (want.dir_invert[i] ? 1U : 0U);
        }
        const bool ok = compare("o_tx_status", want.tx_status, r.o_tx_status) && compare("o_tx_len", want.tx_len, r.o_tx_len) &&
                        compare("o_tx_byte", want.tx_byte, r.o_tx_byte) && compare("o_wr_valid", want.wr_valid, r.o_wr_valid) &&
                        compare("o_wr_word", want.wr_word, r.o_wr_word) && compare("o_wr_port", want.wr_port, r.o_wr_port) &&
                        compare("o_wr_last", want.wr_last, r.o_wr_last) && compare("o_commit", want.commit, r.o_commit) &&
                        compare("o_discard", want.discard, r.o_discard) &&
                        compare("o_refused_pushes", want.refused_pushes, r.o_refused_pushes) &&
                        compare("o_start", want.start, r.o_start) && compare("o_hold", want.hold, r.o_hold) &&
                        compare("o_resume", want.resume, r.o_resume) && compare("o_abort", want.abort, r.o_abort) &&
                        compare("o_rearm", want.rearm, r.o_rearm) && compare("o_step_len", step_len, r.o_step_len) &&
                        compare("o_step_space", step_space, r.o_step_space) &&
                        compare("o_dir_setup", dir_setup, r.o_dir_setup) && compare("o_dir_hold", dir_hold, r.o_dir_hold) &&
                        compare("o_step_invert", step_invert, r.o_step_invert) &&
                        compare("o_dir_invert", dir_invert, r.o_dir_invert) &&
                        compare("o_override", want.override_percent, r.o_override);
        harness_.edge();
        ++clocks_;
        return ok;
    }
    std::uint64_t clocks() const { return clocks_; }

private:
    decas::test::VerilatedHarness<Vdecas_card_cmd> harness_;
    std::uint64_t clocks_ = 0;
};

// A random request payload for `cmd`: usually well formed, sometimes not.
std::vector<std::uint8_t> random_payload(std::mt19937_64& rng, std::uint8_t cmd) {
    std::vector<std::uint8_t> payload;
    const bool malformed = rng() % 6 == 0;
    if (cmd == static_cast<std::uint8_t>(Command::Push)) {
        const std::size_t entries = rng() % 8;
        for (std::size_t e = 0; e < entries; ++e) {
            std::uint8_t flags = static_cast<std::uint8_t>(rng() % 4);
            if (rng() % 20 == 0) flags = static_cast<std::uint8_t>(flags | (4U << (rng() % 6)));  // a reserved bit
            payload.push_back(flags);
            for (int b = 0; b < 4; ++b) payload.push_back(static_cast<std::uint8_t>(rng()));
        }
        if (malformed) payload.resize(rng() % (payload.size() + 5));
    } else if (cmd == static_cast<std::uint8_t>(Command::WriteConfig)) {
        const int kind = static_cast<int>(rng() % 4);
        std::uint8_t address = kRegOverride;
        if (kind < 3) address = config_address(static_cast<int>(rng() % (kAxes + 1)), static_cast<ConfigField>(rng() % 6));
        std::uint32_t value = static_cast<std::uint32_t>(rng() % 210);
        if (rng() % 5 == 0) value = static_cast<std::uint32_t>(rng());
        if (rng() % 10 == 0) address = static_cast<std::uint8_t>(rng());
        payload = test::config_payload(address, value);
        if (malformed) payload.resize(rng() % 8);
    } else if (cmd == static_cast<std::uint8_t>(Command::Override)) {
        payload.push_back(static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : rng() % 202));
        if (malformed) payload.resize(rng() % 3);
    } else if (malformed) {
        payload.resize(1 + rng() % 3);
    }
    return payload;
}

TEST(CardCommandUnit, MatchesTheModelEveryClock) {
    std::mt19937_64 rng(88);
    std::uint64_t clocks = 0;
    int frames = 0, corrupted = 0, truncated = 0, commits = 0, discards = 0, pulses = 0, oks = 0;
    int bad_commands = 0, queue_full = 0, not_now = 0, resent = 0;
    for (int trial = 0; trial < 4; ++trial) {
        CmdBench bench("card_cmd_trial" + std::to_string(trial) + ".vcd");
        test::LinkAndUnit card(kInfo);
        card.card.positions.assign(kAxes, 0);
        std::vector<std::uint8_t> last_request;
        bool ok = true;
        card.on_clock = [&](const CommandInput& in, const CommandOutputs& want) {
            if (ok) ok = bench.cycle(in, want, frames);
        };
        card.perturb = [&](CommandInput& in) {
            if (rng() % 2000 == 0) in.estop_latched = !in.estop_latched;
            if (rng() % 300 == 0) in.idle = !in.idle;
            if (rng() % 500 == 0) in.queue_free = static_cast<std::uint32_t>(rng() % ((2U << kDepthLog2) - 1));
            if (rng() % 20 == 0) in.positions[rng() % kAxes] = static_cast<std::uint32_t>(rng());
        };
        for (int f = 0; f < 300 && ok; ++f, ++frames) {
            CommandInput& c = card.card;
            c.queue_free = static_cast<std::uint32_t>(rng() % 2 == 0 ? 1U << kDepthLog2 : rng() % ((2U << kDepthLog2) - 1));
            c.queue_level = static_cast<std::uint32_t>(rng() % ((2U << kDepthLog2) - 1));
            c.idle = rng() % 4 != 0;
            c.estop_latched = rng() % 12 == 0;
            c.state = static_cast<std::uint8_t>(rng());
            c.tag = static_cast<std::uint16_t>(rng());
            c.override_effective = static_cast<std::uint8_t>(rng());
            std::uint8_t cmd = static_cast<std::uint8_t>(rng() % 16 == 0 ? rng() : rng() % 11);
            if (rng() % 3 == 0) cmd = static_cast<std::uint8_t>(Command::Push);
            const std::vector<std::uint8_t> payload = random_payload(rng, cmd);
            std::vector<std::uint8_t> request = encode_request(cmd, static_cast<std::uint8_t>(f), payload);
            if (!last_request.empty() && rng() % 6 == 0) {  // the last request again, as a host resends it
                request = last_request;
                cmd = request[0];
                ++resent;
            }
            last_request = request;
            const std::size_t reply_len = status_reply_bytes(kAxes);
            std::size_t bits = 0;
            const int kind = static_cast<int>(rng() % 8);
            if (kind == 0) {  // a bit flipped anywhere
                const std::size_t bit = rng() % (8 * request.size());
                request[bit / 8] ^= static_cast<std::uint8_t>(0x80U >> (bit % 8));
                ++corrupted;
            } else if (kind == 1) {  // truncated
                bits = 1 + rng() % (8 * request.size() - 1);
                ++truncated;
            }
            const int good_before = card.commits;
            const int discards_before = card.discards;
            const int pulses_before = card.pulses;
            const std::vector<std::uint8_t> miso = card.transact(request, reply_len, 4 + static_cast<int>(rng() % 3), bits, 8);
            ASSERT_TRUE(ok) << "trial " << trial << ", frame " << f << " (cmd " << int{cmd} << ", kind " << kind << ")";
            if (kind > 1) {
                const Reply reply = decode_reply(miso, request.size());
                if (reply.status == static_cast<std::uint8_t>(Status::Ok)) ++oks;
                if (reply.status == static_cast<std::uint8_t>(Status::BadCommand)) ++bad_commands;
                if (reply.status == static_cast<std::uint8_t>(Status::QueueFull)) ++queue_full;
                if (reply.status == static_cast<std::uint8_t>(Status::NotNow)) ++not_now;
            }
            commits += card.commits - good_before;
            discards += card.discards - discards_before;
            pulses += card.pulses - pulses_before;
        }
        clocks += bench.clocks();
    }
    std::printf("matched %llu clocks, %d frames (%d corrupted, %d truncated, %d sent again; answered %d OK, %d BAD_COMMAND, "
                "%d QUEUE_FULL, %d NOT_NOW; %d commits, %d discards, %d command pulses)\n",
                static_cast<unsigned long long>(clocks), frames, corrupted, truncated, resent, oks, bad_commands, queue_full,
                not_now, commits, discards, pulses);
    EXPECT_GT(clocks, 0U);
    EXPECT_GT(frames, 0);
    EXPECT_GT(commits, 0);
    EXPECT_GT(discards, 0);
    EXPECT_GT(pulses, 0);
    EXPECT_GT(bad_commands, 0);
    EXPECT_GT(queue_full, 0);
    EXPECT_GT(not_now, 0);
    EXPECT_GT(resent, 0);
}

}  // namespace
}  // namespace decas::card
