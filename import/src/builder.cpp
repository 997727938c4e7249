// builder.cpp -- from double-precision Bezier segments to a continuous integer decas-path/1
// (coordinates in 2^-F BLU).
#include <cmath>

#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/import/geometry.hpp"

namespace decas::import {

Point round_point(const DPoint& p, const std::string& file, const std::string& where, int fraction_bits) {
    Point out(p.size());
    for (std::size_t a = 0; a < p.size(); ++a) {
        const double v = p[a];
        if (!std::isfinite(v) || std::fabs(v) > static_cast<double>(kCoordLimit) + 0.5) {
            throw InputError(file + ": " + where + ": coordinate " + std::to_string(v) +
                             " BLU is outside the decas-path/1 range |c| <= 2^23 (reduce the "
                             "scale or move the drawing)");
        }
        out[a] = std::llround(std::ldexp(v, fraction_bits));
    }
    return out;
}

std::optional<double> feed_along(const std::vector<DPoint>& blu, const std::array<double, 3>& blu_per_mm, double mm_per_s) {
    double len_blu = 0, len_mm = 0;
    for (std::size_t i = 1; i < blu.size(); ++i) {
        double sb = 0, sm = 0;
        for (std::size_t a = 0; a < blu[i].size(); ++a) {
            const double d = blu[i][a] - blu[i - 1][a];
            sb += d * d;
            sm += (d / blu_per_mm[a]) * (d / blu_per_mm[a]);
        }
        len_blu += std::sqrt(sb);
        len_mm += std::sqrt(sm);
    }
    if (len_mm <= 0) return std::nullopt;
    return mm_per_s * len_blu / len_mm;
}

PathBuilder::PathBuilder(std::vector<std::string> axes, std::string file, int fraction_bits)
    : file_(std::move(file)), fraction_bits_(fraction_bits) {
    if (fraction_bits < 0 || fraction_bits > kMaxFractionBits)
        throw InputError(file_ + ": fraction bits " + std::to_string(fraction_bits) + " outside 0 .. " +
                         std::to_string(kMaxFractionBits));
    result_.path.axes = std::move(axes);
}

void PathBuilder::set_position(const DPoint& p) {
    if (!result_.path.segments.empty()) throw std::logic_error("set_position after a segment");
    position_ = p;
    position_int_ = round_point(p, file_, "start point", fraction_bits_);
    has_position_ = true;
}

void PathBuilder::add(std::vector<DPoint> points, bool rapid, std::optional<double> feed,
                      const std::string& where, std::optional<double> approximation_error) {
    if (points.size() < 2) throw std::logic_error("Bezier with fewer than two points");
    if (static_cast<int>(points.size()) - 1 > kMaxDegree)
        throw InputError(file_ + ": " + where + ": Bezier of degree " +
                         std::to_string(points.size() - 1) + " exceeds the limit " +
                         std::to_string(kMaxDegree));
    if (!has_position_) set_position(points.front());
    points.front() = position_;
    Segment segment;
    segment.fraction_bits = fraction_bits_;
    segment.points.reserve(points.size());
    segment.points.push_back(position_int_);
    bool moves = false;
    for (std::size_t i = 1; i < points.size(); ++i) {
        segment.points.push_back(round_point(points[i], file_, where, fraction_bits_));
        if (segment.points.back() != position_int_) moves = true;
    }
    position_ = points.back();
    if (!moves) return;  // no motion on the lattice: dropped, the path stays continuous
    position_int_ = segment.points.back();
    segment.rapid = rapid;
    if (!rapid) segment.feed = feed;
    result_.path.segments.push_back(std::move(segment));
    SegmentNote note;
    note.source = where;
    note.approximation_error = approximation_error;
    result_.notes.push_back(std::move(note));
    result_.unrounded.push_back(std::move(points));
    result_.unrounded_weights.emplace_back();
}

void PathBuilder::line_to(const DPoint& p, bool rapid, std::optional<double> feed,
                          const std::string& where) {
    add({position_, p}, rapid, feed, where);
}

Imported PathBuilder::finish() {
    if (result_.path.segments.empty())
        throw InputError(file_ + ": the input has no motion (no segment to write)");
    validate_path(result_.path, file_);
    return std::move(result_);
}

}  // namespace decas::import
