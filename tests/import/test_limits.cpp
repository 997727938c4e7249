// test_limits.cpp -- hostile inputs of issue #12 (docs/import.md, "Limits"): every one a clear
// refusal at its place, or a bounded run. Before the fixes these crashed (deep JSON, deep SVG),
// escaped as internal errors (number overflow), dropped an arc silently (P2147483648), ran for
// minutes (P100000, weights 1e11) or read text wrongly (overlong UTF-8).
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "decas/formats/path_json.hpp"
#include "test_helpers.hpp"

using namespace decas;
using namespace decas::import;
using namespace decas::import::testing;

namespace {

constexpr const char* kFont = DECAS_TEST_FONT;

Imported gcode(const std::string& text, std::map<char, double> steps = {}, ArcForm arcs = ArcForm::Cubic) {
    GcodeOptions options;
    options.steps_per_mm = std::move(steps);
    options.fraction_bits = 0;  // these tests check the importer's geometry on whole-BLU points
    options.arcs = arcs;  // the cubic approximation's limits unless a test says rational
    return import_gcode(text, "t.ngc", options);
}

std::string gcode_error(const std::string& text, std::map<char, double> steps = {}, ArcForm arcs = ArcForm::Cubic) {
    return input_error([&] { gcode(text, std::move(steps), arcs); });
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A job file in a folder of its own.
std::string write_job(const std::string& name, const std::string& json) {
    const auto dir = std::filesystem::temp_directory_path() / "decas_limits_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << json;
    return path;
}

std::string text_job(const std::string& members) {
    return std::string(R"({"format":"decas-text/1","font":")") + kFont + R"(","height":1000,)" + members + "}";
}

Imported text(const std::string& s) {
    TextOptions o;
    o.text = s;
    o.font = kFont;
    o.height = 1000;
    return import_text(o);
}

std::string text_error(const std::string& s) {
    return input_error([&] { text(s); });
}

}  // namespace

// ---- G-code: arc turns, pieces, numbers --------------------------------------------------------

TEST(GcodeLimits, ArcTurnsBeyondTheLimitAreRefusedAtTheWord) {
    // P2147483648 and P4294967296 wrapped an int: the arc vanished, or the sweep overflowed.
    for (const char* p : {"536870912", "2147483648", "4294967296", "1001", "0", "-2147483648"}) {
        const std::string message = gcode_error(std::string("G1 X10\nG2 X10 Y0 I1 J0 P") + p + "\n");
        EXPECT_TRUE(contains(message, "t.ngc:2:17: P (number of turns) must be an integer from 1 to 1000"))
            << p << ": " << message;
    }
}

TEST(GcodeLimits, TheLargestTurnCountOfASmallArcIsDrawnInFull) {
    const auto start = std::chrono::steady_clock::now();
    const Imported r = gcode("G1 X10\nG2 X10 Y0 I-1 J0 P1000\n");
    EXPECT_LT(seconds_since(start), 20.0);  // about 0.3 s; 4000 cubic pieces
    // 1000 full circles of radius 1 mm (100 BLU), at least 4 pieces per turn.
    EXPECT_GE(r.path.segments.size(), 1u + 4 * 1000);
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{1000, 0}));
}

TEST(GcodeLimits, AnArcNeedingTooManyPiecesIsRefusedQuickly) {
    // 1000 turns of radius 8.3e6 BLU take 32 pieces per turn: more than kMaxCurvePieces.
    const auto start = std::chrono::steady_clock::now();
    const std::string message = gcode_error("G1 X83000\nG2 X83000 Y0 I-83000 J0 P1000\n");
    EXPECT_TRUE(contains(message, "t.ngc:2:1: G2 arc: curve needs more than 8192 cubic pieces")) << message;
    EXPECT_LT(seconds_since(start), 20.0);  // the attempts that fail stop at their first bad piece
    // P100000 ran 41 s and took 256 MB: now it is refused at the word.
    EXPECT_TRUE(contains(gcode_error("G1 X10\nG2 X10 Y0 I1 J0 P100000\n"), "must be an integer from 1 to 1000"));
}

