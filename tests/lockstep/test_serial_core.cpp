// test_serial_core.cpp -- the serial datapath (rtl/decas_serial_core.v, docs/rtl.md "Serial
// datapath"), verilated, against the model iteration by iteration: every o_tick carries the step
// of every axis, o_seg_last and o_tag of the model's next iteration (decas::Cascade, the same
// arithmetic as the parallel core), and comes exactly serial_clocks_per_iteration() - 1 edges
// after the edge that started it. With the run input held high and the next image pending, the
// ticks are serial_clocks_per_iteration() apart across segment joins (no idle iteration). The
// faults (velocity rule at load and mid-segment, bad m, bad degree) and the load framing are
// checked too. Each run prints "matched N iterations, M steps" and fails on zero; on a mismatch
// it prints clock, segment, iteration, axis, expected and actual, and keeps its VCD trace.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "Vdecas_serial_core.h"
#include "decas/kernel/cascade.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/path.hpp"
#include "decas/test/verilated_harness.hpp"
#include "lockstep.hpp"

namespace decas::tb {
namespace {

constexpr int kDegree = DECAS_SERIAL_DEGREE;
constexpr int kAxes = DECAS_SERIAL_AXES;
constexpr int kMMax = DECAS_SERIAL_M_MAX;
constexpr int kFrac = DECAS_SERIAL_FRAC_BITS;

using Expectation = IterationExpectation;

struct Frame {
    std::vector<std::uint32_t> words;
    std::optional<std::size_t> last_mark;  // word with i_ld_last (default: the last word)
    bool marked(std::size_t i) const { return last_mark ? i == *last_mark : i + 1 == words.size(); }
};

struct RunOptions {
    std::uint64_t seed = 1;
    double ce_share = 1.0;      // share of clocks with i_ce high
    double valid_share = 1.0;   // share of clocks a load word is offered
    bool back_to_back = false;  // every tick serial_clocks_per_iteration() after the previous one
    int fault_code = DECAS_FAULT_NONE;
    int ld_errors = 0;
    bool trace = true;          // a VCD of the run (kept if it fails)
    bool no_iterations = false; // the run is expected to perform none (a fault before the first)
    // A reset (3 clocks) after this many iterations (0: none); then the frames from
    // resume_frame on are loaded and `after_reset` is what must come.
    std::uint64_t reset_after_iterations = 0;
    std::size_t resume_frame = 0;
    std::deque<Expectation> after_reset;
};

struct RunFigures {
    std::uint64_t iterations = 0, steps = 0, clocks = 0, joins = 0;
};

class SerialCoreTest : public ::testing::Test {
protected:
    static CoreParams params() { return CoreParams{kDegree, kAxes, kMMax, Mode::Exact, kFrac}; }
    static CoreConfig config() { return to_config(params()); }
    static int period() { return config().serial_clocks_per_iteration(); }
    static std::string name() {
        return "d" + std::to_string(kDegree) + "_a" + std::to_string(kAxes) + "_m" + std::to_string(kMMax) + "_f" +
               std::to_string(kFrac);
    }

    // The model's iterations of `spec` (scale degree DEGREE, the core's fraction bits).
    static void expect_segment(const SegmentSpec& spec, std::uint64_t segment, std::uint32_t tag,
                               std::deque<Expectation>& out) {
        append_iterations(spec, kDegree, kFrac, segment, tag & kTagMask, out);
    }

