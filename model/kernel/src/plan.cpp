// plan.cpp -- the choice of m per segment (plan.hpp, docs/algorithm.md 4.3).
#include "decas/kernel/plan.hpp"

#include <algorithm>
#include <string>

#include "decas/kernel/cascade.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {

bool paper_runs_clean(const Segment& segment, int m) {
    auto cascade = make_paper_cascade(make_paper_setup(segment, m));
    while (!cascade->done() && !cascade->overflowed()) cascade->step();
    return !cascade->overflowed();
}

bool rational_runs_clean(const Segment& segment, int m) {
    auto cascade = make_rational_cascade(make_rational_setup(segment, m, segment.degree()));
    while (!cascade->done() && !cascade->overflowed()) cascade->step();
    return !cascade->overflowed();
}

std::string m_problem(const Segment& fractional, Mode mode, int m) {
    if (mode == Mode::Paper && fractional.fraction_bits != 0) return m_problem(with_fraction_bits(fractional, 0), mode, m);
    const Segment& segment = fractional;
    if (m > kModelMaxM) return "m = " + std::to_string(m) + " exceeds the model's limit of " + std::to_string(kModelMaxM);
    if (segment.rational()) {
        if (mode == Mode::Paper) return "paper mode takes polynomial segments only (this one has weights)";
        if (m < kMinM) return "m = " + std::to_string(m) + " is below " + std::to_string(kMinM);
        if (!rational_runs_clean(segment, m)) {
            return "m = " + std::to_string(m) + " is too small for this rational segment: an iteration would need two steps";
        }
        return "";
    }
    const int lower = velocity_m(segment);
    if (m < lower) {
        return "m = " + std::to_string(m) +
               " is too small: the velocity rule (degree * longest control leg <= 2^m) needs m >= " + std::to_string(lower);
    }
    if (mode == Mode::Paper && !paper_runs_clean(segment, m)) {
        return "m = " + std::to_string(m) + " is too small for paper mode: an integrand exceeds 2^m during the run";
    }
    return "";
}

std::optional<int> smallest_valid_m(const Segment& fractional, Mode mode, int max_m, int paper_search) {
    if (mode == Mode::Paper && fractional.fraction_bits != 0)
        return smallest_valid_m(with_fraction_bits(fractional, 0), mode, max_m, paper_search);
    const Segment& segment = fractional;
    if (segment.rational()) {
        if (mode == Mode::Paper) return std::nullopt;
        // The smallest m whose exact dry run needs no second step; the bound's m always does (7.3).
        const int last = std::min(max_m, rational_bound_m(segment));
        for (int m = kMinM; m <= last; ++m) {
            if (rational_runs_clean(segment, m)) return m;
        }
        return std::nullopt;
    }
    const int lower = velocity_m(segment);
    if (mode != Mode::Paper) return lower <= max_m ? std::optional<int>(lower) : std::nullopt;
    const int last = std::min(max_m, lower + paper_search);
    for (int m = lower; m <= last; ++m) {
        if (paper_runs_clean(segment, m)) return m;
    }
    return std::nullopt;
}

int choose_m(const Segment& segment, Mode mode, int requested, int segment_index) {
    const std::string where = "segment " + std::to_string(segment_index) + ": ";
    if (requested > 0) {
        const std::string problem = m_problem(segment, mode, requested);
        if (!problem.empty()) throw InputError(where + problem);
        return requested;
    }
    const std::optional<int> m = smallest_valid_m(segment, mode);
    if (!m) {
        if (segment.rational() && mode == Mode::Paper) throw InputError(where + "paper mode takes polynomial segments only (this one has weights)");
        if (segment.rational()) {
            throw InputError(where + "no m up to " + std::to_string(kModelMaxM) + " runs this rational segment with one step per iteration");
        }
        throw InputError(where + "no m up to " + std::to_string(kModelMaxM) + " keeps the paper-mode integrands in range");
    }
    return *m;
}

std::vector<int> plan_path(const Path& path, Mode mode, int requested_m) {
    std::vector<int> ms;
    ms.reserve(path.segments.size());
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        ms.push_back(choose_m(path.segments[i], mode, requested_m, static_cast<int>(i)));
    }
    return ms;
}

}  // namespace decas
