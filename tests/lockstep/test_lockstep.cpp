// test_lockstep.cpp -- RTL and model in lockstep, every case on every verilated core.
//
// Each test prints "matched N iterations, M steps" and fails on a mismatch or when nothing
// was compared. DECAS_SEED=<n> in the environment changes the seed of every case;
// DECAS_TRACE=<file> (with "{name}" for the test's name) writes a waveform.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "decas/formats/path_json.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/setup.hpp"
#include "decas/sim/cores.hpp"
#include "lockstep.hpp"
#include "test_util.hpp"

namespace decas::tb {
namespace {

std::uint64_t seed_for(const std::string& test) {
    std::uint64_t seed = std::hash<std::string>{}(test) & 0xFFFFFFFFU;  // fixed per test name
    if (const char* env = std::getenv("DECAS_SEED")) seed ^= std::strtoull(env, nullptr, 0);
    return seed;
}

class Lock : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        info_ = find_core(GetParam());
        ASSERT_NE(info_, nullptr) << "no verilated core " << GetParam();
        dut_ = info_->make();
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        name_ = std::string(test->test_suite_name()) + "." + test->name();
        for (char& c : name_) {
            if (c == '/') c = '_';
        }
        const std::string trace = trace_file_from_env(name_);
        if (!trace.empty()) {
            ASSERT_TRUE(dut_->open_trace(trace)) << "cores built without tracing (DECAS_VERILATOR_TRACE=OFF)";
            std::printf("tracing to %s\n", trace.c_str());
        }
    }
    void TearDown() override {
        if (dut_) dut_->close_trace();
    }

    const CoreParams& core() const { return info_->params; }

    // Runs the source in lockstep; fails on a mismatch or when no iteration was compared.
    LockstepStats run(const SegmentSource& source, const StimulusOptions& options, bool expect_iterations = true) {
        const std::uint64_t seed = seed_for(name_);
        Lockstep lock(*dut_, options, seed);
        const bool ok = lock.run(source);
        std::printf("[%s] %s (%llu segments, %llu clocks, %llu resets, seed %llu; corner cases: %s)\n",
                    info_->name.c_str(), lock.summary().c_str(), static_cast<unsigned long long>(lock.stats().segments),
                    static_cast<unsigned long long>(lock.stats().cycles),
                    static_cast<unsigned long long>(lock.stats().resets), static_cast<unsigned long long>(seed),
                    lock.stats().corner_cases().c_str());
        EXPECT_TRUE(ok) << lock.failure() << "\n  seed " << seed << " (DECAS_SEED changes it)";
        if (expect_iterations) {
            EXPECT_GT(lock.stats().iterations, 0U) << "nothing was compared";
        }
        return lock.stats();
    }
    // The first of three random segments gets `value` in its header field [field_lsb, +field_bits):
    // the core must take the image, not run it, raise o_fault with the reason and stay halted
    // (no o_tick, no o_step: every clock is compared) for 2000 clocks.
    LockstepStats run_with_bad_header(std::uint32_t field_lsb, std::uint32_t field_bits, std::uint32_t value);
    // Six random segments; the load frame of the second is altered by `misframe`. The core must
    // reject that frame (and count it), resynchronise, and run the others (compared every clock).
    LockstepStats run_misframed(const std::function<void(Job&)>& misframe);
    // A segment of one axis, other axes 0: the given coordinates of axis 0.
    Segment axis0_segment(std::initializer_list<std::int64_t> coordinates) const {
        Segment seg;
        for (const std::int64_t c : coordinates) {
            Point p(static_cast<std::size_t>(core().axes), 0);
            p[0] = c;
            seg.points.push_back(p);
        }
        return seg;
    }
    SegmentSource random(const SegmentOptions& options, std::uint64_t count) {
        return random_source(seed_for(name_) + 1, core(), options, count);
    }

    const CoreInfo* info_ = nullptr;
    std::unique_ptr<Dut> dut_;
    std::string name_;
};

TEST_P(Lock, WordsPerSegmentMatchesModel) {
    if (dut_->rtl_words_per_segment() < 0) GTEST_SKIP() << "WORDS_PER_SEGMENT is not /*verilator public*/";
    EXPECT_EQ(dut_->rtl_words_per_segment(), to_config(core()).words_per_segment());
}

