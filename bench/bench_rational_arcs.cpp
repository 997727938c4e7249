// decas_bench_rational_arcs -- arcs and rational NURBS as exact rational segments against their
// cubic approximation (docs/import.md, "Arcs"): full circles of radius 10 .. 10^6 BLU and two
// G5.2 NURBS with unequal weights, imported by the builtin G-code reader (1 BLU per mm, F = 8,
// max m 20) as rational quadratics/NURBS spans (--arcs rational) and as cubics within 0.1 BLU
// (--arcs cubic), run through the exact-mode model. Per row: the largest distance of every
// visited lattice point to the TRUE curve (circle: radial, | |p - c| - r |; NURBS: to a polyline
// of 200001 de Boor points), against the lattice limit 0.5 sqrt(2) = 0.7071 BLU, whether
// every segment lands exactly on its rounded end, the segments, and the link bytes of a
// (DEGREE 3, AXES 3, M_MAX 20) core: words_per_segment() * 4 per segment, exact mode F = 8 for
// the cubics, rational mode F = 8, WEIGHT_BITS 31 for the rational segments.
//
//   build/bench/decas_bench_rational_arcs
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "decas/import/import.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/run.hpp"

namespace {

using decas::import::ArcForm;

struct Row {
    double max_error = 0;
    bool lands = true;
    std::size_t segments = 0;
    std::uint64_t link_bytes = 0;
    std::uint64_t iterations = 0;
};

// Runs the path and measures every visited lattice point (start, and after every step) with
// `error`; checks the landing of every segment.
Row measure(const decas::Path& path, const std::function<double(const std::vector<double>&)>& error) {
    Row row;
    const decas::RunResult run = decas::run_path(path, {});
    decas::Point start = path.start();
    std::vector<double> position(start.begin(), start.end());
    row.max_error = error(position);
    std::size_t next = 0;
    const decas::CoreConfig rational{3, 3, 20, decas::Mode::Rational, 8, 31};
    const decas::CoreConfig exact{3, 3, 20, decas::Mode::Exact, 8};
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        while (next < run.steps.size() && run.steps[next].segment == static_cast<int>(i)) {
            for (int a = 0; a < path.axis_count(); ++a) position[a] += run.steps[next].step[a];
            ++next;
            row.max_error = std::max(row.max_error, error(position));
        }
        const decas::Point end = decas::nearest_lattice_point(path.segments[i].points.back(), path.fraction_bits());
        for (int a = 0; a < path.axis_count(); ++a) row.lands = row.lands && position[a] == static_cast<double>(end[a]);
        const decas::CoreConfig& core = path.segments[i].rational() ? rational : exact;
        row.link_bytes += static_cast<std::uint64_t>(core.words_per_segment()) * 4;
    }
    row.segments = path.segments.size();
    row.iterations = run.total_iterations;
    return row;
}

decas::import::Imported import(const std::string& program, ArcForm arcs) {
    decas::import::GcodeOptions options;
    options.steps_per_mm = {{'X', 1.0}, {'Y', 1.0}};
    options.arcs = arcs;
    return decas::import::import_gcode(program, "bench.ngc", options);
}

// The arc alone (the rapid to its start left out).
decas::Path without_first(const decas::Path& path) {
    decas::Path out;
    out.axes = path.axes;
    out.segments.assign(path.segments.begin() + 1, path.segments.end());
    return out;
}

// A full circle's rational pieces (n equal quarters or less, counter-clockwise from angle 0):
// the largest per-axis error of the lattice point after every iteration against the true
// circle's point of the same u, piece k's exact-weight rational quadratic in long double.
double axis_error_at_same_u(const decas::Path& path, long double radius) {
    using LD = long double;
    const decas::RunResult run = decas::run_path(path, {});
    decas::Point position = path.start();
    const int n = static_cast<int>(path.segments.size());
    const LD pi = 3.141592653589793238462643383279502884L, h = pi / n;
    std::size_t next = 0;
    LD worst = 0;
    for (int k = 0; k < n; ++k) {
        const decas::SegmentTiming& t = run.segments[k];
        const LD a = 2 * h * k, m = a + h;
        const LD px[3] = {radius * std::cos(a), radius * std::cos(m) / std::cos(h), radius * std::cos(a + 2 * h)};
        const LD py[3] = {radius * std::sin(a), radius * std::sin(m) / std::cos(h), radius * std::sin(a + 2 * h)};
        const LD w[3] = {1, std::cos(h), 1};
        for (std::uint64_t j = 0; j < t.iterations; ++j) {
            if (next < run.steps.size() && run.steps[next].tick == t.first_tick + j) {
                for (int axis = 0; axis < 2; ++axis) position[axis] += run.steps[next].step[axis];
                ++next;
            }
            const LD u = LD(j + 1) / LD(t.iterations);
            const LD b[3] = {(1 - u) * (1 - u) * w[0], 2 * u * (1 - u) * w[1], u * u * w[2]};
            const LD weight = b[0] + b[1] + b[2];
            const LD x = (b[0] * px[0] + b[1] * px[1] + b[2] * px[2]) / weight;
            const LD y = (b[0] * py[0] + b[1] * py[1] + b[2] * py[2]) / weight;
            worst = std::max({worst, std::fabs(LD(position[0]) - x), std::fabs(LD(position[1]) - y)});
        }
    }
    return static_cast<double>(worst);
}

void print(const std::string& name, const Row& rational, const Row& cubic) {
    std::printf("| %s | %.4f | %s | %zu | %llu | %.4f | %s | %zu | %llu |\n", name.c_str(), rational.max_error,
                rational.lands ? "yes" : "no", rational.segments, static_cast<unsigned long long>(rational.link_bytes),
                cubic.max_error, cubic.lands ? "yes" : "no", cubic.segments, static_cast<unsigned long long>(cubic.link_bytes));
}

