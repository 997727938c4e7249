// path.cpp -- the rules of a decas path (kernel/path.hpp): axes, arity, integer range,
// continuity, degree limits.
#include "decas/kernel/path.hpp"

#include <algorithm>
#include <set>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {

namespace {

std::string segment_prefix(const std::string& source, std::size_t index) {
    return source + ": segment " + std::to_string(index) + ": ";
}

}  // namespace

Point nearest_lattice_point(const Point& point, int fraction_bits) {
    Point lattice(point.size());
    for (std::size_t a = 0; a < point.size(); ++a) lattice[a] = with_fraction_bits(point[a], fraction_bits, 0);
    return lattice;
}

std::int64_t with_fraction_bits(std::int64_t coordinate, int from, int to) {
    if (to >= from) return coordinate * (std::int64_t{1} << (to - from));
    const int drop = from - to;
    // floor(c / 2^drop + 1/2); >> of a negative value is arithmetic (C++20)
    return (coordinate + (std::int64_t{1} << (drop - 1))) >> drop;
}

Segment with_fraction_bits(const Segment& segment, int fraction_bits) {
    Segment result = segment;
    for (Point& point : result.points) {
        for (auto& c : point) c = with_fraction_bits(c, segment.fraction_bits, fraction_bits);
    }
    result.fraction_bits = fraction_bits;
    return result;
}

Path with_fraction_bits(const Path& path, int fraction_bits) {
    Path result;
    result.axes = path.axes;
    result.segments.reserve(path.segments.size());
    for (const Segment& segment : path.segments) result.segments.push_back(with_fraction_bits(segment, fraction_bits));
    return result;
}

bool Path::has_rational() const {
    return std::any_of(segments.begin(), segments.end(), [](const Segment& s) { return s.rational(); });
}

int Path::max_degree() const {
    int degree = 0;
    for (const auto& s : segments) degree = std::max(degree, s.degree());
    return degree;
}

void validate_path(const Path& path, const std::string& source) {
    const int axes = path.axis_count();
    if (axes < 1 || axes > kMaxAxes) {
        throw InputError(source + ": axes: " + std::to_string(axes) + " axes given, 1 to " + std::to_string(kMaxAxes) +
                         " allowed");
    }
    std::set<std::string> names;
    for (const auto& name : path.axes) {
        if (name.empty()) throw InputError(source + ": axes: an axis name is empty");
        if (!names.insert(name).second) throw InputError(source + ": axes: axis '" + name + "' appears twice");
    }
    if (path.segments.empty()) throw InputError(source + ": segments: at least one segment is required");
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& segment = path.segments[i];
        const std::string where = segment_prefix(source, i);
        if (segment.points.size() < 2) {
            throw InputError(where + "a segment needs at least 2 points, got " + std::to_string(segment.points.size()));
        }
        if (segment.fraction_bits < 0 || segment.fraction_bits > kMaxFractionBits) {
            throw InputError(where + "fraction_bits " + std::to_string(segment.fraction_bits) + " is outside 0 .. " +
                             std::to_string(kMaxFractionBits));
        }
        if (i > 0 && segment.fraction_bits != path.segments[i - 1].fraction_bits) {
            throw InputError(where + "fraction_bits differs from segment " + std::to_string(i - 1) +
                             "'s (one F for the whole path)");
        }
        if (segment.degree() > kMaxDegree) {
            throw InputError(where + "degree " + std::to_string(segment.degree()) + " exceeds the limit of " +
                             std::to_string(kMaxDegree) + " (" + std::to_string(kMaxDegree + 1) + " points)");
        }
        for (std::size_t k = 0; k < segment.points.size(); ++k) {
            const Point& point = segment.points[k];
            const std::string at = where + "point " + std::to_string(k) + ": ";
            if (static_cast<int>(point.size()) != axes) {
                throw InputError(at + "expected " + std::to_string(axes) + " coordinates (one per axis), got " +
                                 std::to_string(point.size()));
            }
            const std::int64_t limit = kCoordLimit << segment.fraction_bits;
            for (auto c : point) {
                if (c > limit || c < -limit) {
                    throw InputError(at + "coordinate " + std::to_string(c) + " is out of range (|c| <= " +
                                     std::to_string(limit) +
                                     (segment.fraction_bits > 0 ? " units of 2^-" + std::to_string(segment.fraction_bits) + " BLU" : std::string()) +
                                     ")");
                }
            }
        }
        if (segment.rational()) {
            if (segment.weights.size() != segment.points.size()) {
                throw InputError(where + std::to_string(segment.weights.size()) + " weights for " +
                                 std::to_string(segment.points.size()) + " points (one weight per control point)");
            }
            for (std::size_t k = 0; k < segment.weights.size(); ++k) {
                if (segment.weights[k] < 1 || segment.weights[k] > kMaxWeight) {
                    throw InputError(where + "weight " + std::to_string(k) + ": " + std::to_string(segment.weights[k]) +
                                     " is outside 1 .. " + std::to_string(kMaxWeight));
                }
            }
        }
        if (segment.feed && !(*segment.feed > 0)) throw InputError(where + "feed must be a positive number");
        if (i > 0 && segment.points.front() != path.segments[i - 1].points.back()) {
            throw InputError(where + "does not start where segment " + std::to_string(i - 1) +
                             " ends (each segment must start at the previous segment's last point)");
        }
    }
}

}  // namespace decas
