// test_card_lockstep.cpp -- the whole card (rtl/decas_card.v, verilated) against the card model
// (decas::card::Card) at the pins, every clock: MISO, every step and dir pin, enable, the state
// byte, the position counters and the queue level. The host library's LinkClient drives both
// over SPI through a Transport that clocks the pair (docs/card.md, "Card top").
//
// Scenarios: plain streaming through a small queue (refused pushes retried), a feed hold and
// resume, an e-stop and re-arm, an ABORT, a burst of corrupted frames, a host that stops
// streaming (underrun) and goes on. Each prints what it matched; the final positions read back
// from the card equal the model's counters and the path's end minus its start.
#include <Vdecas_card.h>

#include <cstdio>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "card_link_cmd.hpp"
#include "decas/card/card.hpp"
#include "decas/card/frame.hpp"
#include "decas/governor/governor.hpp"
#include "decas/host/link_client.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/setup.hpp"
#include "spi_master.hpp"
#include "verilated_harness.hpp"

namespace decas::card::test {
namespace {

constexpr int kAxes = DECAS_CARD_TOP_AXES;
constexpr int kDivider = 4;  // SCLK = card clock / 4, the fastest the link takes

CardConfig card_config() {
    CardConfig c;
    c.degree = DECAS_CARD_TOP_DEGREE;
    c.axes = DECAS_CARD_TOP_AXES;
    c.m_max = DECAS_CARD_TOP_M_MAX;
    c.frac_bits = DECAS_CARD_TOP_FRAC_BITS;
    c.queue_depth_log2 = DECAS_CARD_TOP_QUEUE_DEPTH_LOG2;
    c.timing_bits = DECAS_CARD_TOP_TIMING_BITS;
    c.max_payload = DECAS_CARD_TOP_MAX_PAYLOAD;
    return c;
}

std::uint32_t signal_word(const VlWide<(kAxes * 32 + 31) / 32>& w, int i) { return w[static_cast<std::size_t>(i)]; }

// The RTL and the model side by side, compared after every edge.
class CardPair {
public:
    explicit CardPair(const std::string& trace) : harness_(trace, "card", 1), model_(card_config()) {
        Vdecas_card& r = harness_.rtl();
        r.i_reset = 1;
        r.i_sclk = 0;
        r.i_cs_n = 1;
        r.i_mosi = 0;
        r.i_estop = 0;
        harness_.edge();
        harness_.edge();
        r.i_reset = 0;
        model_.reset();
        compare();
    }

    // The card's MISO in the present clock (before the edge).
    bool miso() const { return model_.outputs().miso; }

    // One clock with these pins; false after a mismatch (reported through the harness).
    bool clock(const SpiPins& spi) {
        if (harness_.failed()) return false;
        Vdecas_card& r = harness_.rtl();
        r.i_sclk = spi.sclk;
        r.i_cs_n = spi.cs_n;
        r.i_mosi = spi.mosi;
        r.i_estop = estop;
        CardPins pins;
        pins.sclk = spi.sclk;
        pins.cs_n = spi.cs_n;
        pins.mosi = spi.mosi;
        pins.estop = estop;
        model_.clock(pins);
        harness_.edge();
        ++clocks_;
        steps_ += static_cast<std::uint64_t>(__builtin_popcount(model_.stage().outputs().step_event));
        return compare();
    }

    // Clocks with CS high.
    bool idle(std::uint64_t clocks) {
        for (std::uint64_t i = 0; i < clocks; ++i) {
            if (!clock(SpiPins{})) return false;
        }
        return true;
    }

    bool compare() {
        const Vdecas_card& r = harness_.rtl();
        const CardOutputs want = model_.outputs();
        Where where{clocks_, frame, -1};
        bool ok = harness_.compare(where, "o_miso", want.miso, r.o_miso) &&
                  harness_.compare(where, "o_enable", want.enable, r.o_enable) &&
                  harness_.compare(where, "o_state", want.state, r.o_state) &&
                  harness_.compare(where, "o_queue_level", want.queue_level, r.o_queue_level);
        for (int a = 0; ok && a < kAxes; ++a) {
            where.axis = a;
            ok = harness_.compare(where, "o_step_pin", (want.step_pin >> a) & 1U, (r.o_step_pin >> a) & 1U) &&
                 harness_.compare(where, "o_dir_pin", (want.dir_pin >> a) & 1U, (r.o_dir_pin >> a) & 1U) &&
                 harness_.compare(where, "o_positions", want.positions[static_cast<std::size_t>(a)],
                                  signal_word(r.o_positions, a));
        }
        return ok;
    }