TEST(GcodeLimits, ARationalArcNeedingTooManyPiecesIsRefusedQuickly) {
    // 1000 turns of radius 8.3e6 BLU: 4000 quarters, each needing m > 20, and 16000 pieces
    // are more than kMaxCurvePieces.
    const auto start = std::chrono::steady_clock::now();
    const std::string message = gcode_error("G1 X83000\nG2 X83000 Y0 I-83000 J0 P1000\n", {}, ArcForm::Rational);
    EXPECT_TRUE(contains(message, "t.ngc: line 2 (G2 arc): arc needs more than 8192 rational pieces to run with m <= 20"))
        << message;
    EXPECT_LT(seconds_since(start), 20.0);  // each attempt stops at its first piece that does not fit
}

TEST(GcodeLimits, ApproximationRefusesPieceCountsItCannotHold) {
    SmoothCurve c;
    c.at = [](double t) { return DPoint{std::cos(t), std::sin(t)}; };
    c.derivative = [](double t) { return DPoint{-std::sin(t), std::cos(t)}; };
    c.t0 = 0;
    c.t1 = 2e9 * std::numbers::pi;  // 10^9 turns: 4e9 pieces would wrap an int
    c.angular = true;
    c.max_piece = std::numbers::pi / 2;
    EXPECT_THROW(approximate_by_cubics(c, kApproximationTolerance), InputError);
    c.t1 = 2 * std::numbers::pi;
    c.max_pieces = 2;  // a circle needs 4
    EXPECT_THROW(approximate_by_cubics(c, kApproximationTolerance), InputError);
    c.max_pieces = 4;
    EXPECT_EQ(approximate_by_cubics(c, kApproximationTolerance).pieces.size(), 4u);
}

TEST(GcodeLimits, NumbersOutOfRangeAreInputErrorsAtTheirColumn) {
    // std::stod threw std::out_of_range for these: "internal error", exit status 1.
    std::string message = gcode_error("G1 X10 F" + std::string(400, '9') + "\n");
    EXPECT_TRUE(contains(message, "t.ngc:1:9: number 999")) << message;
    EXPECT_TRUE(contains(message, "...")) << message;  // the number is cut in the message
    EXPECT_LT(message.size(), 200u);
    message = gcode_error("G" + std::string(400, '1') + " X1\n");
    EXPECT_TRUE(contains(message, "t.ngc:1:2: number 111")) << message;
    EXPECT_TRUE(contains(gcode_error("G1 X1000000000001\n"), "t.ngc:1:5: number 1000000000001 after 'X' is out of range"));
    EXPECT_TRUE(contains(gcode_error("G1 X1\nG2 X1 Y0 I0.5 P" + std::string(320, '7') + "\n"), "is out of range"));
    // Below the smallest double is 0, as a double reads it.
    const Imported tiny = gcode("G1 X1 Y0." + std::string(400, '0') + "1\n");
    EXPECT_EQ(tiny.path.segments.back().points.back(), (Point{100, 0}));
    // Huge G and M codes are refused before they are rounded to an integer.
    EXPECT_TRUE(contains(gcode_error("G999999999999\n"), "bad G code"));
    EXPECT_TRUE(contains(gcode_error("M999999999999\n"), "unsupported M code"));
    // Exponents are not G-code: "e" is a word letter.
    EXPECT_TRUE(contains(gcode_error("G1e99 X10\n"), "unsupported word 'E'"));
}

TEST(GcodeLimits, EchoedCharactersArePrintable) {
    // A NUL byte ended the message where it was echoed.
    const std::string message = gcode_error(std::string("G1 X1 \0 Y2\n", 11));
    EXPECT_TRUE(contains(message, "t.ngc:1:7: unexpected character '\\x00' (expected a word letter)")) << message;
}

TEST(GcodeLimits, StepsPerMmItemsAreEchoedBounded) {
    std::string message = input_error([] { parse_steps_per_mm("X=" + std::string(100000, '8') + "q"); });
    EXPECT_TRUE(contains(message, "bad number in 'X=888")) << message.substr(0, 200);
    EXPECT_LT(message.size(), 200u);
    message = input_error([] { parse_steps_per_mm(std::string("\0=8", 3)); });
    EXPECT_EQ(message, "--steps-per-mm: unknown axis '\\x00' (X, Y or Z)");
}

// ---- G-code: NURBS blocks ------------------------------------------------------------------------

TEST(GcodeLimits, NurbsWeightsOutsideTheRangeAreRefused) {
    // G5.2 P1e11 ran 15 s (a weight that concentrates the curve at one point).
    for (const char* block : {"G5.2 P100000000000 L3\nX10 Y0\nX10 Y10\nG5.3\n",
                              "G5.2 L3\nX10 Y0 P0.0001\nX10 Y10\nG5.3\n",
                              "G5.2 L3\nX10 Y0 P1000.5\nX10 Y10\nG5.3\n"}) {
        const std::string message = gcode_error(block);
        EXPECT_TRUE(contains(message, "NURBS weight P must be from 0.001 to 1000")) << block << message;
    }
    EXPECT_NO_THROW(gcode("G5.2 P1000 L3\nX10 Y0 P0.001\nX10 Y10\nG5.3\n"));
}

