// test_queue_lockstep.cpp -- rtl/decas_segment_queue.v and rtl/decas_position_counters.v,
// verilated, in lockstep with the model (decas::card::SegmentQueue, decas::card::PositionCounters)
// at every clock: every output compared before every edge. The queue is driven by a random link
// (staged pushes of random length with gaps, commit or discard after them, now and then in the
// clock of the last word, pulses at odd times, writes without room, flushes, resets) and random
// consumers (ready random, or always); the counters by random step events, loads and resets.
// On a mismatch: the clock, the signal, expected and actual, and the VCD trace is kept. Prints
// "matched N clocks, M words" ("M steps" for the counters) and fails on zero. A consumer that is
// always ready must receive one word per clock across frames while committed words remain.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Vdecas_position_counters.h"
#include "Vdecas_segment_queue.h"
#include "decas/card/position_counters.hpp"
#include "decas/card/segment_queue.hpp"
#include "decas/test/verilated_harness.hpp"

namespace decas::card {
namespace {

constexpr int kDepthLog2 = DECAS_QUEUE_DEPTH_LOG2;
constexpr int kAxes = DECAS_COUNTERS_AXES;
constexpr int kPositionBits = DECAS_COUNTERS_POSITION_BITS;

using decas::test::VerilatedHarness;

class QueueBench {
public:
    explicit QueueBench(const std::string& trace_name) : harness_(trace_name), model_(kDepthLog2) {
        QueueInput in;
        in.reset = true;
        cycle(in);
        clocks_ = 0;
    }

