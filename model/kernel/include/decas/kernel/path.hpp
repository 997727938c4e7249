// path.hpp -- a toolpath: segments of integer Bezier control points, and the rules every path
// obeys (the same whether it came from decas-path/1 JSON, an importer or a program). The file
// format is formats/path_json.hpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace decas {

using Point = std::vector<std::int64_t>;  // one integer per axis, in BLU

struct Segment {
    std::vector<Point> points;      // degree + 1 control points (two points: a line)
    std::optional<double> feed;     // programmed path speed in BLU/s (G-code F), if any
    bool rapid = false;             // G0 or pen-up move

    int degree() const { return static_cast<int>(points.size()) - 1; }
    bool operator==(const Segment& other) const = default;
};

struct Path {
    std::vector<std::string> axes;  // axis names, 1..6 of them
    std::vector<Segment> segments;

    int axis_count() const { return static_cast<int>(axes.size()); }
    int max_degree() const;
    const Point& start() const { return segments.front().points.front(); }
    bool operator==(const Path& other) const = default;
};

// Checks every rule of decas-path/1 (axes, arity, integer range, continuity, degree limits).
// `source` names the file in messages. Throws InputError.
void validate_path(const Path& path, const std::string& source);

}  // namespace decas
