// bench_model -- model iterations per second (Google Benchmark), degree 3 and 7 on 3 axes,
// exact and paper mode. One iteration = every stage of every axis updated once.
#include <random>

#include <benchmark/benchmark.h>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/test/random_segments.hpp"

namespace {

void run_cascade(benchmark::State& state, decas::Mode mode, int degree) {
    std::mt19937_64 rng(42);
    // Legs of ~1000 BLU: m around 12-13, the size of ordinary CNC segments.
    const decas::Segment segment = decas::random_segment(rng, degree, 3, 1000);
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

void BM_Exact_Degree3_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Exact, 3); }
void BM_Exact_Degree7_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Exact, 7); }
void BM_Paper_Degree3_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Paper, 3); }
void BM_Paper_Degree7_Axes3(benchmark::State& state) { run_cascade(state, decas::Mode::Paper, 7); }

}  // namespace

BENCHMARK(BM_Exact_Degree3_Axes3);
BENCHMARK(BM_Exact_Degree7_Axes3);
BENCHMARK(BM_Paper_Degree3_Axes3);
BENCHMARK(BM_Paper_Degree7_Axes3);
BENCHMARK_MAIN();
