// card_scenarios.hpp -- the host's side of the whole-card benches (docs/card.md, "Card top"):
// the scenarios the C++ Verilator lockstep (test_card_lockstep.cpp) and the SystemC
// co-simulation (systemc/sc_card.cpp) both run, through the host library's LinkClient.
//
// A bench is anything that clocks the RTL card and the card model side by side and compares
// them (CardBench): the scenarios see only its MISO and SPI pins (through PinTransport), idle
// clocks, the e-stop pin, the clock and step counts and the model (its positions and pins).
//
// Scenarios: plain streaming through a small queue (refused pushes retried), a feed hold and
// resume, an e-stop and re-arm, a burst of corrupted frames, lost PUSH replies, a host that stops streaming
// (underrun) and goes on, an ABORT. Each prints what it matched; the final positions read back
// from the card equal the model's counters and the path's end minus its start.
//
// The including file defines the card's parameters as DECAS_CARD_TOP_<PARAMETER> (the values
// the RTL was verilated with).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "card_link_cmd.hpp"
#include "decas/card/card.hpp"
#include "decas/card/frame.hpp"
#include "decas/governor/governor.hpp"
#include "decas/host/card_session.hpp"
#include "decas/host/link_client.hpp"
#include "decas/host/transport.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/setup.hpp"
#include "spi_master.hpp"

namespace decas::card::test {

constexpr int kCardAxes = DECAS_CARD_TOP_AXES;
constexpr int kCardSpiDivider = 4;  // SCLK = card clock / 4, the fastest the link takes

inline CardConfig card_config() {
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

// The RTL card and the card model, clocked together and compared by the bench.
class CardBench {
public:
    virtual ~CardBench() = default;
    // The card's MISO in the present clock (before its edge).
    virtual bool miso() const = 0;
    // One clock with these SPI pins and the e-stop pin `estop`; false once a comparison failed.
    virtual bool clock(const SpiPins& spi) = 0;
    virtual bool failed() const = 0;
    virtual std::uint64_t clocks() const = 0;  // clocks of this scenario so far
    virtual std::uint64_t steps() const = 0;   // step pulses the model started in them
    virtual const Card& model() const = 0;

    // Clocks with CS high.
    bool idle(std::uint64_t clocks) {
        for (std::uint64_t i = 0; i < clocks; ++i) {
            if (!clock(SpiPins{})) return false;
        }
        return true;
    }
    std::int64_t position(int axis) const { return model().counters().position(axis); }

    bool estop = false;  // the e-stop pin
    int frame = 0;       // transactions so far (for messages)
};

// The host library's transport to a bench: each transaction clocked out at the pins.
// corrupt_budget requests, each picked with probability corrupt_probability, get one bit
// flipped (not in LEN, which would change the frame's length rather than its CRC);
// lost_push_replies PUSH transactions get a bit of their reply flipped on the way back (the card
// ran the push; the host cannot read its answer).
class PinTransport : public host::Transport {
public:
    explicit PinTransport(CardBench& bench) : bench_(bench) {}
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
        SpiMaster master(bytes, kCardSpiDivider, bytes.size(), 2);
        while (!master.done()) {
            const bool miso = bench_.miso();
            if (!bench_.clock(master.pins())) throw std::runtime_error("card lockstep mismatch");
            master.clock(miso);
        }
        ++bench_.frame;
        std::vector<std::uint8_t> out = master.miso_bytes();
        out.resize(bytes.size(), 0);
        // the first attempt of a push loses its reply, the one sent again gets it
        const bool lose = lost_push_replies > 0 && !lost_last_ && bytes[0] == static_cast<std::uint8_t>(Command::Push);
        lost_last_ = false;
        if (lose) {
            const std::size_t reply = kHeaderBytes + ((std::size_t{bytes[2]} << 8) | bytes[3]) + kCrcBytes + kTurnaroundBytes;
            if (reply + kHeaderBytes + 1 < out.size()) {
                --lost_push_replies;
                ++lost_replies;
                lost_last_ = true;
                out[reply + kHeaderBytes + 1] ^= 0x01;  // the reply CRC low byte: the reply does not check
            }
        }
        return out;
    }
    std::size_t max_transaction_bytes() const override { return 4096; }
    int corrupt_budget = 0;
    double corrupt_probability = 0.0;
    int corrupted = 0;
    int lost_push_replies = 0;
    int lost_replies = 0;

private:
    CardBench& bench_;
    std::mt19937_64 rng_{7};
    bool lost_last_ = false;  // the last transaction's reply was lost on purpose
};

// A continuous chain of random cubic segments with integer points and the m each runs with.
struct Program {
    Path path;
    std::vector<int> ms;
    std::vector<std::vector<QueueWrite>> entries;  // per segment: its profile, then its image
    std::vector<std::int64_t> travel;              // end minus start, per axis
};

// The plan every scenario's program is made with.
constexpr double kPlanFeed = 2.0e5;     // BLU/s
constexpr double kPlanAccel = 2.0e9;    // BLU/s^2
constexpr double kPlanClockHz = 48e6;   // the card clock the plan is made for

inline Program make_program(int segments, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<std::int64_t> leg(-40, 40);
    Program p;
    p.path.axes = {"x", "y", "z"};
    Point at(kCardAxes, 0);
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
    request.feed = kPlanFeed;
    request.accel = kPlanAccel;
    request.clock_hz = kPlanClockHz;
    const governor::GovernorConfig gov{kCardAxes};
    const governor::GovernorPlan plan = governor::plan_governor(p.path, p.ms, gov, request);
    const CoreConfig core = card_config().core();
    for (int s = 0; s < segments; ++s) {
        const auto i = static_cast<std::size_t>(s);
        p.entries.push_back(segment_entries(governor::profile_words(plan.profiles[i]),
                                            make_load_image(p.path.segments[i], p.ms[i], static_cast<std::uint32_t>(s), core)));
    }
    for (int a = 0; a < kCardAxes; ++a) p.travel.push_back(at[static_cast<std::size_t>(a)]);
    return p;
}

using host::CardStatus;

// The host's side of a scenario: the link client over the bench.
class Host {
public:
    explicit Host(CardBench& bench) : bench_(bench), transport_(bench), client_(transport_) {}

