// curve_distance.cpp -- distance from a point to a Bezier curve through an adaptive
// flattening and a bounding-box tree over its chords (curve_distance.hpp).
#include "decas/analysis/curve_distance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decas/geometry/bezier.hpp"

namespace decas {

CurveDistance::CurveDistance(const Segment& segment, double tolerance) {
    if (segment.rational()) {
        flatten(to_homogeneous(segment), true, tolerance);
    } else {
        flatten(to_dpoints(segment), false, tolerance);
    }
}

CurveDistance::CurveDistance(const std::vector<DPoint>& control, double tolerance) { flatten(control, false, tolerance); }

CurveDistance::CurveDistance(const Homogeneous& curve, double tolerance) { flatten(curve.control, true, tolerance); }

void CurveDistance::flatten(const std::vector<DPoint>& control, bool homogeneous, double tolerance) {
    // A rational piece is split in homogeneous coordinates; its projected control points hold
    // the piece in their convex hull (positive weights), so their flatness bounds its deviation.
    const auto euclidean = [&](const std::vector<DPoint>& points) {
        if (!homogeneous) return points;
        std::vector<DPoint> projected;
        projected.reserve(points.size());
        for (const DPoint& p : points) projected.push_back(project(p));
        return projected;
    };
    dims_ = static_cast<int>(control.front().size()) - (homogeneous ? 1 : 0);
    // Adaptive flattening: each emitted chord is within `tolerance` of its piece of curve.
    struct Piece { std::vector<DPoint> control; double u0, u1; int depth; };
    std::vector<Piece> stack{{control, 0.0, 1.0, 0}};
    vertices_.push_back(homogeneous ? project(control.front()) : control.front());
    vertex_u_.push_back(0.0);
    while (!stack.empty()) {
        Piece piece = std::move(stack.back());
        stack.pop_back();
        if (piece.depth >= 40 || flatness(euclidean(piece.control)) <= tolerance) {
            vertices_.push_back(homogeneous ? project(piece.control.back()) : piece.control.back());
            vertex_u_.push_back(piece.u1);
            continue;
        }
        std::vector<DPoint> left, right;
        split_half(piece.control, left, right);
        const double mid = 0.5 * (piece.u0 + piece.u1);
        stack.push_back({std::move(right), mid, piece.u1, piece.depth + 1});
        stack.push_back({std::move(left), piece.u0, mid, piece.depth + 1});
    }
    const int pieces = static_cast<int>(vertices_.size()) - 1;
    nodes_.push_back({});
    build(0, 0, std::max(pieces, 1));
}

void CurveDistance::build(int node, int first, int count) {
    const int pieces = static_cast<int>(vertices_.size()) - 1;
    Node n;
    n.first = first;
    n.count = count;
    n.child = -1;
    n.lo.assign(dims_, std::numeric_limits<double>::infinity());
    n.hi.assign(dims_, -std::numeric_limits<double>::infinity());
    for (int i = first; i <= std::min(first + count, pieces); ++i) {
        for (int d = 0; d < dims_; ++d) {
            n.lo[d] = std::min(n.lo[d], vertices_[i][d]);
            n.hi[d] = std::max(n.hi[d], vertices_[i][d]);
        }
    }
    if (count > 8) {
        n.child = static_cast<int>(nodes_.size());
        nodes_.push_back({});
        nodes_.push_back({});
        nodes_[node] = n;
        const int half = count / 2;
        build(n.child, first, half);
        build(n.child + 1, first + half, count - half);
        return;
    }
    nodes_[node] = n;
}

double CurveDistance::segment_distance(const DPoint& p, int index) const {
    const int pieces = static_cast<int>(vertices_.size()) - 1;
    if (pieces == 0) return std::sqrt(squared_distance(p, vertices_[0]));
    const DPoint& a = vertices_[index];
    const DPoint& b = vertices_[index + 1];
    double dot = 0, length2 = 0;
    for (int d = 0; d < dims_; ++d) {
        dot += (p[d] - a[d]) * (b[d] - a[d]);
        length2 += (b[d] - a[d]) * (b[d] - a[d]);
    }
    const double t = length2 > 0 ? std::clamp(dot / length2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (int d = 0; d < dims_; ++d) {
        const double diff = p[d] - (a[d] + t * (b[d] - a[d]));
        d2 += diff * diff;
    }
    return std::sqrt(d2);
}

double CurveDistance::distance(const DPoint& point, double u_hint) const {
    const int pieces = static_cast<int>(vertices_.size()) - 1;
    if (pieces == 0) return segment_distance(point, 0);
    // Start from the piece at the hinted parameter: a tight first bound prunes most boxes.
    int guess = static_cast<int>(std::upper_bound(vertex_u_.begin(), vertex_u_.end(), u_hint) - vertex_u_.begin()) - 1;
    guess = std::clamp(guess, 0, pieces - 1);
    double best = segment_distance(point, guess);
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& n = nodes_[stack[--top]];
        double outside2 = 0;
        for (int d = 0; d < dims_; ++d) {
            const double below = n.lo[d] - point[d];
            const double above = point[d] - n.hi[d];
            const double gap = std::max({below, above, 0.0});
            outside2 += gap * gap;
        }
        if (outside2 >= best * best) continue;
        if (n.child < 0) {
            for (int i = n.first; i < std::min(n.first + n.count, pieces); ++i) best = std::min(best, segment_distance(point, i));
        } else {
            stack[top++] = n.child;
            stack[top++] = n.child + 1;
        }
    }
    return best;
}

}  // namespace decas