TEST_P(Lock, RegisterWidthsMatchModel) {
    // X and D_1 (S+1 and S+2 bits, S = DEGREE*M_MAX + FRAC_BITS) as the RTL has them.
    if (dut_->rtl_x_width() < 0) GTEST_SKIP() << "X_WIDTH is not /*verilator public*/";
    const CoreConfig config = to_config(core());
    EXPECT_EQ(dut_->rtl_x_width(), config.x_width());
    EXPECT_EQ(dut_->rtl_diff_width(), config.diff_width(1));
    EXPECT_EQ(config.binary_point_max(), core().degree * core().m_max + core().frac_bits);
    // Rational mode's WR = S + WEIGHT_BITS + 3 (docs/algorithm.md 7.4), every mode's RTL has it.
    if (dut_->rtl_rational_width() >= 0) {
        EXPECT_EQ(dut_->rtl_rational_width(), config.rational_register_width());
    }
}

TEST_P(Lock, RandomSegmentsCarryTheCoresFractionBits) {
    // Exact mode: the random segments are in units of 2^-FRAC_BITS BLU and use those bits (so
    // that a core with FRAC_BITS > 0 is run with fractional control points, not whole BLU).
    const int f = core().mode == Mode::Paper ? 0 : core().frac_bits;
    std::mt19937_64 rng(seed_for(name_) + 8);
    int fractional = 0;
    for (int i = 0; i < 50; ++i) {
        const SegmentSpec spec = random_segment(rng, core(), SegmentOptions{});
        ASSERT_EQ(spec.segment.fraction_bits, f);
        for (const Point& p : spec.segment.points) {
            for (const std::int64_t c : p) fractional += (c & ((std::int64_t{1} << f) - 1)) != 0;
        }
    }
    if (f > 0) {
        EXPECT_GT(fractional, 100) << "few control points with fraction bits";
    } else {
        EXPECT_EQ(fractional, 0);
    }
}

TEST_P(Lock, FractionalLinesLandOnTheRoundedEnd) {
    // Exact mode with FRAC_BITS > 0: lines from x0 to x1 (units of 2^-F BLU) around the ties
    // of the rounding floor(x + 1/2): the steps add up to round(x1) - round(x0).
    const int f = core().frac_bits;
    if (core().mode != Mode::Exact || f == 0) GTEST_SKIP() << "needs exact mode with FRAC_BITS > 0";
    const std::int64_t unit = std::int64_t{1} << f, half = unit / 2;
    std::vector<SegmentSpec> specs;
    std::int64_t expected = 0;
    for (const std::int64_t x0 : {-half - 1, -half, half - 1, half, 3 * unit + half}) {
        for (const std::int64_t x1 : {x0 + 1, x0 + half, x0 + unit + 3, x0 - 7 * unit - half, -x0}) {
            Segment line = axis0_segment({x0, x1});
            line.fraction_bits = f;
            const int m = velocity_m(line);
            if (m > core().m_max) continue;
            expected += std::abs(with_fraction_bits(x1, f, 0) - with_fraction_bits(x0, f, 0));
            specs.push_back(SegmentSpec{line, m});
        }
    }
    const LockstepStats stats = run(list_source(std::move(specs)), StimulusOptions{});
    EXPECT_EQ(stats.steps, static_cast<std::uint64_t>(expected));
}

TEST_P(Lock, BackToBackCeAlwaysHigh) {
    SegmentOptions seg;
    seg.kind = SegmentKind::Mixed;
    run(random(seg, 300), StimulusOptions{});
}

TEST_P(Lock, RandomCeAndLoadGaps) {
    SegmentOptions seg;
    seg.kind = SegmentKind::Mixed;
    StimulusOptions stim;
    stim.ce_probability = 0.6;
    stim.valid_probability = 0.7;
    stim.idle_probability = 0.2;
    run(random(seg, 200), stim);
}

