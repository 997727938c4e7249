// fuzz_kernel.cpp -- structure-aware libFuzzer target of the kernel: the input bytes choose a
// small path (1..6 axes, 0..16 fraction bits F, 1..3 segments of degree 1..15 anywhere in
// |c| <= 2^23 BLU, legs short
// enough for the velocity rule's m <= kMaxVelocityM), a mode, an m up to kMaxRunM and a scale
// degree, and run_path runs it; in exact mode the segments may be rational (weights of 1 to 32
// bits, spread up to 1:16, docs/algorithm.md 7), or the mode rational. In exact mode
// every segment must land exactly on its end point (rounded to the lattice, 4.7), and after
// every iteration i of 2^m the position must be within 0.5 BLU per axis of the curve point at
// u = (i + 1) / 2^m (README; docs/algorithm.md), measured here in long double, not with analyse() (too slow per input).
// The only acceptable exception is InputError, from a paper-mode m that overflows.
#include <algorithm>
#include <array>
#include <cmath>

#include <fuzzer/FuzzedDataProvider.h>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/setup.hpp"
#include "fuzz_common.hpp"

namespace {

constexpr int kMaxVelocityM = 10;  // 1024 iterations per segment keep most inputs within milliseconds
// A requested m up to 13 with scale degree 15: binary points up to 195 bits, registers of 1 to 4
// 64-bit limbs (cascade_exact.cpp picks the width from the binary point).
constexpr int kMaxRunM = 13;
// The curve point in long double at |c| <= 2^23 is good to ~1e-12 BLU.
constexpr long double kAxisErrorSlack = 1e-9L;

struct Job {
    decas::Path path;
    decas::RunOptions options;
};

Job make_job(FuzzedDataProvider& in) {
    Job job;
    const int axes = in.ConsumeIntegralInRange(1, decas::kMaxAxes);
    for (int a = 0; a < axes; ++a) job.path.axes.push_back(std::string(1, static_cast<char>('A' + a)));
    job.options.mode = in.ConsumeBool() ? decas::Mode::Paper : (in.ConsumeBool() ? decas::Mode::Rational : decas::Mode::Exact);
    // Weights only outside paper mode; 0 = polynomial segments.
    const int weight_bits = job.options.mode == decas::Mode::Paper || in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange(1, 32);
    const int fraction_bits = in.ConsumeBool() ? 0 : in.ConsumeIntegralInRange(1, decas::kMaxFractionBits);
    const std::int64_t limit = decas::kCoordLimit << fraction_bits;
    const int segments = in.ConsumeIntegralInRange(1, 3);
    decas::Point position(axes);
    for (auto& c : position) c = in.ConsumeIntegralInRange(-limit, limit);
    int velocity = decas::kMinM;
    for (int s = 0; s < segments; ++s) {
        decas::Segment segment;
        segment.fraction_bits = fraction_bits;
        const int degree = in.ConsumeIntegralInRange(1, decas::kMaxDegree);
        const std::int64_t max_leg = (std::int64_t{1} << (kMaxVelocityM + fraction_bits)) / degree;
        segment.points.push_back(position);
        for (int k = 0; k < degree; ++k) {
            decas::Point next = segment.points.back();
            for (auto& c : next) {
                c = std::clamp(c + in.ConsumeIntegralInRange(-max_leg, max_leg), -limit, limit);
            }
            segment.points.push_back(std::move(next));
        }
        position = segment.points.back();
        velocity = std::max(velocity, decas::velocity_m(segment));
        if (weight_bits > 0) {
            const std::int64_t top = (std::int64_t{1} << weight_bits) - 1;
            for (int k = 0; k <= degree; ++k) segment.weights.push_back(in.ConsumeIntegralInRange(std::max<std::int64_t>(1, top >> 4), top));
        }
        job.path.segments.push_back(std::move(segment));
    }
    // Paper mode always runs a requested m: choosing one searches up to 2^32 iterations.
    const int extra_m = in.ConsumeIntegralInRange(0, kMaxRunM - kMaxVelocityM);
    // A rational path's m comes from the dry run (a requested one may need two steps: rejected).
    if (job.options.mode == decas::Mode::Paper || (extra_m > 0 && weight_bits == 0))
        job.options.m = std::min(velocity + extra_m, kMaxRunM);
    // Exact mode: the core runs every segment with its own DEGREE as the scale degree (>= the
    // segment's); 0 means the segment's degree.
    const int scale = in.ConsumeIntegralInRange(0, decas::kMaxDegree);
    job.options.scale_degree = scale == 0 ? 0 : std::max(scale, job.path.max_degree());
    return job;
}

// Coordinate `axis` of the segment's Bezier at u (de Casteljau; a rational one in homogeneous
// coordinates relative to P_0, so that large coordinates keep their precision), in BLU.
long double curve_at(const decas::Segment& segment, int axis, long double u) {
    std::array<long double, decas::kMaxDegree + 1> c, w;
    const std::size_t n = segment.points.size();
    const auto origin = segment.points[0][axis];
    for (std::size_t k = 0; k < n; ++k) {
        w[k] = segment.rational() ? static_cast<long double>(segment.weights[k]) : 1.0L;
        c[k] = w[k] * static_cast<long double>(segment.points[k][axis] - origin);
    }
    for (std::size_t level = 1; level < n; ++level)
        for (std::size_t k = 0; k + level < n; ++k) {
            c[k] = (1 - u) * c[k] + u * c[k + 1];
            w[k] = (1 - u) * w[k] + u * w[k + 1];
        }
    return std::ldexp(c[0] / w[0] + static_cast<long double>(origin), -segment.fraction_bits);
}

// Replays the steps from the start; checks the exact-mode bounds after every iteration.
void check_exact(const decas::Path& path, const decas::RunResult& run) {
    decas::Point position = path.start();
    const int axes = path.axis_count();
    std::size_t next = 0;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const decas::Segment& segment = path.segments[i];
        const decas::SegmentTiming& timing = run.segments[i];
        const std::string where = "segment " + std::to_string(i) + " m " + std::to_string(timing.m);
        for (std::uint64_t k = 0; k < timing.iterations; ++k) {
            if (next < run.steps.size() && run.steps[next].tick == timing.first_tick + k) {
                FUZZ_CHECK(run.steps[next].segment == static_cast<int>(i), where + ": a step of another segment");
                for (int a = 0; a < axes; ++a) position[a] += run.steps[next].step[a];
                ++next;
            }
            const long double u = static_cast<long double>(k + 1) / static_cast<long double>(timing.iterations);
            for (int a = 0; a < axes; ++a) {
                const long double error = std::fabs(static_cast<long double>(position[a]) - curve_at(segment, a, u));
                FUZZ_CHECK(error <= 0.5L + kAxisErrorSlack, where + " iteration " + std::to_string(k) + " axis " +
                                                               std::to_string(a) + ": error " + std::to_string(static_cast<double>(error)));
            }
        }
        FUZZ_CHECK(position == decas::nearest_lattice_point(segment.points.back(), segment.fraction_bits),
                   where + ": did not land on the rounded end point");
    }
    FUZZ_CHECK(next == run.steps.size(), "step records after the last iteration");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    FuzzedDataProvider in(data, size);
    const Job job = make_job(in);
    decas::fuzz::run_guarded([&] {
        decas::RunResult run;
        try {
            run = decas::run_path(job.path, job.options);
        } catch (const decas::InputError& error) {
            if (job.options.mode == decas::Mode::Paper) return;  // the m overflows: a rejected input
            decas::fuzz::finding(std::string("exact mode rejected a valid path: ") + error.what());
        }
        FUZZ_CHECK(run.segments.size() == job.path.segments.size(), "not one timing per segment");
        if (job.options.mode != decas::Mode::Paper) check_exact(job.path, run);
    });
    return 0;
}
