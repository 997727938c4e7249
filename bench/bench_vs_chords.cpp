// decas_bench_vs_chords -- decas against the chord baseline on the same paths, in one process
// (docs/performance.md, "decas against chords"): the bundled examples, text from two DejaVu
// fonts (fonts-dejavu-core) and deterministic random curves of degree 5..15. One row per path:
// contour error (max, RMS over the visited lattice points), closure, host bytes, segments sent,
// iterations and step records per second of the model; then the aims of issue 13 per set,
// MET or NOT MET. With the Verilator build a second table: each verilated core against the
// model on the same work.
//
//   build/bench/decas_bench_vs_chords [--tolerance T] [--examples DIR] [--font-dir DIR]
//
// Host bytes. decas: the segment images the core loads, WORDS_PER_SEGMENT 32-bit words each,
// for the smallest core that holds the path (DEGREE = its highest degree, AXES = its axes,
// M_MAX = 20, the shipped value, or its largest m if higher). chords: one 32-bit word per axis
// per line, the line's end point (the start is the previous end): the smallest sensible line
// format, with no header, as the decas image carries no feed either. When the card's frame
// format lands both figures move to its frames.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "decas/analysis/analyse.hpp"
#include "decas/baseline/chords.hpp"
#include "decas/formats/steps.hpp"
#include "decas/import/import.hpp"
#include "decas/kernel/core_config.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/run.hpp"
#include "decas/test/random_segments.hpp"
#ifdef DECAS_BENCH_WITH_VERILATOR
#include "decas/sim/cores.hpp"
#include "decas/sim/verilator_backend.hpp"
#endif

namespace {

struct Case {
    std::string set;   // "examples", "fonts", "degree"
    std::string name;
    decas::Path path;
};

struct Measured {
    double max_error = 0, rms_error = 0, closure = 0;
    std::uint64_t host_bytes = 0, segments_sent = 0;
    std::uint64_t iterations = 0, records = 0;
    double seconds = 0;  // one run of the interpolator (the model's cascade or the line DDA)
};

// Seconds per call of `work`, repeated until 0.2 s have passed (at least once).
double seconds_per_call(const std::function<void()>& work) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    int calls = 0;
    double elapsed = 0;
    do {
        work();
        ++calls;
        elapsed = std::chrono::duration<double>(clock::now() - start).count();
    } while (elapsed < 0.2);
    return elapsed / calls;
}

void measure_errors(const decas::Path& path, const decas::StepFile& file, Measured& out) {
    const decas::Report report = decas::analyse(path, file, {});
    out.max_error = report.max_contour_error;
    out.closure = report.closure_error;
    double sum = 0;
    for (float e : report.contour_trace) sum += static_cast<double>(e) * e;
    out.rms_error = report.contour_trace.empty() ? 0 : std::sqrt(sum / static_cast<double>(report.contour_trace.size()));
    out.records = file.steps.size();
}

decas::CoreConfig smallest_core(const decas::Path& path, const std::vector<int>& ms) {
    decas::CoreConfig core;
    core.degree = path.max_degree();
    core.axes = path.axis_count();
    core.m_max = std::max(20, *std::max_element(ms.begin(), ms.end()));
    core.mode = decas::Mode::Exact;
    core.validate();
    return core;
}

Measured measure_decas(const decas::Path& path) {
    Measured out;
    decas::RunOptions options;
    const std::vector<int> ms = decas::plan_path(path, options.mode, 0);
    decas::RunResult run;
    out.seconds = seconds_per_call([&] { run = decas::run_planned(path, ms, options); });
    out.iterations = run.total_iterations;
    const decas::CoreConfig core = smallest_core(path, ms);
    out.segments_sent = path.segments.size();
    out.host_bytes = out.segments_sent * static_cast<std::uint64_t>(core.words_per_segment()) * 4;
    measure_errors(path, decas::make_step_file(path, std::move(run)), out);
    return out;
}

Measured measure_chords(const decas::Path& path, double tolerance) {
    Measured out;
    const std::vector<decas::ChordLine> lines = decas::path_chord_lines(path, tolerance);
    decas::ChordRun run;
    out.seconds = seconds_per_call([&] { run = decas::step_chord_lines(path, lines, tolerance); });
    out.iterations = run.total_iterations;
    out.segments_sent = run.lines.size();
    out.host_bytes = out.segments_sent * static_cast<std::uint64_t>(path.axis_count()) * 4;
    decas::StepFile file;
    file.axes = path.axis_count();
    file.start = path.start();
    file.chords = decas::ChordHeader{tolerance, run.lines.size()};
    file.steps = std::move(run.steps);
    measure_errors(path, file, out);
    return out;
}

