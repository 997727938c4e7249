// test_text.cpp -- FreeType outlines: TrueType quadratics, CFF cubics, contours and pen-up moves,
// decas-text/1 job files.
#include <filesystem>
#include <fstream>

#include "decas/formats/io.hpp"
#include "test_helpers.hpp"

using namespace decas;
using namespace decas::import;
using namespace decas::import::testing;

namespace {

constexpr const char* kFont = DECAS_TEST_FONT;
constexpr const char* kCffFont = "/usr/share/fonts/opentype/font-awesome/FontAwesome.otf";

Imported text(const std::string& s, double height = 2048, std::optional<double> lift = std::nullopt,
              const std::string& font = kFont) {
    TextOptions o;
    o.text = s;
    o.font = font;
    o.height = height;
    o.lift = lift;
    o.fraction_bits = 0;  // these tests check the importer's geometry on whole-BLU points
    return import_text(o);
}

}  // namespace

TEST(Text, TrueTypeOutlinesStayQuadratic) {
    const Imported r = text("o");
    int quadratics = 0;
    for (const auto& s : r.path.segments) {
        EXPECT_LE(s.degree(), 2);
        if (s.degree() == 2) ++quadratics;
    }
    EXPECT_GT(quadratics, 4);
    for (const auto& n : r.notes) EXPECT_FALSE(n.approximation_error);
    expect_continuous(r.path);
}

TEST(Text, ContoursJoinedByRapidsAndPathStartsAtFirstContour) {
    const Imported r = text("o");  // two contours
    EXPECT_FALSE(r.path.segments.front().rapid);
    int rapids = 0;
    for (std::size_t i = 0; i < r.path.segments.size(); ++i)
        if (r.path.segments[i].rapid) {
            ++rapids;
            EXPECT_EQ(r.notes[i].source.rfind("pen up before glyph 'o' (U+006F) contour 2", 0), 0u) << r.notes[i].source;
        }
    EXPECT_EQ(rapids, 1);
    // Each contour is closed: the segment before the rapid ends where the first contour began.
    for (std::size_t i = 1; i < r.path.segments.size(); ++i)
        if (r.path.segments[i].rapid) EXPECT_EQ(r.path.segments[i].points.front(), r.path.segments[0].points.front());
}

TEST(Text, HeightIsBluPerEm) {
    // DejaVu Sans: 2048 units per em, capital I from y 0 to 1493.
    auto max_y = [](const Imported& r) {
        std::int64_t m = 0;
        for (const auto& s : r.path.segments) for (const auto& p : s.points) m = std::max(m, p[1]);
        return m;
    };
    EXPECT_EQ(max_y(text("I", 2048)), 1493);
    EXPECT_EQ(max_y(text("I", 1024)), 747);  // 746.5 to nearest
}

TEST(Text, LiftAddsZAndThreeRapidsPerPenUp) {
    const Imported r = text("o", 2048, 100.0);
    EXPECT_EQ(r.path.axes, (std::vector<std::string>{"X", "Y", "Z"}));
    EXPECT_EQ(r.path.segments.front().points.front()[2], 0);
    std::vector<std::size_t> rapid;
    for (std::size_t i = 0; i < r.path.segments.size(); ++i) {
        const Segment& s = r.path.segments[i];
        if (s.rapid) rapid.push_back(i);
        else for (const auto& p : s.points) EXPECT_EQ(p[2], 0);
    }
    ASSERT_EQ(rapid.size(), 3u);
    const auto& up = r.path.segments[rapid[0]].points;
    const auto& over = r.path.segments[rapid[1]].points;
    const auto& down = r.path.segments[rapid[2]].points;
    EXPECT_EQ(up.back()[2], 100);
    EXPECT_EQ(up.front()[0], up.back()[0]);
    EXPECT_EQ(over.front()[2], 100);
    EXPECT_EQ(over.back()[2], 100);
    EXPECT_EQ(down.back()[2], 0);
    EXPECT_EQ(down.front()[0], down.back()[0]);
}

TEST(Text, SeveralGlyphsAdvanceAndNewlineMovesDown) {
    const Imported one = text("ll");
    std::int64_t max_x = 0;
    for (const auto& s : one.path.segments) for (const auto& p : s.points) max_x = std::max(max_x, p[0]);
    EXPECT_GT(max_x, 569);  // second l is beyond the first's advance (569 units in DejaVu Sans)
    const Imported two = text("l\nl");
    std::int64_t min_y = 0;
    for (const auto& s : two.path.segments) for (const auto& p : s.points) min_y = std::min(min_y, p[1]);
    EXPECT_LT(min_y, -1500);
}

