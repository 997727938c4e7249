// bezier.cpp -- floating-point de Casteljau evaluation, subdivision and flatness (bezier.hpp).
#include "decas/geometry/bezier.hpp"

#include <algorithm>
#include <cmath>

namespace decas {

DPoint bezier_point(const std::vector<DPoint>& points, double u) {
    std::vector<DPoint> work = points;
    for (std::size_t level = 1; level < work.size(); ++level) {
        for (std::size_t k = 0; k + level < work.size(); ++k) {
            for (std::size_t i = 0; i < work[k].size(); ++i) work[k][i] = (1 - u) * work[k][i] + u * work[k + 1][i];
        }
    }
    return work.front();
}

std::vector<DPoint> to_dpoints(const Segment& segment) {
    std::vector<DPoint> points;
    points.reserve(segment.points.size());
    for (const auto& p : segment.points) {
        DPoint& point = points.emplace_back(p.begin(), p.end());
        for (double& c : point) c = std::ldexp(c, -segment.fraction_bits);  // 2^-F BLU -> BLU, exact
    }
    return points;
}

std::vector<DPoint> to_homogeneous(const Segment& segment) {
    std::vector<DPoint> points = to_dpoints(segment);
    const double largest =
        segment.rational() ? static_cast<double>(*std::max_element(segment.weights.begin(), segment.weights.end())) : 1.0;
    for (std::size_t k = 0; k < points.size(); ++k) {
        const double w = segment.rational() ? static_cast<double>(segment.weights[k]) / largest : 1.0;
        for (double& c : points[k]) c *= w;
        points[k].push_back(w);
    }
    return points;
}

DPoint project(const DPoint& homogeneous) {
    DPoint point(homogeneous.begin(), homogeneous.end() - 1);
    for (double& c : point) c /= homogeneous.back();
    return point;
}

DPoint bezier_point(const Segment& segment, double u) {
    if (segment.rational()) return project(bezier_point(to_homogeneous(segment), u));
    return bezier_point(to_dpoints(segment), u);
}

double de_casteljau_in_place(double* w, int n, double u) {
    for (int level = 1; level <= n; ++level) {
        for (int k = 0; k + level <= n; ++k) w[k] = (1 - u) * w[k] + u * w[k + 1];
    }
    return w[0];
}

void split_half(const std::vector<DPoint>& control, std::vector<DPoint>& left, std::vector<DPoint>& right) {
    std::vector<DPoint> work = control;
    const std::size_t n = control.size();
    left.assign(n, {});
    right.assign(n, {});
    for (std::size_t level = 0; level < n; ++level) {
        left[level] = work.front();
        right[n - 1 - level] = work[n - 1 - level];
        for (std::size_t k = 0; k + 1 < n - level; ++k) {
            for (std::size_t i = 0; i < work[k].size(); ++i) work[k][i] = 0.5 * (work[k][i] + work[k + 1][i]);
        }
    }
}

void split_at(const double* control, int degree, int axes, double u, double* left, double* right) {
    const int n = degree + 1;
    // `right` is the work row: at each level its first n - level points are that level's de
    // Casteljau points; the first is the left half's point, the last the right half's.
    std::copy(control, control + n * axes, right);
    for (int level = 0; level < n; ++level) {
        for (int i = 0; i < axes; ++i) left[level * axes + i] = right[i];
        for (int k = 0; k + 1 < n - level; ++k) {
            for (int i = 0; i < axes; ++i) {
                right[k * axes + i] = (1 - u) * right[k * axes + i] + u * right[(k + 1) * axes + i];
            }
        }
    }
    // Each level leaves its last point untouched, so right[j] ends as level n-1-j's last point:
    // the right half's control point j, already in order.
}

double flatness(const std::vector<DPoint>& control) {
    const DPoint& a = control.front();
    const DPoint& b = control.back();
    DPoint ab(a.size());
    double length2 = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ab[i] = b[i] - a[i];
        length2 += ab[i] * ab[i];
    }
    double worst = 0;
    for (std::size_t k = 1; k + 1 < control.size(); ++k) {
        double t = 0;
        if (length2 > 0) {
            for (std::size_t i = 0; i < a.size(); ++i) t += (control[k][i] - a[i]) * ab[i];
            t = std::clamp(t / length2, 0.0, 1.0);
        }
        double d2 = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const double diff = control[k][i] - (a[i] + t * ab[i]);
            d2 += diff * diff;
        }
        worst = std::max(worst, d2);
    }
    return std::sqrt(worst);
}

double squared_distance(const DPoint& a, const DPoint& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
    return sum;
}

}  // namespace decas