TEST_P(Lock, SparseCeAndSparseLoads) {
    SegmentOptions seg;
    seg.kind = SegmentKind::Mixed;
    seg.m_cap = 7;
    StimulusOptions stim;
    stim.ce_probability = 0.1;
    stim.valid_probability = 0.25;
    run(random(seg, 60), stim);
}

TEST_P(Lock, ResetsInTheMiddleOfSegments) {
    SegmentOptions seg;
    seg.kind = SegmentKind::Mixed;
    StimulusOptions stim;
    stim.ce_probability = 0.8;
    stim.valid_probability = 0.8;
    stim.reset_probability = 0.004;
    const LockstepStats stats = run(random(seg, 300), stim);
    EXPECT_GT(stats.resets, 0U);
}

TEST_P(Lock, OneAxisOnlyOthersMustNotStep) {
    SegmentOptions seg;
    seg.kind = SegmentKind::Random;
    seg.max_axes = 1;
    run(random(seg, 100), StimulusOptions{});
}

TEST_P(Lock, EveryAxisCount) {
    // Segments with 1 .. AXES axes, in turn.
    std::vector<SegmentSpec> specs;
    std::mt19937_64 rng(seed_for(name_) + 2);
    for (int round = 0; round < 8; ++round) {
        for (int axes = 1; axes <= core().axes; ++axes) {
            SegmentOptions seg;
            seg.min_axes = axes;
            seg.max_axes = axes;
            specs.push_back(random_segment(rng, core(), seg));
        }
    }
    StimulusOptions stim;
    stim.ce_probability = 0.9;
    run(list_source(std::move(specs)), stim);
}

TEST_P(Lock, EveryDegreeAndManyM) {
    // Every degree 1..DEGREE, m from the segment's minimum up to 12.
    std::vector<SegmentSpec> specs;
    std::mt19937_64 rng(seed_for(name_) + 3);
    for (int target = 1; target <= std::min(12, core().m_max); ++target) {
        for (int tries = 0; tries < 4; ++tries) {
            SegmentOptions seg;
            seg.m_cap = target;
            SegmentSpec spec = random_segment(rng, core(), seg);
            specs.push_back(std::move(spec));
        }
    }
    run(list_source(std::move(specs)), StimulusOptions{});
}

TEST_P(Lock, CoordinatesNearTheLimit) {
    SegmentOptions seg;
    seg.kind = SegmentKind::NearLimits;
    StimulusOptions stim;
    stim.ce_probability = 0.9;
    stim.valid_probability = 0.9;
    run(random(seg, 200), stim);
}

TEST_P(Lock, LongLegsAtMMax) {
    // Legs of 2^M_MAX / degree: 2^M_MAX iterations (exact: m = M_MAX exactly).
    SegmentOptions seg;
    seg.kind = SegmentKind::LongLegs;
    run(random(seg, 1), StimulusOptions{});
}

TEST_P(Lock, FullSpeedLinesAtMMax) {
    // A line of 2^M_MAX BLU at m = M_MAX steps every iteration: D_1 = +-2^s exactly, the corner
    // where bit s and the sign bit of D_1 differ (positive) or agree (negative). Even axes go
    // up, odd axes down; then the reverse.
    const std::int64_t leg = std::int64_t{1} << core().m_max;
    std::vector<SegmentSpec> specs;
    for (const std::int64_t sign : {1, -1}) {
        Segment line;
        line.points = {Point(static_cast<std::size_t>(core().axes), 0), Point(static_cast<std::size_t>(core().axes), 0)};
        for (int a = 0; a < core().axes; ++a) line.points[1][static_cast<std::size_t>(a)] = (a % 2 == 0 ? sign : -sign) * leg;
        ASSERT_TRUE(m_is_valid(line, core().mode, core().m_max)) << m_problem(line, core().mode, core().m_max);
        specs.push_back(SegmentSpec{line, core().m_max});
    }
    const LockstepStats stats = run(list_source(std::move(specs)), StimulusOptions{});
    EXPECT_EQ(stats.steps, 2U * static_cast<std::uint64_t>(core().axes) * static_cast<std::uint64_t>(leg));
}

