// curve_distance.hpp -- Euclidean distance from a point to a Bezier curve (double precision),
// accurate to a tolerance (1e-3 BLU by default): the contour error of the analysis and the plot.
// Throws nothing.
#pragma once

#include <vector>

#include "decas/kernel/path.hpp"

namespace decas {

class CurveDistance {
public:
    explicit CurveDistance(const Segment& segment, double tolerance = 1e-3);
    // A curve given by its control points in BLU (doubles), e.g. an importer's unrounded ones.
    explicit CurveDistance(const std::vector<std::vector<double>>& control, double tolerance = 1e-3);
    // A rational curve given by homogeneous control points (geometry/bezier.hpp to_homogeneous).
    struct Homogeneous { std::vector<std::vector<double>> control; };
    CurveDistance(const Homogeneous& curve, double tolerance);
    // `u_hint` (the curve parameter the point belongs to, if known) speeds up the search only.
    double distance(const std::vector<double>& point, double u_hint) const;
    const std::vector<std::vector<double>>& polyline() const { return vertices_; }

private:
    struct Node { std::vector<double> lo, hi; int first, count, child; };
    std::vector<std::vector<double>> vertices_;
    std::vector<double> vertex_u_;
    std::vector<Node> nodes_;
    int dims_;
    void flatten(const std::vector<std::vector<double>>& control, bool homogeneous, double tolerance);
    void build(int node, int first, int count);
    double segment_distance(const std::vector<double>& p, int index) const;
};

}  // namespace decas
