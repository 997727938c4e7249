// chords.cpp -- adaptive chord segmentation and Bresenham/DDA lines (chords.hpp).
#include "decas/baseline/chords.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "decas/geometry/bezier.hpp"

namespace decas {

namespace {

std::int64_t magnitude(std::int64_t value) { return value < 0 ? -value : value; }

void check_tolerance(double tolerance) {
    if (!std::isfinite(tolerance) || tolerance < kMinChordTolerance) {
        throw std::invalid_argument("chord tolerance " + std::to_string(tolerance) + " is not a finite number >= " +
                                    std::to_string(kMinChordTolerance));
    }
}

// The control points as one flat array, point k axis i at [k * axes + i].
// A rational curve is held in homogeneous coordinates (the weight last, geometry/bezier.hpp
// to_homogeneous): it splits like a polynomial one, and its projected control points bound it.
struct FlatCurve {
    int degree = 0;
    int axes = 0;  // coordinates per stored point (the weight included when homogeneous)
    bool homogeneous = false;
    std::vector<double> points;
};

FlatCurve flatten(const std::vector<std::vector<double>>& control, bool homogeneous = false) {
    FlatCurve curve;
    curve.homogeneous = homogeneous;
    curve.degree = static_cast<int>(control.size()) - 1;
    curve.axes = static_cast<int>(control.front().size());
    for (const auto& p : control) curve.points.insert(curve.points.end(), p.begin(), p.end());
    return curve;
}

// Scratch arrays of the bound, reused between calls so that the search does not allocate.
struct Scratch {
    std::vector<double> a, b, c, d;
    void size_for(const FlatCurve& curve) {
        const std::size_t n = curve.points.size();
        a.resize(n);
        b.resize(n);
        c.resize(n);
        d.resize(n);
    }
};

// Distance of p from the segment a + t (b - a), t in [0, 1].
double distance_to_segment(const double* p, const double* a, const double* b, int axes) {
    double along = 0, length2 = 0;
    for (int i = 0; i < axes; ++i) {
        along += (p[i] - a[i]) * (b[i] - a[i]);
        length2 += (b[i] - a[i]) * (b[i] - a[i]);
    }
    const double t = length2 > 0 ? std::clamp(along / length2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (int i = 0; i < axes; ++i) {
        const double diff = p[i] - (a[i] + t * (b[i] - a[i]));
        d2 += diff * diff;
    }
    return std::sqrt(d2);
}

// The bound of chord_deviation_bound; stops as soon as it exceeds `limit` (the answer is then
// some value above `limit`, enough for the search).
double deviation_bound(const FlatCurve& curve, double u0, double u1, double limit, Scratch& s) {
    const int n = curve.degree + 1;
    const int axes = curve.axes;
    // s.b = the curve over [0, u1]; then s.c = over [u0, u1].
    split_at(curve.points.data(), curve.degree, axes, u1, s.b.data(), s.a.data());
    split_at(s.b.data(), curve.degree, axes, u0 / u1, s.a.data(), s.c.data());
    // Euclidean coordinates of a stored point (projected when homogeneous).
    const int euclidean = curve.homogeneous ? axes - 1 : axes;
    double projected[kMaxAxes + 1];
    const auto at = [&](const double* p) -> const double* {
        if (!curve.homogeneous) return p;
        for (int i = 0; i < euclidean; ++i) projected[i] = p[i] / p[euclidean];
        return projected;
    };
    const double* first = at(s.c.data());
    const std::vector<double> chord_a(first, first + euclidean);
    const double* last_point = at(s.c.data() + (n - 1) * axes);
    const std::vector<double> chord_b(last_point, last_point + euclidean);
    double worst = 0;
    for (int piece = 0; piece < kDeviationPieces; ++piece) {
        const bool last = piece + 1 == kDeviationPieces;
        // s.a = this piece, s.c = the rest.
        if (!last) {
            split_at(s.c.data(), curve.degree, axes, 1.0 / (kDeviationPieces - piece), s.a.data(), s.d.data());
            std::swap(s.c, s.d);
        } else {
            std::swap(s.a, s.c);
        }
        for (int k = 0; k < n; ++k) {
            worst = std::max(worst, distance_to_segment(at(s.a.data() + k * axes), chord_a.data(), chord_b.data(), euclidean));
        }
        if (worst > limit) return worst;
    }
    return worst;
}

}  // namespace

double chord_deviation_bound(const std::vector<std::vector<double>>& control, double u0, double u1) {
    if (!(0 <= u0 && u0 < u1 && u1 <= 1)) throw std::invalid_argument("chord_deviation_bound: need 0 <= u0 < u1 <= 1");
    const FlatCurve curve = flatten(control);
    Scratch scratch;
    scratch.size_for(curve);
    return deviation_bound(curve, u0, u1, INFINITY, scratch);
}

Point round_to_lattice(const std::vector<double>& point) {
    Point lattice(point.size());
    for (std::size_t i = 0; i < point.size(); ++i) lattice[i] = std::llround(point[i]);
    return lattice;
}

SegmentChords segment_chords(const Segment& segment, double tolerance) {
    check_tolerance(tolerance);
    const std::vector<DPoint> control = segment.rational() ? to_homogeneous(segment) : to_dpoints(segment);
    const FlatCurve curve = flatten(control, segment.rational());
    Scratch scratch;
    scratch.size_for(curve);
    const auto fits = [&](double u0, double u1) { return deviation_bound(curve, u0, u1, tolerance, scratch) <= tolerance; };

    SegmentChords chords;
    chords.parameters.push_back(0.0);
    chords.ends.push_back(nearest_lattice_point(segment.points.front(), segment.fraction_bits));
    double u0 = 0;
    double width = 1;  // the previous chord's parameter length: where the next search starts
    while (u0 < 1) {
        double u1 = 1;
        if (!fits(u0, 1)) {
            // A bracket lo < hi with lo fitting (lo = u0 trivially) and hi not, from the
            // previous width by doubling or halving, then bisection to 1/64 of the chord.
            double lo = u0, hi = 1;
            double step = std::min(width, (1 - u0) / 2);
            if (fits(u0, u0 + step)) {
                lo = u0 + step;
                for (step *= 2; u0 + step < hi; step *= 2) {
                    if (!fits(u0, u0 + step)) {
                        hi = u0 + step;
                        break;
                    }
                    lo = u0 + step;
                }
            } else {
                hi = u0 + step;
                for (step /= 2; u0 + step > u0; step /= 2) {
                    if (fits(u0, u0 + step)) {
                        lo = u0 + step;
                        break;
                    }
                    hi = u0 + step;
                }
            }
            while (lo > u0 && hi - lo > (lo - u0) / 64) {
                const double mid = lo + (hi - lo) / 2;
                if (mid <= lo || mid >= hi) break;
                (fits(u0, mid) ? lo : hi) = mid;
            }
            // lo == u0 only if no width above the double spacing fits, which a curve with
            // |c| <= 2^23 and a tolerance > 0 cannot do; move on rather than loop.
            u1 = lo > u0 ? lo : hi;
        }
        chords.parameters.push_back(u1);
        const Point end = u1 >= 1 ? nearest_lattice_point(segment.points.back(), segment.fraction_bits)
                                  : round_to_lattice(segment.rational() ? project(bezier_point(control, u1))
                                                                        : bezier_point(control, u1));
        if (end != chords.ends.back()) chords.ends.push_back(end);
        width = u1 - u0;
        u0 = u1;
    }
    return chords;
}

void step_line(const Point& from, const Point& to, int segment, std::uint64_t& tick, std::vector<StepRecord>& out) {
    if (from.size() != to.size() || from.size() > static_cast<std::size_t>(kMaxAxes)) {
        throw std::invalid_argument("step_line: end points of different or too many axes");
    }
    const int axes = static_cast<int>(from.size());
    std::int64_t delta[kMaxAxes] = {};
    std::int64_t error[kMaxAxes] = {};
    std::int64_t n = 0;
    for (int a = 0; a < axes; ++a) {
        delta[a] = to[a] - from[a];
        n = std::max(n, magnitude(delta[a]));
    }
    // Axis a has stepped floor((|d_a| i + floor(n/2)) / n) times after iteration i: the nearest
    // lattice point of the line (ties towards the start), exactly |d_a| after iteration n.
    for (int a = 0; a < axes; ++a) error[a] = n / 2;
    for (std::int64_t i = 0; i < n; ++i) {
        StepRecord record;
        record.tick = tick++;
        record.segment = segment;
        for (int a = 0; a < axes; ++a) {
            error[a] += magnitude(delta[a]);
            if (error[a] >= n) {
                error[a] -= n;
                record.step[a] = static_cast<std::int8_t>(delta[a] > 0 ? 1 : -1);
            }
        }
        out.push_back(record);
    }
}

std::vector<ChordLine> path_chord_lines(const Path& path, double tolerance) {
    check_tolerance(tolerance);
    std::vector<ChordLine> lines;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const SegmentChords chords = segment_chords(path.segments[i], tolerance);
        for (std::size_t k = 1; k < chords.ends.size(); ++k) lines.push_back({static_cast<int>(i), chords.ends[k], 0});
    }
    return lines;
}

std::uint64_t chord_step_records(const Path& path, const std::vector<ChordLine>& lines) {
    std::uint64_t records = 0;
    const Point start = path.start();
    const Point* from = &start;
    for (const ChordLine& line : lines) {
        std::int64_t n = 0;
        for (std::size_t a = 0; a < line.end.size(); ++a) n = std::max(n, magnitude(line.end[a] - (*from)[a]));
        records += static_cast<std::uint64_t>(n);
        from = &line.end;
    }
    return records;
}

ChordRun step_chord_lines(const Path& path, std::vector<ChordLine> lines, double tolerance, std::size_t reserve_steps) {
    check_tolerance(tolerance);
    ChordRun run;
    run.tolerance = tolerance;
    run.steps.reserve(reserve_steps);
    std::uint64_t tick = 0;
    const Point start = path.start();
    const Point* from = &start;
    for (ChordLine& line : lines) {
        step_line(*from, line.end, line.segment, tick, run.steps);
        line.end_tick = tick - 1;
        from = &line.end;
    }
    run.lines = std::move(lines);
    run.total_iterations = tick;
    return run;
}

ChordRun run_chords(const Path& path, double tolerance) {
    std::vector<ChordLine> lines = path_chord_lines(path, tolerance);
    const std::uint64_t records = chord_step_records(path, lines);
    return step_chord_lines(path, std::move(lines), tolerance, static_cast<std::size_t>(records));
}

}  // namespace decas