TEST_P(Lock, DegenerateSegments) {
    SegmentOptions seg;
    seg.kind = SegmentKind::Degenerate;
    StimulusOptions stim;
    stim.ce_probability = 0.7;
    const LockstepStats stats = run(random(seg, 100), stim);
    EXPECT_EQ(stats.steps, 0U) << "a segment whose points are all equal must not step";
}

TEST_P(Lock, TagWrapsAt16Bits) {
    SegmentOptions seg;
    seg.m_cap = 3;
    StimulusOptions stim;
    stim.first_index = 65536 - 10;
    run(random(seg, 20), stim);
}

TEST_P(Lock, PaperOverflowRaisesFault) {
    if (core().mode != Mode::Paper) GTEST_SKIP() << "exact mode never overflows";
    std::mt19937_64 rng(seed_for(name_) + 4);
    std::optional<SegmentSpec> bad = overflowing_paper_segment(rng, core());
    if (!bad) GTEST_SKIP() << "no overflowing segment for DEGREE " << core().degree;
    std::printf("overflowing segment: %s\n", describe_segment(*bad).c_str());
    SegmentOptions seg;
    std::vector<SegmentSpec> specs{random_segment(rng, core(), seg), *bad, random_segment(rng, core(), seg)};
    StimulusOptions stim;
    stim.clocks_after_fault = 2000;  // every clock compared: no o_tick, no o_step after the fault
    const LockstepStats stats = run(list_source(std::move(specs)), stim);
    EXPECT_EQ(stats.faults, 1U) << "the model's overflow (and the matching o_fault) did not happen";
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_PAPER_OVERFLOW);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, PaperOverflowOfALargeCorrectionRaisesFault) {
    // Degree 4 at m = 2: the level-4 integrand reaches 12 > 2^2. On a core with M_MAX = 2 the
    // corrections 2r = 8 exceed the M_MAX+2-bit integrand's range; the update must not wrap
    // (it used to give -4 and no fault).
    if (core().mode != Mode::Paper) GTEST_SKIP() << "exact mode never overflows";
    if (core().degree < 4 || core().m_max < 2) GTEST_SKIP() << "needs DEGREE >= 4 and M_MAX >= 2";
    Segment seg;
    for (const std::int64_t c : {0, -1, -2, -1, -2}) {
        Point p(static_cast<std::size_t>(core().axes), 0);
        p[0] = c;
        seg.points.push_back(p);
    }
    ASSERT_FALSE(m_is_valid(seg, Mode::Paper, 2)) << "the segment must overflow at m = 2";
    ASSERT_EQ(velocity_m(seg), 2);
    // A segment after it keeps the bench running until o_fault has risen.
    std::mt19937_64 rng(seed_for(name_) + 5);
    const SegmentSpec after = random_segment(rng, core(), SegmentOptions{});
    const LockstepStats stats = run(list_source({SegmentSpec{seg, 2}, after}), StimulusOptions{});
    EXPECT_EQ(stats.faults, 1U) << "the model's overflow (and the matching o_fault) did not happen";
}

LockstepStats Lock::run_with_bad_header(std::uint32_t field_lsb, std::uint32_t field_bits, std::uint32_t value) {
    std::mt19937_64 rng(seed_for(name_) + 6);
    SegmentOptions seg;
    std::vector<SegmentSpec> specs;
    for (int i = 0; i < 3; ++i) specs.push_back(random_segment(rng, core(), seg));
    StimulusOptions stim;
    stim.clocks_after_fault = 2000;
    stim.corrupt_first_image = [=](std::vector<std::uint32_t>& image) {
        const std::uint32_t mask = ((1U << field_bits) - 1) << field_lsb;
        image[0] = (image[0] & ~mask) | ((value << field_lsb) & mask);
    };
    return run(list_source(std::move(specs)), stim, /*expect_iterations=*/false);
}