// Random curves of one degree: `count` segments joined end to start, legs up to 1000 BLU
// around a base point (the size of ordinary CNC segments), 2 axes, fixed seed.
decas::Path random_curves(int degree, int count, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    decas::Path path;
    path.axes = {"X", "Y"};
    for (int i = 0; i < count; ++i) {
        decas::Segment segment = decas::random_segment(rng, degree, 2, 1000, 1000000);
        if (!path.segments.empty()) {
            const decas::Point end = path.segments.back().points.back();
            const decas::Point first = segment.points.front();
            for (auto& p : segment.points) {
                for (int a = 0; a < 2; ++a) p[a] += end[a] - first[a];
            }
        }
        path.segments.push_back(segment);
    }
    return path;
}

std::vector<Case> bench_cases(const std::string& examples, const std::string& fonts) {
    std::vector<Case> cases;
    const char* const kExamples[] = {"paths/degree7.json", "paths/flower.json", "paths/helix3d.json",
                                     "gcode/shapes.ngc",   "svg/drawing.svg",   "text/hello.json"};
    for (const char* name : kExamples) {
        cases.push_back({"examples", name, decas::import::import_file(examples + "/" + name, {}).path});
    }
    const struct {
        const char* font;
        double height;
    } kFonts[] = {{"DejaVuSans.ttf", 2000}, {"DejaVuSerif.ttf", 2000}, {"DejaVuSans.ttf", 20000}};
    for (const auto& f : kFonts) {
        decas::import::TextOptions text;
        text.text = "Sphinx of black quartz, judge my vow";
        text.font = fonts + "/" + f.font;
        text.height = f.height;
        cases.push_back({"fonts", std::string(f.font) + " h=" + std::to_string(static_cast<int>(f.height)),
                         decas::import::import_text(text).path});
    }
    for (int degree = 5; degree <= 15; degree += 2) {
        cases.push_back({"degree", "random degree " + std::to_string(degree) + " x8",
                         random_curves(degree, 8, 1000 + static_cast<std::uint64_t>(degree))});
    }
    return cases;
}

const char* verdict(bool met) { return met ? "MET" : "NOT MET"; }

#ifdef DECAS_BENCH_WITH_VERILATOR
// Each verilated core against the model on a path of its own degree and axes. Cycles: the
// backend keeps i_ce high and loads images back to back behind the running segment, so the
// clocks are the iterations plus one image load and the reset: iterations are counted.
void print_core_table() {
    std::printf("\nTable 2: Verilator cores against the model (same path, same iterations)\n");
    std::printf("%-16s %12s %14s %14s %8s %s\n", "core", "iterations", "verilator it/s", "model it/s", "ratio", "aim >= 10x");
    for (const decas::sim::CoreInfo& core : decas::sim::verilated_cores()) {
        decas::Path path = random_curves(core.params.degree, 4, 77);
        path.axes.clear();
        for (int a = 0; a < core.params.axes; ++a) path.axes.push_back(std::string(1, static_cast<char>('X' + a)));
        for (auto& segment : path.segments) {
            for (auto& p : segment.points) p.resize(static_cast<std::size_t>(core.params.axes), 0);
        }
        decas::RunOptions options;
        options.mode = core.params.mode;
        try {
            const std::string selected = decas::verilator_backend::select_core(path, options);
            if (selected != core.name) {
                std::printf("%-16s skipped: a path of its degree and axes runs on %s\n", core.name.c_str(), selected.c_str());
                continue;
            }
            decas::RunResult model, rtl;
            const double model_s = seconds_per_call([&] { model = decas::run_path(path, options); });
            const double rtl_s = seconds_per_call([&] { rtl = decas::verilator_backend::run_path(path, options); });
            const double it = static_cast<double>(model.total_iterations);
            const double ratio = rtl_s / model_s;
            std::printf("%-16s %12llu %14.3g %14.3g %8.1f %s%s\n", core.name.c_str(),
                        static_cast<unsigned long long>(model.total_iterations), it / rtl_s, it / model_s, ratio,
                        verdict(ratio >= 10), model.steps == rtl.steps ? "" : " (STEPS DIFFER)");
        } catch (const std::exception& error) {
            std::printf("%-16s skipped: %s\n", core.name.c_str(), error.what());
        }
    }
}
#endif

}  // namespace

