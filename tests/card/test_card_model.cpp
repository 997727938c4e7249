// test_card_model.cpp -- the card top's model on its own (docs/card.md, "Card top"): the load
// framing, the image decoding, the profile words, and the whole card model driven at its pins
// by the host library's link client (model only: these also run in the sanitizer tree).
#include <algorithm>
#include <cstdio>
#include <random>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "card_link_cmd.hpp"
#include "decas/card/card.hpp"
#include "decas/card/core_model.hpp"
#include "decas/host/card_session.hpp"
#include "decas/host/link_client.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/setup.hpp"
#include "spi_master.hpp"

namespace decas::card::test {
namespace {

TEST(CardFrameBuffer, CompletesMarkedFramesAndRejectsEarlyAndMissingMarks) {
    FrameBuffer b(3);
    EXPECT_FALSE(b.clock(false, true, 1, false, false));
    EXPECT_FALSE(b.clock(false, true, 2, false, false));
    EXPECT_TRUE(b.clock(false, true, 3, true, false));
    EXPECT_TRUE(b.pending());
    EXPECT_FALSE(b.ready(false));
    EXPECT_EQ(b.frame(), (std::vector<std::uint32_t>{1, 2, 3}));
    EXPECT_FALSE(b.clock(false, true, 9, true, true));  // not accepted while pending; taken
    EXPECT_FALSE(b.pending());
    // early mark: rejected, the next word starts a new frame
    EXPECT_FALSE(b.clock(false, true, 4, true, false));
    EXPECT_TRUE(b.error());
    EXPECT_FALSE(b.clock(false, true, 5, false, false));
    EXPECT_FALSE(b.error());
    EXPECT_FALSE(b.clock(false, true, 6, false, false));
    EXPECT_TRUE(b.clock(false, true, 7, true, false));
    EXPECT_EQ(b.frame(), (std::vector<std::uint32_t>{5, 6, 7}));
    b.clock(false, false, 0, false, true);
    // missing mark: rejected at the third word, the words up to the next mark skipped
    b.clock(false, true, 1, false, false);
    b.clock(false, true, 2, false, false);
    EXPECT_FALSE(b.clock(false, true, 3, false, false));
    EXPECT_TRUE(b.error());
    EXPECT_FALSE(b.clock(false, true, 4, true, false));  // the end of the bad frame
    EXPECT_FALSE(b.pending());
    EXPECT_THROW(FrameBuffer(1), std::invalid_argument);
}

TEST(CardCoreModel, AnImageDecodesToTheCascadeItWasMadeFrom) {
    CoreConfig core;
    core.degree = 3;
    core.axes = 3;
    core.m_max = 12;
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<std::int64_t> coord(-500, 500);
    for (int trial = 0; trial < 20; ++trial) {
        Segment s;
        for (int k = 0; k < 4; ++k) s.points.push_back({coord(rng), coord(rng), coord(rng)});
        const int m = std::min(std::max(velocity_m(s), 1), core.m_max);
        if (velocity_m(s) > core.m_max) continue;
        const auto image = make_load_image(s, m, 7, core);
        auto decoded = exact_cascade_from_image(image, core);
        auto reference = make_cascade(s, Mode::Exact, m, core.degree);
        ASSERT_EQ(decoded->iterations(), reference->iterations());
        for (std::uint64_t i = 0; i < reference->iterations(); ++i) {
            ASSERT_EQ(decoded->step(), reference->step()) << "trial " << trial << ", iteration " << i;
        }
    }
    std::vector<std::uint32_t> bad(static_cast<std::size_t>(core.words_per_segment()), 0);
    EXPECT_THROW(exact_cascade_from_image(bad, core), std::invalid_argument);  // m = 0
    bad.pop_back();
    EXPECT_THROW(exact_cascade_from_image(bad, core), std::invalid_argument);  // a word short
}

TEST(CardCoreModel, ProfileWordsKeepTheFeedWidthAndAllOfKd) {
    governor::SegmentProfile p{0x123456789ULL, 0x42ULL, 0x7ULL, 0xFFFFFFF0U};
    auto words = governor::profile_words(p);
    const int vw = governor::GovernorConfig{3}.feed_width();
    ASSERT_GT(vw, 32);
    ASSERT_LT(vw, 64);
    words[1] |= ~((1U << (vw - 32)) - 1);  // bits above VW are ignored
    words[3] |= 1U << 31;
    const governor::SegmentProfile q = profile_from_words(words, 3);
    EXPECT_EQ(q, p);
    words.pop_back();
    EXPECT_THROW(profile_from_words(words, 3), std::invalid_argument);
}

// The card model alone, at its pins, under the link client.
class ModelTransport final : public host::Transport {
public:
    explicit ModelTransport(Card& card) : card_(card) {}
    std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) override {
        std::vector<std::uint8_t> bytes(mosi.begin(), mosi.end());
        SpiMaster master(bytes, 4, bytes.size(), 2);
        while (!master.done()) {
            const bool miso = card_.outputs().miso;
            const SpiPins p = master.pins();
            card_.clock(CardPins{p.sclk, p.cs_n, p.mosi, false});
            master.clock(miso);
        }
        std::vector<std::uint8_t> out = master.miso_bytes();
        out.resize(bytes.size(), 0);
        return out;
    }
    std::size_t max_transaction_bytes() const override { return 4096; }
    void idle_clocks(int clocks) {
        for (int i = 0; i < clocks; ++i) card_.clock(CardPins{});
    }

private:
    Card& card_;
};

TEST(CardModel, RunsTwoSegmentsToTheirEndUnderTheLinkClient) {
    CardConfig config;
    config.m_max = 12;
    config.queue_depth_log2 = 7;
    Card card(config);
    ModelTransport transport(card);
    host::LinkClient client(transport);
    const auto ok = static_cast<std::uint8_t>(Status::Ok);
    EXPECT_EQ(client.exchange(Command::Start, {}).status, static_cast<std::uint8_t>(Status::NotNow));  // latched after reset
    ASSERT_EQ(client.exchange(Command::Rearm, {}).status, ok);

    Path path;
    path.axes = {"x", "y", "z"};
    for (const std::vector<Point>& points : {std::vector<Point>{{0, 0, 0}, {30, 10, -5}, {50, 40, -20}, {60, 70, -10}},
                                             std::vector<Point>{{60, 70, -10}, {70, 100, 0}, {40, 110, 10}, {20, 100, 25}}}) {
        Segment s;
        s.points = points;
        path.segments.push_back(s);
    }
    std::vector<int> ms;
    for (const Segment& s : path.segments) ms.push_back(velocity_m(s));
    governor::FeedRequest request;
    request.feed = 4e5;
    request.accel = 4e9;
    request.clock_hz = 48e6;
    const auto plan = governor::plan_governor(path, ms, governor::GovernorConfig{3}, request);
    std::vector<QueueWrite> entries;
    for (std::size_t s = 0; s < path.segments.size(); ++s) {
        const auto segment = segment_entries(governor::profile_words(plan.profiles[s]),
                                             make_load_image(path.segments[s], ms[s], static_cast<std::uint32_t>(s), config.core()));
        entries.insert(entries.end(), segment.begin(), segment.end());
    }
    for (std::size_t i = 0; i < entries.size(); i += 40) {
        const std::vector<QueueWrite> chunk(entries.begin() + static_cast<std::ptrdiff_t>(i),
                                            entries.begin() + static_cast<std::ptrdiff_t>(std::min(entries.size(), i + 40)));
        ASSERT_EQ(client.exchange(Command::Push, push_payload(chunk)).status, ok);
    }
    ASSERT_EQ(client.exchange(Command::Start, {}).status, ok);
    for (int i = 0; i < 200 && (card.core().busy() || card.queue().outputs().level > 0); ++i) transport.idle_clocks(5000);
    const Reply status = client.exchange(Command::ReadStatus, {}, status_reply_bytes(3));
    ASSERT_EQ(status.status, ok);
    EXPECT_TRUE(status.payload[0] & kStateUnderrun);
    EXPECT_FALSE(status.payload[0] & kStateFault);
    const std::vector<std::int64_t> want = {20, 100, 25};
    for (int a = 0; a < 3; ++a) {
        const std::size_t at = kStatusHeadBytes + 4 * static_cast<std::size_t>(a);
        const auto raw = static_cast<std::int32_t>((std::uint32_t{status.payload[at]} << 24) |
                                                   (std::uint32_t{status.payload[at + 1]} << 16) |
                                                   (std::uint32_t{status.payload[at + 2]} << 8) | status.payload[at + 3]);
        EXPECT_EQ(raw, want[static_cast<std::size_t>(a)]) << "axis " << a;
        EXPECT_EQ(card.counters().position(a), want[static_cast<std::size_t>(a)]);
    }
    EXPECT_GT(card.core().iterations(), 0U);
}

// What the governor's feed did while the queue ran dry (docs/governor.md 3.3).
struct DryRun {
    std::uint64_t cruise = 0;      // V before the host stopped sending
    std::uint64_t last = 0;        // V in the last clock the core was busy
    std::uint64_t largest_step = 0;  // the largest change of V from one clock to the next
    std::uint64_t accel = 0;       // a of the profiles
    std::vector<std::int64_t> end; // the positions where it stopped
    std::vector<std::int64_t> final_positions;
};

// A straight line of 8 segments (smooth joins: each segment's exit feed is the cruise feed);
// the host pushes 4, starts, lets the queue run dry, then pushes the rest.
DryRun run_dry(bool stop_ahead) {
    CardConfig config;
    config.m_max = 12;
    config.queue_depth_log2 = 8;
    config.stop_ahead = stop_ahead;
    Card card(config);
    ModelTransport transport(card);
    host::LinkClient client(transport);
    const auto ok = static_cast<std::uint8_t>(Status::Ok);
    EXPECT_EQ(client.exchange(Command::Rearm, {}).status, ok);
    Path path;
    path.axes = {"x", "y", "z"};
    for (int i = 0; i < 8; ++i) {
        Segment s;
        s.points = {Point{150 * i, 50 * i, 0}, Point{150 * i + 100, 50 * i + 30, 0}, Point{150 * i + 150, 50 * i + 50, 0}};
        path.segments.push_back(s);
    }
    std::vector<int> ms;
    for (const Segment& s : path.segments) ms.push_back(velocity_m(s));
    governor::FeedRequest request;
    request.feed = 2e5;
    request.accel = 2e9;
    request.clock_hz = 48e6;
    const auto plan = governor::plan_governor(path, ms, governor::GovernorConfig{3}, request);
    const auto push = [&](std::size_t s) {
        const auto entries = segment_entries(governor::profile_words(plan.profiles[s]),
                                             make_load_image(path.segments[s], ms[s], static_cast<std::uint32_t>(s), config.core()));
        EXPECT_EQ(client.exchange(Command::Push, push_payload(entries)).status, ok);
    };
    for (std::size_t s = 0; s < 4; ++s) push(s);
    EXPECT_EQ(client.exchange(Command::Start, {}).status, ok);
    DryRun run;
    run.accel = plan.profiles[0].accel;
    std::uint64_t previous = card.core().feed();  // the governor has been running since START's edge
    for (int clock = 0; clock < 2'000'000; ++clock) {
        const bool busy = card.core().busy();
        const std::uint64_t v = card.core().feed();
        run.largest_step = std::max(run.largest_step, v > previous ? v - previous : previous - v);
        previous = v;
        if (card.core().governor().control().segment_iterations() > 0 && card.outputs().tag == 1) run.cruise = std::max(run.cruise, v);
        if (busy) run.last = v;
        if (!busy && clock > 1000) break;
        transport.idle_clocks(1);
    }
    for (int a = 0; a < 3; ++a) run.end.push_back(card.counters().position(a));
    for (std::size_t s = 4; s < 8; ++s) push(s);
    for (int i = 0; i < 400 && (card.core().busy() || card.queue().outputs().level > 0); ++i) transport.idle_clocks(5000);
    for (int a = 0; a < 3; ++a) run.final_positions.push_back(card.counters().position(a));
    return run;
}

TEST(CardModel, TheQueueRunningDryIsMetAtTheFloorSpeedNotAtTheCruise) {
    const DryRun with = run_dry(true);
    const DryRun without = run_dry(false);
    std::printf("V at cruise %llu, in the last busy clock %llu with the stop ahead, %llu without; largest step %llu, a %llu\n",
                static_cast<unsigned long long>(with.cruise), static_cast<unsigned long long>(with.last),
                static_cast<unsigned long long>(without.last), static_cast<unsigned long long>(with.largest_step),
                static_cast<unsigned long long>(with.accel));
    ASSERT_GT(with.cruise, 0U);
    // The stop ahead slows to the floor (a stopping distance of half a BLU over G) before the
    // queue's end; without it the tool is still at the segment's exit feed, the cruise.
    EXPECT_LT(static_cast<double>(with.last), 0.25 * static_cast<double>(with.cruise));
    EXPECT_GT(static_cast<double>(without.last), 0.9 * static_cast<double>(without.cruise));
    // never more than the acceleration per clock, and both stop at the end of the 4th segment
    EXPECT_LE(with.largest_step, with.accel);
    EXPECT_EQ(with.end, (std::vector<std::int64_t>{600, 200, 0}));
    EXPECT_EQ(without.end, with.end);
    // and go on when segments arrive, to the path's end
    EXPECT_EQ(with.final_positions, (std::vector<std::int64_t>{1200, 400, 0}));
    EXPECT_EQ(without.final_positions, with.final_positions);
}

TEST(CardModel, ReadInfoNamesTheCardAndASessionPlannedForAnotherIsRefusedBeforeItMoves) {
    CardConfig config;
    config.m_max = 12;
    config.frac_bits = 4;
    config.queue_depth_log2 = 7;
    config.max_payload = 300;
    Card card(config);
    ModelTransport transport(card);
    host::LinkClient client(transport);
    const CardConfig read = host::read_card_config(client);
    EXPECT_EQ(read.info(), config.info());
    EXPECT_EQ(host::describe(read), "degree 3, 3 axes, M_MAX 12, FRAC_BITS 4, 128 queue entries, 16 timing bits, payload 300");
    CardConfig other = config;
    other.m_max = 20;
    host::CardSession session(client, transport, other);
    try {
        session.prepare({});
        ADD_FAILURE() << "a card of another M_MAX was taken";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("the card is built as degree 3, 3 axes, M_MAX 12"), std::string::npos)
            << error.what();
        EXPECT_NE(std::string(error.what()).find("planned for degree 3, 3 axes, M_MAX 20"), std::string::npos) << error.what();
    }
    // nothing was sent after READ_INFO: the card is still latched as after reset
    EXPECT_TRUE(card.outputs().state & kStateEstopLatched);
    host::CardSession right(client, transport, config);
    right.prepare({});
    EXPECT_FALSE(card.outputs().state & kStateEstopLatched);
}

TEST(CardModel, ParametersTheRtlRejectsAreRefused) {
    CardConfig c;
    c.max_payload = 4;
    EXPECT_THROW(Card{c}, std::invalid_argument);
    c = CardConfig{};
    c.queue_depth_log2 = 15;
    EXPECT_THROW(Card{c}, std::invalid_argument);
    c = CardConfig{};
    c.axes = 7;
    EXPECT_THROW(Card{c}, std::invalid_argument);
}

}  // namespace
}  // namespace decas::card::test