    std::uint8_t command(Command c, const std::vector<std::uint8_t>& payload = {}) {
        return client_.exchange(c, payload).status;
    }
    CardStatus status() {
        const Reply r = client_.exchange(Command::ReadStatus, {}, status_reply_bytes(kCardAxes));
        EXPECT_EQ(r.status, static_cast<std::uint8_t>(Status::Ok));
        return host::decode_status(r.payload, kCardAxes);
    }
    // READ_INFO (the card's parameters), REARM and the step timing (2-clock pulse, space, setup
    // and hold on every axis).
    void prepare() {
        const Reply info = client_.exchange(Command::ReadInfo, {}, kInfoBytes);
        ASSERT_EQ(info.status, static_cast<std::uint8_t>(Status::Ok));
        ASSERT_EQ(decode_info_reply(info.payload), card_config().info()) << "READ_INFO";
        ASSERT_EQ(command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        for (int a = 0; a < kCardAxes; ++a) {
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
        StallWatch watch;
        while (!all_pushed() && !bench_.failed()) {
            const bool taken = push_next();
            if (taken) watch = StallWatch{};
            if (!taken && watch.stalled(bench_)) {
                ADD_FAILURE() << "the queue stays full and the card makes no step for " << watch.clocks(bench_)
                              << " clocks (state byte " << int{status().state} << ")";
                return;
            }
            if (!taken || all_pushed()) {
                if (!started_) {
                    ASSERT_EQ(command(Command::Start), static_cast<std::uint8_t>(Status::Ok));
                    started_ = true;
                }
            }
            if (!taken) bench_.idle(backoff);
            if (during) during();
        }
        finish();
    }
    void finish() {
        StallWatch watch;
        while (!bench_.failed()) {
            const CardStatus s = status();
            if (!(s.state & kStateBusy) && s.queue_level == 0) return;
            if (watch.stalled(bench_)) {
                ADD_FAILURE() << "the card did not finish: no step for " << watch.clocks(bench_) << " clocks (state byte "
                              << int{s.state} << ", queue level " << s.queue_level << ", tag " << s.tag << ")";
                return;
            }
            bench_.idle(5000);
        }
    }
    const Program* program = nullptr;
    PinTransport& transport() { return transport_; }
    const host::LinkStats& stats() const { return client_.stats(); }

private:
    // A card that makes no step for kStallClocks while it should move has stopped for good
    // (a scenario's longest standstill, a hold, is 20 000 clocks): the scenario fails there
    // instead of waiting on.
    struct StallWatch {
        static constexpr std::uint64_t kStallClocks = 2'000'000;
        std::uint64_t steps = 0, since = 0;
        bool armed = false;
        bool stalled(const CardBench& bench) {
            if (!armed || bench.steps() != steps) {
                armed = true;
                steps = bench.steps();
                since = bench.clocks();
            }
            return bench.clocks() - since > kStallClocks;
        }
        std::uint64_t clocks(const CardBench& bench) const { return bench.clocks() - since; }
    };

    CardBench& bench_;
    PinTransport transport_;
    host::LinkClient client_;
    std::size_t seg_ = 0, word_ = 0;
    bool started_ = false;
};

// Prints "<what>: matched N clocks, M steps (link figures)<extra>" and checks that the scenario
// compared something and moved.
inline void report(const CardBench& bench, const Host& host, const char* what, const std::string& extra = {}) {
    const host::LinkStats& s = host.stats();
    const std::string line = std::string(what) + ": matched " + std::to_string(bench.clocks()) + " clocks, " +
                             std::to_string(bench.steps()) + " steps (" + std::to_string(s.frames) + " frames, " +
                             std::to_string(s.bytes) + " bytes, " + std::to_string(s.crc_errors) + " CRC errors, " +
                             std::to_string(s.retries) + " retries, " + std::to_string(s.refused_pushes) +
                             " refused pushes)" + extra;
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
    EXPECT_GT(bench.clocks(), 0U) << what;
    EXPECT_GT(bench.steps(), 0U) << what;
}

inline void expect_positions(const CardBench& bench, const CardStatus& s, const std::vector<std::int64_t>& want) {
    for (int a = 0; a < kCardAxes; ++a) {
        EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], bench.position(a)) << "axis " << a;
        EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], want[static_cast<std::size_t>(a)]) << "axis " << a;
    }
}

