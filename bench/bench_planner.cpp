// bench_planner -- the feed planner's cost (Google Benchmark): the arc length table of one
// segment (ArcLength: length, s(u), u(s) tables) at degree 3 and 15 on 3 axes, u(s) lookups,
// and a whole plan of a 1000-segment path.
#include <random>

#include <benchmark/benchmark.h>

#include "decas/planner/arc_length.hpp"
#include "decas/planner/feed_plan.hpp"
#include "decas/test/random_segments.hpp"

namespace {

decas::Segment segment_of(int degree, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    return decas::random_segment(rng, degree, 3, 1000);
}

void arc_length(benchmark::State& state, int degree) {
    const decas::Segment segment = segment_of(degree, 42);
    std::size_t pieces = 0;
    for (auto _ : state) {
        const decas::planner::ArcLength arc(segment);
        benchmark::DoNotOptimize(arc.length());
        pieces = arc.pieces();
    }
    state.counters["pieces"] = static_cast<double>(pieces);
    state.counters["segments_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ArcLength_Degree3(benchmark::State& state) { arc_length(state, 3); }
void BM_ArcLength_Degree15(benchmark::State& state) { arc_length(state, 15); }

void BM_InverseArcLength_Degree3(benchmark::State& state) {
    const decas::planner::ArcLength arc(segment_of(3, 42));
    double s = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(arc.u_at(s));
        s += 0.618 * arc.length();
        if (s > arc.length()) s -= arc.length();
    }
}

void BM_PlanFeed_1000Cubics(benchmark::State& state) {
    std::mt19937_64 rng(7);
    decas::Path path;
    path.axes = {"X", "Y", "Z"};
    decas::Point at{0, 0, 0};
    for (int i = 0; i < 1000; ++i) {
        decas::Segment s = decas::random_segment(rng, 3, 3, 1000);
        const decas::Point offset{at[0] - s.points[0][0], at[1] - s.points[0][1], at[2] - s.points[0][2]};
        for (auto& p : s.points) {
            for (int a = 0; a < 3; ++a) p[a] += offset[a];
        }
        at = s.points.back();
        path.segments.push_back(s);
    }
    decas::planner::PlanOptions options;
    options.feed = 5000;
    options.accel = 50000;
    for (auto _ : state) benchmark::DoNotOptimize(decas::planner::plan_feed(path, options).ideal_time);
    state.counters["segments_per_s"] =
        benchmark::Counter(1000.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_ArcLength_Degree3);
BENCHMARK(BM_ArcLength_Degree15);
BENCHMARK(BM_InverseArcLength_Degree3);
BENCHMARK(BM_PlanFeed_1000Cubics);
BENCHMARK_MAIN();