    RunFigures run(const std::vector<Frame>& frames, std::deque<Expectation> expected, const RunOptions& options) {
        const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        // Random initial values (registers and RAMs): nothing may depend on them.
        decas::test::VerilatedHarness<Vdecas_serial_core> harness(
            options.trace ? "serial_" + name() + "_" + test + ".vcd" : "", "top", 99, /*rand_reset=*/2);
        auto& p = harness.rtl();
        p.i_clk = 0;
        p.i_reset = 1;
        p.eval();
        std::uint64_t cycles = 0;  // clock edges so far
        std::mt19937_64 rng(options.seed);
        std::bernoulli_distribution ce_draw(options.ce_share), valid_draw(options.valid_share);
        const std::uint64_t clocks_per_iteration = static_cast<std::uint64_t>(period());
        RunFigures figures;
        std::deque<std::uint64_t> starts;  // edges that started an iteration
        std::optional<std::uint64_t> last_tick;
        bool last_was_seg_last = false;
        std::string failure;
        const auto fail = [&](const std::string& what) {
            if (failure.empty()) failure = "clock " + std::to_string(cycles) + ": " + what;
        };
        // After a clock (both edges), the registered outputs are those of its rising edge.
        const auto on_edge = [&](const Vdecas_serial_core& t) {
            const std::uint64_t edge = cycles;
            if (!t.o_tick) {
                if (t.o_step != 0 || t.o_dir != 0) fail("o_step/o_dir without o_tick");
                return;
            }
            if (starts.empty()) return fail("an o_tick without a started iteration");
            const std::uint64_t latency = edge - starts.front();
            starts.pop_front();
            if (latency != clocks_per_iteration - 1)
                fail("o_tick " + std::to_string(latency) + " edges after its start, documented " +
                     std::to_string(clocks_per_iteration - 1));
            if (options.back_to_back && last_tick && edge - *last_tick != clocks_per_iteration)
                fail("ticks " + std::to_string(edge - *last_tick) + " clocks apart with i_ce high, documented " +
                     std::to_string(clocks_per_iteration));
            if (last_tick && last_was_seg_last) ++figures.joins;
            last_tick = edge;
            last_was_seg_last = t.o_seg_last != 0;
            if (expected.empty()) return fail("an o_tick beyond the model's iterations");
            const Expectation e = expected.front();
            expected.pop_front();
            const std::string where = "segment " + std::to_string(e.segment) + " iteration " + std::to_string(e.iteration);
            for (int a = 0; a < kAxes; ++a) {
                const bool s = ((t.o_step >> a) & 1U) != 0;
                const bool d = ((t.o_dir >> a) & 1U) != 0;
                const int actual = s ? (d ? -1 : 1) : 0;
                figures.steps += s ? 1 : 0;
                if (!s && d) fail(where + " axis " + std::to_string(a) + ": o_dir without o_step");
                if (e.step_known && actual != e.step[static_cast<std::size_t>(a)])
                    fail(where + " axis " + std::to_string(a) + ": expected step " +
                         std::to_string(e.step[static_cast<std::size_t>(a)]) + ", actual " + std::to_string(actual));
            }
            if ((t.o_seg_last != 0) != e.seg_last) fail(where + ": o_seg_last " + std::to_string(t.o_seg_last));
            if (t.o_tag != e.tag) fail(where + ": expected tag " + std::to_string(e.tag) + ", actual " + std::to_string(t.o_tag));
            ++figures.iterations;
        };

        p.i_reset = 1;
        p.i_ld_valid = 0;
        p.i_ce = 0;
        const auto clock = [&] {
            harness.edge();
            on_edge(p);
            ++cycles;
        };
        for (int i = 0; i < 4; ++i) clock();
        p.i_reset = 0;
        std::size_t frame = 0, word = 0;
        bool reset_done = false;
        std::uint64_t quiet = 0;  // clocks since everything was sent and expected
        std::uint64_t idle = 0;   // clocks without a tick or an accepted word
        const std::uint64_t stall = 100 * clocks_per_iteration + 1000;
        while (quiet < 4 * clocks_per_iteration + 64 && failure.empty()) {
            const bool offer = frame < frames.size() && valid_draw(rng);
            p.i_ld_valid = offer ? 1 : 0;
            p.i_ld_data = offer ? frames[frame].words[word] : 0;
            p.i_ld_last = offer && frames[frame].marked(word) ? 1 : 0;
            p.i_ce = ce_draw(rng) ? 1 : 0;
            p.eval();
            if (p.i_ce && p.o_iter_ready) starts.push_back(cycles);  // the index of the coming edge
            const bool accepted = offer && p.o_ld_ready;
            if (accepted && ++word == frames[frame].words.size()) {
                ++frame;
                word = 0;
            }
            clock();
            if (options.reset_after_iterations != 0 && !reset_done && figures.iterations == options.reset_after_iterations) {
                reset_done = true;
                if (!p.o_busy) fail("the reset came while no segment was active");
                p.i_reset = 1;
                p.i_ld_valid = 0;
                p.i_ce = 0;
                for (int i = 0; i < 3; ++i) clock();  // o_tick must stay low: the iteration in flight is dropped
                p.i_reset = 0;
                expected = options.after_reset;
                starts.clear();
                last_tick.reset();
                last_was_seg_last = false;
                frame = options.resume_frame;
                word = 0;
                idle = 0;
                continue;
            }
            idle = (accepted || p.o_tick) ? 0 : idle + 1;
            if (frame == frames.size() && expected.empty()) ++quiet;
            else if (idle > stall)
                fail("stalled: no tick and no load word for " + std::to_string(stall) + " clocks, " +
                     std::to_string(expected.size()) + " iterations of the model still to come");
        }
        figures.clocks = cycles;
        std::printf("[serial %s %s] matched %llu iterations, %llu steps (%llu clocks, %d per iteration, %llu joins)\n",
                    name().c_str(), test.c_str(), static_cast<unsigned long long>(figures.iterations),
                    static_cast<unsigned long long>(figures.steps), static_cast<unsigned long long>(figures.clocks),
                    period(), static_cast<unsigned long long>(figures.joins));
        if (!failure.empty()) harness.fail(failure);
        EXPECT_TRUE(expected.empty()) << expected.size() << " iterations of the model did not come";
        if (options.no_iterations) {
            EXPECT_EQ(figures.iterations, 0U);
        } else {
            EXPECT_GT(figures.iterations, 0U) << "nothing was compared";
        }
        EXPECT_EQ(p.o_fault != 0, options.fault_code != DECAS_FAULT_NONE);
        EXPECT_EQ(static_cast<int>(p.o_fault_code), options.fault_code);
        EXPECT_EQ(static_cast<int>(p.o_ld_errors), options.ld_errors);
        return figures;
    }

