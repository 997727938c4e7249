// toolpath_input.hpp -- how the decas command reads a toolpath: decas-path/1 JSON, or (through
// the importers in import/) G-code, SVG and text. Also registers the import-only subcommands.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "decas/formats/notes.hpp"
#include "decas/formats/report.hpp"
#include "decas/kernel/run.hpp"
#include "decas/kernel/path.hpp"

namespace decas::app {

struct ImportOptions {
    // Filled by add_import_options; the importers own their meaning.
    std::string steps_per_mm;   // G-code: per-axis BLU per mm, e.g. "X=800,Y=800,Z=400"
    double default_steps_per_mm = 100.0;  // G-code axes not named in steps_per_mm
    double scale = 1.0;         // SVG: BLU per user unit
    bool flip_y = false;        // SVG
    std::optional<double> lift;    // text jobs: override the job's "lift" (BLU)
    // F of the control points (2^-F BLU): the importers round to it (default
    // kImportFractionBits); a decas-path/1 input is re-expressed with it when given.
    std::optional<int> fraction_bits;
    // Arcs, circles, ellipses and rational NURBS: "rational" (exact rational segments, the
    // default) or "cubic" (cubic Beziers within 0.1 BLU); empty when --arcs is not given.
    std::string arcs;
    // Cut every segment that needs m > m_max into exact dyadic pieces (decas::fit_to_m_max).
    std::optional<int> m_max;
    // G-code reader: "linuxcnc" (LinuxCNC's interpreter, when built with it: the default) or
    // "builtin" (import/gcode.cpp).
    std::string gcode_reader = default_gcode_reader();
    std::vector<std::string> subroutine_path;  // LinuxCNC reader: o<name> call folders
    static std::string default_gcode_reader();
};

// Whether `options` (after --arcs) makes rational arcs.
bool rational_arcs(const ImportOptions& options);

struct LoadedToolpath {
    Path path;
    std::vector<SegmentNote> notes;  // one per segment (may be empty for JSON input)
    std::optional<SubdivisionReport> subdivision;  // when the path was fitted to an m_max
};

// Progress on stderr, a few times a second, only when stderr is a terminal (else empty).
Progress terminal_progress(const std::string& what);

// Adds the options that shape an import (run, check and convert share them).
void add_import_options(CLI::App& command, ImportOptions& options);

// Reads any supported toolpath by its file type. Throws InputError.
LoadedToolpath load_toolpath(const std::string& filename, const ImportOptions& options);

// Cuts the segments of `loaded` that need m > m_max into exact dyadic pieces, the notes copied to
// every piece with piece_of set, and records the subdivision. Throws InputError naming the file.
void fit_to_m_max(LoadedToolpath& loaded, int m_max, const std::string& filename);

// Registers subcommands that only exist for imports (convert, text). Each callback returns
// the process exit status through `exit_status`.
void register_import_commands(CLI::App& app, int& exit_status);

}  // namespace decas::app
