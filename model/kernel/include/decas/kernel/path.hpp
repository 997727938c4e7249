// path.hpp -- a toolpath: segments of integer Bezier control points, and the rules every path
// obeys (the same whether it came from decas-path/1 JSON, an importer or a program). The file
// format is formats/path_json.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace decas {

using Point = std::vector<std::int64_t>;  // one integer per axis, in BLU (or in 2^-F BLU, see Segment)

// The lattice point nearest a coordinate given in units of 2^-F BLU: floor(c / 2^F + 1/2) per
// axis (halves rounded up, the rule of docs/algorithm.md 4.7). F = 0 returns the point.
Point nearest_lattice_point(const Point& point, int fraction_bits);
// A coordinate re-expressed with `to` fraction bits: exact when to >= from, else rounded to the
// nearest multiple of 2^-to BLU with the same tie rule.
std::int64_t with_fraction_bits(std::int64_t coordinate, int from, int to);

struct Segment {
    std::vector<Point> points;      // degree + 1 control points (two points: a line)
    std::optional<double> feed;     // programmed path speed in BLU/s (G-code F), if any
    bool rapid = false;             // G0 or pen-up move
    // F: the points are in units of 2^-F BLU (0 .. kMaxFractionBits). Every segment of a path
    // has the same F (decas-path/1's top-level "fraction_bits").
    int fraction_bits = 0;
    // Rational segments (docs/algorithm.md 7): one positive weight per control point, 1 ..
    // kMaxWeight; empty for a polynomial segment.
    std::vector<std::int64_t> weights;

    bool rational() const { return !weights.empty(); }
    int degree() const { return static_cast<int>(points.size()) - 1; }
    bool operator==(const Segment& other) const = default;
};

struct Path {
    std::vector<std::string> axes;  // axis names, 1..6 of them
    std::vector<Segment> segments;

    int axis_count() const { return static_cast<int>(axes.size()); }
    int max_degree() const;
    bool has_rational() const;  // some segment has weights
    int fraction_bits() const { return segments.empty() ? 0 : segments.front().fraction_bits; }
    // Where the tool starts: the lattice point nearest the first control point.
    Point start() const { return nearest_lattice_point(segments.front().points.front(), fraction_bits()); }
    bool operator==(const Path& other) const = default;
};

// Checks every rule of decas-path/1 (axes, arity, integer range, continuity, degree limits).
// `source` names the file in messages. Throws InputError.
void validate_path(const Path& path, const std::string& source);

// The segment, or the path, with its points re-expressed with `fraction_bits` fraction bits
// (with_fraction_bits per coordinate: exact when F grows; rounded when it shrinks, and then the
// path stays continuous because a shared point rounds the same way in both segments).
Segment with_fraction_bits(const Segment& segment, int fraction_bits);
Path with_fraction_bits(const Path& path, int fraction_bits);

}  // namespace decas