    static Frame frame_of(const std::vector<std::uint32_t>& image) { return Frame{image, std::nullopt}; }

    // A segment that stands still on every axis (all points at the origin): D_t = 0, so an
    // image edit decides every step.
    // The largest m <= cap whose 2^s still fits an std::int64_t (the edits below build values of 2^s).
    static int m_for_int64(int cap) { return std::max(1, std::min(cap, (61 - kFrac) / kDegree)); }
    static std::vector<std::uint32_t> standing_image(int m, std::uint32_t tag) {
        Segment segment;
        segment.points.assign(2, Point(static_cast<std::size_t>(kAxes), 0));
        segment.fraction_bits = kFrac;
        return make_load_image(segment, m, tag, config());
    }
    // Writes `value` (two's complement, sign-extended over the register's words) into register
    // t of axis 0 of an exact image.
    static void set_register(std::vector<std::uint32_t>& image, int t, std::int64_t value) {
        const CoreConfig c = config();
        std::size_t at = 1;
        for (int k = 0; k < t; ++k) at += static_cast<std::size_t>(c.words_of_register(k));
        for (int w = 0; w < c.words_of_register(t); ++w) {
            const int shift = 32 * w;
            image[at + static_cast<std::size_t>(w)] =
                shift >= 64 ? (value < 0 ? 0xFFFFFFFFU : 0U) : static_cast<std::uint32_t>(value >> std::min(shift, 63));
        }
    }
    static std::vector<SegmentSpec> random_specs(std::uint64_t seed, int count, int min_m) {
        std::mt19937_64 rng(seed);
        SegmentOptions options;
        options.kind = SegmentKind::Mixed;
        options.m_cap = std::min(kMMax, 9);
        std::vector<SegmentSpec> specs;
        while (static_cast<int>(specs.size()) < count) {
            SegmentSpec spec = random_segment(rng, params(), options);
            if (spec.m >= min_m) specs.push_back(std::move(spec));
        }
        return specs;
    }
};

TEST_F(SerialCoreTest, RandomSegmentsMatchTheModelWithGaps) {
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    const auto specs = random_specs(20261224, 40, 1);
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const auto tag = static_cast<std::uint32_t>(i + 1);
        frames.push_back(frame_of(make_load_image(specs[i].segment, specs[i].m, tag, config())));
        expect_segment(specs[i], i, tag, expected);
    }
    RunOptions options;
    options.seed = 5;
    options.ce_share = 0.6;
    options.valid_share = 0.7;
    run(frames, std::move(expected), options);
}

TEST_F(SerialCoreTest, BackToBackAcrossJoinsWithTheRunInputHigh) {
    // m >= 4: a segment lasts 16 periods, longer than its image takes to load, so the next
    // image is always pending at the join.
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    const auto specs = random_specs(77, 24, 4);
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const auto tag = static_cast<std::uint32_t>(0xFFF0 + i);  // wraps past 2^16
        frames.push_back(frame_of(make_load_image(specs[i].segment, specs[i].m, tag, config())));
        expect_segment(specs[i], i, tag, expected);
    }
    ASSERT_LT(config().words_per_segment(), 16 * period());
    RunOptions options;
    options.back_to_back = true;
    const RunFigures figures = run(frames, std::move(expected), options);
    EXPECT_EQ(figures.joins, specs.size() - 1);
}

