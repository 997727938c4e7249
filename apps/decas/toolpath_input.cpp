// toolpath_input.cpp -- decas-path/1 input, and the importers of import/ (G-code, SVG, text):
// `run`/`check` accept any of them by file type; `convert` and `text` write decas-path/1.
#include "toolpath_input.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>

#include "decas/formats/io.hpp"
#include "decas/formats/path_json.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/import/import.hpp"
#ifdef DECAS_HAVE_LINUXCNC
#include "decas/import/linuxcnc.hpp"
#endif
#include "decas/kernel/errors.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/subdivide.hpp"
#include "exit_status.hpp"

namespace decas::app {

Progress terminal_progress(const std::string& what) {
    if (!isatty(2)) return {};
    auto last = std::make_shared<std::chrono::steady_clock::time_point>();
    auto printed = std::make_shared<bool>(false);
    return [what, last, printed](std::size_t done, std::size_t total) {
        const auto now = std::chrono::steady_clock::now();
        const bool finished = total != 0 && done >= total;
        if (finished) {
            if (*printed) std::fprintf(stderr, "\r%s: done%30s\n", what.c_str(), "");
            return;
        }
        if (now - *last < std::chrono::milliseconds(250)) return;
        *last = now;
        *printed = true;
        if (total) std::fprintf(stderr, "\r%s: %zu/%zu", what.c_str(), done, total);
        else std::fprintf(stderr, "\r%s: %zu", what.c_str(), done);
        std::fflush(stderr);
    };
}

std::string ImportOptions::default_gcode_reader() {
#ifdef DECAS_HAVE_LINUXCNC
    return "linuxcnc";
#else
    return "builtin";
#endif
}

namespace {

import::ImportOptions to_import_options(const ImportOptions& options, const std::string& filename) {
    import::ImportOptions out;
    if (!options.steps_per_mm.empty()) out.gcode.steps_per_mm = import::parse_steps_per_mm(options.steps_per_mm);
    if (!(options.default_steps_per_mm > 0)) throw InputError("--default-steps-per-mm must be positive");
    out.gcode.default_steps_per_mm = options.default_steps_per_mm;
    out.svg.scale = options.scale;
    out.svg.flip_y = options.flip_y;
    out.text_lift = options.lift;
    if (options.fraction_bits) {
        out.gcode.fraction_bits = out.svg.fraction_bits = out.text_fraction_bits = *options.fraction_bits;
    }
    const import::ArcForm arcs = rational_arcs(options) ? import::ArcForm::Rational : import::ArcForm::Cubic;
    out.gcode.arcs = out.svg.arcs = arcs;
    if (options.m_max) out.gcode.max_m = out.svg.max_m = *options.m_max;
    out.progress = terminal_progress("decas: reading " + filename);
    return out;
}

struct ConvertArgs {
    std::string input;
    std::string output;
    ImportOptions import;
};

struct TextArgs {
    std::string text;
    std::string font;
    double height = 0;
    std::optional<double> lift;
    double x = 0, y = 0;
    int fraction_bits = kImportFractionBits;
    std::string output;
};

constexpr const char* kFractionBitsHelp =
    "fraction bits F of the control points: units of 2^-F BLU, 0 .. 16 (importers: default 8; "
    "a decas-path/1 input is re-expressed with F, exactly if F grows, rounded if it shrinks)";

CLI::Validator fraction_bits_range() { return CLI::Range(0, kMaxFractionBits); }

}  // namespace

bool rational_arcs(const ImportOptions& options) {
    if (options.arcs.empty() || options.arcs == "rational") return true;
    if (options.arcs == "cubic") return false;
    throw InputError("--arcs: unknown form " + quoted_excerpt(options.arcs) + " (rational or cubic)");
}

void add_import_options(CLI::App& command, ImportOptions& options) {
    command.add_option("--steps-per-mm", options.steps_per_mm,
                       "G-code: BLU per mm for each axis, e.g. X=800,Y=800,Z=400 (default 100 each)");
    command.add_option("--default-steps-per-mm", options.default_steps_per_mm,
                       "G-code: BLU per mm for axes not named in --steps-per-mm (default 100)");
    command.add_option("--scale", options.scale, "SVG: BLU per user unit (default 1)");
    command.add_flag("--flip-y", options.flip_y, "SVG: y up (y -> viewBox height - y)");
    command.add_option("--lift", options.lift, "text jobs: lift Z by this many BLU for pen-up moves");
    command.add_option("--fraction-bits", options.fraction_bits, kFractionBitsHelp)->check(fraction_bits_range());
    command.add_option("--arcs", options.arcs,
                       "arcs, circles, ellipses, rational NURBS: rational (exact rational segments, the default; not with "
                       "a feed run or paper mode, which take cubic by default) or cubic (within 0.1 BLU)");
    command.add_option("--m-max", options.m_max,
                       "cut every segment that needs m > M into the fewest exact dyadic pieces that fit (as for a core "
                       "with M_MAX = M, docs/algorithm.md 4.8); check takes the same M to measure the same pieces")
        ->check(CLI::Range(kMinM, kModelMaxM));
#ifdef DECAS_HAVE_LINUXCNC
    const std::string readers = "linuxcnc (LinuxCNC's interpreter, the default) or builtin";
#else
    const std::string readers = "builtin (this decas is built without LinuxCNC's interpreter)";
#endif
    command.add_option("--gcode", options.gcode_reader, "G-code reader: " + readers);
    command.add_option("--subroutine-path", options.subroutine_path,
                       "G-code, LinuxCNC reader: folder(s) searched for o<name> call subroutines "
                       "(repeatable, or ':'-separated)")
        ->delimiter(':');
}

namespace {

#ifdef DECAS_HAVE_LINUXCNC
bool is_gcode_file(const std::string& filename) {
    // detect_input_kind decides G-code by the extension alone (no content needed).
    try {
        return import::detect_input_kind(filename, "") == import::InputKind::Gcode;
    } catch (const InputError&) {
        return false;  // import_file reports the unknown type
    }
}
#endif

import::Imported read_toolpath(const std::string& filename, const ImportOptions& options) {
    const import::ImportOptions import_options = to_import_options(options, filename);
    if (options.gcode_reader != "builtin" && options.gcode_reader != "linuxcnc")
        throw InputError("--gcode: unknown G-code reader '" + excerpt(options.gcode_reader) + "' (linuxcnc or builtin)");
    if (options.gcode_reader == "linuxcnc") {
#ifdef DECAS_HAVE_LINUXCNC
        if (is_gcode_file(filename)) {
            import::LinuxcncOptions linuxcnc;
            linuxcnc.subroutine_path = options.subroutine_path;
            import::GcodeOptions gcode = import_options.gcode;
            gcode.progress = import_options.progress;
            return import::import_gcode_linuxcnc(filename, gcode, linuxcnc);
        }
#else
        throw InputError("--gcode linuxcnc: this decas is built without LinuxCNC's interpreter "
                         "(-DDECAS_WITH_LINUXCNC=OFF); use --gcode builtin");
#endif
    }
    if (!options.subroutine_path.empty())
        throw InputError("--subroutine-path: only the LinuxCNC G-code reader (--gcode linuxcnc) has subroutines");
    return import::import_file(filename, import_options);
}

}  // namespace

LoadedToolpath load_toolpath(const std::string& filename, const ImportOptions& options) {
    import::Imported imported = read_toolpath(filename, options);
    LoadedToolpath loaded;
    loaded.path = std::move(imported.path);
    loaded.notes = std::move(imported.notes);
    if (options.fraction_bits && loaded.path.fraction_bits() != *options.fraction_bits) {
        loaded.path = with_fraction_bits(loaded.path, *options.fraction_bits);  // a decas-path/1 input
        validate_path(loaded.path, filename);
    }
    if (options.m_max) fit_to_m_max(loaded, *options.m_max, filename);
    return loaded;
}

void fit_to_m_max(LoadedToolpath& loaded, int m_max, const std::string& filename) {
    FittedPath fitted;
    try {
        fitted = decas::fit_to_m_max(loaded.path, m_max);
    } catch (const InputError& error) {
        throw InputError(filename + ": " + error.what());
    }
    if (fitted.split_segments == 0) return;
    std::vector<SegmentNote> notes;
    notes.reserve(fitted.path.segments.size());
    std::vector<int> pieces;  // per segment as read: a fit of an already fitted path counts from the first
    for (int source : fitted.source) {
        SegmentNote note = static_cast<std::size_t>(source) < loaded.notes.size() ? loaded.notes[source] : SegmentNote{};
        if (!note.piece_of) note.piece_of = source;
        if (pieces.size() <= static_cast<std::size_t>(*note.piece_of)) pieces.resize(*note.piece_of + 1, 0);
        ++pieces[*note.piece_of];
        notes.push_back(std::move(note));
    }
    SubdivisionReport report;
    report.m_max = m_max;
    report.segments_read =
        loaded.subdivision ? loaded.subdivision->segments_read : static_cast<int>(loaded.path.segments.size());
    report.split_segments = static_cast<int>(std::count_if(pieces.begin(), pieces.end(), [](int n) { return n > 1; }));
    report.rounding_bound = fitted.rounding_bound;
    loaded.path = std::move(fitted.path);
    loaded.notes = std::move(notes);
    loaded.subdivision = report;
}

void register_import_commands(CLI::App& app, int& exit_status) {
    auto convert_args = std::make_shared<ConvertArgs>();
    CLI::App* convert = app.add_subcommand("convert", "convert G-code, SVG or a text job to decas-path/1 JSON");
    convert->add_option("input", convert_args->input, "G-code (.ngc .nc .gcode .tap), SVG (.svg), decas-text/1 or decas-path/1 (.json)")
        ->required();
    convert->add_option("-o,--output", convert_args->output, "decas-path/1 file to write (- for stdout)")->required();
    add_import_options(*convert, convert_args->import);
    convert->callback([convert_args, &exit_status] {
        exit_status = run_guarded([&] {
            OutputSet outputs({convert_args->input});
            outputs.add("-o", convert_args->output);
            const LoadedToolpath loaded = load_toolpath(convert_args->input, convert_args->import);
            const std::string json = path_to_json(loaded.path);
            outputs.commit({[&json](OutputStream& out) { out.write(json); }});
            return kExitOk;
        });
    });

    auto text_args = std::make_shared<TextArgs>();
    CLI::App* text = app.add_subcommand("text", "draw text with a font (FreeType) as a decas-path/1 toolpath");
    text->add_option("text", text_args->text, "the text (UTF-8)")->required();
    text->add_option("--font", text_args->font, "font file (TrueType, OpenType/CFF)")->required();
    text->add_option("--height", text_args->height, "BLU per em (font size)")->required();
    text->add_option("--lift", text_args->lift, "add a Z axis: pen-up moves rise to Z = LIFT BLU");
    text->add_option("--x", text_args->x, "x of the first baseline origin, BLU (default 0)");
    text->add_option("--y", text_args->y, "y of the first baseline origin, BLU (default 0)");
    text->add_option("--fraction-bits", text_args->fraction_bits, kFractionBitsHelp)->check(fraction_bits_range());
    text->add_option("-o,--output", text_args->output, "decas-path/1 file to write (- for stdout)")->required();
    text->callback([text_args, &exit_status] {
        exit_status = run_guarded([&] {
            OutputSet outputs({text_args->font});
            outputs.add("-o", text_args->output);
            import::TextOptions options;
            options.text = text_args->text;
            options.font = text_args->font;
            options.height = text_args->height;
            options.lift = text_args->lift;
            options.x = text_args->x;
            options.y = text_args->y;
            options.fraction_bits = text_args->fraction_bits;
            const import::Imported imported = import::import_text(options);
            const std::string json = path_to_json(imported.path);
            outputs.commit({[&json](OutputStream& out) { out.write(json); }});
            return kExitOk;
        });
    });
}

}  // namespace decas::app