    const Card& model() const { return model_; }
    std::uint64_t clocks() const { return clocks_; }
    std::uint64_t steps() const { return steps_; }
    bool failed() const { return harness_.failed(); }
    std::int64_t position(int axis) const { return model_.counters().position(axis); }

    bool estop = false;  // the e-stop pin
    int frame = 0;       // transactions so far (for messages)

private:
    VerilatedHarness<Vdecas_card> harness_;
    Card model_;
    std::uint64_t clocks_ = 0, steps_ = 0;
};

// The host library's transport to the pair: each transaction clocked out at the pins.
// corrupt_budget requests, each picked with probability corrupt_probability, get one bit
// flipped (not in LEN, which would change the frame's length rather than its CRC).
class PairTransport : public host::Transport {
public:
    explicit PairTransport(CardPair& pair) : pair_(pair) {}
    std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) override {
        std::vector<std::uint8_t> bytes(mosi.begin(), mosi.end());
        if (corrupt_budget > 0 && bytes.size() > kHeaderBytes &&
            std::bernoulli_distribution(corrupt_probability)(rng_)) {
            --corrupt_budget;
            // the request is CMD SEQ LEN payload CRC; the rest of the transaction clocks the reply
            const std::size_t request = kHeaderBytes + ((std::size_t{bytes[2]} << 8) | bytes[3]) + kCrcBytes;
            std::size_t at;
            do {
                at = std::uniform_int_distribution<std::size_t>(0, 8 * request - 1)(rng_);
            } while (at / 8 == 2 || at / 8 == 3);
            bytes[at / 8] = static_cast<std::uint8_t>(bytes[at / 8] ^ (0x80U >> (at % 8)));
            ++corrupted;
        }
        SpiMaster master(bytes, kDivider, bytes.size(), 2);
        while (!master.done()) {
            const bool miso = pair_.miso();
            if (!pair_.clock(master.pins())) throw std::runtime_error("card lockstep mismatch");
            master.clock(miso);
        }
        ++pair_.frame;
        std::vector<std::uint8_t> out = master.miso_bytes();
        out.resize(bytes.size(), 0);
        return out;
    }
    std::size_t max_transaction_bytes() const override { return 4096; }
    int corrupt_budget = 0;
    double corrupt_probability = 0.0;
    int corrupted = 0;

private:
    CardPair& pair_;
    std::mt19937_64 rng_{7};
};

// A continuous chain of random cubic segments with integer points and the m each runs with.
struct Program {
    Path path;
    std::vector<int> ms;
    std::vector<std::vector<QueueWrite>> entries;  // per segment: its profile, then its image
    std::vector<std::int64_t> travel;              // end minus start, per axis
};

Program make_program(int segments, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::int64_t> leg(-40, 40);
    Program p;
    p.path.axes = {"x", "y", "z"};
    Point at(kAxes, 0);
    for (int s = 0; s < segments; ++s) {
        Segment seg;
        seg.points.push_back(at);
        for (int k = 0; k < 3; ++k) {
            Point next = seg.points.back();
            for (auto& c : next) c += leg(rng);
            seg.points.push_back(next);
        }
        at = seg.points.back();
        p.ms.push_back(std::max(velocity_m(seg), 4));
        p.path.segments.push_back(seg);
    }
    governor::FeedRequest request;
    request.feed = 2.0e5;     // BLU/s
    request.accel = 2.0e9;    // BLU/s^2
    request.clock_hz = 48e6;  // the card clock the plan is made for
    const governor::GovernorConfig gov{kAxes};
    const governor::GovernorPlan plan = governor::plan_governor(p.path, p.ms, gov, request);
    const CoreConfig core = card_config().core();
    for (int s = 0; s < segments; ++s) {
        std::vector<QueueWrite> e;
        const std::vector<std::uint32_t> profile = governor::profile_words(plan.profiles[static_cast<std::size_t>(s)]);
        for (std::size_t i = 0; i < profile.size(); ++i) e.push_back({profile[i], true, i + 1 == profile.size()});
        const std::vector<std::uint32_t> image =
            make_load_image(p.path.segments[static_cast<std::size_t>(s)], p.ms[static_cast<std::size_t>(s)],
                            static_cast<std::uint32_t>(s), core);
        for (std::size_t i = 0; i < image.size(); ++i) e.push_back({image[i], false, i + 1 == image.size()});
        p.entries.push_back(std::move(e));
    }
    for (int a = 0; a < kAxes; ++a) p.travel.push_back(at[static_cast<std::size_t>(a)]);
    return p;
}

struct CardStatus {
    std::uint8_t state = 0;
    std::uint16_t level = 0, free = 0, crc_errors = 0, frame_errors = 0, refused = 0, tag = 0;
    std::vector<std::int64_t> positions;
};

std::uint16_t be16(const std::vector<std::uint8_t>& b, std::size_t i) {
    return static_cast<std::uint16_t>((b[i] << 8) | b[i + 1]);
}

// The host's side of a scenario: the link client over the pair.
class Host {
public:
    explicit Host(CardPair& pair) : pair_(pair), transport_(pair), client_(transport_) {}

