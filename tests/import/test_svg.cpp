// test_svg.cpp -- every SVG path command, the basic shapes, transforms, viewBox, and errors.
#include <numbers>

#include "test_helpers.hpp"

using namespace decas;
using namespace decas::import;
using namespace decas::import::testing;

namespace {

std::string doc(const std::string& body, const std::string& attrs = "") {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\"" + attrs + ">" + body + "</svg>";
}

Imported svg(const std::string& body, double scale = 1, bool flip = false, const std::string& attrs = "") {
    SvgOptions options;
    options.scale = scale;
    options.flip_y = flip;
    options.fraction_bits = 0;  // these tests check the importer's geometry on whole-BLU points
    // Arcs as cubics (--arcs cubic): these tests check the cubic approximation; rational arcs,
    // the default, are test_rational_arcs.cpp's.
    options.arcs = ArcForm::Cubic;
    return import_svg(doc(body, attrs), "t.svg", options);
}

Imported path(const std::string& d, double scale = 1) { return svg("<path d=\"" + d + "\"/>", scale); }

std::string svg_error(const std::string& text) {
    return input_error([&] { import_svg(text, "t.svg", SvgOptions{}); });
}

std::vector<std::vector<Point>> points(const Imported& r) {
    std::vector<std::vector<Point>> out;
    for (const auto& s : r.path.segments) out.push_back(s.points);
    return out;
}

using Pts = std::vector<std::vector<Point>>;

}  // namespace

TEST(Svg, MoveToLineToStartsAtTheFirstMoveto) {
    const Imported r = path("M10 20 L30 40");
    EXPECT_EQ(points(r), (Pts{{{10, 20}, {30, 40}}}));
    EXPECT_FALSE(r.path.segments[0].rapid);
    EXPECT_FALSE(r.path.segments[0].feed);
    EXPECT_EQ(r.notes[0].source, "line 1 <path> L");
}

TEST(Svg, HorizontalVerticalAbsoluteAndRelative) {
    EXPECT_EQ(points(path("M0 0 h10 v10 H0 V0")),
              (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{10, 10}, {0, 10}}, {{0, 10}, {0, 0}}}));
}

TEST(Svg, ImplicitLinetoAfterMovetoAndRelativeFirstMoveto) {
    EXPECT_EQ(points(path("M0 0 10 0 10 10")), (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}}));
    EXPECT_EQ(points(path("m5 5 10 0 l0 10")), (Pts{{{5, 5}, {15, 5}}, {{15, 5}, {15, 15}}}));
}

TEST(Svg, CubicAndSmoothCubic) {
    EXPECT_EQ(points(path("M0 0 C10 0 20 10 20 20")), (Pts{{{0, 0}, {10, 0}, {20, 10}, {20, 20}}}));
    // S reflects the previous second control point (10,10) about (10,0).
    EXPECT_EQ(points(path("M0 0 C0 10 10 10 10 0 S20 -10 20 0")),
              (Pts{{{0, 0}, {0, 10}, {10, 10}, {10, 0}}, {{10, 0}, {10, -10}, {20, -10}, {20, 0}}}));
    // S after a non-cubic: the first control point is the current point.
    EXPECT_EQ(points(path("M0 0 L10 0 S20 10 30 0")), (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {10, 0}, {20, 10}, {30, 0}}}));
    // Relative forms.
    EXPECT_EQ(points(path("M10 10 c0 10 10 10 10 0 s10 -10 10 0")),
              (Pts{{{10, 10}, {10, 20}, {20, 20}, {20, 10}}, {{20, 10}, {20, 0}, {30, 0}, {30, 10}}}));
}

TEST(Svg, QuadraticStaysQuadraticAndSmoothQuadratic) {
    EXPECT_EQ(points(path("M0 0 Q10 10 20 0 T40 0")),
              (Pts{{{0, 0}, {10, 10}, {20, 0}}, {{20, 0}, {30, -10}, {40, 0}}}));
    EXPECT_EQ(points(path("M0 0 q10 10 20 0 t20 0")),
              (Pts{{{0, 0}, {10, 10}, {20, 0}}, {{20, 0}, {30, -10}, {40, 0}}}));
    // T after a non-quadratic: the control point is the current point (a line as a quadratic).
    EXPECT_EQ(points(path("M0 0 T10 0")), (Pts{{{0, 0}, {0, 0}, {10, 0}}}));
}

TEST(Svg, ClosePathAndSubpathsJoinedByRapids) {
    const Imported r = path("M0 0 L10 0 L10 10 Z M20 0 L30 0 z l0 5");
    EXPECT_EQ(points(r), (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{10, 10}, {0, 0}}, {{0, 0}, {20, 0}},
                              {{20, 0}, {30, 0}}, {{30, 0}, {20, 0}}, {{20, 0}, {20, 5}}}));
    EXPECT_TRUE(r.path.segments[3].rapid);
    EXPECT_EQ(r.notes[3].source, "pen up before line 1 <path> M");
    for (std::size_t i = 0; i < r.path.segments.size(); ++i) EXPECT_EQ(r.path.segments[i].rapid, i == 3);
}