// --- The scenarios; each starts on a card just out of reset.

inline void scenario_streaming(CardBench& bench) {
    const Program program = make_program(12, 1);
    Host host(bench);
    host.program = &program;
    host.prepare();
    host.stream();
    const CardStatus s = host.status();
    report(bench, host, "streaming");
    EXPECT_FALSE(bench.failed());
    EXPECT_GT(host.stats().refused_pushes, 0U);  // the queue was full at times
    EXPECT_EQ(s.refused_pushes, host.stats().refused_pushes);
    EXPECT_TRUE(s.state & kStateUnderrun);        // the normal end: the core ran out of segments
    EXPECT_FALSE(s.state & kStateFault);
    expect_positions(bench, s, program.travel);
}

inline void scenario_hold(CardBench& bench) {
    const Program program = make_program(12, 2);
    Host host(bench);
    host.program = &program;
    host.prepare();
    bool held = false;
    std::uint64_t held_clocks = 0;
    host.stream([&] {
        if (held || bench.steps() < 300) return;
        held = true;
        ASSERT_EQ(host.command(Command::Hold), static_cast<std::uint8_t>(Status::Ok));
        CardStatus s = host.status();
        for (int polls = 0; polls < 200 && !(s.state & kStateHeld); ++polls) {
            bench.idle(500);
            s = host.status();
        }
        ASSERT_TRUE(s.state & kStateHeld) << "the feed did not ramp down to 0";
        bench.idle(2000);  // the budget's last iteration, if any
        const std::uint64_t before = bench.steps();
        const std::uint64_t clocks = bench.clocks();
        bench.idle(20000);
        EXPECT_EQ(bench.steps(), before) << "a step during the hold";
        held_clocks = bench.clocks() - clocks;
        ASSERT_EQ(host.command(Command::Resume), static_cast<std::uint8_t>(Status::Ok));
    });
    const CardStatus s = host.status();
    report(bench, host, "hold/resume", ", held still for " + std::to_string(held_clocks) + " clocks");
    EXPECT_TRUE(held);
    EXPECT_FALSE(bench.failed());
    expect_positions(bench, s, program.travel);  // the same lattice path, to its end
}

