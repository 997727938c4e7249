// import.hpp -- converters from toolpaths users already have (G-code, SVG, text) to decas-path/1.
//
// Every converter returns the path and one SegmentNote per segment (source location, and the
// approximation error when a segment approximates the source curve). Control points are computed
// in double precision in BLU and rounded to the nearest integer once, at the end; see
// docs/import.md for the bounds. All input errors are decas::InputError naming file:line:column.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "decas/formats/notes.hpp"
#include "decas/kernel/defs.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/progress.hpp"

namespace decas::import {

using DPoint = std::vector<double>;  // BLU, one per axis (decas/geometry/bezier.hpp's)

struct Imported {
    Path path;
    std::vector<SegmentNote> notes;  // one per segment of path
    // Per segment of path: its control points in BLU before rounding, the first being the
    // previous segment's unrounded end (what the drawing says; for measurements against it).
    std::vector<std::vector<DPoint>> unrounded;
    // Per segment of path: its weights before scaling and rounding (a rational segment; empty
    // for a polynomial one). With `unrounded`, the true rational curve of the segment.
    std::vector<std::vector<double>> unrounded_weights;
};

// How arcs, circles, ellipses and rational NURBS become segments (docs/import.md, "Arcs"):
// exact rational segments (docs/algorithm.md 7), or cubic Beziers within kApproximationTolerance.
enum class ArcForm { Rational, Cubic };

// The largest m a rational piece may need (2^m iterations): the M_MAX of the default core.
// A piece that needs more is cut into more pieces.
constexpr int kImportMaxM = 20;

// Largest distance (BLU, before rounding) between an approximating Bezier and the true curve.
constexpr double kApproximationTolerance = 0.1;

// ---- Limits (docs/import.md, "Limits") ------------------------------------------------------
// What one line, element or text may ask for, so that every accepted input converts in a time
// and memory that grow with its size, a second or so per line at most; beyond them the input is
// refused at its place (InputError). The JSON readers' nesting limit is kMaxJsonNesting
// (decas/formats/path_json.hpp).
constexpr int kMaxCurvePieces = 8192;       // cubic pieces approximating one arc or ellipse
// Cubic pieces times order (degree + 1) for one span of a rational NURBS: its evaluation costs
// about the order, so order 3 may take 5461 pieces, order 16 1024.
constexpr int kRationalPieceBudget = 16384;
constexpr int kMaxArcTurns = 1000;          // G2/G3 P
constexpr double kMaxGcodeNumber = 1e12;    // |value| of any G-code word
constexpr int kMaxNurbsControlPoints = 100000;  // one G5.2 ... G5.3 block, counting the start point
constexpr double kMinNurbsWeight = 1e-3;    // G5.2 control point weights P
constexpr double kMaxNurbsWeight = 1e3;
constexpr int kMaxSvgDepth = 256;           // SVG elements nested below the root
constexpr std::size_t kMaxTextLength = 10000;  // characters (code points) of one text


// ---- G-code (LinuxCNC dialect) --------------------------------------------------------------
// One motion of a G-code program as its reader understood it, in mm and machine coordinates
// (X Y Z), before any conversion to BLU: what the differential test of the two G-code readers
// (builtin and LinuxCNC's, docs/import.md) compares.
struct CanonicalMove {
    enum class Kind { Line, Arc, Nurbs };
    Kind kind = Kind::Line;
    int line = 0;                      // source line (1-based)
    bool rapid = false;                // G0
    std::array<double, 3> start{}, end{};  // mm
    std::optional<double> feed;        // mm per minute (none: no F yet, or rapid)
    // Arc: the plane (17 XY, 18 XZ, 19 YZ), the centre (its normal coordinate is the start's)
    // and LinuxCNC's rotation: +n counterclockwise, -n clockwise seen from the normal's +end,
    // n full or partial turns.
    // u_axis and v_axis are the plane's first and second axis in machine coordinates (they
    // differ from X Y / Z X / Y Z only under a G10 L2 R rotation); the normal is u x v.
    int plane = 17;
    std::array<double, 3> centre{};
    std::array<double, 3> u_axis{1, 0, 0}, v_axis{0, 1, 0};
    int rotation = 0;
    // Nurbs (G5, G5.1 and G5.2 blocks; G5 is order 4 with 4 points, G5.1 order 3 with 3):
    // control points in mm (X Y Z; Z is the start's), weights, order; LinuxCNC's clamped
    // uniform knots (linuxcnc_knots).
    std::vector<std::array<double, 3>> control;
    std::vector<double> weights;
    int order = 0;
};

struct GcodeOptions {
    // BLU per mm for each axis letter; axes missing here use default_steps_per_mm.
    std::map<char, double> steps_per_mm;
    double default_steps_per_mm = 100.0;
    int fraction_bits = kImportFractionBits;  // F of the path's control points (2^-F BLU)
    ArcForm arcs = ArcForm::Rational;  // G2/G3 arcs (not helices: always cubics) and rational G5.2
    int max_m = kImportMaxM;           // largest m of a rational piece
    Progress progress;
    // Called with every motion the reader reads, in order, before it becomes segments (tests).
    std::function<void(const CanonicalMove&)> on_move;
};

// Parses "X=800,Y=800,Z=400" (letters X Y Z, positive numbers). Throws InputError.
std::map<char, double> parse_steps_per_mm(const std::string& text);

Imported import_gcode(const std::string& text, const std::string& source, const GcodeOptions& options);

// ---- SVG -----------------------------------------------------------------------------------
struct SvgOptions {
    double scale = 1.0;   // BLU per user unit
    bool flip_y = false;  // y -> H - y (H: viewBox height, else the height attribute, else 0)
    int fraction_bits = kImportFractionBits;  // F of the path's control points (2^-F BLU)
    ArcForm arcs = ArcForm::Rational;  // A arcs, circles, ellipses, rounded rect corners
    int max_m = kImportMaxM;           // largest m of a rational piece
    Progress progress;
};

Imported import_svg(const std::string& text, const std::string& source, const SvgOptions& options);

// ---- Text (FreeType outlines) --------------------------------------------------------------
struct TextOptions {
    std::string text;               // UTF-8; '\n' starts a new line
    std::string font;               // font file (TrueType, OpenType/CFF, anything FreeType reads)
    double height = 0;              // BLU per em (the font size)
    std::optional<double> lift;     // when set: a Z axis, 0 while drawing, +lift for pen-up moves
    double x = 0, y = 0;            // BLU position of the first baseline origin
    double line_spacing = 1.0;      // multiple of the font's line height
    int fraction_bits = kImportFractionBits;  // F of the path's control points (2^-F BLU)
    std::string source;             // the job file the text comes from, named in messages ("": none)
    Progress progress;
};

// Throws InputError for invalid UTF-8 (with the byte offset), text beyond kMaxTextLength, a font
// FreeType cannot read or that lacks a glyph, and coordinates out of range.
Imported import_text(const TextOptions& options);

// decas-text/1 job file (JSON): {"format":"decas-text/1","text":"...","font":"...","height":H,
// optional "lift", "x", "y", "line_spacing"}. A relative font path is resolved against the job
// file's folder. `source` is the job file name.
TextOptions parse_text_job(const std::string& json_text, const std::string& source);

// ---- Detection -----------------------------------------------------------------------------
enum class InputKind { PathJson, TextJob, Gcode, Svg };

// By file extension; .json files by their "format" tag (read from `content`). Throws InputError
// for unknown extensions or JSON without a known format tag.
InputKind detect_input_kind(const std::string& filename, const std::string& content);

// Reads `filename`, detects its kind and converts it (decas-path/1 JSON is read and validated).
struct ImportOptions {
    GcodeOptions gcode;
    SvgOptions svg;
    std::optional<double> text_lift;  // overrides a text job's "lift"
    std::optional<double> text_height;
    int text_fraction_bits = kImportFractionBits;  // a text job's F
    Progress progress;
};
Imported import_file(const std::string& filename, const ImportOptions& options);

}  // namespace decas::import