    std::uint8_t command(Command c, const std::vector<std::uint8_t>& payload = {}) {
        return client_.exchange(c, payload).status;
    }
    CardStatus status() {
        const Reply r = client_.exchange(Command::ReadStatus, {}, status_reply_bytes(kAxes));
        EXPECT_EQ(r.status, static_cast<std::uint8_t>(Status::Ok));
        CardStatus s;
        s.state = r.payload.at(0);
        s.level = be16(r.payload, 1);
        s.free = be16(r.payload, 3);
        s.crc_errors = be16(r.payload, 5);
        s.frame_errors = be16(r.payload, 7);
        s.refused = be16(r.payload, 9);
        s.tag = be16(r.payload, 11);
        for (int a = 0; a < kAxes; ++a) {
            const std::size_t i = kStatusHeadBytes + static_cast<std::size_t>(a) * kStatusPositionBytes;
            const std::uint32_t raw = (std::uint32_t{r.payload[i]} << 24) | (std::uint32_t{r.payload[i + 1]} << 16) |
                                      (std::uint32_t{r.payload[i + 2]} << 8) | r.payload[i + 3];
            s.positions.push_back(static_cast<std::int32_t>(raw));
        }
        return s;
    }
    // REARM and the step timing (2-clock pulse, space, setup and hold on every axis).
    void prepare() {
        ASSERT_EQ(command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        for (int a = 0; a < kAxes; ++a) {
            for (ConfigField f : {ConfigField::StepLen, ConfigField::StepSpace, ConfigField::DirSetup, ConfigField::DirHold}) {
                ASSERT_EQ(command(Command::WriteConfig, config_payload(config_address(a, f), 2)),
                          static_cast<std::uint8_t>(Status::Ok));
            }
        }
    }
    // Pushes the next chunk of the program's entries; false when the queue refused it.
    bool push_next() {
        std::vector<QueueWrite> chunk;
        const std::size_t max_entries = static_cast<std::size_t>(card_config().max_payload) / kPushEntryBytes;
        for (std::size_t s = seg_, w = word_; s < program->entries.size() && chunk.size() < max_entries;) {
            chunk.push_back(program->entries[s][w]);
            if (++w == program->entries[s].size()) {
                ++s;
                w = 0;
            }
        }
        const std::uint8_t st = command(Command::Push, push_payload(chunk));
        if (st == static_cast<std::uint8_t>(Status::QueueFull)) return false;
        EXPECT_EQ(st, static_cast<std::uint8_t>(Status::Ok));
        for (std::size_t i = 0; i < chunk.size(); ++i) {
            if (++word_ == program->entries[seg_].size()) {
                ++seg_;
                word_ = 0;
            }
        }
        return true;
    }
    bool all_pushed() const { return seg_ == program->entries.size(); }
    // After an e-stop or abort (the queue flushed): go on from the next whole segment, START again.
    void restart() {
        if (word_ != 0) {
            ++seg_;
            word_ = 0;
        }
        started_ = false;
    }
    // Streams the program: pushes while the queue takes it (idling `backoff` clocks after a
    // refusal), STARTs once the queue first refused or everything is in, and calls `during`
    // after every push attempt (a scenario's events). Then waits until the card is idle.
    void stream(const std::function<void()>& during = {}, std::uint64_t backoff = 3000) {
        while (!all_pushed() && !pair_.failed()) {
            const bool taken = push_next();
            if (!taken || all_pushed()) {
                if (!started_) {
                    ASSERT_EQ(command(Command::Start), static_cast<std::uint8_t>(Status::Ok));
                    started_ = true;
                }
            }
            if (!taken) pair_.idle(backoff);
            if (during) during();
        }
        finish();
    }
    void finish() {
        for (int polls = 0; polls < 10000 && !pair_.failed(); ++polls) {
            const CardStatus s = status();
            if (!(s.state & kStateBusy) && s.level == 0) return;
            pair_.idle(5000);
        }
        ADD_FAILURE() << "the card did not finish";
    }
    const Program* program = nullptr;
    PairTransport& transport() { return transport_; }
    const host::LinkStats& stats() const { return client_.stats(); }

private:
    CardPair& pair_;
    PairTransport transport_;
    host::LinkClient client_;
    std::size_t seg_ = 0, word_ = 0;
    bool started_ = false;
};

std::string summary(const CardPair& pair, const Host& host, const char* what) {
    const host::LinkStats& s = host.stats();
    return std::string(what) + ": matched " + std::to_string(pair.clocks()) + " clocks, " + std::to_string(pair.steps()) +
           " steps (" + std::to_string(s.frames) + " frames, " + std::to_string(s.bytes) + " bytes, " +
           std::to_string(s.crc_errors) + " CRC errors, " + std::to_string(s.retries) + " retries, " +
           std::to_string(s.refused_pushes) + " refused pushes)";
}

void expect_positions(const CardPair& pair, const CardStatus& s, const std::vector<std::int64_t>& want) {
    for (int a = 0; a < kAxes; ++a) {
        EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], pair.position(a)) << "axis " << a;
        EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], want[static_cast<std::size_t>(a)]) << "axis " << a;
    }
}

