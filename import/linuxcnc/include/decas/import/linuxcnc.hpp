// linuxcnc.hpp -- G-code read by LinuxCNC's own interpreter (librs274 of Debian's
// linuxcnc-uspace), the default G-code reader of a decas built with it (docs/import.md,
// "LinuxCNC reader"). LinuxCNC is GPL-2.0: a program linking this library is distributed under
// GPL-2.0 terms (README, "License").
//
// The interpreter runs without an INI file in a temporary folder of its own (its parameter
// file and a minimal INI naming the subroutine path live there and are removed afterwards;
// nothing is written next to the input). Offsets (G54-G59.3, G92), tool length offsets, cutter
// compensation, canned cycles, o-word subroutines, parameters and expressions are LinuxCNC's;
// decas receives the canonical motions, in machine coordinates.
#pragma once

#include <string>
#include <vector>

#include "decas/import/import.hpp"

namespace decas::import {

struct LinuxcncOptions {
    // Folders searched for o<name> call subroutine files (LinuxCNC's SUBROUTINE_PATH).
    std::vector<std::string> subroutine_path;
    Progress progress;  // (blocks read, 0)
    long max_blocks = 5'000'000;  // blocks executed before the program counts as an endless loop
};

// A non-motion canonical call (spindle, coolant, dwell, tool change, comment, message, ...),
// kept for the report: it came before motion number `before_move` of the program.
struct MachineEvent {
    std::size_t before_move = 0;
    int line = 0;
    std::string text;
};

struct CanonicalProgram {
    std::vector<CanonicalMove> moves;  // mm, machine coordinates
    std::vector<MachineEvent> events;
};

// Interprets `filename` with LinuxCNC's interpreter. Throws InputError when the file cannot be
// read or LinuxCNC rejects the program ("FILE:LINE: LinuxCNC: its message"), or when the
// program runs beyond options.max_blocks blocks or kMaxLinuxcncMoves motions (an endless
// loop); InternalError when the interpreter cannot start. One interpretation at a time in a
// process (librs274 keeps global state); concurrent calls wait for each other.
CanonicalProgram interpret_with_linuxcnc(const std::string& filename, const LinuxcncOptions& options);

constexpr long kMaxLinuxcncMoves = 5'000'000;

// The motions as a decas path in BLU (GcodeOptions: steps per mm; the on_move observer sees
// every motion), arcs and rational NURBS as exact rational segments (GcodeOptions::arcs; helices
// and, with ArcForm::Cubic, all of them approximated by cubics within kApproximationTolerance),
// the machine events in the notes of the segments they precede. Throws InputError (no motion,
// coordinates out of range, an approximation beyond the limits).
Imported canonical_program_to_path(const CanonicalProgram& program, const std::string& filename,
                                   const GcodeOptions& options);

// Both steps.
Imported import_gcode_linuxcnc(const std::string& filename, const GcodeOptions& gcode, const LinuxcncOptions& options);

}  // namespace decas::import