TEST(GcodeLimits, ARationalSpanNeedingTooManyPiecesIsRefusedAtTheBlock) {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = gcode_error("G1 X0 Y0\nG5.2 P1000 L3\nX80000 Y0\nX80000 Y80000\nG5.3\n");
    // Order 3: 16384 / 3 pieces.
    EXPECT_TRUE(contains(message, "t.ngc:2:1: G5.2 NURBS: curve needs more than 5461 cubic pieces")) << message;
    EXPECT_LT(seconds_since(start), 20.0);
}

TEST(GcodeLimits, ALargeHighOrderBlockConvertsInLinearTime) {
    // 5000 control points of order 16 took 112 s (every insertion copied every point).
    std::string program = "G5.2 L16\n";
    for (int i = 1; i < 5000; ++i) program += "X" + std::to_string(i) + " Y" + std::to_string(i * 37 % 100) + "\n";
    program += "G5.3\n";
    const auto start = std::chrono::steady_clock::now();
    const Imported r = gcode(program);
    EXPECT_LT(seconds_since(start), 20.0);  // about 0.1 s
    EXPECT_EQ(r.path.segments.size(), 5000u - 15u);
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{499900, 6300}));
}

TEST(GcodeLimits, NurbsBlocksBeyondTheControlPointLimitAreRefusedAtTheLine) {
    std::string program = "G5.2 L3\n";
    for (int i = 1; i <= kMaxNurbsControlPoints; ++i) program += "X" + std::to_string(i % 1000) + " Y1\n";
    program += "G5.3\n";
    const std::string message = gcode_error(program);
    EXPECT_TRUE(contains(message, "t.ngc:" + std::to_string(kMaxNurbsControlPoints + 1) +
                                      ":1: NURBS block with more than 100000 control points"))
        << message;
}

// ---- SVG -------------------------------------------------------------------------------------------

std::string nested_groups(int depth) {
    std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\">";
    for (int i = 0; i < depth; ++i) s += "<g>";
    s += "<path d=\"M0 0 L10 10\"/>";
    for (int i = 0; i < depth; ++i) s += "</g>";
    return s + "</svg>";
}

TEST(SvgLimits, DeeplyNestedGroupsAreRefusedAtTheElement) {
    // 5000 levels overflowed the stack (one recursion per level).
    const std::string message = input_error([] { import_svg(nested_groups(5000), "t.svg", SvgOptions{}); });
    // The 257th <g> is refused; pugixml places an element at its name, after the '<'.
    const std::size_t svg_tag = std::string("<svg xmlns=\"http://www.w3.org/2000/svg\">").size();
    EXPECT_TRUE(contains(message, "t.svg:1:" + std::to_string(svg_tag + 3 * kMaxSvgDepth + 2) +
                                      ": <g>: elements nested deeper than 256 levels"))
        << message;
    // The path at depth 256 is drawn.
    EXPECT_EQ(import_svg(nested_groups(kMaxSvgDepth - 1), "t.svg", SvgOptions{}).path.segments.size(), 1u);
}

TEST(SvgLimits, EchoedAttributesAreBounded) {
    const std::string big(100000, '9');
    for (const std::string& element :
         {"<path transform=\"" + big + "\" d=\"M0 0 L1 1\"/>", "<polyline points=\"1 2 x" + big + "\"/>",
          "<rect width=\"" + big + "mm\" height=\"1\"/>"}) {
        const std::string message = input_error(
            [&] { import_svg("<svg xmlns=\"http://www.w3.org/2000/svg\">" + element + "</svg>", "t.svg", SvgOptions{}); });
        EXPECT_TRUE(contains(message, "t.svg:1:")) << message.substr(0, 200);
        EXPECT_LT(message.size(), 300u) << message.substr(0, 200);
    }
}

// ---- Text and text jobs ------------------------------------------------------------------------