TEST(Svg, ElementsAreJoinedByRapids) {
    const Imported r = svg("<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/>\n<line x1=\"20\" y1=\"0\" x2=\"30\" y2=\"0\"/>");
    EXPECT_EQ(points(r), (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {20, 0}}, {{20, 0}, {30, 0}}}));
    EXPECT_TRUE(r.path.segments[1].rapid);
    EXPECT_EQ(r.notes[2].source, "line 2 <line> L");
}

TEST(Svg, NumberSyntax) {
    EXPECT_EQ(points(path("M1e1,2.5e0L1.5.5")), (Pts{{{10, 3}, {2, 1}}}));  // 2.5 -> 3, .5 -> 1 (to nearest)
    EXPECT_EQ(points(path("M0-10-20-30")), (Pts{{{0, -10}, {-20, -30}}}));
}

TEST(Svg, EllipticalArcWithinTolerance) {
    // Semicircle (0,0) -> (20,0), r 10, sweep 1: through (10,-10); scale 10 -> r 100 BLU.
    const Imported r = path("M0 0 A10 10 0 0 1 20 0", 10);
    EXPECT_GE(r.path.segments.size(), 2u);
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{200, 0}));
    double min_y = 0;
    for (std::size_t i = 0; i < r.path.segments.size(); ++i) {
        const Segment& s = r.path.segments[i];
        EXPECT_EQ(s.degree(), 3);
        ASSERT_TRUE(r.notes[i].approximation_error);
        EXPECT_LE(*r.notes[i].approximation_error, kApproximationTolerance);
        EXPECT_LE(max_deviation(s, [](const DPoint& p) { return std::fabs(std::hypot(p[0] - 100, p[1]) - 100); }),
                  kApproximationTolerance + rounding_bound(2));
        for (int k = 0; k <= 20; ++k) min_y = std::min(min_y, bezier_point(as_double(s), k / 20.0)[1]);
    }
    EXPECT_NEAR(min_y, -100, 0.6);
    // Sweep flag 0 goes the other way, through (10, +10).
    const Imported other = path("M0 0 A10 10 0 0 0 20 0", 10);
    double max_y = 0;
    for (const auto& s : other.path.segments) for (const auto& p : s.points) max_y = std::max<double>(max_y, p[1]);
    EXPECT_GT(max_y, 99);
}

TEST(Svg, ArcLargeFlagRotationCompactFlagsAndRadiusScaling) {
    // Large arc flag: of the two circles through the end points, the long way round.
    const Imported large = path("M0 0 a10,10 0 1120,0", 10);  // flags "1" "1" packed
    const Imported small = path("M0 0 a10,10 0 0120,0", 10);
    EXPECT_EQ(large.path.segments.back().points.back(), (Point{200, 0}));
    EXPECT_EQ(large.path.segments.size(), small.path.segments.size());  // r = half chord: both semicircles
    // Radii too small are scaled up (SVG F.6.6): same as the exact semicircle.
    EXPECT_EQ(points(path("M0 0 A1 1 0 0 1 20 0", 10)), points(path("M0 0 A10 10 0 0 1 20 0", 10)));
    // Zero radius: a straight line.
    EXPECT_EQ(points(path("M0 0 A0 5 0 0 1 20 0")), (Pts{{{0, 0}, {20, 0}}}));
    // Rotated ellipse: every point on the rotated ellipse x'^2/rx^2 + y'^2/ry^2 = 1.
    const Imported rot = path("M0 0 A200 100 30 1 1 100 100", 1);
    EXPECT_EQ(rot.path.segments.back().points.back(), (Point{100, 100}));
    for (const auto& n : rot.notes) EXPECT_LE(*n.approximation_error, kApproximationTolerance);
}

TEST(Svg, LinePolylinePolygon) {
    EXPECT_EQ(points(svg("<line x1=\"1\" y1=\"2\" x2=\"3px\" y2=\"4\"/>")), (Pts{{{1, 2}, {3, 4}}}));
    EXPECT_EQ(points(svg("<polyline points=\"0,0 10,0 10,10\"/>")), (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}}));
    EXPECT_EQ(points(svg("<polygon points=\"0,0 10,0 10,10\"/>")),
              (Pts{{{0, 0}, {10, 0}}, {{10, 0}, {10, 10}}, {{10, 10}, {0, 0}}}));
}