    struct Seen {
        bool ok = true;
        QueueOutputs out;  // the outputs before the edge
    };
    Seen cycle(const QueueInput& in) {
        Vdecas_segment_queue& r = harness_.rtl();
        r.i_reset = in.reset;
        r.i_wr_valid = in.wr_valid;
        r.i_wr_word = in.wr_word;
        r.i_wr_port = in.wr_port;
        r.i_wr_last = in.wr_last;
        r.i_commit = in.commit;
        r.i_discard = in.discard;
        r.i_flush = in.flush;
        r.i_ld_ready = in.ld_ready;
        r.i_gv_ready = in.gv_ready;
        r.eval();
        const QueueOutputs want = model_.outputs();
        const decas::test::Where c{clocks_};
        const bool ok = harness_.compare(c, "o_ld_valid", want.ld_valid, r.o_ld_valid) &&
                        harness_.compare(c, "o_ld_data", want.ld_data, r.o_ld_data) &&
                        harness_.compare(c, "o_ld_last", want.ld_last, r.o_ld_last) &&
                        harness_.compare(c, "o_gv_valid", want.gv_valid, r.o_gv_valid) &&
                        harness_.compare(c, "o_gv_data", want.gv_data, r.o_gv_data) &&
                        harness_.compare(c, "o_gv_last", want.gv_last, r.o_gv_last) &&
                        harness_.compare(c, "o_level", want.level, r.o_level) &&
                        harness_.compare(c, "o_free", want.free, r.o_free) &&
                        harness_.compare(c, "o_staged", want.staged, r.o_staged) &&
                        harness_.compare(c, "o_frames", want.frames, r.o_frames) &&
                        harness_.compare(c, "o_wr_room", want.wr_room, r.o_wr_room) &&
                        harness_.compare(c, "o_wr_overflow", want.wr_overflow, r.o_wr_overflow);
        if (!in.reset && !in.flush && ((want.ld_valid && in.ld_ready) || (want.gv_valid && in.gv_ready))) ++words_;
        model_.clock(in);
        harness_.edge();
        ++clocks_;
        return {ok, want};
    }
    // The outputs in this clock, before the edge (they do not depend on this clock's inputs).
    QueueOutputs peek() const { return model_.outputs(); }
    std::uint64_t clocks() const { return clocks_; }
    std::uint64_t words() const { return words_; }

private:
    VerilatedHarness<Vdecas_segment_queue> harness_;
    SegmentQueue model_;
    std::uint64_t clocks_ = 0, words_ = 0;
};

// The host link: pushes of frames, staged word by word, then committed or discarded.
class RandomLink {
public:
    RandomLink(std::uint64_t seed, bool respects_room) : rng_(seed), respects_room_(respects_room) {}
    void drive(QueueInput& in, const QueueOutputs& seen) {
        if (left_ == 0 && wait_ == 0) {
            if (rng_() % 4 == 0) return;  // idle clock
            left_ = 1 + static_cast<int>(rng_() % (rng_() % 5 == 0 ? 24 : 8));
            wait_ = static_cast<int>(rng_() % 4);  // clocks between the last word and the commit
            frame_left_ = 0;
        }
        if (left_ > 0) {
            if (rng_() % 5 == 0) return;  // a gap in the push
            if (respects_room_ && !seen.wr_room) {
                // the command unit would have refused a push this long; give it up
                if (seen.level == 0) {
                    left_ = wait_ = 0;
                    in.discard = true;
                }
                return;
            }
            if (frame_left_ == 0) {
                frame_left_ = 1 + static_cast<int>(rng_() % 6);
                port_ = rng_() % 3 == 0;
            }
            in.wr_valid = true;
            in.wr_word = static_cast<std::uint32_t>(rng_());
            in.wr_port = port_;
            in.wr_last = --frame_left_ == 0 || left_ == 1;
            if (in.wr_last) frame_left_ = 0;
            if (--left_ > 0 || wait_ > 0) return;
        } else if (--wait_ > 0) {
            return;
        }
        // the push is over: its CRC decides
        if (rng_() % 5 == 0) in.discard = true;
        else in.commit = true;
        wait_ = 0;
    }

private:
    std::mt19937_64 rng_;
    bool respects_room_;
    int left_ = 0, wait_ = 0, frame_left_ = 0;
    bool port_ = false;
};

TEST(SegmentQueue, MatchesTheModelEveryClock) {
    std::mt19937_64 rng(23);
    std::uint64_t clocks = 0, words = 0, idle_clocks = 0, full_clocks = 0, overflow_clocks = 0;
    for (int trial = 0; trial < 48; ++trial) {
        QueueBench bench("segment_queue_trial" + std::to_string(trial) + ".vcd");
        RandomLink link(rng(), trial % 3 != 2);
        std::mt19937_64 consumer(rng());
        // ready per mille of each consumer; trial % 4 == 0: both always ready
        const unsigned ready_ld = trial % 4 == 0 ? 1000 : 200 + 100 * (trial % 8);
        const unsigned ready_gv = trial % 4 == 0 ? 1000 : 900 - 100 * (trial % 8);
        QueueOutputs before;
        bool commit_before = false;
        for (int c = 0; c < 10000; ++c) {
            QueueInput in;
            link.drive(in, bench.peek());
            in.ld_ready = consumer() % 1000 < ready_ld;
            in.gv_ready = consumer() % 1000 < ready_gv;
            if (consumer() % 600 == 0) in.commit = true;  // pulses at odd times
            if (consumer() % 900 == 0) in.discard = true;
            if (consumer() % 1500 == 0) in.flush = true;
            if (consumer() % 4000 == 0) in.reset = true;
            const QueueBench::Seen seen = bench.cycle(in);
            ASSERT_TRUE(seen.ok) << "trial " << trial;
            // A committed word is at the head whenever the queue holds one, except in the clock
            // after a commit of words all written in that clock (nothing staged before it).
            if (c > 0 && seen.out.level > 0 && !seen.out.ld_valid && !seen.out.gv_valid &&
                !(commit_before && before.staged == 0)) {
                ++idle_clocks;
                ADD_FAILURE() << "trial " << trial << ", clock " << c << ": level " << seen.out.level << " but no word offered";
            }
            full_clocks += seen.out.level == (1U << kDepthLog2) ? 1 : 0;
            overflow_clocks += seen.out.wr_overflow ? 1 : 0;
            before = seen.out;
            commit_before = in.commit && !in.discard && !in.flush && !in.reset;
        }
        clocks += bench.clocks();
        words += bench.words();
    }
    std::printf("matched %llu clocks, %llu words (%llu clocks full, %llu with the overflow flag)\n",
                static_cast<unsigned long long>(clocks), static_cast<unsigned long long>(words),
                static_cast<unsigned long long>(full_clocks), static_cast<unsigned long long>(overflow_clocks));
    EXPECT_GT(clocks, 0U);
    EXPECT_GT(words, 0U);
    EXPECT_GT(full_clocks, 0U);
    EXPECT_GT(overflow_clocks, 0U);
    EXPECT_EQ(idle_clocks, 0U);
}

// Frames committed ahead, then a link that keeps pushing at full rate: a consumer always ready
// must see a word in every clock until the queue is empty.
TEST(SegmentQueue, AConsumerAlwaysReadyGetsOneWordPerClock) {
    QueueBench bench("segment_queue_rate.vcd");
    std::mt19937_64 rng(5);
    std::uint32_t next = 0, expect = 0;
    int frame_left = 0;
    bool port = false;
    auto push = [&](QueueInput& in) {
        if (frame_left == 0) {
            frame_left = 1 + static_cast<int>(rng() % 5);
            port = rng() % 2 == 0;
        }
        in.wr_valid = true;
        in.wr_word = next++;
        in.wr_port = port;
        in.wr_last = --frame_left == 0;
        in.commit = in.wr_last;  // the push ends with its frame, committed in its last clock
    };
    // stage and commit 10 words while the consumers wait
    for (int c = 0; c < 10; ++c) {
        QueueInput in;
        push(in);
        in.commit = c == 9;
        if (c == 9) frame_left = 0;
        in.wr_last = in.wr_last || c == 9;
        ASSERT_TRUE(bench.cycle(in).ok);
    }
    QueueInput idle;
    ASSERT_TRUE(bench.cycle(idle).ok);
    std::uint64_t clocks_with_word = 0;
    bool emptied = false;
    for (int c = 0; c < 2000 && !emptied; ++c) {
        QueueInput in;
        in.ld_ready = in.gv_ready = true;
        if (c < 1500) push(in);
        const QueueBench::Seen seen = bench.cycle(in);
        ASSERT_TRUE(seen.ok);
        if (seen.out.level == 0) {
            emptied = true;
            break;
        }
        ASSERT_TRUE(seen.out.ld_valid || seen.out.gv_valid) << "idle clock " << c << " with level " << seen.out.level;
        ASSERT_EQ(seen.out.ld_data, expect) << "clock " << c;
        ++expect;
        ++clocks_with_word;
    }
    EXPECT_TRUE(emptied);
    EXPECT_GE(clocks_with_word, 1500U);
    std::printf("one word per clock for %llu clocks\n", static_cast<unsigned long long>(clocks_with_word));
}

class CounterBench {
public:
    explicit CounterBench(const std::string& trace_name) : harness_(trace_name), model_(kAxes, kPositionBits) {
        CounterInput in;
        in.reset = true;
        cycle(in);
        clocks_ = 0;
    }
    bool cycle(const CounterInput& in) {
        Vdecas_position_counters& r = harness_.rtl();
        r.i_reset = in.reset;
        r.i_step_event = in.step_event;
        r.i_step_negative = in.step_negative;
        r.i_load = in.load;
        std::uint64_t packed = 0;
        for (int a = 0; a < kAxes && !in.load_value.empty(); ++a) {
            packed |= static_cast<std::uint64_t>(in.load_value[a] & ((1U << kPositionBits) - 1)) << (a * kPositionBits);
        }
        r.i_load_value = packed;
        r.eval();
        bool ok = true;
        for (int a = 0; a < kAxes && ok; ++a) {
            const std::uint64_t got = (static_cast<std::uint64_t>(r.o_position) >> (a * kPositionBits)) & ((1U << kPositionBits) - 1);
            ok = harness_.compare(decas::test::Where{clocks_, -1, a}, "o_position", model_.outputs()[a], got);
        }
        for (int a = 0; a < kAxes; ++a) steps_ += (in.step_event >> a) & 1U;
        model_.clock(in);
        harness_.edge();
        ++clocks_;
        return ok;
    }
    std::uint64_t clocks() const { return clocks_; }
    std::uint64_t steps() const { return steps_; }
    const PositionCounters& model() const { return model_; }

private:
    VerilatedHarness<Vdecas_position_counters> harness_;
    PositionCounters model_;
    std::uint64_t clocks_ = 0, steps_ = 0;
};

TEST(PositionCounters, MatchesTheModelEveryClock) {
    static_assert(kAxes * kPositionBits <= 64, "the bench packs o_position into 64 bits");
    std::mt19937_64 rng(31);
    std::uint64_t clocks = 0, steps = 0;
    int wraps = 0;
    for (int trial = 0; trial < 8; ++trial) {
        CounterBench bench("position_counters_trial" + std::to_string(trial) + ".vcd");
        const unsigned event_per_mille = 100 + 100 * trial;
        const unsigned negative_per_mille = 100 * (trial % 5) + 50;  // a drift either way: wraps
        std::vector<std::int64_t> before(kAxes, 0);
        for (int c = 0; c < 5000; ++c) {
            CounterInput in;
            for (int a = 0; a < kAxes; ++a) {
                if (rng() % 1000 < event_per_mille) in.step_event |= 1U << a;
                if (rng() % 1000 < negative_per_mille) in.step_negative |= 1U << a;  // also without an event
                if (rng() % 700 == 0) in.load |= 1U << a;
            }
            if (in.load != 0) {
                for (int a = 0; a < kAxes; ++a) in.load_value.push_back(static_cast<std::uint32_t>(rng()));
            }
            in.reset = rng() % 3000 == 0;
            ASSERT_TRUE(bench.cycle(in)) << "trial " << trial;
            for (int a = 0; a < kAxes; ++a) {
                const std::int64_t now = bench.model().position(a);
                if ((before[a] - now) == (std::int64_t{1} << kPositionBits) - 1 || (now - before[a]) == (std::int64_t{1} << kPositionBits) - 1) ++wraps;
                before[a] = now;
            }
        }
        clocks += bench.clocks();
        steps += bench.steps();
    }
    std::printf("matched %llu clocks, %llu steps, %d wraps\n", static_cast<unsigned long long>(clocks),
                static_cast<unsigned long long>(steps), wraps);
    EXPECT_GT(clocks, 0U);
    EXPECT_GT(steps, 0U);
    EXPECT_GT(wraps, 0);
}

}  // namespace
}  // namespace decas::card