TEST_P(Lock, HeaderWithMZeroFaults) {
    const LockstepStats stats = run_with_bad_header(DECAS_HDR_M_LSB, DECAS_HDR_M_BITS, 0);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_BAD_M);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, HeaderWithMAboveMMaxFaults) {
    const LockstepStats stats =
        run_with_bad_header(DECAS_HDR_M_LSB, DECAS_HDR_M_BITS, static_cast<std::uint32_t>(core().m_max + 1));
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_BAD_M);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, HeaderWithDegreeAboveDegreeFaults) {
    const int bad = core().degree < DECAS_MAX_DEGREE ? core().degree + 1 : 0;
    const LockstepStats stats =
        run_with_bad_header(DECAS_HDR_DEGREE_LSB, DECAS_HDR_DEGREE_BITS, static_cast<std::uint32_t>(bad));
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_BAD_DEGREE);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, HeaderWithDegreeZeroFaults) {
    const LockstepStats stats = run_with_bad_header(DECAS_HDR_DEGREE_LSB, DECAS_HDR_DEGREE_BITS, 0);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_BAD_DEGREE);
}

TEST_P(Lock, VelocityRuleBrokenByALineFaults) {
    // A line 0 -> 10 at m = 2 needs 2.5 steps per iteration: bit s alone would give 2 steps.
    // The core must not iterate at all, and say why.
    if (core().mode != Mode::Exact) GTEST_SKIP() << "the velocity check is exact mode's";
    if (core().m_max < 2) GTEST_SKIP() << "needs M_MAX >= 2";
    const Segment line = axis0_segment({0, 10});
    ASSERT_FALSE(m_is_valid(line, Mode::Exact, 2));
    StimulusOptions stim;
    stim.clocks_after_fault = 2000;
    const LockstepStats stats = run(list_source({SegmentSpec{line, 2}}), stim, /*expect_iterations=*/false);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_VELOCITY);
    EXPECT_EQ(stats.iterations, 0U);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, VelocityRuleBrokenMidSegmentFaults) {
    // B(u) = L u^2 with L = 2^m: the speed 2 L u passes one step per iteration half way, so the
    // core runs the first half (compared step by step) and faults before the first bad iteration.
    if (core().mode != Mode::Exact) GTEST_SKIP() << "the velocity check is exact mode's";
    if (core().degree < 2 || core().m_max < 3) GTEST_SKIP() << "needs DEGREE >= 2 and M_MAX >= 3";
    const int m = std::min(core().m_max, 8);
    const Segment curve = axis0_segment({0, 0, std::int64_t{1} << m});
    ASSERT_FALSE(m_is_valid(curve, Mode::Exact, m));
    StimulusOptions stim;
    stim.ce_probability = 0.7;
    stim.clocks_after_fault = 2000;
    const LockstepStats stats = run(list_source({SegmentSpec{curve, m}}), stim);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_VELOCITY);
    EXPECT_EQ(stats.iterations, std::uint64_t{1} << (m - 1)) << "iterations before the first with |D_1| > 2^s";
    EXPECT_GT(stats.steps, 0U);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

// ---------------------------------------------------------------- rational core (docs/algorithm.md 7)

TEST_P(Lock, RationalSegmentsOfEveryDegreeRegistersEveryClock) {
    // Random rational segments (degrees 1 .. DEGREE, weights spread up to 1:64, scales up to
    // 2^WEIGHT_BITS - 1), then polynomial ones on the same core: steps, dir and every T_t and V_t
    // (mod 2^WR) compared at every clock.
    if (core().mode != Mode::Rational) GTEST_SKIP() << "a rational core's test";
    std::mt19937_64 rng(seed_for(name_) + 11);
    for (const double share : {1.0, 0.0}) {
        SegmentOptions seg;
        seg.kind = SegmentKind::Mixed;
        seg.rational_share = share;
        seg.m_cap = 9;
        std::vector<SegmentSpec> specs;
        std::vector<int> degrees(static_cast<std::size_t>(core().degree) + 1, 0);
        double widest_spread = 1.0;
        std::int64_t largest_weight = 0;
        for (int i = 0; i < 60; ++i) {
            specs.push_back(random_segment(rng, core(), seg));
            const Segment& s = specs.back().segment;
            ++degrees[static_cast<std::size_t>(s.degree())];
            ASSERT_EQ(s.rational(), share == 1.0);
            if (s.rational()) {
                const auto [lo, hi] = std::minmax_element(s.weights.begin(), s.weights.end());
                widest_spread = std::max(widest_spread, static_cast<double>(*hi) / static_cast<double>(*lo));
                largest_weight = std::max(largest_weight, *hi);
            }
        }
        for (int d = 1; d <= core().degree; ++d) EXPECT_GT(degrees[static_cast<std::size_t>(d)], 0) << "degree " << d;
        if (share == 1.0) {
            EXPECT_GE(widest_spread, 16.0) << "weights spread less than 1:16";
            EXPECT_GE(largest_weight, std::int64_t{1} << (core().weight_bits - 4)) << "no large weights";
        }
        StimulusOptions stim;
        stim.ce_probability = 0.8;
        stim.valid_probability = 0.8;
        const LockstepStats stats = run(list_source(std::move(specs)), stim);
        std::printf("[%s] %s segments: matched %llu clocks, %llu steps (registers compared at %llu clocks; "
                    "widest weight spread 1:%.0f, largest weight %lld)\n",
                    info_->name.c_str(), share == 1.0 ? "rational" : "polynomial",
                    static_cast<unsigned long long>(stats.cycles), static_cast<unsigned long long>(stats.steps),
                    static_cast<unsigned long long>(stats.register_checks), widest_spread,
                    static_cast<long long>(largest_weight));
        EXPECT_GT(stats.steps, 0U);
        EXPECT_GT(stats.register_checks, stats.iterations) << "registers not compared at every clock";
        EXPECT_EQ(stats.segments, 60U);
    }
}