TEST(Svg, RectPlainAndRounded) {
    EXPECT_EQ(points(svg("<rect x=\"1\" y=\"2\" width=\"10\" height=\"5\"/>")),
              (Pts{{{1, 2}, {11, 2}}, {{11, 2}, {11, 7}}, {{11, 7}, {1, 7}}, {{1, 7}, {1, 2}}}));
    // rx only: ry = rx; corners are quarter circles approximated by cubics.
    const Imported r = svg("<rect x=\"0\" y=\"0\" width=\"400\" height=\"200\" rx=\"50\"/>");
    EXPECT_EQ(r.path.segments.front().points.front(), (Point{50, 0}));
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{50, 0}));
    int lines = 0, cubics = 0;
    for (const auto& s : r.path.segments) (s.degree() == 1 ? lines : cubics)++;
    EXPECT_EQ(lines, 4);
    EXPECT_GE(cubics, 4);
    // rx larger than half the width is clamped.
    const Imported clamped = svg("<rect width=\"100\" height=\"100\" rx=\"80\" ry=\"80\"/>");
    for (const auto& s : clamped.path.segments) EXPECT_EQ(s.degree(), 3);  // a circle: no straight sides
}

TEST(Svg, CircleAndEllipse) {
    const Imported c = svg("<circle cx=\"500\" cy=\"500\" r=\"300\"/>");
    EXPECT_EQ(c.path.segments.front().points.front(), (Point{800, 500}));
    EXPECT_EQ(c.path.segments.back().points.back(), (Point{800, 500}));
    EXPECT_GE(c.path.segments.size(), 4u);
    for (const auto& s : c.path.segments)
        EXPECT_LE(max_deviation(s, [](const DPoint& p) { return std::fabs(std::hypot(p[0] - 500, p[1] - 500) - 300); }),
                  kApproximationTolerance + rounding_bound(2));
    const Imported e = svg("<ellipse cx=\"0\" cy=\"0\" rx=\"400\" ry=\"100\"/>");
    EXPECT_EQ(e.path.segments.front().points.front(), (Point{400, 0}));
    for (const auto& n : e.notes) EXPECT_LE(*n.approximation_error, kApproximationTolerance);
}

TEST(Svg, TransformsEveryForm) {
    auto first = [](const std::string& t) {
        return svg("<path transform=\"" + t + "\" d=\"M10 0 L10 10\"/>").path.segments[0].points;
    };
    EXPECT_EQ(first("translate(5 7)"), (std::vector<Point>{{15, 7}, {15, 17}}));
    EXPECT_EQ(first("translate(5)"), (std::vector<Point>{{15, 0}, {15, 10}}));
    EXPECT_EQ(first("scale(2 3)"), (std::vector<Point>{{20, 0}, {20, 30}}));
    EXPECT_EQ(first("scale(2)"), (std::vector<Point>{{20, 0}, {20, 20}}));
    EXPECT_EQ(first("rotate(90)"), (std::vector<Point>{{0, 10}, {-10, 10}}));
    EXPECT_EQ(first("rotate(180 10 0)"), (std::vector<Point>{{10, 0}, {10, -10}}));
    EXPECT_EQ(first("skewX(45)"), (std::vector<Point>{{10, 0}, {20, 10}}));
    EXPECT_EQ(first("skewY(45)"), (std::vector<Point>{{10, 10}, {10, 20}}));
    EXPECT_EQ(first("matrix(1 2 3 4 5 6)"), (std::vector<Point>{{15, 26}, {45, 66}}));
    EXPECT_EQ(first("translate(100,0) scale(2)"), (std::vector<Point>{{120, 0}, {120, 20}}));  // scale first
}

TEST(Svg, NestedGroupsCompose) {
    const Imported r = svg("<g transform=\"translate(10 0)\"><g transform=\"scale(2)\">"
                           "<path transform=\"translate(0 1)\" d=\"M1 1 L2 1\"/></g></g>");
    EXPECT_EQ(points(r), (Pts{{{12, 4}, {14, 4}}}));
}

TEST(Svg, ViewBoxScaleAndFlipY) {
    EXPECT_EQ(points(svg("<path d=\"M100 100 L110 100\"/>", 1, false, " viewBox=\"100 100 50 50\"")),
              (Pts{{{0, 0}, {10, 0}}}));
    EXPECT_EQ(points(svg("<path d=\"M100 110 L110 110\"/>", 2, true, " viewBox=\"100 100 50 50\"")),
              (Pts{{{0, 80}, {20, 80}}}));  // (50 - 10) * 2
    EXPECT_EQ(points(svg("<path d=\"M0 10 L0 0\"/>", 1, true, " height=\"30\"")), (Pts{{{0, 20}, {0, 30}}}));
    EXPECT_EQ(points(svg("<path d=\"M0 10 L0 0\"/>", 1, true)), (Pts{{{0, -10}, {0, 0}}}));
}

