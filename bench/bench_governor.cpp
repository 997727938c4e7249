// bench_governor -- the cost of a governed run in the model (Google Benchmark): run_governed
// over about 10^8 clocks and more, at a slow feed (an iteration every few thousand clocks: the
// bulk skip takes almost every clock) and at a fast one (an iteration about every P clocks, the
// norm's latency: most clocks are stepped one by one). Counters: clocks and iterations per second.
#include <benchmark/benchmark.h>

#include "decas/governor/governor.hpp"
#include "decas/kernel/plan.hpp"

namespace {

// A cubic whose parametric speed varies 80x along it (tests/governor/test_governed_run.cpp).
decas::Path uneven_cubic(std::int64_t scale) {
    decas::Path path;
    path.axes = {"X", "Y", "Z"};
    decas::Segment segment;
    segment.points = {{0, 0, 0}, {200 * scale, 0, 0}, {4000 * scale, 6000 * scale, 100 * scale}, {20000 * scale, 6000 * scale, 200 * scale}};
    path.segments.push_back(segment);
    return path;
}

void governed_run(benchmark::State& state, std::int64_t scale, double feed) {
    const decas::Path path = uneven_cubic(scale);
    const std::vector<int> ms = decas::plan_path(path, decas::Mode::Exact, 0);
    decas::governor::GovernorConfig config;
    config.axes = 3;
    decas::governor::FeedRequest request;
    request.feed = feed;
    request.accel = 50000;
    request.clock_hz = 48e6;
    const decas::governor::GovernorPlan plan = decas::governor::plan_governor(path, ms, config, request);
    std::uint64_t clocks = 0, iterations = 0;
    for (auto _ : state) {
        const decas::governor::GovernedRun run = decas::governor::run_governed(path, ms, plan);
        clocks = run.clocks;
        iterations = run.run.total_iterations;
        benchmark::DoNotOptimize(run.run.steps.data());
    }
    state.counters["clocks"] = static_cast<double>(clocks);
    state.counters["iterations"] = static_cast<double>(iterations);
    state.counters["clocks_per_s"] =
        benchmark::Counter(static_cast<double>(clocks) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["iterations_per_s"] =
        benchmark::Counter(static_cast<double>(iterations) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// 2.1e8 clocks, 65 536 iterations: 1e-4 BLU per clock.
void BM_GovernedRun_SlowFeed(benchmark::State& state) { governed_run(state, 1, 5000); }
// 2.8e8 clocks, 2^24 iterations of about 0.33 BLU at 0.02 BLU per clock.
void BM_GovernedRun_FastFeed(benchmark::State& state) { governed_run(state, 256, 960000); }

}  // namespace

BENCHMARK(BM_GovernedRun_SlowFeed)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GovernedRun_FastFeed)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