TEST(CardLockstep, StreamsAPathThroughAFullQueueToItsEnd) {
    const Program program = make_program(12, 1);
    CardPair pair("card_stream.vcd");
    Host host(pair);
    host.program = &program;
    host.prepare();
    host.stream();
    const CardStatus s = host.status();
    std::printf("%s\n", summary(pair, host, "streaming").c_str());
    EXPECT_FALSE(pair.failed());
    EXPECT_GT(pair.steps(), 0U);
    EXPECT_GT(host.stats().refused_pushes, 0U);  // the queue was full at times
    EXPECT_EQ(s.refused, host.stats().refused_pushes);
    EXPECT_TRUE(s.state & kStateUnderrun);        // the normal end: the core ran out of segments
    EXPECT_FALSE(s.state & kStateFault);
    expect_positions(pair, s, program.travel);
}

TEST(CardLockstep, FeedHoldStopsOnThePathAndResumeFinishesIt) {
    const Program program = make_program(12, 2);
    CardPair pair("card_hold.vcd");
    Host host(pair);
    host.program = &program;
    host.prepare();
    bool held = false;
    std::uint64_t held_clocks = 0;
    host.stream([&] {
        if (held || pair.steps() < 300) return;
        held = true;
        ASSERT_EQ(host.command(Command::Hold), static_cast<std::uint8_t>(Status::Ok));
        CardStatus s = host.status();
        for (int polls = 0; polls < 200 && !(s.state & kStateHeld); ++polls) {
            pair.idle(500);
            s = host.status();
        }
        ASSERT_TRUE(s.state & kStateHeld) << "the feed did not ramp down to 0";
        pair.idle(2000);  // the budget's last iteration, if any
        const std::uint64_t before = pair.steps();
        const std::uint64_t clocks = pair.clocks();
        pair.idle(20000);
        EXPECT_EQ(pair.steps(), before) << "a step during the hold";
        held_clocks = pair.clocks() - clocks;
        ASSERT_EQ(host.command(Command::Resume), static_cast<std::uint8_t>(Status::Ok));
    });
    const CardStatus s = host.status();
    std::printf("%s, held still for %llu clocks\n", summary(pair, host, "hold/resume").c_str(),
                static_cast<unsigned long long>(held_clocks));
    EXPECT_TRUE(held);
    EXPECT_FALSE(pair.failed());
    expect_positions(pair, s, program.travel);  // the same lattice path, to its end
}