TEST(Svg, NonDrawingElementsAndEditorNamespacesAreIgnored) {
    const Imported r = svg("<title>x</title><defs><path d=\"M0 0 L5 5\"/></defs><metadata/>"
                           "<sodipodi:namedview xmlns:sodipodi=\"s\"/><path d=\"M1 1 L2 2\"/>");
    EXPECT_EQ(points(r), (Pts{{{1, 1}, {2, 2}}}));
}

// ---- Errors ----------------------------------------------------------------------------------

TEST(SvgErrors, UnknownPathCommand) {
    const std::string e = svg_error("<svg>\n  <path d=\"M0 0 X5 5\"/>\n</svg>");
    EXPECT_NE(e.find("t.svg:2:"), std::string::npos) << e;
    EXPECT_NE(e.find("unknown path command 'X'"), std::string::npos) << e;
    EXPECT_NE(e.find("character 6"), std::string::npos) << e;
}

TEST(SvgErrors, MalformedXmlNamesTheLine) {
    const std::string e = svg_error("<svg>\n<path d=\"M0 0 L1 1\">\n</svg>\n");
    EXPECT_NE(e.find("t.svg:3:"), std::string::npos) << e;
    EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
    EXPECT_NE(svg_error("<svg><path d=\"M0 0\"").find("malformed XML"), std::string::npos);
}

TEST(SvgErrors, PathDataErrors) {
    EXPECT_NE(svg_error(doc("<path d=\"L0 0\"/>")).find("must begin with a moveto"), std::string::npos);
    EXPECT_NE(svg_error(doc("<path d=\"M0 0 L5\"/>")).find("expected a number"), std::string::npos);
    EXPECT_NE(svg_error(doc("<path d=\"M0 0 A5 5 0 2 1 3 3\"/>")).find("arc flag"), std::string::npos);
    EXPECT_NE(svg_error(doc("<path d=\"M0 0 L5 5 Z 3\"/>")).find("after closepath"), std::string::npos);
    EXPECT_NE(svg_error(doc("<path/>")).find("missing attribute 'd'"), std::string::npos);
}

TEST(SvgErrors, ElementAndAttributeErrors) {
    EXPECT_NE(svg_error(doc("<text>hi</text>")).find("<text>: unsupported element"), std::string::npos);
    EXPECT_NE(svg_error(doc("<use href=\"#a\"/>")).find("unsupported element"), std::string::npos);
    EXPECT_NE(svg_error(doc("<rect width=\"10mm\" height=\"5\"/>")).find("units such as mm"), std::string::npos);
    EXPECT_NE(svg_error(doc("<rect width=\"-1\" height=\"5\"/>")).find("negative"), std::string::npos);
    EXPECT_NE(svg_error(doc("<rect height=\"5\"/>")).find("missing attribute 'width'"), std::string::npos);
    EXPECT_NE(svg_error(doc("<circle r=\"-5\"/>")).find("negative radius"), std::string::npos);
    EXPECT_NE(svg_error(doc("<polyline points=\"0 0 1\"/>")).find("odd number"), std::string::npos);
    EXPECT_NE(svg_error(doc("<path transform=\"spin(3)\" d=\"M0 0 L1 1\"/>")).find("unknown transform function"),
              std::string::npos);
    EXPECT_NE(svg_error(doc("<path transform=\"rotate(1 2)\" d=\"M0 0 L1 1\"/>")).find("wrong number of arguments"),
              std::string::npos);
    EXPECT_NE(svg_error(doc("<path transform=\"scale(2\" d=\"M0 0 L1 1\"/>")).find("missing ')'"), std::string::npos);
    EXPECT_NE(svg_error("<html/>").find("root element is not <svg>"), std::string::npos);
    EXPECT_NE(svg_error(doc("<g/>")).find("nothing to draw"), std::string::npos);
    EXPECT_NE(svg_error(doc("<path d=\"M0 0 L1 1\"/>", " viewBox=\"0 0 10\"")).find("viewBox"), std::string::npos);
    EXPECT_NE(input_error([] {
                  SvgOptions o;
                  o.scale = 0;
                  import_svg(doc("<path d=\"M0 0 L1 1\"/>"), "t.svg", o);
              }).find("--scale"),
              std::string::npos);
}

TEST(Svg, ViewBoxWithLongFractionalNumbers) {
    // Attribute values longer than the small-string buffer once dangled in the number scanner;
    // real files (e.g. drawings exported by Inkscape) carry such viewBoxes.
    const Imported r = svg("<path d=\"M 1434.979 0.25 L 1000.125 946.875\"/>", 1, false,
                           " viewBox=\"0.000000 0.000000 1434.979000 947.000000\"");
    EXPECT_EQ(points(r), (Pts{{{1435, 0}, {1000, 947}}}));
}