// de Boor of a clamped NURBS, homogeneous.
std::array<double, 2> de_boor(const std::vector<std::array<double, 2>>& p, const std::vector<double>& w,
                              const std::vector<double>& knots, int degree, double t) {
    int span = degree;
    while (span + 1 < static_cast<int>(p.size()) && knots[span + 1] <= t) ++span;
    std::vector<std::array<double, 3>> d;
    for (int j = 0; j <= degree; ++j) {
        const int i = span - degree + j;
        d.push_back({p[i][0] * w[i], p[i][1] * w[i], w[i]});
    }
    for (int r = 1; r <= degree; ++r)
        for (int j = degree; j >= r; --j) {
            const int i = span - degree + j;
            const double alpha = (t - knots[i]) / (knots[i + degree - r + 1] - knots[i]);
            for (int a = 0; a < 3; ++a) d[j][a] = (1 - alpha) * d[j - 1][a] + alpha * d[j][a];
        }
    return {d[degree][0] / d[degree][2], d[degree][1] / d[degree][2]};
}

}  // namespace

int main() {
    std::printf("| curve | rational: max distance (BLU) | lands | segments | link bytes | cubic: max distance (BLU) | lands | segments | link bytes |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    std::vector<std::string> same_u;
    for (const double radius : {10.0, 100.0, 1e3, 1e4, 1e5, 1e6}) {
        const std::string r = std::to_string(static_cast<long long>(radius));
        const std::string program = "G0 X" + r + "\nG3 X" + r + " Y0 I-" + r + "\n";
        const auto circle_error = [radius](const std::vector<double>& p) { return std::fabs(std::hypot(p[0], p[1]) - radius); };
        const Row rational = measure(without_first(import(program, ArcForm::Rational).path), circle_error);
        const Row cubic = measure(without_first(import(program, ArcForm::Cubic).path), circle_error);
        print("circle r = " + r + " BLU", rational, cubic);
        same_u.push_back("r = " + r + ": " + std::to_string(axis_error_at_same_u(without_first(import(program, ArcForm::Rational).path), radius)));
    }
    struct Nurbs {
        std::string name, program;
        int order;
        std::vector<std::array<double, 2>> points;
        std::vector<double> weights;
    };
    const std::vector<Nurbs> samples = {
        {"G5.2 L3, 6 points", "G0 X0 Y0\nG5.2 X0 Y0 P1 L3\nX1000 Y3000 P2.5\nX4000 Y3000 P0.5\nX5000 Y0 P1\nX8000 Y-1000 P3\nG5.3\n", 3,
         {{0, 0}, {0, 0}, {1000, 3000}, {4000, 3000}, {5000, 0}, {8000, -1000}}, {1, 1, 2.5, 0.5, 1, 3}},
        {"G5.2 L4, 6 points", "G0 X0 Y0\nG5.2 X100 Y0 P1 L4\nX2000 Y4000 P4\nX6000 Y-2000 P0.3\nX9000 Y1000 P1.5\nX10000 Y5000 P1\nG5.3\n", 4,
         {{0, 0}, {100, 0}, {2000, 4000}, {6000, -2000}, {9000, 1000}, {10000, 5000}}, {1, 1, 4, 0.3, 1.5, 1}},
    };
    for (const Nurbs& n : samples) {
        const int count = static_cast<int>(n.points.size());
        std::vector<double> knots;
        for (int i = 0; i <= count - 1 + n.order; ++i) knots.push_back(i < n.order ? 0 : i <= count - 1 ? i - n.order + 1 : count - n.order + 1);
        std::vector<std::array<double, 2>> polyline;
        const double end = knots.back();
        constexpr int kSamples = 200000;
        for (int s = 0; s <= kSamples; ++s) polyline.push_back(de_boor(n.points, n.weights, knots, n.order - 1, end * s / kSamples * (1 - 1e-15)));
        polyline.back() = n.points.back();
        // The tool moves along the curve: the search starts near the last nearest piece (a window
        // of 2% of the samples either side, far more than a step moves).
        std::size_t hint = 1;
        const auto nurbs_error = [&polyline, &hint](const std::vector<double>& p) {
            double best = 1e300;
            const std::size_t window = polyline.size() / 50;
            const std::size_t from = hint > window ? hint - window : 1, to = std::min(polyline.size(), hint + window);
            std::size_t best_k = hint;
            for (std::size_t k = from; k < to; ++k) {
                const double ax = polyline[k - 1][0], ay = polyline[k - 1][1];
                const double dx = polyline[k][0] - ax, dy = polyline[k][1] - ay;
                const double len2 = dx * dx + dy * dy;
                const double t = len2 > 0 ? std::clamp(((p[0] - ax) * dx + (p[1] - ay) * dy) / len2, 0.0, 1.0) : 0.0;
                const double d = std::hypot(p[0] - ax - t * dx, p[1] - ay - t * dy);
                if (d < best) best = d, best_k = k;
            }
            hint = best_k;
            return best;
        };
        const Row rational = measure(import(n.program, ArcForm::Rational).path, nurbs_error);  // G0 X0 Y0: no segment
        hint = 1;
        const Row cubic = measure(import(n.program, ArcForm::Cubic).path, nurbs_error);
        print(n.name, rational, cubic);
    }
    std::printf("\nrational circles, largest per-axis error at every iteration against the true circle's point of the same u (BLU):\n");
    for (const std::string& line : same_u) std::printf("  %s\n", line.c_str());
    return 0;
}