TEST_F(SerialCoreTest, AResetMidSegmentDropsItAndTheImagesAfterItRun) {
    // Three segments, a reset three iterations into the second (the third is pending or being
    // loaded), then three new segments: they run from the reset state, none of the old ones does.
    const auto before = random_specs(31, 3, 4);
    const auto after = random_specs(32, 3, 1);
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    RunOptions options;
    options.ce_share = 0.8;
    options.valid_share = 0.8;
    for (std::size_t i = 0; i < before.size(); ++i) {
        const auto tag = static_cast<std::uint32_t>(i + 1);
        frames.push_back(frame_of(make_load_image(before[i].segment, before[i].m, tag, config())));
        expect_segment(before[i], i, tag, expected);
    }
    options.reset_after_iterations = (std::uint64_t{1} << before[0].m) + 3;
    options.resume_frame = frames.size();
    for (std::size_t i = 0; i < after.size(); ++i) {
        const auto tag = static_cast<std::uint32_t>(i + 11);
        frames.push_back(frame_of(make_load_image(after[i].segment, after[i].m, tag, config())));
        expect_segment(after[i], 10 + i, tag, options.after_reset);
    }
    const std::uint64_t after_iterations = options.after_reset.size();
    const RunFigures figures = run(frames, std::move(expected), options);
    EXPECT_EQ(figures.iterations, options.reset_after_iterations + after_iterations);
}

