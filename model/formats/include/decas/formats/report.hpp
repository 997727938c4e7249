// report.hpp -- the decas-report/1 JSON report of a run or a check (README, "Report").
// Throws nothing (barring std::bad_alloc).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace decas {

struct SegmentReport {
    int degree = 0;
    std::optional<int> m;
    std::optional<std::uint64_t> iterations;
    std::uint64_t steps = 0;
    double closure = 0;                       // max over axes |end - P_d|
    double contour_error = 0;                 // max Euclidean distance to the exact curve
    std::optional<double> axis_error;         // run only
    bool rapid = false;
    std::optional<double> approximation_error;
    std::string source;
    std::vector<std::string> machine;  // SegmentNote::machine
};

struct Report {
    std::string command;       // "run" or "check": which command wrote the report
    std::string mode;          // "exact", "paper", "unknown" (check of a foreign file), or
                               // "" (chords: no cascade mode; written as null)
    std::string backend;       // "model", "verilator", or "" (check)
    // "decas" (the cascade), "chords" (the chord baseline) or "unknown" (check of a file that
    // says neither a mode nor an interpolator).
    std::string interpolator = "decas";
    std::optional<double> chord_tolerance;    // chords only
    std::optional<std::uint64_t> chords;      // chords only: lines sent
    int axes = 0;
    std::vector<std::string> axis_names;
    std::uint64_t iterations = 0;
    std::vector<std::int64_t> steps;  // per-axis totals of |d|
    double closure_error = 0;
    double max_contour_error = 0;
    std::optional<double> max_axis_error;
    std::vector<SegmentReport> per_segment;
    // Per visited lattice point (one per step record): the contour error, for the plot.
    std::vector<float> contour_trace;
};

std::string report_to_json(const Report& report);

}  // namespace decas
