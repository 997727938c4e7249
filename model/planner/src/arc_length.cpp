// arc_length.cpp -- adaptive Gauss-Legendre arc length of a Bezier segment (arc_length.hpp).
#include "decas/planner/arc_length.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "decas/geometry/bezier.hpp"
#include "decas/kernel/defs.hpp"
#include "number_text.hpp"

namespace decas::planner {

namespace {

constexpr int kNodes = 16;
// A piece is accepted when its rules differ by at most this much of the first estimate of the
// length per unit of u: a thousand times below kArcLengthTolerance, so that the estimate may be
// off by that factor and the promise still holds.
constexpr double kPieceTolerance = 1e-9;
constexpr int kInitialPanels = 4;
constexpr int kMaxDepth = 44;  // pieces no narrower than 2^-46 of [0, 1]

struct GaussLegendre {
    std::array<double, kNodes> x{};  // nodes on [-1, 1]
    std::array<double, kNodes> w{};  // weights, summing to 2
};

// The nodes are the roots of the Legendre polynomial P_16, found by Newton's method from the
// usual cosine guesses; the weights are 2 / ((1 - x^2) P_16'(x)^2).
const GaussLegendre& gauss_legendre() {
    static const GaussLegendre rule = [] {
        GaussLegendre r;
        for (int i = 0; i < kNodes; ++i) {
            double x = std::cos(std::numbers::pi * (i + 0.75) / (kNodes + 0.5));
            double derivative = 1;
            for (int iteration = 0; iteration < 100; ++iteration) {
                double p0 = 1, p1 = x;
                for (int k = 1; k < kNodes; ++k) {
                    const double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
                    p0 = p1;
                    p1 = p2;
                }
                derivative = kNodes * (x * p1 - p0) / (x * x - 1);
                const double step = p1 / derivative;
                x -= step;
                if (std::abs(step) < 1e-17) break;
            }
            r.x[i] = x;
            r.w[i] = 2 / ((1 - x * x) * derivative * derivative);
        }
        return r;
    }();
    return rule;
}

void check_unit(double u, const char* function) {
    if (!(u >= 0 && u <= 1)) {
        throw std::out_of_range(std::string("decas::planner::ArcLength::") + function + ": u = " +
                                number_text(u) + " is outside [0, 1]");
    }
}

}  // namespace

ArcLength::ArcLength(const Segment& segment) {
    const std::size_t points = segment.points.size();
    if (points < 2 || points > static_cast<std::size_t>(kMaxDegree) + 1) {
        throw std::invalid_argument("decas::planner::ArcLength: a segment needs 2 to " + std::to_string(kMaxDegree + 1) +
                                    " points, got " + std::to_string(points));
    }
    axes_ = static_cast<int>(segment.points.front().size());
    if (axes_ < 1 || axes_ > kMaxAxes) {
        throw std::invalid_argument("decas::planner::ArcLength: 1 to " + std::to_string(kMaxAxes) + " axes, got " +
                                    std::to_string(axes_));
    }
    for (const Point& p : segment.points) {
        if (static_cast<int>(p.size()) != axes_) {
            throw std::invalid_argument("decas::planner::ArcLength: control points of unequal size");
        }
    }
    degree_ = segment.degree();
    zero_length_ = std::all_of(segment.points.begin(), segment.points.end(),
                               [&](const Point& p) { return p == segment.points.front(); });
    hodograph_.resize(static_cast<std::size_t>(degree_) * axes_);
    for (int i = 0; i < degree_; ++i) {
        for (int a = 0; a < axes_; ++a) {
            // Exact: integer differences below 2^25, times at most 15.
            hodograph_[a * degree_ + i] =
                static_cast<double>(degree_) *
                std::ldexp(static_cast<double>(segment.points[i + 1][a] - segment.points[i][a]), -segment.fraction_bits);
        }
    }
    breaks_u_ = {0.0};
    breaks_s_ = {0.0};
    if (zero_length_) {
        breaks_u_.push_back(1.0);
        breaks_s_.push_back(0.0);
        return;
    }
    std::array<double, kInitialPanels> panel{};
    double first_estimate = 0;
    for (int p = 0; p < kInitialPanels; ++p) {
        panel[p] = piece_integral(double(p) / kInitialPanels, double(p + 1) / kInitialPanels);
        first_estimate += panel[p];
    }
    const double tolerance_per_u = kPieceTolerance * first_estimate;
    // Depth-first, left half first, so that the pieces come out in order of u.
    struct Pending {
        double a, b, whole;
        int depth;
    };
    std::vector<Pending> stack;
    for (int p = kInitialPanels - 1; p >= 0; --p) {
        stack.push_back({double(p) / kInitialPanels, double(p + 1) / kInitialPanels, panel[p], 0});
    }
    while (!stack.empty()) {
        const Pending piece = stack.back();
        stack.pop_back();
        const double middle = 0.5 * (piece.a + piece.b);
        const double left = piece_integral(piece.a, middle);
        const double right = piece_integral(middle, piece.b);
        const double difference = std::abs(piece.whole - (left + right));
        if (difference <= tolerance_per_u * (piece.b - piece.a) || piece.depth >= kMaxDepth) {
            breaks_u_.push_back(piece.b);
            breaks_s_.push_back(breaks_s_.back() + left + right);
            error_estimate_ += difference;
        } else {
            stack.push_back({middle, piece.b, right, piece.depth + 1});
            stack.push_back({piece.a, middle, left, piece.depth + 1});
        }
    }
    breaks_u_.back() = 1.0;
}

void ArcLength::derivative(double u, double* first) const {
    std::array<double, kMaxDegree> w;  // scratch, written before it is read
    for (int a = 0; a < axes_; ++a) {
        const double* row = &hodograph_[static_cast<std::size_t>(a) * degree_];
        std::copy(row, row + degree_, w.begin());
        first[a] = de_casteljau_in_place(w.data(), degree_ - 1, u);
    }
}

double ArcLength::speed_at(double u) const {
    check_unit(u, "speed_at");
    std::array<double, kMaxAxes> d{};
    derivative(u, d.data());
    double sum = 0;
    for (int a = 0; a < axes_; ++a) sum += d[a] * d[a];
    return std::sqrt(sum);
}

double ArcLength::piece_integral(double a, double b) const {
    const GaussLegendre& rule = gauss_legendre();
    const double half = 0.5 * (b - a), centre = 0.5 * (a + b);
    std::array<double, kMaxAxes> d{};
    double sum = 0;
    for (int i = 0; i < kNodes; ++i) {
        derivative(centre + half * rule.x[i], d.data());
        double square = 0;
        for (int k = 0; k < axes_; ++k) square += d[k] * d[k];
        sum += rule.w[i] * std::sqrt(square);
    }
    return half * sum;
}

double ArcLength::s_at(double u) const {
    check_unit(u, "s_at");
    if (zero_length_) return 0;
    // The piece holding u; inside it the same two half rules the table summed, so that s is
    // continuous at the piece ends.
    const auto it = std::upper_bound(breaks_u_.begin(), breaks_u_.end(), u);
    if (it == breaks_u_.end()) return breaks_s_.back();
    const std::size_t k = static_cast<std::size_t>(it - breaks_u_.begin()) - 1;
    const double a = breaks_u_[k], b = breaks_u_[k + 1], middle = 0.5 * (a + b);
    if (u <= middle) return breaks_s_[k] + piece_integral(a, u);
    return breaks_s_[k] + piece_integral(a, middle) + piece_integral(middle, u);
}

double ArcLength::u_at(double s) const {
    if (!(s >= 0 && s <= length())) {
        throw std::out_of_range("decas::planner::ArcLength::u_at: s = " + number_text(s) + " is outside [0, " +
                                number_text(length()) + "]");
    }
    if (zero_length_ || s == 0) return 0;
    if (s == length()) return 1;
    const auto it = std::upper_bound(breaks_s_.begin(), breaks_s_.end(), s);
    const std::size_t k = static_cast<std::size_t>(it - breaks_s_.begin()) - 1;
    double lo = breaks_u_[k], hi = breaks_u_[k + 1];
    const double s_lo = breaks_s_[k], s_hi = breaks_s_[k + 1];
    if (s_hi <= s_lo) return lo;
    const double tolerance = 1e-10 * length();
    // Newton on s(u) - s from the linear guess, kept inside a bracket that shrinks every
    // iteration; a bisection step where the speed vanishes or Newton leaves the bracket.
    double u = lo + (hi - lo) * (s - s_lo) / (s_hi - s_lo);
    for (int iteration = 0; iteration < 200; ++iteration) {
        const double residual = s_at(u) - s;
        if (std::abs(residual) <= tolerance) return u;
        if (residual < 0) {
            lo = u;
        } else {
            hi = u;
        }
        if (hi - lo <= 4 * std::numeric_limits<double>::epsilon()) return u;
        const double speed = speed_at(u);
        double next = speed > 0 ? u - residual / speed : lo - 1;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        u = next;
    }
    return u;
}

double ArcLength::min_radius_of_curvature() const {
    double smallest = std::numeric_limits<double>::infinity();
    if (zero_length_ || degree_ < 2) return smallest;
    // Second derivative control points: (degree - 1) * (H[i+1] - H[i]).
    std::vector<double> second(static_cast<std::size_t>(degree_ - 1) * axes_);
    for (int i = 0; i + 1 < degree_; ++i) {
        for (int a = 0; a < axes_; ++a) {
            second[i * axes_ + a] = (degree_ - 1) * (hodograph_[a * degree_ + i + 1] - hodograph_[a * degree_ + i]);
        }
    }
    const GaussLegendre& rule = gauss_legendre();
    std::array<double, kMaxAxes> d1{}, d2{};
    std::array<double, kMaxDegree> w{};
    const double infinity = std::numeric_limits<double>::infinity();
    auto radius = [&](double u) {
        derivative(u, d1.data());
        for (int a = 0; a < axes_; ++a) {
            for (int i = 0; i + 1 < degree_; ++i) w[i] = second[i * axes_ + a];
            d2[a] = de_casteljau_in_place(w.data(), degree_ - 2, u);
        }
        double speed2 = 0, cross2 = 0;
        for (int a = 0; a < axes_; ++a) {
            speed2 += d1[a] * d1[a];
            // |B' x B''|^2 as the sum of the squared 2x2 minors (Lagrange's identity), which
            // does not cancel the way |B'|^2 |B''|^2 - (B'.B'')^2 does on nearly straight pieces.
            for (int b = a + 1; b < axes_; ++b) {
                const double minor = d1[a] * d2[b] - d1[b] * d2[a];
                cross2 += minor * minor;
            }
        }
        // At a cusp's exact point (speed 0) the samples around it see the turn.
        if (speed2 == 0 || cross2 == 0) return infinity;
        return speed2 * std::sqrt(speed2) / std::sqrt(cross2);
    };
    std::vector<double> samples(breaks_u_);
    for (std::size_t k = 0; k + 1 < breaks_u_.size(); ++k) {
        const double a = breaks_u_[k], b = breaks_u_[k + 1], middle = 0.5 * (a + b);
        for (const auto& [lo, hi] : {std::pair{a, middle}, std::pair{middle, b}}) {
            for (int i = 0; i < kNodes; ++i) samples.push_back(0.5 * (lo + hi) + 0.5 * (hi - lo) * rule.x[i]);
        }
    }
    std::sort(samples.begin(), samples.end());
    std::size_t best = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const double r = radius(samples[k]);
        if (r < smallest) smallest = r, best = k;
    }
    if (!std::isfinite(smallest)) return smallest;
    // Golden-section search between the best sample's neighbours: the minimum itself when the
    // radius has a single dip there.
    double lo = samples[best > 0 ? best - 1 : 0], hi = samples[std::min(best + 1, samples.size() - 1)];
    const double ratio = (std::sqrt(5.0) - 1) / 2;
    double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
    double r1 = radius(x1), r2 = radius(x2);
    for (int iteration = 0; iteration < 80 && hi - lo > 1e-15; ++iteration) {
        if (r1 < r2) {
            hi = x2, x2 = x1, r2 = r1;
            x1 = hi - ratio * (hi - lo);
            r1 = radius(x1);
        } else {
            lo = x1, x1 = x2, r1 = r2;
            x2 = lo + ratio * (hi - lo);
            r2 = radius(x2);
        }
    }
    smallest = std::min({smallest, r1, r2});
    return smallest;
}

}  // namespace decas::planner
