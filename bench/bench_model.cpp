// bench_model -- model iterations per second (Google Benchmark), degree 3 and 7 on 3 axes,
// exact and paper mode, and the rational arithmetic (docs/algorithm.md 7) on the same segments
// with weights spread 1:16 (Rational_*) and on a quarter circle of radius 10^5 BLU. One
// iteration = every stage of every axis updated once.
#include <random>

#include <benchmark/benchmark.h>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/test/random_segments.hpp"

namespace {

void run_segment(benchmark::State& state, const decas::Segment& segment, decas::Mode mode) {
    const int m = decas::choose_m(segment, mode, 0, 0);
    std::uint64_t iterations = 0;
    std::int64_t sink = 0;
    for (auto _ : state) {
        auto cascade = decas::make_cascade(segment, mode, m);
        while (!cascade->done()) {
            const decas::StepVector step = cascade->step();
            sink += step[0] + step[1] + step[2];
        }
        iterations += cascade->iterations();
    }
    benchmark::DoNotOptimize(sink);
    state.counters["iterations_per_s"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kIsRate);
    state.counters["m"] = m;
}

void run_cascade(benchmark::State& state, decas::Mode mode, int degree, bool weighted = false) {
    std::mt19937_64 rng(42);
    // Legs of ~1000 BLU: m around 12-13, the size of ordinary CNC segments.
    decas::Segment segment = decas::random_segment(rng, degree, 3, 1000);
    if (weighted) {
        for (int k = 0; k <= degree; ++k) segment.weights.push_back(decas::uniform_int(rng, 1 << 26, (1 << 30) - 1));
    }
    run_segment(state, segment, mode);
}

void BM_Rational_QuarterCircle_R1e5(benchmark::State& state) {
    const std::int64_t r = 100000 << 8, one = std::int64_t{1} << 30;
    decas::Segment arc;
    arc.fraction_bits = 8;
    arc.points = {{r, 0, 0}, {r, r, 0}, {0, r, 0}};
    arc.weights = {one, 759250125, one};  // round(2^30 cos 45 deg)
    run_segment(state, arc, decas::Mode::Exact);
}

void BM_Exact_Degree3_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Exact, 3); }
void BM_Exact_Degree7_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Exact, 7); }
void BM_Paper_Degree3_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Paper, 3); }
void BM_Paper_Degree7_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Paper, 7); }
void BM_Rational_Degree3_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Exact, 3, true); }
void BM_Rational_Degree7_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Exact, 7, true); }

}  // namespace

BENCHMARK(BM_Exact_Degree3_Axes3);
BENCHMARK(BM_Exact_Degree7_Axes3);
BENCHMARK(BM_Paper_Degree3_Axes3);
BENCHMARK(BM_Paper_Degree7_Axes3);
BENCHMARK(BM_Rational_Degree3_Axes3);
BENCHMARK(BM_Rational_Degree7_Axes3);
BENCHMARK(BM_Rational_QuarterCircle_R1e5);
BENCHMARK_MAIN();
