// governed_paths.hpp -- paths for the governed-run tests (test_governed_run.cpp: the parallel
// core; test_governed_serial_run.cpp: the serial one): corners, a reversal, a point segment, a
// rapid move, 1 to 6 axes.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "decas/kernel/path.hpp"
#include "decas/test/random_segments.hpp"

namespace decas::governor::test {

inline Segment bezier(std::vector<Point> points, bool rapid = false) {
    Segment segment;
    segment.points = std::move(points);
    segment.rapid = rapid;
    return segment;
}

inline Path make_path(std::vector<std::string> axes, std::vector<Segment> segments) {
    Path path;
    path.axes = std::move(axes);
    path.segments = std::move(segments);
    return path;
}

// `first`, then a 3-axis path with a corner, a point segment, a rapid move and a reversal, a
// 1-axis cubic that turns back, and a chain of four random segments (degrees 1 to 4) on 6 axes
// drawn with `seed`.
inline std::vector<Path> corner_paths(Path first, std::uint64_t seed) {
    std::vector<Path> paths;
    paths.push_back(std::move(first));
    paths.push_back(make_path({"x", "y", "z"}, {bezier({{0, 0, 0}, {300, 0, 0}}),
                                                bezier({{300, 0, 0}, {300, 0, 0}}),
                                                bezier({{300, 0, 0}, {300, 200, 40}, {0, 200, 80}}),
                                                bezier({{0, 200, 80}, {600, 200, 80}}, true),
                                                bezier({{600, 200, 80}, {100, 200, 80}})}));
    paths.push_back(make_path({"x"}, {bezier({{0}, {500}, {-200}, {900}})}));
    std::mt19937_64 rng(seed);
    std::vector<Segment> chain;
    Point at(6, 0);
    for (int i = 0; i < 4; ++i) {
        Segment s = random_segment(rng, 1 + i, 6, 300);
        const Point offset = s.points[0];
        for (auto& p : s.points) {
            for (int a = 0; a < 6; ++a) p[a] = p[a] - offset[a] + at[a];
        }
        at = s.points.back();
        chain.push_back(s);
    }
    paths.push_back(make_path({"a", "b", "c", "d", "e", "f"}, chain));
    return paths;
}

}  // namespace decas::governor::test
