// test_backend.cpp -- decas::verilator_backend::run_path against decas::run_path, in process.
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "decas/formats/steps.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/subdivide.hpp"
#include "decas/sim/cores.hpp"
#include "test_util.hpp"
#include "decas/sim/verilator_backend.hpp"

namespace decas::tb {
using namespace decas::sim;  // NOLINT(google-build-using-namespace): test code only
namespace {

void expect_same(const Path& path, const RunOptions& options, const std::string& what) {
    const RunResult model = decas::run_path(path, options);
    const RunResult rtl = verilator_backend::run_path(path, options);
    // The planned entry point gives the same run.
    const RunResult planned = verilator_backend::run_planned(path, plan_path(path, options.mode, options.m), options);
    EXPECT_EQ(planned.steps, rtl.steps) << what;
    EXPECT_EQ(planned.total_iterations, rtl.total_iterations) << what;
    EXPECT_EQ(rtl.mode, model.mode) << what;
    EXPECT_EQ(rtl.total_iterations, model.total_iterations) << what;
    ASSERT_EQ(rtl.segments.size(), model.segments.size()) << what;
    for (std::size_t i = 0; i < model.segments.size(); ++i) {
        EXPECT_EQ(rtl.segments[i].m, model.segments[i].m) << what << " segment " << i;
        EXPECT_EQ(rtl.segments[i].first_tick, model.segments[i].first_tick) << what << " segment " << i;
        EXPECT_EQ(rtl.segments[i].iterations, model.segments[i].iterations) << what << " segment " << i;
        EXPECT_EQ(rtl.segments[i].degree, model.segments[i].degree) << what << " segment " << i;
    }
    ASSERT_EQ(rtl.steps.size(), model.steps.size()) << what;
    for (std::size_t i = 0; i < model.steps.size(); ++i) {
        ASSERT_EQ(rtl.steps[i], model.steps[i]) << what << ": step record " << i << " (tick " << model.steps[i].tick << ")";
    }
}

// B(u) on one axis in the segment's units, de Casteljau in long double relative to P_0.
long double curve_axis(const Segment& segment, int axis, long double u) {
    std::vector<long double> w;
    for (const Point& p : segment.points) w.push_back(static_cast<long double>(p[axis] - segment.points[0][axis]));
    for (std::size_t level = 1; level < w.size(); ++level)
        for (std::size_t k = 0; k + level < w.size(); ++k) w[k] = (1 - u) * w[k] + u * w[k + 1];
    return w[0] + static_cast<long double>(segment.points[0][axis]);
}

// Whether a verilated core of the mode holds degree, axes, m and (exact mode) F fraction bits.
bool some_core_holds(Mode mode, int degree, int axes, int fraction_bits, int m = 1) {
    for (const CoreInfo& core : verilated_cores()) {
        const CoreParams& p = core.params;
        if (p.mode == mode && p.degree >= degree && p.axes >= axes && p.m_max >= m &&
            (mode == Mode::Paper || p.frac_bits >= fraction_bits)) {
            return true;
        }
    }
    return false;
}

TEST(VerilatorBackend, RandomPathsEqualTheModel) {
    // Every degree and axis count some core holds (all of them with the default
    // DECAS_VCORE_SETS; a reduced build skips the others and says how many).
    std::mt19937_64 rng(20261213);
    std::uint64_t iterations = 0;
    int skipped = 0;
    for (Mode mode : {Mode::Exact, Mode::Paper}) {
        for (int degree = 1; degree <= 7; ++degree) {
            for (int axes : {1, 2, 3}) {
                const Path path = test::random_path(rng, degree, axes, 6, mode, 9, 20, degree);
                const std::vector<int> ms = plan_path(path, mode, 0);
                if (!some_core_holds(mode, degree, axes, 0, *std::max_element(ms.begin(), ms.end()))) {
                    ++skipped;
                    continue;
                }
                RunOptions options;
                options.mode = mode;
                const std::string what = std::string(mode_name(mode)) + " degree " + std::to_string(degree) + " axes " +
                                         std::to_string(axes) + " on " + verilator_backend::select_core(path, options);
                expect_same(path, options, what);
                iterations += decas::run_path(path, options).total_iterations;
            }
        }
    }
    std::printf("backend: %llu iterations equal to the model (%d paths without a core skipped)\n",
                static_cast<unsigned long long>(iterations), skipped);
    EXPECT_GT(iterations, 0U);
}

TEST(VerilatorBackend, FractionalRandomPathsEqualTheModel) {
    // Control points with 8 fraction bits, byte for byte as the model: exact mode on a core with
    // FRAC_BITS >= 8, paper mode (the rounded points) on any core; every degree and axis count
    // some core holds.
    if (!some_core_holds(Mode::Exact, 1, 1, 8)) GTEST_SKIP() << "no exact core with FRAC_BITS >= 8";
    std::mt19937_64 rng(20261215);
    std::uint64_t iterations = 0;
    int paths = 0;
    for (Mode mode : {Mode::Exact, Mode::Paper}) {
        for (int degree = 1; degree <= 7; ++degree) {
            for (int axes : {1, 2, 3}) {
                const Path path = test::random_path(rng, degree, axes, 6, mode, 9, 20, degree, 8);
                const std::vector<int> ms = plan_path(path, mode, 0);
                if (!some_core_holds(mode, degree, axes, 8, *std::max_element(ms.begin(), ms.end()))) continue;
                RunOptions options;
                options.mode = mode;
                const std::string what = std::string(mode_name(mode)) + " degree " + std::to_string(degree) + " axes " +
                                         std::to_string(axes) + " F 8 on " + verilator_backend::select_core(path, options);
                expect_same(path, options, what);
                iterations += decas::run_path(path, options).total_iterations;
                ++paths;
            }
        }
    }
    std::printf("backend: %d paths with 8 fraction bits, %llu iterations equal to the model\n", paths,
                static_cast<unsigned long long>(iterations));
    EXPECT_GT(iterations, 0U);
}

// A random path of `segments` segments (degrees 1 .. max_degree, F = 8) of which about 3 in 4
// get weights (spread up to 1:64, scaled up to 2^30) whose m plan fits M_MAX 20 in exact mode.
Path random_rational_path(std::mt19937_64& rng, int max_degree, int axes, int segments) {
    for (;;) {
        Path path = test::random_path(rng, max_degree, axes, segments, Mode::Exact, 6, 20, 0, 8);
        for (Segment& segment : path.segments) {
            if (rng() % 4 == 0) continue;
            const int spread = static_cast<int>(rng() % 7);
            const std::int64_t hi = std::int64_t{1} << (spread + static_cast<int>(rng() % static_cast<unsigned>(31 - spread)));
            const std::int64_t lo = std::max<std::int64_t>(1, hi >> spread);
            for (std::size_t k = 0; k < segment.points.size(); ++k) segment.weights.push_back(uniform_int(rng, lo, hi));
            segment.weights[rng() % segment.weights.size()] = lo;
        }
        try {
            const std::vector<int> ms = plan_path(path, Mode::Exact, 0);
            if (*std::max_element(ms.begin(), ms.end()) <= 20 && path.has_rational()) return path;
        } catch (const InputError&) {
        }
    }
}

TEST(VerilatorBackend, RationalPathsEqualTheModelByteForByte) {
    // docs/algorithm.md 7: a path with weights runs on the rational core (its polynomial
    // segments too, with equal weights), in exact mode and with --mode rational; the step files
    // (decas::format_step_file) are identical to the model backend's, byte for byte.
    if (find_core("d3_a3_rational_f8") == nullptr) GTEST_SKIP() << "needs the core d3_a3_rational_f8";
    std::mt19937_64 rng(20261216);
    std::uint64_t iterations = 0;
    std::size_t bytes = 0;
    int rational_segments = 0;
    for (const Mode mode : {Mode::Exact, Mode::Rational}) {
        for (int degree = 1; degree <= 3; ++degree) {
            const Path path = random_rational_path(rng, degree, 1 + degree % 3, 5);
            for (const Segment& s : path.segments) rational_segments += s.rational() ? 1 : 0;
            RunOptions options;
            options.mode = mode;
            const std::string what = std::string(mode_name(mode)) + " rational path, degrees <= " + std::to_string(degree);
            ASSERT_EQ(verilator_backend::select_core(path, options), "d3_a3_rational_f8") << what;
            expect_same(path, options, what);
            const RunResult model = decas::run_path(path, options);
            const RunResult rtl = verilator_backend::run_path(path, options);
            const std::string model_file = format_step_file(make_step_file(path, model));
            EXPECT_EQ(format_step_file(make_step_file(path, rtl)), model_file) << what << ": step files differ";
            iterations += model.total_iterations;
            bytes += model_file.size();
        }
    }
    // A polynomial path with --mode rational also goes to the rational core.
    const Path polynomial = test::random_path(rng, 3, 3, 4, Mode::Exact, 7, 20, 0, 8);
    RunOptions rational;
    rational.mode = Mode::Rational;
    EXPECT_EQ(verilator_backend::select_core(polynomial, rational), "d3_a3_rational_f8");
    expect_same(polynomial, rational, "polynomial path, --mode rational");
    std::printf("backend: %d rational segments, %llu iterations, %zu bytes of step files equal to the model\n",
                rational_segments, static_cast<unsigned long long>(iterations), bytes);
    EXPECT_GT(rational_segments, 10);
    // Paper mode takes no weights: a clear refusal, not a wrong run.
    RunOptions paper;
    paper.mode = Mode::Paper;
    EXPECT_THROW(verilator_backend::select_core(random_rational_path(rng, 2, 2, 2), paper), InputError);
}

TEST(VerilatorBackend, ACoreWithEnoughFractionBitsIsChosen) {
    // Exact mode: F = 8 needs FRAC_BITS >= 8; F = 0 prefers the core without fraction bits.
    if (find_core("d3_a3_exact") == nullptr || find_core("d3_a3_exact_f8") == nullptr) {
        GTEST_SKIP() << "needs the cores d3_a3_exact and d3_a3_exact_f8";
    }
    std::mt19937_64 rng(17);
    RunOptions options;
    for (int degree = 1; degree <= 3; ++degree) {
        const Path whole = test::random_path(rng, degree, 3, 2, Mode::Exact, 8, 20, degree, 0);
        const Path fractional = test::random_path(rng, degree, 3, 2, Mode::Exact, 8, 20, degree, 8);
        EXPECT_EQ(verilator_backend::select_core(whole, options), "d3_a3_exact");
        EXPECT_EQ(verilator_backend::select_core(fractional, options), "d3_a3_exact_f8");
        // A path with fewer fraction bits than the core's is shifted up, exactly.
        const Path fewer = test::random_path(rng, degree, 3, 3, Mode::Exact, 8, 20, degree, 5);
        EXPECT_EQ(verilator_backend::select_core(fewer, options), "d3_a3_exact_f8");
        expect_same(fewer, options, "F 5 on d3_a3_exact_f8, degree " + std::to_string(degree));
    }
}

TEST(VerilatorBackend, MoreFractionBitsThanEveryCoreIsAnInputError) {
    // F = 9 in exact mode: no core has FRAC_BITS >= 9; the message names F and the FRAC_BITS
    // of the cores that would hold the path otherwise. Paper mode runs the rounded points.
    int most = -1;
    for (const CoreInfo& core : verilated_cores()) {
        if (core.params.mode == Mode::Exact && core.params.degree >= 2 && core.params.axes >= 2) {
            most = std::max(most, core.params.frac_bits);
        }
    }
    if (most < 0 || most >= kMaxFractionBits) GTEST_SKIP() << "no exact core of (2, 2) or one with the most fraction bits";
    const int f = most + 1;
    std::mt19937_64 rng(19);
    const Path path = test::random_path(rng, 2, 2, 2, Mode::Exact, 6, 20, 2, f);
    RunOptions options;
    try {
        verilator_backend::run_path(path, options);
        FAIL() << "a path with " << f << " fraction bits ran";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("have " + std::to_string(f) + " fraction bits (F), more than the FRAC_BITS of every "
                               "verilated core that holds it ("), std::string::npos) << message;
        EXPECT_NE(message.find(std::to_string(most) + ")"), std::string::npos) << message;
        std::printf("%s\n", message.c_str());
    }
    if (some_core_holds(Mode::Paper, 2, 2, 0)) {
        options.mode = Mode::Paper;
        expect_same(path, options, "paper, F " + std::to_string(f));
    }
}

TEST(VerilatorBackend, SegmentsBeyondEveryMMaxAreCutIntoExactPieces) {
    // docs/algorithm.md 4.8, the aim of issue 9: random degree 4..7 paths on 4 axes with 8
    // fraction bits need m up to 12; only (9, 4) with M_MAX 8 holds 4 axes. The backend's answer
    // is that M_MAX, the pieces run on it byte for byte as the model, the tool lands exactly on the
    // rounded end of every original segment and stays within 0.5 + 2^-9 BLU per axis of the
    // original curve at every iteration.
    if (!some_core_holds(Mode::Exact, 7, 4, 8) || some_core_holds(Mode::Exact, 7, 4, 8, 12)) {
        GTEST_SKIP() << "needs an exact core holding degree 7, 4 axes and F 8 with M_MAX below 12 (the default sets)";
    }
    std::mt19937_64 rng(99);
    RunOptions options;
    long double worst = 0;
    std::uint64_t iterations = 0;
    int pieces = 0, landings = 0;
    for (int trial = 0; trial < 4; ++trial) {
        const Path path = test::random_path(rng, 7, 4, 3, Mode::Exact, 12, 32, 4 + trial, 8);
        const int m_max = verilator_backend::m_max_to_fit(path, options);
        ASSERT_GT(m_max, 0) << "trial " << trial << ": no cut needed";
        EXPECT_THROW(verilator_backend::run_path(path, options), InputError);  // as it is: refused
        const FittedPath fitted = fit_to_m_max(path, m_max);
        EXPECT_EQ(verilator_backend::m_max_to_fit(fitted.path, options), 0);
        expect_same(fitted.path, options, "trial " + std::to_string(trial) + " cut for M_MAX " + std::to_string(m_max));
        const RunResult run = verilator_backend::run_path(fitted.path, options);
        Point position = fitted.path.start();
        std::size_t next = 0;
        int r = 0;  // the piece's place in its segment: it covers [r, r + 1] / n of the original parameter
        for (std::size_t piece = 0; piece < fitted.path.segments.size(); ++piece) {
            const int source = fitted.source[piece];
            const Segment& original = path.segments[source];
            r = piece > 0 && fitted.source[piece - 1] == source ? r + 1 : 0;
            const long double n = fitted.pieces[source];
            const SegmentTiming& timing = run.segments[piece];
            for (std::uint64_t k = 0; k < timing.iterations; ++k) {
                while (next < run.steps.size() && run.steps[next].tick == timing.first_tick + k) {
                    for (int a = 0; a < 4; ++a) position[a] += run.steps[next].step[a];
                    ++next;
                }
                const long double u = (r + static_cast<long double>(k + 1) / timing.iterations) / n;
                for (int a = 0; a < 4; ++a) {
                    const long double exact = std::ldexp(curve_axis(original, a, u), -8);
                    worst = std::max(worst, std::fabs(static_cast<long double>(position[a]) - exact));
                }
            }
            iterations += timing.iterations;
            if (piece + 1 == fitted.path.segments.size() || fitted.source[piece + 1] != source) {
                EXPECT_EQ(position, nearest_lattice_point(original.points.back(), 8)) << "trial " << trial << " segment " << source;
                ++landings;
            }
        }
        pieces += static_cast<int>(fitted.path.segments.size());
    }
    std::printf("backend: 4 paths of 3 segments cut into %d pieces, %llu iterations, %d exact landings, worst axis error "
                "%.6Lf BLU from the original curves\n",
                pieces, static_cast<unsigned long long>(iterations), landings, worst);
    EXPECT_EQ(landings, 12);
    EXPECT_LE(worst, 0.5L + std::ldexp(1.0L, -9) + 1e-9L);
    EXPECT_GT(iterations, 0U);
}

TEST(VerilatorBackend, ForcedMAndScaleDegree) {
    std::mt19937_64 rng(7);
    const Path path = test::random_path(rng, 3, 3, 4, Mode::Exact, 6);
    RunOptions options;
    options.m = 9;
    expect_same(path, options, "--m 9");
    options.scale_degree = 3;
    expect_same(path, options, "--m 9, scale degree 3");
}

TEST(VerilatorBackend, ChoosesTheSmallestCore) {
    // Written for the default DECAS_VCORE_SETS (1,2;3,3;5,2;7,3;3,6;5,1,2,paper;9,4,8,exact,8;2,5,6): the
    // smallest (DEGREE, AXES) that holds the path and its m wins.
    for (const char* name : {"d1_a2_exact", "d3_a3_exact", "d5_a2_exact", "d7_a3_exact", "d3_a6_exact", "d3_a6_paper",
                             "d2_a5_m6_exact", "d9_a4_m8_exact_f8"}) {
        if (find_core(name) == nullptr) GTEST_SKIP() << "not the default parameter sets: no " << name;
    }
    std::mt19937_64 rng(11);
    RunOptions options;
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 1, 1, 2, Mode::Exact, 5, 20, 1), options), "d1_a2_exact");
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 1, 3, 2, Mode::Exact, 5, 20, 1), options), "d2_a5_m6_exact");
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 2, 2, 2, Mode::Exact, 5, 20, 2), options), "d2_a5_m6_exact");
    // m 8 > 6: past the (2, 5) core
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 2, 2, 2, Mode::Exact, 8, 20, 2), options), "d3_a3_exact");
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 4, 1, 2, Mode::Exact, 5, 20, 4), options), "d5_a2_exact");
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 3, 4, 2, Mode::Exact, 5, 20, 3), options), "d3_a6_exact");
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 6, 3, 2, Mode::Exact, 5, 20, 6), options), "d7_a3_exact");
    options.mode = Mode::Paper;
    EXPECT_EQ(verilator_backend::select_core(test::random_path(rng, 1, 6, 2, Mode::Paper, 5, 20, 1), options), "d3_a6_paper");
}

