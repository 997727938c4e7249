// test_segment_queue.cpp -- decas::card::SegmentQueue and decas::card::PositionCounters, the
// model alone (the lockstep, test_queue_lockstep.cpp, holds the RTL equal to them): staged words
// stay invisible until a commit, a discard drops them, a write without room is refused and
// flagged, a flush empties, words come out in order on their port with "last", the counts, and
// the position counters' sums, loads and wrap.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "decas/card/position_counters.hpp"
#include "decas/card/segment_queue.hpp"

namespace decas::card {
namespace {

struct Word {
    std::uint32_t data;
    bool port;
    bool last;
};

QueueInput write(const Word& w) {
    QueueInput in;
    in.wr_valid = true;
    in.wr_word = w.data;
    in.wr_port = w.port;
    in.wr_last = w.last;
    return in;
}

QueueInput pulse(bool commit, bool discard, bool flush) {
    QueueInput in;
    in.commit = commit;
    in.discard = discard;
    in.flush = flush;
    return in;
}

// Takes every word the queue offers for `clocks` clocks, both consumers ready.
std::vector<Word> drain(SegmentQueue& q, int clocks) {
    std::vector<Word> out;
    QueueInput in;
    in.ld_ready = in.gv_ready = true;
    for (int c = 0; c < clocks; ++c) {
        const QueueOutputs o = q.outputs();
        EXPECT_FALSE(o.ld_valid && o.gv_valid);
        if (o.ld_valid) out.push_back({o.ld_data, false, o.ld_last});
        if (o.gv_valid) out.push_back({o.gv_data, true, o.gv_last});
        q.clock(in);
    }
    return out;
}

TEST(SegmentQueueModel, StagedWordsAreInvisibleUntilCommit) {
    SegmentQueue q(4);
    for (std::uint32_t i = 0; i < 5; ++i) q.clock(write({100 + i, false, i == 4}));
    for (int c = 0; c < 4; ++c) {
        const QueueOutputs o = q.outputs();
        EXPECT_FALSE(o.ld_valid || o.gv_valid);
        EXPECT_EQ(o.level, 0U);
        EXPECT_EQ(o.staged, 5U);
        EXPECT_EQ(o.free, 11U);
        EXPECT_EQ(o.frames, 0U);
        QueueInput idle;
        idle.ld_ready = idle.gv_ready = true;
        q.clock(idle);
    }
    q.clock(pulse(true, false, false));
    const QueueOutputs o = q.outputs();
    EXPECT_EQ(o.level, 5U);
    EXPECT_EQ(o.staged, 0U);
    EXPECT_EQ(o.frames, 1U);
    EXPECT_TRUE(o.ld_valid);  // fetched at the commit edge
    EXPECT_EQ(o.ld_data, 100U);
    const std::vector<Word> out = drain(q, 10);
    ASSERT_EQ(out.size(), 5U);
    for (std::uint32_t i = 0; i < 5; ++i) {
        EXPECT_EQ(out[i].data, 100 + i);
        EXPECT_EQ(out[i].last, i == 4);
    }
    EXPECT_EQ(q.outputs().level, 0U);
    EXPECT_EQ(q.outputs().frames, 0U);
}

TEST(SegmentQueueModel, CommitIncludesAWriteInTheSameClock) {
    SegmentQueue q(4);
    q.clock(write({1, false, false}));
    QueueInput in = write({2, false, true});
    in.commit = true;
    q.clock(in);
    EXPECT_EQ(q.outputs().level, 2U);
    EXPECT_EQ(q.outputs().staged, 0U);
    const std::vector<Word> out = drain(q, 4);
    ASSERT_EQ(out.size(), 2U);
    EXPECT_EQ(out[1].data, 2U);
    EXPECT_TRUE(out[1].last);
}

TEST(SegmentQueueModel, DiscardDropsTheStagedWordsOnly) {
    SegmentQueue q(4);
    q.clock(write({7, true, true}));
    q.clock(pulse(true, false, false));
    for (std::uint32_t i = 0; i < 3; ++i) q.clock(write({20 + i, false, false}));
    EXPECT_EQ(q.outputs().staged, 3U);
    q.clock(pulse(true, true, false));  // discard wins over commit
    EXPECT_EQ(q.outputs().staged, 0U);
    EXPECT_EQ(q.outputs().level, 1U);
    EXPECT_EQ(q.outputs().free, 15U);
    q.clock(write({30, false, true}));
    q.clock(pulse(true, false, false));
    const std::vector<Word> out = drain(q, 5);
    ASSERT_EQ(out.size(), 2U);
    EXPECT_EQ(out[0].data, 7U);
    EXPECT_TRUE(out[0].port);
    EXPECT_EQ(out[1].data, 30U);
    EXPECT_FALSE(out[1].port);
}

TEST(SegmentQueueModel, AWriteWithoutRoomIsRefusedAndFlagged) {
    SegmentQueue q(2);  // 4 entries
    q.clock(write({1, false, false}));
    q.clock(write({2, false, false}));
    q.clock(pulse(true, false, false));
    q.clock(write({3, false, false}));
    q.clock(write({4, false, true}));
    EXPECT_FALSE(q.outputs().wr_room);
    EXPECT_EQ(q.outputs().free, 0U);
    EXPECT_FALSE(q.outputs().wr_overflow);
    q.clock(write({5, false, true}));  // refused
    EXPECT_TRUE(q.outputs().wr_overflow);
    EXPECT_EQ(q.outputs().staged, 2U);
    q.clock(pulse(true, false, false));
    EXPECT_TRUE(q.outputs().wr_overflow);  // sticky across a commit
    const std::vector<Word> out = drain(q, 6);
    ASSERT_EQ(out.size(), 4U);
    for (std::uint32_t i = 0; i < 4; ++i) EXPECT_EQ(out[i].data, i + 1);
    q.clock(pulse(false, true, false));
    EXPECT_FALSE(q.outputs().wr_overflow);
}

TEST(SegmentQueueModel, FlushEmptiesCommittedAndStaged) {
    SegmentQueue q(4);
    for (std::uint32_t i = 0; i < 4; ++i) q.clock(write({i, i % 2 == 1, true}));
    q.clock(pulse(true, false, false));
    q.clock(write({9, false, false}));
    q.clock(write({10, false, false}));
    EXPECT_EQ(q.outputs().level, 4U);
    EXPECT_EQ(q.outputs().staged, 2U);
    EXPECT_EQ(q.outputs().frames, 2U);
    q.clock(pulse(false, false, true));
    const QueueOutputs o = q.outputs();
    EXPECT_EQ(o.level, 0U);
    EXPECT_EQ(o.staged, 0U);
    EXPECT_EQ(o.frames, 0U);
    EXPECT_EQ(o.free, 16U);
    EXPECT_FALSE(o.ld_valid || o.gv_valid);
    EXPECT_TRUE(drain(q, 4).empty());
}

TEST(SegmentQueueModel, WordsGoToTheirPortInOrderAndWaitForTheirConsumer) {
    SegmentQueue q(4);
    const std::vector<Word> words = {{1, true, false}, {2, true, true}, {3, false, false}, {4, false, false}, {5, false, true}};
    for (const Word& w : words) q.clock(write(w));
    q.clock(pulse(true, false, false));
    // only the image consumer is ready: the profile at the head blocks everything
    QueueInput ld_only;
    ld_only.ld_ready = true;
    for (int c = 0; c < 3; ++c) {
        const QueueOutputs o = q.outputs();
        EXPECT_TRUE(o.gv_valid);
        EXPECT_FALSE(o.ld_valid);
        EXPECT_EQ(o.gv_data, 1U);
        q.clock(ld_only);
    }
    const std::vector<Word> out = drain(q, 8);
    ASSERT_EQ(out.size(), words.size());
    for (std::size_t i = 0; i < words.size(); ++i) {
        EXPECT_EQ(out[i].data, words[i].data);
        EXPECT_EQ(out[i].port, words[i].port);
        EXPECT_EQ(out[i].last, words[i].last);
    }
}

TEST(SegmentQueueModel, AConsumerAlwaysReadyGetsOneWordPerClock) {
    SegmentQueue q(3);
    QueueInput in;
    in.ld_ready = in.gv_ready = true;
    std::uint32_t next = 0, seen = 0;
    int clocks_with_level = 0, clocks_with_word = 0;
    // pushes of 3 words staged one clock, committed the next, while the consumer takes
    for (int c = 0; c < 200; ++c) {
        const QueueOutputs o = q.outputs();
        if (o.level > 0 && c > 3) {
            ++clocks_with_level;
            clocks_with_word += (o.ld_valid || o.gv_valid) ? 1 : 0;
        }
        if (o.ld_valid || o.gv_valid) {
            EXPECT_EQ(o.ld_data, seen++);
        }
        QueueInput step = in;
        if (c % 3 != 2 && o.wr_room && c < 180) {
            step.wr_valid = true;
            step.wr_word = next++;
            step.wr_port = (next / 3) % 2 == 0;
            step.wr_last = c % 3 == 1;
        }
        step.commit = c % 3 == 2;
        q.clock(step);
    }
    EXPECT_GT(clocks_with_level, 100);
    EXPECT_EQ(clocks_with_word, clocks_with_level);
    EXPECT_EQ(seen, next);
}

TEST(SegmentQueueModel, RejectsABadDepth) {
    EXPECT_THROW(SegmentQueue(1), std::invalid_argument);
    EXPECT_THROW(SegmentQueue(15), std::invalid_argument);
    EXPECT_EQ(SegmentQueue(14).capacity(), 16384U);
}

TEST(PositionCountersModel, CountsEventsAndLoads) {
    PositionCounters p(2, 32);
    CounterInput in;
    for (int i = 0; i < 10; ++i) {
        in.step_event = 0b11;
        in.step_negative = i < 3 ? 0b10 : 0b00;  // axis 1: 3 negative, 7 positive
        p.clock(in);
    }
    EXPECT_EQ(p.position(0), 10);
    EXPECT_EQ(p.position(1), 4);
    in = {};
    in.load = 0b01;
    in.step_event = 0b11;
    in.load_value = {static_cast<std::uint32_t>(-5), 0};
    p.clock(in);  // the load wins over axis 0's event
    EXPECT_EQ(p.position(0), -5);
    EXPECT_EQ(p.position(1), 5);
    in = {};
    in.step_event = 0b01;
    in.step_negative = 0b01;
    p.clock(in);
    EXPECT_EQ(p.position(0), -6);
    EXPECT_EQ(p.outputs()[0], 0xFFFFFFFAU);
    in = {};
    in.reset = true;
    p.clock(in);
    EXPECT_EQ(p.position(0), 0);
    EXPECT_EQ(p.position(1), 0);
}

TEST(PositionCountersModel, WrapsAsTwosComplement) {
    PositionCounters p(1, 8);
    CounterInput in;
    in.load = 1;
    in.load_value = {127};
    p.clock(in);
    in = {};
    in.step_event = 1;
    p.clock(in);
    EXPECT_EQ(p.position(0), -128);
    EXPECT_EQ(p.outputs()[0], 0x80U);
    in.step_negative = 1;
    p.clock(in);
    EXPECT_EQ(p.position(0), 127);
    EXPECT_THROW(PositionCounters(0, 8), std::invalid_argument);
    EXPECT_THROW(PositionCounters(1, 7), std::invalid_argument);
    EXPECT_THROW(PositionCounters(1, 33), std::invalid_argument);
}

}  // namespace
}  // namespace decas::card