TEST_F(SerialCoreTest, TheVelocityLimitItselfRunsAtOneStepPerIteration) {
    // D_1 = +2^s and -2^s (the rule's bounds, D_1 over every word at the top m): a step on
    // every iteration, in the right direction; the other axes stand.
    const int m = m_for_int64(kMMax);
    const int s = kDegree * m + kFrac;
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    for (int sign : {+1, -1}) {
        const auto tag = static_cast<std::uint32_t>(sign > 0 ? 1 : 2);
        auto image = standing_image(m, tag);
        set_register(image, 1, sign * (std::int64_t{1} << s));
        frames.push_back(frame_of(image));
        for (std::uint64_t j = 0; j < (std::uint64_t{1} << m); ++j) {
            Expectation e;
            e.segment = tag - 1;
            e.iteration = j;
            e.step[0] = static_cast<std::int8_t>(sign);
            e.seg_last = j + 1 == (std::uint64_t{1} << m);
            e.tag = tag;
            expected.push_back(e);
        }
    }
    const RunFigures figures = run(frames, std::move(expected), RunOptions{});
    EXPECT_EQ(figures.steps, 2 * (std::uint64_t{1} << m));
}

TEST_F(SerialCoreTest, AVelocityBreakStopsTheCoreBeforeTheIterationThatWouldLoseSteps) {
    // D_1 = 2^s - 2, D_2 = 1: D_1 is 2^s - 1, 2^s, 2^s + 1 after iterations 1, 2, 3, so three
    // iterations run and the fourth is not performed (as on decas_core, docs/rtl.md "Faults").
    if (kDegree < 2) GTEST_SKIP() << "D_1 is constant with DEGREE 1";
    const int m = 3;
    const int s = kDegree * m + kFrac;
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    auto image = standing_image(m, 9);
    set_register(image, 1, (std::int64_t{1} << s) - 2);
    set_register(image, 2, 1);
    frames.push_back(frame_of(image));
    for (std::uint64_t j = 0; j < 3; ++j) {
        Expectation e;
        e.iteration = j;
        e.step_known = false;
        e.tag = 9;
        expected.push_back(e);
    }
    // A further image stays pending: a fault stops every activation.
    frames.push_back(frame_of(standing_image(1, 10)));
    RunOptions options;
    options.fault_code = DECAS_FAULT_VELOCITY;
    run(frames, std::move(expected), options);
}

TEST_F(SerialCoreTest, AnImageBreakingTheVelocityRuleIsNotRun) {
    // A good segment, then one whose loaded D_1 is -2^s - 1: the first runs, the second faults
    // at once (the check reads the flags gathered while the image was loaded).
    const auto specs = random_specs(3, 1, 1);
    std::vector<Frame> frames{frame_of(make_load_image(specs[0].segment, specs[0].m, 1, config()))};
    std::deque<Expectation> expected;
    expect_segment(specs[0], 0, 1, expected);
    const int m = m_for_int64(kMMax - 1);
    auto image = standing_image(m, 2);
    set_register(image, 1, -(std::int64_t{1} << (kDegree * m + kFrac)) - 1);
    frames.push_back(frame_of(image));
    RunOptions options;
    options.fault_code = DECAS_FAULT_VELOCITY;
    run(frames, std::move(expected), options);
}

TEST_F(SerialCoreTest, AVelocityBreakInAWordAboveTheBinaryPointsWordIsSeen) {
    // s = N + F < 32 (m = 1): the word of bit s is word 0, and the break is in word 1 only, where
    // every bit is >= s. Loaded: D_1 = 2^32 faults before its first iteration. Mid-segment:
    // D_1 = 0, D_2 = 2^32 runs one iteration (no step) and faults before the second.
    const CoreConfig c = config();
    const int s = kDegree + kFrac;
    if (c.words_of_register(1) < 2 || s >= 32) GTEST_SKIP() << "D_1 has one word, or s is not in word 0";
    for (const bool mid_segment : {false, true}) {
        SCOPED_TRACE(mid_segment ? "mid-segment" : "loaded");
        if (mid_segment && (kDegree < 2 || c.diff_width(2) < 34)) continue;
        auto image = standing_image(1, 5);
        set_register(image, mid_segment ? 2 : 1, std::int64_t{1} << 32);
        std::deque<Expectation> expected;
        if (mid_segment) {
            Expectation e;
            e.tag = 5;
            expected.push_back(e);  // no step on any axis
        }
        RunOptions options;
        options.fault_code = DECAS_FAULT_VELOCITY;
        options.no_iterations = !mid_segment;
        const RunFigures figures = run({frame_of(image)}, std::move(expected), options);
        EXPECT_EQ(figures.iterations, mid_segment ? 1U : 0U);
    }
}

