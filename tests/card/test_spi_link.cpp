// test_spi_link.cpp -- rtl/decas_spi_link.v, verilated, in lockstep with the model
// (decas::card::SpiLink) at every clock: MISO and every o_* output. Random transactions (good
// frames, frames with a bit flipped, truncated ones, LEN above MAX_PAYLOAD, CS rising during
// the reply), a random SCLK divider 4..9 per transaction, random gaps, random reply contents
// and a random moment (up to the deadline) at which the fake command unit presents its reply.
// Both get the same pins every clock. Good frames' replies must decode with a good CRC. On a
// mismatch: the clock, the frame, the signal, expected and actual, and the VCD trace is kept.
// Prints "matched N clocks, M frames" and fails on zero.
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "Vdecas_spi_link.h"
#include "decas/card/frame.hpp"
#include "decas/card/spi_link.hpp"
#include "spi_master.hpp"
#include "decas/test/verilated_harness.hpp"

namespace decas::card {
namespace {

constexpr int kMaxPayload = DECAS_SPI_LINK_MAX_PAYLOAD;

class LinkBench {
public:
    explicit LinkBench(const std::string& trace_name) : harness_(trace_name, "link"), model_(kMaxPayload) {
        Vdecas_spi_link& r = harness_.rtl();
        r.i_reset = 1;
        r.i_cs_n = 1;
        r.i_sclk = r.i_mosi = 0;
        r.i_tx_status = 0;
        r.i_tx_len = 0;
        r.i_tx_byte = 0;
        r.i_clk = 0;
        r.eval();
        harness_.edge();
        r.i_reset = 0;
    }