TEST(CardLockstep, EstopStopsEveryStepPinAndKeepsThePositions) {
    const Program program = make_program(12, 3);
    CardPair pair("card_estop.vcd");
    Host host(pair);
    host.program = &program;
    host.prepare();
    bool stopped = false;
    int pin_clocks = -1;
    host.stream([&] {
        if (stopped || pair.steps() < 200) return;
        stopped = true;
        pair.estop = true;
        // the pin goes through a 2-flip-flop synchronizer, then the stage stops at the next edge
        for (int c = 1; c <= 8; ++c) {
            pair.idle(1);
            if (pin_clocks < 0 && (pair.model().outputs().step_pin == 0) && !pair.model().outputs().enable) pin_clocks = c;
        }
        const std::uint64_t before = pair.steps();
        pair.idle(5000);
        EXPECT_EQ(pair.steps(), before);
        CardStatus s = host.status();
        EXPECT_TRUE(s.state & kStateEstopLatched);
        EXPECT_TRUE(s.state & kStateEstopPin);
        EXPECT_EQ(s.level, 0U);  // flushed
        for (int a = 0; a < kAxes; ++a) EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], pair.position(a));
        EXPECT_EQ(host.command(Command::Start), static_cast<std::uint8_t>(Status::NotNow));
        // REARM while the pin is still active does not re-arm
        EXPECT_EQ(host.command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        EXPECT_TRUE(host.status().state & kStateEstopLatched);
        pair.estop = false;
        pair.idle(10);
        EXPECT_EQ(host.command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        s = host.status();
        EXPECT_FALSE(s.state & kStateEstopLatched);
        EXPECT_FALSE(s.state & kStateStarted);
        host.restart();
    });
    // the rest of the program is still streamed and started again: the card moves it from where
    // it stopped (the positions are not those of the path's end, but counters and status agree)
    const CardStatus s = host.status();
    std::printf("%s, step pins inactive %d clocks after the e-stop pin\n", summary(pair, host, "e-stop").c_str(),
                pin_clocks);
    EXPECT_TRUE(stopped);
    EXPECT_GE(pin_clocks, 1);
    EXPECT_LE(pin_clocks, 3);
    EXPECT_FALSE(pair.failed());
    for (int a = 0; a < kAxes; ++a) EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], pair.position(a));
}

TEST(CardLockstep, CorruptedFramesAreRetriedAndChangeNothing) {
    const Program program = make_program(10, 4);
    CardPair pair("card_corrupt.vcd");
    Host host(pair);
    host.program = &program;
    host.prepare();
    host.transport().corrupt_budget = 20;  // 20 requests, half of them from now on, get a bit flipped
    host.transport().corrupt_probability = 0.5;
    host.stream();
    const CardStatus s = host.status();
    std::printf("%s, %d frames corrupted\n", summary(pair, host, "corrupted frames").c_str(), host.transport().corrupted);
    EXPECT_EQ(host.transport().corrupted, 20);
    EXPECT_EQ(host.stats().retries, 20U);  // each answered CRC_ERROR and sent again
    EXPECT_EQ(host.stats().crc_errors, 20U);
    EXPECT_EQ(s.crc_errors, 20U);          // and counted by the card
    EXPECT_FALSE(pair.failed());
    expect_positions(pair, s, program.travel);
}

TEST(CardLockstep, AnUnderrunStopsAndStreamingGoesOn) {
    const Program program = make_program(12, 5);
    CardPair pair("card_underrun.vcd");
    Host host(pair);
    host.program = &program;
    host.prepare();
    bool paused = false;
    bool flagged = false;
    host.stream([&] {
        if (paused || pair.steps() < 300) return;
        paused = true;
        // the host stops sending until the core has run dry
        for (int polls = 0; polls < 400; ++polls) {
            const CardStatus s = host.status();
            if (s.state & kStateUnderrun) {
                flagged = true;
                break;
            }
            pair.idle(5000);
        }
    });
    const CardStatus s = host.status();
    std::printf("%s\n", summary(pair, host, "underrun").c_str());
    EXPECT_TRUE(flagged);
    EXPECT_FALSE(pair.failed());
    expect_positions(pair, s, program.travel);
}

TEST(CardLockstep, AbortFlushesTheQueueAndLatches) {
    const Program program = make_program(12, 6);
    CardPair pair("card_abort.vcd");
    Host host(pair);
    host.program = &program;
    host.prepare();
    bool aborted = false;
    host.stream([&] {
        if (aborted || pair.steps() < 200) return;
        aborted = true;
        ASSERT_EQ(host.command(Command::Abort), static_cast<std::uint8_t>(Status::Ok));
        const std::uint64_t before = pair.steps();
        pair.idle(3000);
        EXPECT_EQ(pair.steps(), before);
        const CardStatus s = host.status();
        EXPECT_TRUE(s.state & kStateEstopLatched);
        EXPECT_EQ(s.level, 0U);
        EXPECT_EQ(host.command(Command::Push, push_payload({program.entries[0][0]})), static_cast<std::uint8_t>(Status::NotNow));
        ASSERT_EQ(host.command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        host.restart();
    });
    const CardStatus s = host.status();
    std::printf("%s\n", summary(pair, host, "abort").c_str());
    EXPECT_TRUE(aborted);
    EXPECT_FALSE(pair.failed());
    for (int a = 0; a < kAxes; ++a) EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], pair.position(a));
}

}  // namespace
}  // namespace decas::card::test