int main(int argc, char** argv) {
    double tolerance = decas::kDefaultChordTolerance;
    std::string examples = DECAS_BENCH_EXAMPLES_DIR;
    std::string fonts = "/usr/share/fonts/truetype/dejavu";
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--tolerance") {
            tolerance = std::atof(argv[i + 1]);
        } else if (flag == "--examples") {
            examples = argv[i + 1];
        } else if (flag == "--font-dir") {
            fonts = argv[i + 1];
        } else {
            std::fprintf(stderr, "usage: decas_bench_vs_chords [--tolerance T] [--examples DIR] [--font-dir DIR]\n");
            return 2;
        }
    }
    try {
        const std::vector<Case> cases = bench_cases(examples, fonts);
        std::printf("Table 1: decas (exact mode) against chords (tolerance %g BLU, Bresenham lines); d = decas, c = chords\n",
                    tolerance);
        std::printf("%-8s %-26s %3s %2s | %6s %6s | %6s %6s | %5s %5s | %8s %8s %6s | %5s %6s | %7s %7s | %7s %7s\n",
                    "set", "path", "deg", "ax", "max d", "max c", "rms d", "rms c", "clo d", "clo c", "bytes d", "bytes c",
                    "c/d", "seg d", "seg c", "Mit/s d", "Mit/s c", "Mst/s d", "Mst/s c");
        struct SetTotals {
            std::uint64_t decas_bytes = 0, chord_bytes = 0;
            bool decas_within_lattice = true, chords_above_lattice = true, both_land = true;
            // decas: its largest max error minus the lattice limit (<= 0 when within); chords: its
            // smallest (> 0 when every path is above the limit).
            double decas_margin = -INFINITY, chords_margin = INFINITY;
        };
        std::vector<std::pair<std::string, SetTotals>> sets;
        for (const Case& c : cases) {
            const Measured d = measure_decas(c.path);
            const Measured k = measure_chords(c.path, tolerance);
            std::printf("%-8s %-26s %3d %2d | %6.3f %6.3f | %6.3f %6.3f | %5.2f %5.2f | %8llu %8llu %6.2f | %5llu %6llu | "
                        "%7.1f %7.1f | %7.1f %7.1f\n",
                        c.set.c_str(), c.name.c_str(), c.path.max_degree(), c.path.axis_count(), d.max_error, k.max_error,
                        d.rms_error, k.rms_error, d.closure, k.closure, static_cast<unsigned long long>(d.host_bytes),
                        static_cast<unsigned long long>(k.host_bytes),
                        static_cast<double>(k.host_bytes) / static_cast<double>(d.host_bytes),
                        static_cast<unsigned long long>(d.segments_sent), static_cast<unsigned long long>(k.segments_sent),
                        static_cast<double>(d.iterations) / d.seconds / 1e6, static_cast<double>(k.iterations) / k.seconds / 1e6,
                        static_cast<double>(d.records) / d.seconds / 1e6, static_cast<double>(k.records) / k.seconds / 1e6);
            if (sets.empty() || sets.back().first != c.set) sets.push_back({c.set, {}});
            SetTotals& t = sets.back().second;
            const double lattice = 0.5 * std::sqrt(static_cast<double>(c.path.axis_count()));
            t.decas_bytes += d.host_bytes;
            t.chord_bytes += k.host_bytes;
            t.decas_within_lattice = t.decas_within_lattice && d.max_error <= lattice;
            t.chords_above_lattice = t.chords_above_lattice && k.max_error > lattice;
            t.both_land = t.both_land && d.closure == 0 && k.closure == 0;
            t.decas_margin = std::max(t.decas_margin, d.max_error - lattice);
            t.chords_margin = std::min(t.chords_margin, k.max_error - lattice);
        }
        std::printf("\nAims (issue 13), per set:\n");
        for (const auto& [name, t] : sets) {
            std::printf("%-8s accuracy: decas within the lattice limit 0.5 sqrt(axes) on every path: %s (max error - limit "
                        "at most %+.4f BLU); chords above it on every path: %s (max error - limit at least %+.4f BLU); "
                        "both land: %s\n",
                        name.c_str(), verdict(t.decas_within_lattice), t.decas_margin, verdict(t.chords_above_lattice),
                        t.chords_margin, verdict(t.both_land));
            const double ratio = static_cast<double>(t.chord_bytes) / static_cast<double>(t.decas_bytes);
            std::printf("%-8s host bytes: chords / decas = %llu / %llu = %.2f; aim >= 10 on fonts and degree: %s\n",
                        name.c_str(), static_cast<unsigned long long>(t.chord_bytes),
                        static_cast<unsigned long long>(t.decas_bytes), ratio,
                        name == "examples" ? "(no aim)" : verdict(ratio >= 10));
        }
#ifdef DECAS_BENCH_WITH_VERILATOR
        print_core_table();
#else
        std::printf("\nTable 2 (Verilator cores against the model): not built; configure with DECAS_WITH_VERILATOR=ON.\n");
#endif
    } catch (const std::exception& error) {
        std::fprintf(stderr, "decas_bench_vs_chords: %s\n", error.what());
        return 1;
    }
    return 0;
}