TEST(TextLimits, InvalidUtf8IsRefusedWithItsByteOffset) {
    // C0 AF is an overlong '/': it drew "a/b".
    EXPECT_EQ(text_error("a\xc0\xaf" "b"), "text: invalid UTF-8 at byte 2 (bytes c0 af 62)");
    // Surrogates and code points above U+10FFFF were reported as glyphs missing from the font.
    EXPECT_EQ(text_error("ab\xed\xa0\x80"), "text: invalid UTF-8 at byte 3 (bytes ed a0 80)");
    EXPECT_EQ(text_error("\xf4\x90\x80\x80"), "text: invalid UTF-8 at byte 1 (bytes f4 90 80 80)");
    EXPECT_EQ(text_error("\xe0\x80\xaf"), "text: invalid UTF-8 at byte 1 (bytes e0 80 af)");
    EXPECT_EQ(text_error("abc\xe4\xb8"), "text: invalid UTF-8 at byte 4 (bytes e4 b8)");
    // Valid characters the font lacks are still that error.
    EXPECT_TRUE(contains(text_error("\xf4\x8f\xbf\xbf"), "no glyph for U+10FFFF"));
}

TEST(TextLimits, TextBeyondTheLengthLimitIsRefused) {
    EXPECT_EQ(text_error(std::string(kMaxTextLength + 1, 'a')), "text: longer than 10000 characters");
    // A character of several bytes counts once.
    EXPECT_FALSE(contains(text_error(std::string(kMaxTextLength / 2, 'i') + "\xc3\xa9"), "longer than"));
}

TEST(TextLimits, TextJobErrorsNameTheJobFile) {
    const std::string job = write_job("cjk.json", text_job(R"("text":"\u4e2d")"));
    const std::string message = input_error([&] { import_file(job, ImportOptions{}); });
    EXPECT_EQ(message.rfind(job + ": " + kFont + ": the font has no glyph for U+4E2D", 0), 0u) << message;
    const std::string long_job = write_job("long.json", text_job(R"("text":")" + std::string(kMaxTextLength + 1, 'a') + "\""));
    EXPECT_EQ(input_error([&] { import_file(long_job, ImportOptions{}); }),
              long_job + ": text: longer than 10000 characters");
}

TEST(TextLimits, TextJobKeysAreEchoedBoundedAndWithoutCuttingAtNul) {
    const std::string src = "/tmp/job.json";
    auto err = [&](const std::string& json) { return input_error([&] { parse_text_job(json, src); }); };
    std::string message = err(text_job(R"("text":"a",")" + std::string(100000, 'k') + R"(":1)"));
    EXPECT_TRUE(contains(message, "unknown key \"" + std::string(60, 'k') + "...\"")) << message.substr(0, 200);
    EXPECT_LT(message.size(), 300u);
    message = err(text_job(R"("text":"a","ab\u0000cd":1)"));
    EXPECT_TRUE(contains(message, "unknown key \"ab\\x00cd\" (decas-text/1 has")) << message;
    // The parser's own message quotes what it read: bounded too.
    message = err(R"({"format":"decas-text/1","text":")" + std::string(100000, 'x'));
    EXPECT_TRUE(contains(message, "not valid JSON")) << message.substr(0, 200);
    EXPECT_LT(message.size(), 400u);
}

TEST(TextLimits, TextJobsRefuseDeepNestingAndHugeNumbers) {
    const std::string src = "/tmp/job.json";
    auto err = [&](const std::string& json) { return input_error([&] { parse_text_job(json, src); }); };
    const std::string deep(100000, '[');
    EXPECT_TRUE(contains(err(R"({"format":"decas-text/1","text":)" + deep), "/tmp/job.json: line 1, column 64: "
                                                                          "arrays and objects nested deeper than 32"));
    // 1e999 was a json::out_of_range: "internal error", exit status 1.
    EXPECT_EQ(err(text_job(R"("text":"a","x":1e999)")).rfind("/tmp/job.json: line 1, column ", 0), 0u);
    EXPECT_TRUE(contains(err(text_job(R"("text":"a","x":1e999)")), "number 1e999 is out of range"));
    // Detection reads the file too: the same refusals, before a document is built.
    const std::string job = write_job("deep.json", R"({"format":"decas-text/1","text":)" + deep);
    EXPECT_TRUE(contains(input_error([&] { import_file(job, ImportOptions{}); }), "nested deeper than 32"));
    const std::string path = write_job("deep_path.json", R"({"format":"decas-path/1","axes":[)" + deep);
    EXPECT_TRUE(contains(input_error([&] { import_file(path, ImportOptions{}); }), path + ": line 1, column 64: "));
}
