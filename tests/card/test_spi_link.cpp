// test_spi_link.cpp -- rtl/decas_spi_link.v, verilated, in lockstep with the model
// (decas::card::SpiLink) at every clock: MISO and every o_* output. Random transactions (good
// frames, frames with a bit flipped, truncated ones, LEN above MAX_PAYLOAD, CS rising during
// the reply), a random SCLK divider 4..9 per transaction, random gaps, random reply contents
// and a random moment (up to the deadline) at which the fake command unit presents its reply.
// Both get the same pins every clock. Good frames' replies must decode with a good CRC. On a
// mismatch: the clock, the frame, the signal, expected and actual, and the VCD trace is kept.
// Prints "matched N clocks, M frames" and fails on zero.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <verilated.h>
#include <verilated_vcd_c.h>

#include "Vdecas_spi_link.h"
#include "decas/card/frame.hpp"
#include "decas/card/spi_link.hpp"
#include "spi_master.hpp"

namespace decas::card {
namespace {

constexpr int kMaxPayload = DECAS_SPI_LINK_MAX_PAYLOAD;

class LinkBench {
public:
    explicit LinkBench(const std::string& trace_name)
        : context_(std::make_unique<VerilatedContext>()), model_(kMaxPayload), trace_path_(trace_name) {
        context_->randReset(0);
        context_->traceEverOn(true);
        rtl_ = std::make_unique<Vdecas_spi_link>(context_.get(), "link");
        trace_ = std::make_unique<VerilatedVcdC>();
        rtl_->trace(trace_.get(), 99);
        trace_->open(trace_path_.c_str());
        rtl_->i_reset = 1;
        rtl_->i_cs_n = 1;
        rtl_->i_sclk = rtl_->i_mosi = 0;
        rtl_->i_tx_status = 0;
        rtl_->i_tx_len = 0;
        rtl_->i_tx_byte = 0;
        rtl_->i_clk = 0;
        rtl_->eval();
        edge();
        rtl_->i_reset = 0;
    }
    ~LinkBench() {
        trace_->close();
        rtl_->final();
        if (!failed_) std::filesystem::remove(trace_path_);
    }

    // One clock with these inputs: compare every output, then the clock edge. Returns the
    // model's outputs before the edge (equal to the RTL's when it returns true in `ok`).
    LinkOutputs cycle(const LinkInput& in, int frame, bool& ok) {
        rtl_->i_sclk = in.sclk;
        rtl_->i_cs_n = in.cs_n;
        rtl_->i_mosi = in.mosi;
        rtl_->i_tx_status = in.tx_status;
        rtl_->i_tx_len = in.tx_len;
        rtl_->i_tx_byte = in.tx_byte;
        rtl_->eval();
        const LinkOutputs want = model_.outputs();
        frame_ = frame;
        ok = compare("o_miso", want.miso, rtl_->o_miso) && compare("o_rx_header", want.rx_header, rtl_->o_rx_header) &&
             compare("o_rx_cmd", want.rx_cmd, rtl_->o_rx_cmd) && compare("o_rx_seq", want.rx_seq, rtl_->o_rx_seq) &&
             compare("o_rx_len", want.rx_len, rtl_->o_rx_len) &&
             compare("o_rx_byte_valid", want.rx_byte_valid, rtl_->o_rx_byte_valid) &&
             compare("o_rx_byte", want.rx_byte, rtl_->o_rx_byte) && compare("o_rx_index", want.rx_index, rtl_->o_rx_index) &&
             compare("o_rx_good", want.rx_good, rtl_->o_rx_good) &&
             compare("o_rx_crc_error", want.rx_crc_error, rtl_->o_rx_crc_error) &&
             compare("o_rx_abort", want.rx_abort, rtl_->o_rx_abort) && compare("o_tx_index", want.tx_index, rtl_->o_tx_index) &&
             compare("o_crc_errors", want.crc_errors, rtl_->o_crc_errors) &&
             compare("o_frame_errors", want.frame_errors, rtl_->o_frame_errors) &&
             compare("o_frames_good", want.frames_good, rtl_->o_frames_good) && compare("o_busy", want.busy, rtl_->o_busy);
        model_.clock(in);
        edge();
        ++clocks_;
        return want;
    }
    std::uint64_t clocks() const { return clocks_; }

private:
    bool compare(const char* what, unsigned want, unsigned got) {
        if (want == got) return true;
        ADD_FAILURE() << "clock " << clocks_ << ", frame " << frame_ << ", " << what << ": expected " << want << ", got "
                      << got << " (trace kept: " << trace_path_ << ")";
        failed_ = true;
        return false;
    }
    void edge() {
        rtl_->i_clk = 1;
        rtl_->eval();
        trace_->dump(++trace_time_);
        rtl_->i_clk = 0;
        rtl_->eval();
        trace_->dump(++trace_time_);
    }

    std::unique_ptr<VerilatedContext> context_;
    std::unique_ptr<Vdecas_spi_link> rtl_;
    std::unique_ptr<VerilatedVcdC> trace_;
    SpiLink model_;
    std::string trace_path_;
    std::uint64_t clocks_ = 0, trace_time_ = 0;
    int frame_ = 0;
    bool failed_ = false;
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