TEST_F(SerialCoreTest, BadHeadersFault) {
    for (const auto& [bad_m, code] : {std::pair{kMMax + 1, DECAS_FAULT_BAD_M}, std::pair{0, DECAS_FAULT_BAD_DEGREE}}) {
        SCOPED_TRACE(code);
        const auto specs = random_specs(11, 1, 1);
        std::vector<Frame> frames{frame_of(make_load_image(specs[0].segment, specs[0].m, 1, config()))};
        std::deque<Expectation> expected;
        expect_segment(specs[0], 0, 1, expected);
        auto image = standing_image(1, 2);
        if (code == DECAS_FAULT_BAD_M) {
            image[0] = image_header(bad_m, 1, 2);
        } else {
            image[0] &= ~(((1U << DECAS_HDR_DEGREE_BITS) - 1) << DECAS_HDR_DEGREE_LSB);  // degree 0
        }
        frames.push_back(frame_of(image));
        RunOptions options;
        options.fault_code = code;
        run(frames, std::move(expected), options);
    }
}

TEST_F(SerialCoreTest, MisframedImagesAreRejectedAndTheOthersRun) {
    // Frame 2 loses a word (its marker comes early), frame 4 gains one (the marker comes late:
    // the words up to it are skipped). Both are counted and not run; frames 1, 3, 5 run.
    const auto specs = random_specs(99, 5, 1);
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const auto tag = static_cast<std::uint32_t>(i + 1);
        Frame f = frame_of(make_load_image(specs[i].segment, specs[i].m, tag, config()));
        if (i == 1) {
            f.words.erase(f.words.begin() + 2);
        } else if (i == 3) {
            f.words.push_back(0xDEADBEEF);
        } else {
            expect_segment(specs[i], i, tag, expected);
        }
        frames.push_back(std::move(f));
    }
    RunOptions options;
    options.ld_errors = 2;
    options.ce_share = 0.8;
    run(frames, std::move(expected), options);
}

// The soak: not in CTest (DISABLED_), a long random run without a trace, e.g.
//   DECAS_SERIAL_SOAK_SEED=7 DECAS_SERIAL_SOAK_SEGMENTS=5000 \
//     build/tests/lockstep/decas_serial_core_tests_d7_a2_m12_f2 --gtest_also_run_disabled_tests --gtest_filter='*Soak*'
TEST_F(SerialCoreTest, DISABLED_Soak) {
    const auto env = [](const char* name, std::uint64_t fallback) {
        const char* value = std::getenv(name);
        return value != nullptr ? std::stoull(value) : fallback;
    };
    const std::uint64_t seed = env("DECAS_SERIAL_SOAK_SEED", 1);
    const auto count = static_cast<int>(env("DECAS_SERIAL_SOAK_SEGMENTS", 2000));
    std::vector<Frame> frames;
    std::deque<Expectation> expected;
    const auto specs = random_specs(seed, count, 1);
    for (std::size_t i = 0; i < specs.size(); ++i) {
        const auto tag = static_cast<std::uint32_t>(i + 1);
        frames.push_back(frame_of(make_load_image(specs[i].segment, specs[i].m, tag, config())));
        expect_segment(specs[i], i, tag, expected);
    }
    RunOptions options;
    options.seed = seed;
    options.ce_share = 0.9;
    options.valid_share = 0.9;
    options.trace = false;
    std::printf("soak seed %llu, %d segments\n", static_cast<unsigned long long>(seed), count);
    run(frames, std::move(expected), options);
}

}  // namespace
}  // namespace decas::tb