// The model's own verdict on a segment at m: the iteration at which its rational cascade needs
// two steps (CascadeOverflowAt::rational), or nullopt.
std::optional<std::uint64_t> model_rational_fault(const Segment& segment, int m, const CoreParams& core) {
    auto cascade = make_cascade(with_fraction_bits(segment, core.frac_bits), Mode::Rational, m, core.degree);
    while (!cascade->done() && !cascade->overflowed()) cascade->step();
    if (!cascade->overflowed() || !cascade->overflow()->rational) return std::nullopt;
    return cascade->overflow()->iteration;
}

TEST_P(Lock, RationalTwoStepsByALineFaults) {
    // A line 0 -> 10 at m = 2 moves 2.5 BLU per iteration: the first iteration needs two steps.
    if (core().mode != Mode::Rational) GTEST_SKIP() << "a rational core's test";
    if (core().m_max < 2) GTEST_SKIP() << "needs M_MAX >= 2";
    Segment line = axis0_segment({0, 10});
    line.weights = {1, 3};  // faster still at the start: B(h) = 5
    ASSERT_FALSE(m_is_valid(line, Mode::Rational, 2));
    ASSERT_EQ(model_rational_fault(line, 2, core()), std::optional<std::uint64_t>(0));
    StimulusOptions stim;
    stim.clocks_after_fault = 2000;
    const LockstepStats stats = run(list_source({SegmentSpec{line, 2}}), stim, /*expect_iterations=*/false);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_RATIONAL);
    EXPECT_EQ(stats.iterations, 0U);
    EXPECT_EQ(stats.steps, 0U);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, RationalTwoStepsMidSegmentFaults) {
    // B(u) = L u^2 (weights 1, 1, 1) with L = 2^(m+1): the speed passes two steps per iteration
    // late in the segment. The core runs up to that iteration (compared step by step) and
    // faults at the iteration where the model's cascade needs two steps.
    if (core().mode != Mode::Rational) GTEST_SKIP() << "a rational core's test";
    if (core().degree < 2 || core().m_max < 3) GTEST_SKIP() << "needs DEGREE >= 2 and M_MAX >= 3";
    const int m = std::min(core().m_max, 8);
    Segment curve = axis0_segment({0, 0, std::int64_t{1} << (m + 1)});
    curve.weights = {1, 2, 1};
    const std::optional<std::uint64_t> at = model_rational_fault(curve, m, core());
    ASSERT_TRUE(at.has_value()) << "the model must fault on this segment";
    ASSERT_GT(*at, 0U);
    StimulusOptions stim;
    stim.ce_probability = 0.7;
    stim.clocks_after_fault = 2000;
    const LockstepStats stats = run(list_source({SegmentSpec{curve, m}}), stim);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_RATIONAL);
    EXPECT_EQ(stats.iterations, *at) << "iterations before the one that needs two steps";
    EXPECT_GT(stats.steps, 0U);
    EXPECT_GE(stats.clocks_after_fault, 2000U);
}