inline void scenario_estop(CardBench& bench) {
    const Program program = make_program(12, 3);
    Host host(bench);
    host.program = &program;
    host.prepare();
    bool stopped = false;
    int pin_clocks = -1;
    host.stream([&] {
        if (stopped || bench.steps() < 200) return;
        stopped = true;
        bench.estop = true;
        // the pin goes through a 2-flip-flop synchronizer, then the stage stops at the next edge
        for (int c = 1; c <= 8; ++c) {
            bench.idle(1);
            const CardOutputs out = bench.model().outputs();
            if (pin_clocks < 0 && out.step_pin == 0 && !out.enable) pin_clocks = c;
        }
        const std::uint64_t before = bench.steps();
        bench.idle(5000);
        EXPECT_EQ(bench.steps(), before);
        CardStatus s = host.status();
        EXPECT_TRUE(s.state & kStateEstopLatched);
        EXPECT_TRUE(s.state & kStateEstopPin);
        EXPECT_EQ(s.queue_level, 0U);  // flushed
        for (int a = 0; a < kCardAxes; ++a) EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], bench.position(a));
        EXPECT_EQ(host.command(Command::Start), static_cast<std::uint8_t>(Status::NotNow));
        // REARM while the pin is still active does not re-arm
        EXPECT_EQ(host.command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        EXPECT_TRUE(host.status().state & kStateEstopLatched);
        bench.estop = false;
        bench.idle(10);
        EXPECT_EQ(host.command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        s = host.status();
        EXPECT_FALSE(s.state & kStateEstopLatched);
        EXPECT_FALSE(s.state & kStateStarted);
        host.restart();
    });
    // the rest of the program is still streamed and started again: the card moves it from where
    // it stopped (the positions are not those of the path's end, but counters and status agree)
    const CardStatus s = host.status();
    report(bench, host, "e-stop", ", step pins inactive " + std::to_string(pin_clocks) + " clocks after the e-stop pin");
    EXPECT_TRUE(stopped);
    EXPECT_GE(pin_clocks, 1);
    EXPECT_LE(pin_clocks, 3);
    EXPECT_FALSE(bench.failed());
    for (int a = 0; a < kCardAxes; ++a) EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], bench.position(a));
}

inline void scenario_corrupted_frames(CardBench& bench) {
    const Program program = make_program(10, 4);
    Host host(bench);
    host.program = &program;
    host.prepare();
    host.transport().corrupt_budget = 20;  // 20 requests, half of them from now on, get a bit flipped
    host.transport().corrupt_probability = 0.5;
    host.stream();
    const CardStatus s = host.status();
    report(bench, host, "corrupted frames", ", " + std::to_string(host.transport().corrupted) + " frames corrupted");
    EXPECT_EQ(host.transport().corrupted, 20);
    EXPECT_EQ(host.stats().retries, 20U);  // each answered CRC_ERROR and sent again
    EXPECT_EQ(host.stats().crc_errors, 20U);
    EXPECT_EQ(s.crc_errors, 20U);          // and counted by the card
    EXPECT_FALSE(bench.failed());
    expect_positions(bench, s, program.travel);
}