TEST(Text, CffOutlinesAreCubic) {
    if (!std::filesystem::exists(kCffFont)) GTEST_SKIP() << "no CFF font installed";
    const Imported r = text("\xef\x80\x80", 2048, std::nullopt, kCffFont);  // U+F000
    int cubics = 0;
    for (const auto& s : r.path.segments) {
        EXPECT_TRUE(s.degree() == 1 || s.degree() == 3);
        if (s.degree() == 3) ++cubics;
    }
    EXPECT_GT(cubics, 0);
}

TEST(TextErrors, MissingFontMissingGlyphBadOptions) {
    EXPECT_NE(input_error([] { text("a", 2048, std::nullopt, "/nonexistent/font.ttf"); })
                  .find("/nonexistent/font.ttf: cannot open font"),
              std::string::npos);
    EXPECT_NE(input_error([] { text("\xe4\xb8\xad"); }).find("no glyph for U+4E2D"), std::string::npos);
    EXPECT_NE(input_error([] { text("a", 0); }).find("--height"), std::string::npos);
    EXPECT_NE(input_error([] { text(""); }).find("empty"), std::string::npos);
    EXPECT_NE(input_error([] { text("   "); }).find("nothing to draw"), std::string::npos);
    EXPECT_NE(input_error([] { text("\xff"); }).find("UTF-8"), std::string::npos);
    EXPECT_NE(input_error([] { text("a", 2048, -1.0); }).find("--lift"), std::string::npos);
    // A file that is not a font.
    const std::string bogus = (std::filesystem::temp_directory_path() / "decas_not_a_font.ttf").string();
    { std::ofstream(bogus) << "hello"; }
    EXPECT_NE(input_error([&] { text("a", 2048, std::nullopt, bogus); }).find("cannot open font"), std::string::npos);
}

TEST(TextJob, ParsesAndResolvesRelativeFontAgainstTheJobFolder) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "decas_text_job_test";
    fs::create_directories(dir / "fonts");
    fs::copy_file(kFont, dir / "fonts" / "f.ttf", fs::copy_options::overwrite_existing);
    const std::string job = (dir / "job.json").string();
    const TextOptions o = parse_text_job(
        R"({"format":"decas-text/1","text":"Hi","font":"fonts/f.ttf","height":1000,"lift":50,"x":10,"y":-5})", job);
    EXPECT_EQ(o.text, "Hi");
    EXPECT_EQ(fs::path(o.font), dir / "fonts" / "f.ttf");
    EXPECT_EQ(o.height, 1000);
    EXPECT_EQ(*o.lift, 50);
    EXPECT_EQ(o.x, 10);
    EXPECT_EQ(o.y, -5);
    // Absolute system paths are kept.
    const TextOptions abs = parse_text_job(
        std::string(R"({"format":"decas-text/1","text":"a","height":10,"font":")") + kFont + "\"}", job);
    EXPECT_EQ(abs.font, kFont);
    // Through import_file.
    { std::ofstream(job) << R"({"format":"decas-text/1","text":"Hi","font":"fonts/f.ttf","height":1000})"; }
    const Imported r = import_file(job, ImportOptions{});
    EXPECT_GT(r.path.segments.size(), 3u);
}

TEST(TextJob, Errors) {
    const std::string src = "/tmp/job.json";
    auto err = [&](const std::string& json) { return input_error([&] { parse_text_job(json, src); }); };
    EXPECT_NE(err("{").find("not valid JSON"), std::string::npos);
    EXPECT_NE(err(R"({"text":"a"})").find("not a decas-text/1 job"), std::string::npos);
    EXPECT_NE(err(R"({"format":"decas-text/1","font":"x","height":1})").find("\"text\" is missing"), std::string::npos);
    EXPECT_NE(err(R"({"format":"decas-text/1","text":"a","height":1})").find("\"font\" is missing"), std::string::npos);
    EXPECT_NE(err(R"({"format":"decas-text/1","text":"a","font":"x"})").find("height"), std::string::npos);
    EXPECT_NE(err(R"({"format":"decas-text/1","text":"a","font":"x","height":"big"})").find("must be a number"),
              std::string::npos);
    EXPECT_NE(err(R"({"format":"decas-text/1","text":"a","font":"x","height":1,"size":3})").find("unknown key"),
              std::string::npos);
    EXPECT_NE(err(R"({"format":"decas-text/1","text":"a","font":"missing.ttf","height":1})")
                  .find("font file not found: /tmp/missing.ttf"),
              std::string::npos);
}