TEST_P(Lock, RationalCorruptImageFaults) {
    // A good segment, then one whose image has T_0 of axis 0 = 3 V_0 (beyond 2 V, 7.4), then a
    // good one: the core runs the first, takes the corrupt image and faults before its first
    // iteration, no step, as the model started from the same registers.
    if (core().mode != Mode::Rational) GTEST_SKIP() << "a rational core's test";
    std::mt19937_64 rng(seed_for(name_) + 12);
    SegmentOptions seg;
    seg.m_cap = 6;
    seg.rational_share = 1.0;
    SegmentSpec first = random_segment(rng, core(), seg);
    SegmentSpec corrupt = random_segment(rng, core(), seg);
    const SegmentSpec last = random_segment(rng, core(), seg);
    const CoreConfig config = to_config(core());
    const int words = CoreConfig::words_for(config.rational_register_width());
    corrupt.edit_image = [words, &config](std::vector<std::uint32_t>& image) {
        // T_0 of axis 0 (register N+1) := 3 V_0 (register 0), word by word with carries
        std::uint64_t carry = 0;
        for (int w = 0; w < words; ++w) {
            const std::uint64_t sum = 3 * static_cast<std::uint64_t>(image[static_cast<std::size_t>(1 + w)]) + carry;
            image[static_cast<std::size_t>(1 + (config.degree + 1) * words + w)] = static_cast<std::uint32_t>(sum);
            carry = sum >> 32;
        }
    };
    // The model's verdict from its own set-up with the same corruption: a rational fault at 0.
    RationalSetup setup = make_rational_setup(with_fraction_bits(corrupt.segment, core().frac_bits), corrupt.m, core().degree);
    setup.weight_bits = core().weight_bits;
    setup.remainder[0][0] = setup.v[0] * 3;
    auto model = make_rational_cascade(setup);
    model->step();
    ASSERT_TRUE(model->overflowed() && model->overflow()->rational && model->overflow()->iteration == 0U);
    StimulusOptions stim;
    stim.clocks_after_fault = 500;
    const LockstepStats stats = run(list_source({first, corrupt, last}), stim);
    EXPECT_EQ(stats.fault_code, DECAS_FAULT_RATIONAL);
    EXPECT_EQ(stats.iterations, std::uint64_t{1} << first.m) << "only the first segment's iterations";
    EXPECT_EQ(stats.segments, 1U);
    EXPECT_GE(stats.clocks_after_fault, 500U);
}

LockstepStats Lock::run_misframed(const std::function<void(Job&)>& misframe) {
    std::mt19937_64 rng(seed_for(name_) + 7);
    SegmentOptions seg;
    seg.kind = SegmentKind::Mixed;
    seg.m_cap = 6;
    std::vector<SegmentSpec> specs;
    for (int i = 0; i < 6; ++i) specs.push_back(random_segment(rng, core(), seg));
    StimulusOptions stim;
    stim.valid_probability = 0.7;
    stim.misframe_image = misframe;
    return run(list_source(std::move(specs)), stim);
}

TEST_P(Lock, FrameWithADroppedWordIsRejected) {
    // The marker comes one word early: rejected at once, the next word starts a new frame.
    const LockstepStats stats = run_misframed([](Job& job) { job.image.erase(job.image.begin() + 1); });
    EXPECT_EQ(stats.ld_errors, 1);
    EXPECT_EQ(stats.segments, 5U);
}

TEST_P(Lock, FrameWithAnExtraWordIsRejected) {
    // No marker on the image's last word: rejected, and the extra (marked) word is skipped.
    const LockstepStats stats = run_misframed([](Job& job) { job.image.push_back(job.image.back()); });
    EXPECT_EQ(stats.ld_errors, 1);
    EXPECT_EQ(stats.segments, 5U);
}

TEST_P(Lock, FrameWithoutItsLastMarkIsRejected) {
    // The skip runs to the next marker: the following image is lost with it (not counted twice).
    const LockstepStats stats = run_misframed([](Job& job) { job.unmarked = true; });
    EXPECT_EQ(stats.ld_errors, 1);
    EXPECT_EQ(stats.segments, 4U);
}