// PUSH replies lost on the way back: the host sends each push again with its SEQ, and the card
// answers it from its record without queueing it twice (docs/card.md, "Repeats").
inline void scenario_lost_replies(CardBench& bench) {
    const Program program = make_program(10, 7);
    Host host(bench);
    host.program = &program;
    host.prepare();
    host.transport().lost_push_replies = 12;
    host.stream();
    const CardStatus s = host.status();
    report(bench, host, "lost replies", ", " + std::to_string(host.transport().lost_replies) + " PUSH replies lost");
    EXPECT_EQ(host.transport().lost_replies, 12);
    EXPECT_EQ(host.stats().retries, 12U);  // each push sent once more and answered from the card's record
    EXPECT_FALSE(bench.failed());
    EXPECT_FALSE(s.state & kStateFault);
    expect_positions(bench, s, program.travel);  // every segment ran once
}

inline void scenario_underrun(CardBench& bench) {
    const Program program = make_program(12, 5);
    Host host(bench);
    host.program = &program;
    host.prepare();
    bool paused = false;
    bool flagged = false;
    std::uint64_t fastest = 0, last_busy = 0;  // the governor's V while the queue runs dry
    host.stream([&] {
        if (paused || bench.steps() < 300) return;
        paused = true;
        // the host stops sending until the core has run dry
        for (int polls = 0; polls < 400; ++polls) {
            const CardStatus s = host.status();
            if (s.state & kStateUnderrun) {
                flagged = true;
                break;
            }
            for (int clock = 0; clock < 5000; ++clock) {
                const std::uint64_t v = bench.model().core().feed();
                fastest = std::max(fastest, v);
                if (bench.model().core().busy()) last_busy = v;
                if (!bench.idle(1)) return;
            }
        }
    });
    const CardStatus s = host.status();
    report(bench, host, "underrun", ", V " + std::to_string(fastest) + " when the host stopped sending, " +
                                        std::to_string(last_busy) + " at the queue's end");
    EXPECT_TRUE(flagged);
    // the stop ahead (docs/governor.md 3.3): the card slowed down before the queue ran dry
    EXPECT_GT(fastest, 0U);
    EXPECT_LT(static_cast<double>(last_busy), 0.25 * static_cast<double>(fastest));
    EXPECT_FALSE(bench.failed());
    expect_positions(bench, s, program.travel);
}

inline void scenario_abort(CardBench& bench) {
    const Program program = make_program(12, 6);
    Host host(bench);
    host.program = &program;
    host.prepare();
    bool aborted = false;
    host.stream([&] {
        if (aborted || bench.steps() < 200) return;
        aborted = true;
        ASSERT_EQ(host.command(Command::Abort), static_cast<std::uint8_t>(Status::Ok));
        const std::uint64_t before = bench.steps();
        bench.idle(3000);
        EXPECT_EQ(bench.steps(), before);
        const CardStatus s = host.status();
        EXPECT_TRUE(s.state & kStateEstopLatched);
        EXPECT_EQ(s.queue_level, 0U);
        EXPECT_EQ(host.command(Command::Push, push_payload({program.entries[0][0]})), static_cast<std::uint8_t>(Status::NotNow));
        ASSERT_EQ(host.command(Command::Rearm), static_cast<std::uint8_t>(Status::Ok));
        host.restart();
    });
    const CardStatus s = host.status();
    report(bench, host, "abort");
    EXPECT_TRUE(aborted);
    EXPECT_FALSE(bench.failed());
    for (int a = 0; a < kCardAxes; ++a) EXPECT_EQ(s.positions[static_cast<std::size_t>(a)], bench.position(a));
}

