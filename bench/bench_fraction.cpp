// decas_bench_fraction -- the stepped path against the drawing (docs/algorithm.md 4.7, "Against
// the drawing"): SVG icons and font outlines imported with F = 0 (control points rounded to whole
// BLU, what every importer did before) and with F fraction bits (default 8), run through the
// exact-mode model, and every visited lattice point measured against the *unrounded* curve of
// its segment (the importer's double-precision control points, evaluated in floating point by
// the analysis's adaptive flattening at 1e-3 BLU). One row per input and F: the largest and the
// RMS distance, against the aim 0.5 sqrt(axes) + 0.05 BLU.
//
//   build/bench/decas_bench_fraction [--fraction-bits F] [--scale S] [--font-dir DIR] [SVG ...]
//
// Without SVG arguments: three GNOME symbolic icons of adwaita-icon-theme (skipped when the
// package is not installed). Arcs (SVG "A", rare in these icons) are measured against their
// cubic approximation (--arcs cubic), which the report lists as approximation error; as exact
// rational segments they are measured by decas_bench_rational_arcs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "decas/analysis/curve_distance.hpp"
#include "decas/formats/io.hpp"
#include "decas/formats/number_format.hpp"
#include "decas/import/import.hpp"
#include "decas/kernel/run.hpp"

namespace {

struct Distance {
    double max = 0, rms = 0;
    std::size_t points = 0;
};

// Every lattice point the tool visits (the start and after each step record) against the
// unrounded curve of the segment it belongs to.
Distance measure(const decas::import::Imported& imported) {
    const decas::Path& path = imported.path;
    const decas::RunResult run = decas::run_path(path, {});
    decas::Point start = path.start();
    std::vector<double> position(start.begin(), start.end());
    Distance d;
    double sum = 0;
    const auto visit = [&](const decas::CurveDistance& curve, double u) {
        const double e = curve.distance(position, u);
        d.max = std::max(d.max, e);
        sum += e * e;
        ++d.points;
    };
    std::size_t next = 0;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const decas::CurveDistance curve(imported.unrounded[i]);
        if (i == 0) visit(curve, 0);
        const double iterations = static_cast<double>(run.segments[i].iterations);
        while (next < run.steps.size() && run.steps[next].segment == static_cast<int>(i)) {
            const decas::StepRecord& record = run.steps[next++];
            for (int a = 0; a < path.axis_count(); ++a) position[a] += record.step[a];
            visit(curve, static_cast<double>(record.tick - run.segments[i].first_tick + 1) / iterations);
        }
    }
    d.rms = d.points > 0 ? std::sqrt(sum / static_cast<double>(d.points)) : 0;
    return d;
}

}  // namespace

int main(int argc, char** argv) {
    int fraction_bits = decas::kImportFractionBits;
    double scale = 64;  // BLU per SVG user unit: a 16-unit icon becomes 1024 BLU
    std::string font_dir = "/usr/share/fonts/truetype/dejavu";
    std::vector<std::string> svgs;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--fraction-bits" && i + 1 < argc) {
            fraction_bits = std::atoi(argv[++i]);
        } else if (flag == "--scale" && i + 1 < argc) {
            scale = std::atof(argv[++i]);
        } else if (flag == "--font-dir" && i + 1 < argc) {
            font_dir = argv[++i];
        } else if (!flag.empty() && flag[0] != '-') {
            svgs.push_back(flag);
        } else {
            std::fprintf(stderr, "usage: decas_bench_fraction [--fraction-bits F] [--scale S] [--font-dir DIR] [SVG ...]\n");
            return 2;
        }
    }
    if (fraction_bits < 1 || fraction_bits > decas::kMaxFractionBits || !(scale > 0)) {
        std::fprintf(stderr, "decas_bench_fraction: F must be 1..%d and the scale > 0\n", decas::kMaxFractionBits);
        return 2;
    }
    if (svgs.empty()) {
        const std::string icons = "/usr/share/icons/Adwaita/scalable/";
        for (const char* name : {"places/folder-symbolic.svg", "places/user-home-symbolic.svg",
                                 "devices/printer-symbolic.svg"}) {
            if (std::filesystem::exists(icons + name)) svgs.push_back(icons + name);
        }
    }
    std::printf("%-44s %4s %8s %10s %10s %8s\n", "input", "F", "points", "max BLU", "rms BLU", "aim");
    int failures = 0;
    const auto row = [&](const std::string& name, int f, const decas::import::Imported& imported) {
        const Distance d = measure(imported);
        const double aim = 0.5 * std::sqrt(static_cast<double>(imported.path.axis_count())) + 0.05;
        const bool met = d.max <= aim;
        if (f > 0 && !met) ++failures;
        std::printf("%-44s %4d %8zu %10.4f %10.4f %8s\n", name.c_str(), f, d.points, d.max, d.rms,
                    f == 0 ? "(before)" : met ? "MET" : "NOT MET");
    };
    try {
        for (const std::string& svg : svgs) {
            for (int f : {0, fraction_bits}) {
                decas::import::SvgOptions options;
                options.scale = scale;
                options.fraction_bits = f;
                // Cubic arcs: the measure below evaluates polynomial segments (CurveDistance);
                // rational arcs are decas_bench_rational_arcs's.
                options.arcs = decas::import::ArcForm::Cubic;
                row(std::filesystem::path(svg).filename().string() + " x" + decas::format_number(scale, 6), f,
                    decas::import::import_svg(decas::read_text_file(svg), svg, options));
            }
        }
        for (const char* font : {"DejaVuSans.ttf", "DejaVuSerif.ttf"}) {
            const std::string file = font_dir + "/" + font;
            if (!std::filesystem::exists(file)) continue;
            for (int f : {0, fraction_bits}) {
                decas::import::TextOptions text;
                text.text = "Sphinx of black quartz, judge my vow";
                text.font = file;
                text.height = 1000.3;  // a height that puts the outline points between lattice points
                text.fraction_bits = f;
                row(std::string(font) + " h=1000.3", f, decas::import::import_text(text));
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "decas_bench_fraction: %s\n", e.what());
        return 1;
    }
    std::printf("aim 0.5 sqrt(axes) + 0.05 BLU with F = %d: %s\n", fraction_bits, failures == 0 ? "MET" : "NOT MET");
    return failures == 0 ? 0 : 1;
}