TEST_P(Lock, FrameWithAnEarlyLastMarkIsRejected) {
    // Marked one word early: rejected; the word after it misaligns the next frame, whose last
    // word then comes unmarked at the count's end: rejected too, and resynchronised at its marker.
    const LockstepStats stats = run_misframed([](Job& job) { job.last_mark = job.image.size() - 2; });
    EXPECT_EQ(stats.ld_errors, 2);
    EXPECT_EQ(stats.segments, 4U);
}

TEST_P(Lock, CheckerCatchesACorruptedImage) {
    // Self-test of the harness: the RTL gets a line whose first velocity differs from the
    // model's by half a BLU per segment; the lockstep must report an axis-0 step mismatch.
    Segment line;
    line.points = {Point(static_cast<std::size_t>(core().axes), 0), Point(static_cast<std::size_t>(core().axes), 0)};
    line.points[1][0] = 100;
    const int m = 7;
    if (core().m_max < m) GTEST_SKIP() << "the line needs m = " << m;
    const CoreConfig config = to_config(core());
    StimulusOptions stim;
    stim.corrupt_first_image = [&](std::vector<std::uint32_t>& image) {
        if (core().mode == Mode::Exact) {
            const int words = config.words_of_register(0);  // X comes first
            const int bit = core().degree * m + core().frac_bits - 1;  // D_1 of axis 0, bit s-1
            image[static_cast<std::size_t>(1 + words + bit / 32)] ^= std::uint32_t{1} << (bit % 32);
        } else if (core().mode == Mode::Rational) {
            // T_1 of axis 0 (register N+2), bit 2 of its first word: the registers differ
            const int words = CoreConfig::words_for(config.rational_register_width());
            image[static_cast<std::size_t>(1 + (core().degree + 2) * words)] ^= 4U;
        } else {
            image[1] ^= 16U;  // Y_0^1 of axis 0: 100 -> 116
        }
    };
    Lockstep lock(*dut_, stim, 1);
    EXPECT_FALSE(lock.run(list_source({SegmentSpec{line, m}})));
    std::printf("expected failure: %s\n", lock.failure().c_str());
    // A rational core's registers are compared every clock: the image differs at activation.
    const char* expected = core().mode == Mode::Rational ? "register T_1 of axis 0" : "axis 0: expected step";
    EXPECT_NE(lock.failure().find(expected), std::string::npos) << lock.failure();
}

TEST_P(Lock, BundledExamples) {
    const auto files = test::example_paths(DECAS_EXAMPLES_DIR);
    std::vector<SegmentSpec> specs;
    std::string used;
    for (const auto& file : files) {
        const Path path = read_path_file(file.string());
        std::vector<int> ms;
        for (const Segment& segment : path.segments) ms.push_back(smallest_valid_m(segment, core().mode).value_or(-1));
        if (std::find(ms.begin(), ms.end(), -1) != ms.end()) continue;  // not runnable in this mode
        // Every segment that fits this core, with the path's m plan.
        if (path.axis_count() > core().axes) continue;
        int taken = 0;
        for (std::size_t i = 0; i < path.segments.size(); ++i) {
            if (path.segments[i].degree() > core().degree || ms[i] > core().m_max) continue;
            specs.push_back(SegmentSpec{path.segments[i], ms[i]});
            ++taken;
        }
        if (taken > 0) {
            used += " " + file.filename().string() + "(" + std::to_string(taken) + "/" +
                    std::to_string(path.segments.size()) + ")";
        }
    }
    if (specs.empty()) GTEST_SKIP() << "no bundled example fits this core";
    std::printf("examples:%s\n", used.c_str());
    run(list_source(std::move(specs)), StimulusOptions{});
}

std::vector<std::string> core_names() {
    std::vector<std::string> names;
    for (const auto& core : verilated_cores()) names.push_back(core.name);
    return names;
}

INSTANTIATE_TEST_SUITE_P(Cores, Lock, ::testing::ValuesIn(core_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace decas::tb
