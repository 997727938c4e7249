// governed_jobs.hpp -- random segments with random governor profiles, for the governed-core
// benches (test_governed.cpp: the parallel core; test_governed_serial.cpp: the serial one).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>

#include "decas/governor/governor.hpp"
#include "decas/kernel/core_config.hpp"
#include "lockstep.hpp"

namespace decas::tb {

// One segment of a governed run: the core's job and the governor's profile.
struct GovernedJob {
    std::shared_ptr<Job> job;
    governor::SegmentProfile profile;
};

// The range of the random feeds, log2 of BLU per clock.
struct FeedRange {
    double lo_log2 = -7;
    double hi_log2 = 1;
};

// Random profiles: cruise and exit feeds in `range` (by default 2^-7 to 2 BLU per clock, above
// one iteration per clock too: the budget saturates), accelerations from 2^-16 to 2^-4 BLU per
// clock^2, the deceleration at any iteration of the segment (or never). Slower feeds only take
// more clocks of the same arithmetic (the model's own tests cover them).
inline governor::SegmentProfile random_profile(std::mt19937_64& rng, int m, int axes, const FeedRange& range = {}) {
    const governor::GovernorConfig config{axes};
    const double unit = config.gain() * std::ldexp(1.0, DECAS_GOV_NORM_FRAC_BITS + DECAS_GOV_BUDGET_SHIFT);
    const double vmax = std::ldexp(1.0, config.feed_width()) - 1;
    auto feed = [&](double lo_log2, double hi_log2) {
        const double v = std::exp2(std::uniform_real_distribution<double>(lo_log2, hi_log2)(rng)) * unit;
        return static_cast<std::uint64_t>(std::min(v, vmax));
    };
    governor::SegmentProfile p;
    p.cruise = feed(range.lo_log2, range.hi_log2);
    p.exit = feed(range.lo_log2, range.hi_log2);
    p.accel = std::max<std::uint64_t>(1, feed(-16, -4));
    p.decel_iteration = std::uniform_int_distribution<std::uint32_t>(0, (1U << m))(rng);
    return p;
}

// `count` random segments (m from m_min to 7) of the core, each with a random profile.
inline std::deque<GovernedJob> random_jobs(const CoreParams& core_params, std::uint64_t seed, int count, int m_min,
                                           const FeedRange& range = {}) {
    std::mt19937_64 rng(seed);
    SegmentOptions options;
    options.kind = SegmentKind::Random;
    options.m_cap = std::min(core_params.m_max, 7);
    const CoreConfig config = to_config(core_params);
    std::deque<GovernedJob> jobs;
    for (int i = 0; i < count; ++i) {
        SegmentSpec spec = random_segment(rng, core_params, options);
        spec.m = std::max(spec.m, m_min);
        auto job = std::make_shared<Job>();
        job->spec = spec;
        job->index = static_cast<std::uint64_t>(i);
        job->tag = static_cast<std::uint32_t>(i) & kTagMask;
        job->image = make_load_image(spec.segment, spec.m, job->tag, config);
        job->rtl_header = job->image[0];
        jobs.push_back(GovernedJob{job, random_profile(rng, spec.m, core_params.axes, range)});
    }
    return jobs;
}

}  // namespace decas::tb