TEST(VerilatorBackend, NoCoreFitsIsAnInputError) {
    std::mt19937_64 rng(13);
    RunOptions options;
    const Path high = test::random_path(rng, 12, 2, 1, Mode::Exact, 5, 20, 12);  // the highest core DEGREE is 9
    try {
        verilator_backend::run_path(high, options);
        FAIL() << "degree 12 ran";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("no verilated core holds degree 12 with 2 axes"), std::string::npos) << message;
        std::pair<int, int> smallest{99, 99};  // the first set of the list
        for (const CoreInfo& core : verilated_cores()) smallest = std::min(smallest, std::pair(core.params.degree, core.params.axes));
        EXPECT_NE(message.find("available: (DEGREE, AXES) = (" + std::to_string(smallest.first) + ", " +
                               std::to_string(smallest.second) + ")"),
                  std::string::npos)
            << message;
        std::printf("%s\n", message.c_str());
    }
    const Path wide = test::random_path(rng, 5, 5, 1, Mode::Exact, 5, 20, 5);  // 5 axes: (2, 5) and (3, 6) have them
    EXPECT_THROW(verilator_backend::run_path(wide, options), InputError);
    const Path ok = test::random_path(rng, 2, 2, 1, Mode::Exact, 5, 20, 2);
    options.m = 21;  // above M_MAX = 20 of every core
    EXPECT_THROW(verilator_backend::run_path(ok, options), InputError);
}

}  // namespace
}  // namespace decas::tb
