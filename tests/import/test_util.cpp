// test_util.cpp -- file type detection, import_file, and round trips through decas-path/1.
#include <filesystem>
#include <fstream>

#include "decas/formats/path_json.hpp"
#include "decas/formats/io.hpp"
#include "test_helpers.hpp"

using namespace decas;
using namespace decas::import;
using namespace decas::import::testing;

TEST(Detect, ByExtensionAndFormatTag) {
    EXPECT_EQ(detect_input_kind("a.ngc", ""), InputKind::Gcode);
    EXPECT_EQ(detect_input_kind("a.NC", ""), InputKind::Gcode);
    EXPECT_EQ(detect_input_kind("a.gcode", ""), InputKind::Gcode);
    EXPECT_EQ(detect_input_kind("a.tap", ""), InputKind::Gcode);
    EXPECT_EQ(detect_input_kind("a.svg", ""), InputKind::Svg);
    EXPECT_EQ(detect_input_kind("a.json", R"({"format":"decas-text/1"})"), InputKind::TextJob);
    EXPECT_EQ(detect_input_kind("a.json", R"({"format":"decas-path/1"})"), InputKind::PathJson);
    EXPECT_EQ(detect_input_kind("a.json", "not json"), InputKind::PathJson);  // its reader reports why
    EXPECT_NE(input_error([] { detect_input_kind("a.dxf", ""); }).find("unknown file type '.dxf'"), std::string::npos);
}

namespace {

// convert -> write -> read_path_file -> equal.
void round_trip(const std::string& example) {
    const std::string input = std::string(DECAS_EXAMPLES_DIR) + "/" + example;
    const Imported imported = import_file(input, ImportOptions{});
    EXPECT_EQ(imported.notes.size(), imported.path.segments.size());
    expect_continuous(imported.path);
    const std::string out = (std::filesystem::temp_directory_path() /
                             ("decas_rt_" + std::filesystem::path(example).filename().string() + ".json")).string();
    write_file_atomic(out, path_to_json(imported.path));
    const Path back = read_path_file(out);
    EXPECT_EQ(back, imported.path) << example;
    // The velocity rule of the examples: degree * max control leg <= 2^20 on every axis.
    for (const auto& s : imported.path.segments)
        for (std::size_t k = 1; k < s.points.size(); ++k)
            for (std::size_t a = 0; a < s.points[k].size(); ++a)
                EXPECT_LE(s.degree() * std::llabs(s.points[k][a] - s.points[k - 1][a]), 1 << 20);
    // A second import of the written path gives the same path.
    EXPECT_EQ(import_file(out, ImportOptions{}).path, imported.path);
}

}  // namespace

TEST(RoundTrip, GcodeExample) {
    round_trip("gcode/shapes.ngc");
    const Imported r = import_file(std::string(DECAS_EXAMPLES_DIR) + "/gcode/shapes.ngc", ImportOptions{});
    bool rapid = false, feed = false, approx = false, exact_cubic = false;
    for (std::size_t i = 0; i < r.path.segments.size(); ++i) {
        rapid |= r.path.segments[i].rapid;
        feed |= r.path.segments[i].feed.has_value();
        approx |= r.notes[i].approximation_error.has_value();
        exact_cubic |= r.path.segments[i].degree() == 3 && !r.notes[i].approximation_error;
    }
    EXPECT_TRUE(rapid && feed && approx && exact_cubic);
    EXPECT_EQ(r.path.segments.front().points.front(), (Point{0, 0, 0}));  // a program starts at the origin
}

TEST(RoundTrip, SvgExample) { round_trip("svg/drawing.svg"); }
TEST(RoundTrip, TextExample) { round_trip("text/hello.json"); }

TEST(RoundTrip, RapidAndFeedSurviveJson) {
    const Imported r = import_gcode("G0 X1\nG1 X2 F60\n", "t.ngc", GcodeOptions{});
    const Path back = parse_path_json(path_to_json(r.path), "t.json");
    EXPECT_EQ(back, r.path);
    EXPECT_TRUE(back.segments[0].rapid);
    EXPECT_NEAR(*back.segments[1].feed, 100.0, 1e-9);
}

TEST(ImportFile, MissingFileIsAnInputError) {
    EXPECT_NE(input_error([] { import_file("/nonexistent/x.ngc", ImportOptions{}); }).find("/nonexistent/x.ngc"),
              std::string::npos);
}
