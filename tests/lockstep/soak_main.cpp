// soak_main.cpp -- long lockstep soak (not in CTest).
//
//   decas_lockstep_soak [--seed S] [--iterations N] [--core NAME|all] [--trace FILE]
//
// Defaults: seed 1, 100000000 iterations in total, all verilated cores (the iterations are
// shared out evenly). Random segments of every kind (long legs included, m up to M_MAX),
// random i_ce and i_ld_valid gaps, occasional resets; the segment counter starts 500 below
// 2^16 so the tag wraps. Prints "matched N iterations, M steps" per core and in total; exit status 0
// only when everything matched and N > 0.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "decas/sim/cores.hpp"
#include "lockstep.hpp"

namespace {

std::uint64_t g_seed = 1;
std::uint64_t g_iterations = 100000000ULL;
std::string g_core = "all";
std::string g_trace;

TEST(Soak, Lockstep) {
    std::vector<const decas::tb::CoreInfo*> cores;
    for (const auto& core : decas::tb::verilated_cores()) {
        if (g_core == "all" || core.name == g_core) cores.push_back(&core);
    }
    ASSERT_FALSE(cores.empty()) << "no verilated core " << g_core;
    const std::uint64_t per_core = std::max<std::uint64_t>(1, g_iterations / cores.size());
    std::uint64_t total_iterations = 0, total_steps = 0;
    std::mt19937_64 seeds(g_seed);
    const auto start = std::chrono::steady_clock::now();
    for (const auto* info : cores) {
        const std::uint64_t seed = seeds();
        auto dut = info->make();
        if (!g_trace.empty()) {
            ASSERT_TRUE(dut->open_trace(info->name + "_" + g_trace));
        }
        std::mt19937_64 rng(seed);
        // Each segment: a random kind, a random stimulus phase every 1000 segments.
        auto segment_rng = std::make_shared<std::mt19937_64>(seed + 1);
        const decas::tb::CoreParams params = info->params;
        decas::tb::SegmentSource source = [segment_rng, params]() -> std::optional<decas::tb::SegmentSpec> {
            decas::tb::SegmentOptions options;
            const auto r = (*segment_rng)() % 1000;
            options.kind = r == 0 ? decas::tb::SegmentKind::LongLegs : decas::tb::SegmentKind::Mixed;
            options.m_cap = (*segment_rng)() % 8 == 0 ? params.m_max : 10;
            return decas::tb::random_segment(*segment_rng, params, options);
        };
        decas::tb::StimulusOptions stim;
        stim.ce_probability = 0.9;
        stim.valid_probability = 0.8;
        stim.idle_probability = 0.05;
        stim.reset_probability = 1e-6;
        stim.first_index = 65536 - 500;  // the 16-bit tag wraps early in the run
        decas::tb::Lockstep lock(*dut, stim, seed);
        const bool ok = lock.run(source, per_core);
        std::printf("[%s] seed %llu: %s (%llu segments, %llu clocks, %llu resets; corner cases: %s)\n",
                    info->name.c_str(), static_cast<unsigned long long>(seed), lock.summary().c_str(),
                    static_cast<unsigned long long>(lock.stats().segments),
                    static_cast<unsigned long long>(lock.stats().cycles),
                    static_cast<unsigned long long>(lock.stats().resets), lock.stats().corner_cases().c_str());
        std::fflush(stdout);
        total_iterations += lock.stats().iterations;
        total_steps += lock.stats().steps;
        ASSERT_TRUE(ok) << lock.failure();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("soak seed %llu: matched %llu iterations, %llu steps in %.1f s\n",
                static_cast<unsigned long long>(g_seed), static_cast<unsigned long long>(total_iterations),
                static_cast<unsigned long long>(total_steps), seconds);
    EXPECT_GT(total_iterations, 0U);
}

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        const bool has_value = i + 1 < argc;
        if (key == "--seed" && has_value) g_seed = std::strtoull(argv[++i], nullptr, 0);
        else if (key == "--iterations" && has_value) g_iterations = std::strtoull(argv[++i], nullptr, 0);
        else if (key == "--core" && has_value) g_core = argv[++i];
        else if (key == "--trace" && has_value) g_trace = argv[++i];
        else {
            std::fprintf(stderr, "usage: %s [--seed S] [--iterations N] [--core NAME|all] [--trace FILE]\n", argv[0]);
            return 2;
        }
    }
    return RUN_ALL_TESTS();
}