// The feed override (docs/card.md, "Feed override"): 50 % from the start, 100 % from the 700th
// step on. The card runs the governor on E of every FULL clocks, so the steps come at about half
// the rate while E is 50; E climbs one percent per RAMP clocks while the feed cruises; the
// lattice path is the planned one.
inline void scenario_override(CardBench& bench) {
    const Program program = make_program(12, 8);
    Host host(bench);
    host.program = &program;
    host.prepare();
    const auto ok = static_cast<std::uint8_t>(Status::Ok);
    // RAMP as the host library computes it for this plan: E's ramp within the acceleration limit
    const std::uint16_t ramp = host::override_ramp_clocks(kPlanFeed, kPlanClockHz, kOverrideFullReset, kPlanAccel);
    ASSERT_EQ(host.command(Command::WriteConfig, config_payload(kRegOverrideRamp, ramp)), ok);
    ASSERT_EQ(host.command(Command::WriteConfig, config_payload(kRegOverrideFull, 250)),
              static_cast<std::uint8_t>(Status::BadCommand));  // FULL is 100 .. 200
    ASSERT_EQ(host.command(Command::Override, {50}), ok);
    // phases: E = 50 (from the first step to the raise), and E = 100 (after it got there)
    std::uint64_t slow_steps = 0, slow_clocks = 0, fast_steps = 0, fast_clocks = 0;
    std::uint64_t mark_steps = 0, mark_clocks = 0;
    bool raised = false, at_full = false;
    int lowest = 1000, highest = 0;
    host.stream([&] {
        const int e = bench.model().effective_override();
        if (bench.steps() > 0) {
            lowest = std::min(lowest, e);
            highest = std::max(highest, e);
        }
        if (!raised && bench.steps() > 0 && mark_steps == 0) {
            mark_steps = bench.steps();
            mark_clocks = bench.clocks();
        }
        if (!raised && bench.steps() >= 700) {
            raised = true;
            slow_steps = bench.steps() - mark_steps;
            slow_clocks = bench.clocks() - mark_clocks;
            EXPECT_EQ(e, 50);
            EXPECT_EQ(host.status().override_effective, 50);  // E as READ_STATUS shows it
            ASSERT_EQ(host.command(Command::Override, {100}), ok);
            EXPECT_EQ(host.command(Command::WriteConfig, config_payload(kRegOverrideFull, 150)),
                      static_cast<std::uint8_t>(Status::NotNow));  // only while idle
        }
        if (raised && !at_full && e == 100 && bench.model().core().busy()) {
            at_full = true;
            mark_steps = bench.steps();
            mark_clocks = bench.clocks();
        }
    });
    if (at_full) {
        fast_steps = bench.steps() - mark_steps;
        fast_clocks = bench.clocks() - mark_clocks;
    }
    const CardStatus s = host.status();
    EXPECT_EQ(s.override_effective, 100);
    const double slow_rate = slow_clocks ? static_cast<double>(slow_steps) / static_cast<double>(slow_clocks) : 0;
    const double fast_rate = fast_clocks ? static_cast<double>(fast_steps) / static_cast<double>(fast_clocks) : 0;
    char extra[160];
    std::snprintf(extra, sizeof extra, ", E from %d to %d %%, steps per 1000 clocks %.2f at 50 %%, %.2f at 100 %%", lowest,
                  highest, 1000 * slow_rate, 1000 * fast_rate);
    report(bench, host, "override", extra);
    EXPECT_TRUE(raised);
    EXPECT_TRUE(at_full) << "E did not reach 100 % while the card moved";
    EXPECT_EQ(lowest, 50);
    EXPECT_EQ(highest, 100);
    EXPECT_GT(fast_steps, 100U);
    EXPECT_LT(slow_rate, 0.7 * fast_rate) << "the steps did not slow down at 50 %";
    EXPECT_FALSE(bench.failed());
    EXPECT_FALSE(s.state & kStateFault);
    expect_positions(bench, s, program.travel);
}

struct CardScenario {
    const char* name;  // for the command line and the trace's file name
    void (*run)(CardBench&);
};

// Every scenario, in the order the benches run them.
inline const std::vector<CardScenario>& card_scenarios() {
    static const std::vector<CardScenario> list = {
        {"stream", scenario_streaming},  {"hold", scenario_hold},         {"estop", scenario_estop},
        {"corrupt", scenario_corrupted_frames}, {"lost", scenario_lost_replies}, {"underrun", scenario_underrun},
        {"abort", scenario_abort},       {"override", scenario_override},
    };
    return list;
}

}  // namespace decas::card::test