    // One clock with these inputs: compare every output, then the clock edge. Returns the
    // model's outputs before the edge (equal to the RTL's when it returns true in `ok`).
    LinkOutputs cycle(const LinkInput& in, int frame, bool& ok) {
        Vdecas_spi_link& r = harness_.rtl();
        r.i_sclk = in.sclk;
        r.i_cs_n = in.cs_n;
        r.i_mosi = in.mosi;
        r.i_tx_status = in.tx_status;
        r.i_tx_len = in.tx_len;
        r.i_tx_byte = in.tx_byte;
        r.eval();
        const LinkOutputs want = model_.outputs();
        const decas::test::Where c{clocks_, frame};
        ok = harness_.compare(c, "o_miso", want.miso, r.o_miso) && harness_.compare(c, "o_rx_header", want.rx_header, r.o_rx_header) &&
             harness_.compare(c, "o_rx_cmd", want.rx_cmd, r.o_rx_cmd) && harness_.compare(c, "o_rx_seq", want.rx_seq, r.o_rx_seq) &&
             harness_.compare(c, "o_rx_len", want.rx_len, r.o_rx_len) &&
             harness_.compare(c, "o_rx_byte_valid", want.rx_byte_valid, r.o_rx_byte_valid) &&
             harness_.compare(c, "o_rx_byte", want.rx_byte, r.o_rx_byte) && harness_.compare(c, "o_rx_index", want.rx_index, r.o_rx_index) &&
             harness_.compare(c, "o_rx_good", want.rx_good, r.o_rx_good) &&
             harness_.compare(c, "o_rx_crc_error", want.rx_crc_error, r.o_rx_crc_error) &&
             harness_.compare(c, "o_rx_abort", want.rx_abort, r.o_rx_abort) && harness_.compare(c, "o_tx_index", want.tx_index, r.o_tx_index) &&
             harness_.compare(c, "o_crc_errors", want.crc_errors, r.o_crc_errors) &&
             harness_.compare(c, "o_frame_errors", want.frame_errors, r.o_frame_errors) &&
             harness_.compare(c, "o_frames_good", want.frames_good, r.o_frames_good) && harness_.compare(c, "o_busy", want.busy, r.o_busy);
        model_.clock(in);
        harness_.edge();
        ++clocks_;
        return want;
    }
    std::uint64_t clocks() const { return clocks_; }

private:
    decas::test::VerilatedHarness<Vdecas_spi_link> harness_;
    SpiLink model_;
    std::uint64_t clocks_ = 0;
};

std::vector<std::uint8_t> random_bytes(std::mt19937_64& rng, std::size_t n) {
    std::vector<std::uint8_t> out(n);
    for (auto& b : out) b = static_cast<std::uint8_t>(rng());
    return out;
}

TEST(SpiLink, MatchesTheModelEveryClock) {
    std::mt19937_64 rng(8);
    std::uint64_t clocks = 0;
    int frames = 0, goods = 0, crc_errors = 0, aborts = 0, oversize = 0, replies_checked = 0;
    for (int trial = 0; trial < 8; ++trial) {
        LinkBench bench("spi_link_trial" + std::to_string(trial) + ".vcd");
        test::FakeCommandUnit unit;
        for (int f = 0; f < 150; ++f, ++frames) {
            const int divider = 4 + static_cast<int>(rng() % 6);
            const std::size_t length = rng() % (kMaxPayload + 1);
            const std::uint8_t seq = static_cast<std::uint8_t>(rng());
            std::vector<std::uint8_t> request =
                encode_request(static_cast<std::uint8_t>(rng() % 12), seq, random_bytes(rng, length));
            const std::size_t reply_length = rng() % 24;
            unit.set_reply(static_cast<std::uint8_t>(rng()), random_bytes(rng, reply_length),
                           static_cast<int>(rng() % (8 * divider - 1)));  // 0 .. the deadline
            std::size_t bits = 8 * (transaction_bytes(request.size(), reply_length) + rng() % 3);
            const int kind = static_cast<int>(rng() % 10);
            bool expect_reply = true;
            if (kind == 0) {  // a bit flipped anywhere (in LEN it may turn into a truncated or oversize frame)
                const std::size_t bit = rng() % (8 * request.size());
                request[bit / 8] ^= static_cast<std::uint8_t>(0x80U >> (bit % 8));
                expect_reply = false;
            } else if (kind == 1) {  // truncated, often inside a byte
                bits = rng() % (8 * request.size());
                expect_reply = false;
            } else if (kind == 2) {  // LEN above MAX_PAYLOAD
                const unsigned len = kMaxPayload + 1 + static_cast<unsigned>(rng() % (65535 - kMaxPayload));
                request[2] = static_cast<std::uint8_t>(len >> 8);
                request[3] = static_cast<std::uint8_t>(len & 0xFF);
                expect_reply = false;
            } else if (kind == 3) {  // CS rises somewhere in the reply
                bits = 8 * (request.size() + 1) + rng() % (8 * (reply_length + 6));
                expect_reply = false;
            }
            const int gap = 2 + static_cast<int>(rng() % 6);
            test::SpiMaster master(request, bits, divider, gap, gap);
            const int goods_before = unit.goods(), crc_before = unit.crc_errors(), aborts_before = unit.aborts();
            bool ok = true;
            while (!master.done() && ok) {
                LinkInput in;
                const test::SpiPins pins = master.pins();
                in.sclk = pins.sclk;
                in.cs_n = pins.cs_n;
                in.mosi = pins.mosi;
                unit.answer(in);
                // the pins between transactions: SCLK and MOSI may wiggle while CS is high
                if (pins.cs_n && rng() % 4 == 0) {
                    in.sclk = rng() % 2 == 0;
                    in.mosi = rng() % 2 == 0;
                }
                const LinkOutputs out = bench.cycle(in, frames, ok);
                unit.clock(out);
                master.clock(out.miso);
            }
            ASSERT_TRUE(ok) << "trial " << trial << ", frame " << f << " (kind " << kind << ", divider " << divider << ")";
            goods += unit.goods() - goods_before;
            crc_errors += unit.crc_errors() - crc_before;
            aborts += unit.aborts() - aborts_before;
            if (kind == 2) ++oversize;
            if (expect_reply) {
                const Reply reply = decode_reply(master.miso_bytes(), request.size());
                ASSERT_EQ(reply.seq, seq) << "frame " << frames;
                EXPECT_EQ(reply.payload.size(), reply_length) << "frame " << frames;
                EXPECT_EQ(unit.goods() - goods_before, 1) << "frame " << frames;
                ++replies_checked;
            }
        }
        EXPECT_EQ(unit.order_errors(), 0);
        clocks += bench.clocks();
    }
    std::printf("matched %llu clocks, %d frames (%d good, %d CRC errors, %d aborted, %d oversize; %d replies decoded)\n",
                static_cast<unsigned long long>(clocks), frames, goods, crc_errors, aborts, oversize, replies_checked);
    EXPECT_GT(clocks, 0U);
    EXPECT_GT(frames, 0);
    EXPECT_GT(goods, 0);
    EXPECT_GT(crc_errors, 0);
    EXPECT_GT(aborts, 0);
}

}  // namespace
}  // namespace decas::card
