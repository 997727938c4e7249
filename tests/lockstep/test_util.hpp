// test_util.hpp -- helpers shared by the tests/lockstep tests: random continuous paths, the
// bundled examples.
#pragma once

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "decas/formats/io.hpp"
#include "decas/import/import.hpp"
#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"
#include "decas/test/random_segments.hpp"

namespace decas::tb::test {

// A random continuous path: `segments` segments of degree 1..max_degree (exactly `degree`
// when > 0), `axes` axes, legs up to 2^leg_log2 / degree BLU, control points with
// `fraction_bits` fraction bits (units of 2^-F BLU, random fractions). In paper mode, retries
// until the m plan exists with every m <= m_max.
inline Path random_path(std::mt19937_64& rng, int max_degree, int axes, int segments, Mode mode, int leg_log2,
                        int m_max = 20, int degree = 0, int fraction_bits = 0) {
    const std::int64_t limit = kCoordLimit << fraction_bits;
    static const char* names[] = {"X", "Y", "Z", "A", "B", "C"};
    for (int attempt = 0;; ++attempt) {
        Path path;
        for (int a = 0; a < axes; ++a) path.axes.push_back(names[a]);
        Point at(static_cast<std::size_t>(axes));
        for (auto& c : at) c = uniform_int(rng, -(std::int64_t{100000} << fraction_bits), std::int64_t{100000} << fraction_bits);
        const int shrink = mode == Mode::Paper ? std::min(attempt / 3, leg_log2 - 1) : 0;
        for (int s = 0; s < segments; ++s) {
            const int d = degree > 0 ? degree : static_cast<int>(uniform_int(rng, 1, max_degree));
            const std::int64_t leg = std::max<std::int64_t>(1, (std::int64_t{1} << (leg_log2 - shrink + fraction_bits)) / d);
            Segment seg;
            seg.fraction_bits = fraction_bits;
            seg.points.push_back(at);
            for (int k = 1; k <= d; ++k) {
                Point next = seg.points.back();
                for (auto& c : next) {
                    c = std::clamp<std::int64_t>(c + uniform_int(rng, -leg, leg), -limit, limit);
                }
                seg.points.push_back(next);
            }
            at = seg.points.back();
            path.segments.push_back(std::move(seg));
        }
        if (std::all_of(path.segments.begin(), path.segments.end(),
                        [&](const Segment& s) { return smallest_valid_m(s, mode, m_max).has_value(); })) {
            return path;
        }
    }
}

// decas-path/1 JSON files bundled under examples/ (any depth), sorted.
inline std::vector<std::filesystem::path> example_paths(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) return files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        // decas-text/1 jobs are .json too: the importers' own detection tells the paths.
        if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
        const std::string name = entry.path().string();
        if (import::detect_input_kind(name, read_text_file(name)) == import::InputKind::PathJson) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace decas::tb::test
