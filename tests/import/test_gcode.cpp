// test_gcode.cpp -- G-code words and codes against hand-worked segments, LinuxCNC's documented
// examples, and every error case.
#include <numbers>

#include "test_helpers.hpp"

using namespace decas;
using namespace decas::import;
using namespace decas::import::testing;

namespace {

Imported gcode(const std::string& text, std::map<char, double> steps = {}) {
    GcodeOptions options;
    options.steps_per_mm = std::move(steps);
    options.fraction_bits = 0;  // these tests check the importer's geometry on whole-BLU points
    // Arcs as cubics (--arcs cubic): these tests check the cubic approximation; rational arcs,
    // the default, are test_rational_arcs.cpp's.
    options.arcs = ArcForm::Cubic;
    return import_gcode(text, "t.ngc", options);
}

std::string gcode_error(const std::string& text) {
    return input_error([&] { gcode(text); });
}

Segment seg(std::vector<Point> pts, bool rapid = false) {
    Segment s;
    s.points = std::move(pts);
    s.rapid = rapid;
    return s;
}

}  // namespace

TEST(Gcode, RapidFromOriginIsMarkedRapidWithoutFeed) {
    const Imported r = gcode("G0 X1 Y2\n");
    ASSERT_EQ(r.path.segments.size(), 1u);
    EXPECT_EQ(r.path.axes, (std::vector<std::string>{"X", "Y"}));
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0}, {100, 200}}));
    EXPECT_TRUE(r.path.segments[0].rapid);
    EXPECT_FALSE(r.path.segments[0].feed);
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_EQ(r.notes[0].source, "line 1");
    EXPECT_FALSE(r.notes[0].approximation_error);
}

TEST(Gcode, LinearMoveCarriesFeedInBluPerSecond) {
    const Imported r = gcode("G1 X10 F600\n");  // 600 mm/min = 10 mm/s = 1000 BLU/s
    ASSERT_EQ(r.path.segments.size(), 1u);
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0}, {1000, 0}}));
    EXPECT_FALSE(r.path.segments[0].rapid);
    ASSERT_TRUE(r.path.segments[0].feed);
    EXPECT_NEAR(*r.path.segments[0].feed, 1000.0, 1e-9);
}

TEST(Gcode, FeedWithDifferentAxisScalesFollowsTheDirection) {
    const Imported r = gcode("G1 X1 Y1 F60\n", {{'X', 800}, {'Y', 400}});
    ASSERT_EQ(r.path.segments.size(), 1u);
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0}, {800, 400}}));
    // 1 mm/s along a sqrt(2) mm chord that is sqrt(800^2+400^2) BLU long.
    EXPECT_NEAR(*r.path.segments[0].feed, std::hypot(800.0, 400.0) / std::sqrt(2.0), 1e-9);
}

TEST(Gcode, StepsPerMmPerAxisAndZAxisWhenUsed) {
    const Imported r = gcode("G1 X1 Y1 Z1 F60\n", {{'X', 800}, {'Y', 800}, {'Z', 400}});
    EXPECT_EQ(r.path.axes, (std::vector<std::string>{"X", "Y", "Z"}));
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0, 0}, {800, 800, 400}}));
}

TEST(Gcode, InchesG20AndMillimetresG21) {
    const Imported r = gcode("G20 G0 X1\nG21 G0 X1\n");
    ASSERT_EQ(r.path.segments.size(), 2u);
    EXPECT_EQ(r.path.segments[0].points.back(), (Point{2540, 0}));
    EXPECT_EQ(r.path.segments[1].points.back(), (Point{100, 0}));
}

TEST(Gcode, IncrementalG91AndAbsoluteG90) {
    const Imported r = gcode("G91 G0 X1\nX1 Y1\nG90 X0\n");
    ASSERT_EQ(r.path.segments.size(), 3u);
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0}, {100, 0}}));
    EXPECT_EQ(r.path.segments[1].points, (std::vector<Point>{{100, 0}, {200, 100}}));
    EXPECT_EQ(r.path.segments[2].points, (std::vector<Point>{{200, 100}, {0, 100}}));
}

TEST(Gcode, CommentsLineNumbersPercentCaseAndSpaces) {
    const Imported r = gcode("%\n(header comment)\nn10 g1 x 1 0 (inline) y5 ; rest\n\n  N20 G0 X0 Y0\n%\nthis is ignored\n");
    ASSERT_EQ(r.path.segments.size(), 2u);
    EXPECT_EQ(r.path.segments[0].points.back(), (Point{1000, 500}));
    EXPECT_EQ(r.notes[0].source, "line 3");
    EXPECT_EQ(r.notes[1].source, "line 5");
}

TEST(Gcode, M2AndM30EndTheProgram) {
    EXPECT_EQ(gcode("G0 X1\nM2\nG0 X5 S9\n").path.segments.size(), 1u);
    EXPECT_EQ(gcode("G0 X1\nM30\nnonsense\n").path.segments.size(), 1u);
}

TEST(Gcode, AcceptedNoOpCodes) {
    EXPECT_EQ(gcode("G17 G21 G90 G91.1 G94 G40 G49 G54 G80\nG0 X1\n").path.segments.size(), 1u);
}

TEST(Gcode, RoundingToNearestBluAndZeroLengthPiecesDropped) {
    const Imported r = gcode("G1 X0.004 Y0.006\nG1 X0.001 Y0.006\nG1 X1 Y0\n");
    ASSERT_EQ(r.path.segments.size(), 2u);
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0}, {0, 1}}));
    EXPECT_EQ(r.path.segments[1].points, (std::vector<Point>{{0, 1}, {100, 0}}));
    EXPECT_EQ(r.notes[1].source, "line 3");
}

// ---- Arcs ------------------------------------------------------------------------------------

TEST(Gcode, G3QuarterArcWithinToleranceOfTheCircle) {
    const Imported r = gcode("G0 X10\nG3 X0 Y10 I-10 J0 F600\n");  // centre (0,0), r = 1000 BLU
    ASSERT_GE(r.path.segments.size(), 2u);
    EXPECT_TRUE(r.path.segments[0].rapid);
    EXPECT_EQ(r.path.segments[1].points.front(), (Point{1000, 0}));
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{0, 1000}));
    expect_continuous(r.path);
    for (std::size_t i = 1; i < r.path.segments.size(); ++i) {
        const Segment& s = r.path.segments[i];
        EXPECT_EQ(s.degree(), 3);
        ASSERT_TRUE(r.notes[i].approximation_error);
        EXPECT_LE(*r.notes[i].approximation_error, kApproximationTolerance);
        EXPECT_NE(r.notes[i].source.find("line 2"), std::string::npos);
        EXPECT_NEAR(*s.feed, 1000.0, 1.0);
        const double dev = max_deviation(s, [](const DPoint& p) { return std::fabs(std::hypot(p[0], p[1]) - 1000); });
        EXPECT_LE(dev, kApproximationTolerance + rounding_bound(2));
        // Counter-clockwise: y grows, x shrinks along the arc.
        EXPECT_GE(s.points.back()[1], s.points.front()[1]);
    }
}

TEST(Gcode, G2IsClockwise) {
    // From (10,0) clockwise around the origin to (0,10): three quarters, through (0,-10).
    const Imported r = gcode("G0 X10\nG2 X0 Y10 I-10 J0\n");
    double min_y = 0;
    for (const auto& s : r.path.segments)
        for (const auto& p : s.points) min_y = std::min<double>(min_y, p[1]);
    EXPECT_LT(min_y, -990);
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{0, 1000}));
}

TEST(Gcode, FullCircleWhenEndEqualsStartAndTurnsP) {
    const Imported one = gcode("G0 X10\nG2 X10 Y0 I-10\n");
    const Imported two = gcode("G0 X10\nG2 X10 Y0 I-10 P2\n");
    EXPECT_EQ(one.path.segments.back().points.back(), (Point{1000, 0}));
    const std::size_t arcs1 = one.path.segments.size() - 1, arcs2 = two.path.segments.size() - 1;
    EXPECT_GE(arcs1, 4u);
    EXPECT_EQ(arcs2, 2 * arcs1);
    for (const auto& s : two.path.segments)
        if (!s.rapid)
            EXPECT_LE(max_deviation(s, [](const DPoint& p) { return std::fabs(std::hypot(p[0], p[1]) - 1000); }),
                      kApproximationTolerance + rounding_bound(2));
}

TEST(Gcode, AbsoluteArcCentreG901) {
    const Imported a = gcode("G0 X20 Y10\nG90.1 G3 X10 Y20 I10 J10\n");
    const Imported b = gcode("G0 X20 Y10\nG91.1 G3 X10 Y20 I-10 J0\n");
    EXPECT_EQ(a.path, b.path);
}

TEST(Gcode, RadiusFormShortAndLongArc) {
    // Chord (0,0)-(10,0), R 10: centre (5, +-8.66).
    const Imported short_arc = gcode("G3 X10 Y0 R10\n");
    const Imported long_arc = gcode("G3 X10 Y0 R-10\n");
    auto min_y = [](const Imported& r) {
        double m = 1e9;
        for (const auto& s : r.path.segments)
            for (int i = 0; i <= 50; ++i) m = std::min(m, bezier_point(as_double(s), i / 50.0)[1]);
        return m;
    };
    EXPECT_NEAR(min_y(short_arc), (std::sqrt(75.0) - 10) * 100, 1.0);   // about -134
    EXPECT_NEAR(min_y(long_arc), (-std::sqrt(75.0) - 10) * 100, 1.0);   // about -1866
    for (const auto& s : long_arc.path.segments)
        EXPECT_LE(max_deviation(s, [](const DPoint& p) { return std::fabs(std::hypot(p[0] - 500, p[1] + std::sqrt(75.0) * 100) - 1000); }),
                  kApproximationTolerance + rounding_bound(2));
}

TEST(Gcode, HelicalArcWithZ) {
    const Imported r = gcode("G2 X10 Y0 Z-5 I5 J0\n");  // half circle around (5,0), Z 0 -> -5
    EXPECT_EQ(r.path.axes.size(), 3u);
    EXPECT_EQ(r.path.segments.front().points.front(), (Point{0, 0, 0}));
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{1000, 0, -500}));
    for (std::size_t i = 0; i < r.path.segments.size(); ++i) {
        EXPECT_LE(*r.notes[i].approximation_error, kApproximationTolerance);
        const double dev = max_deviation(r.path.segments[i], [](const DPoint& p) {
            // On the helix: radius 500 around (500, 0), z = -500 * (angle travelled) / pi.
            const double angle = std::atan2(p[1], p[0] - 500);  // from pi down to 0 through +pi/2
            const double travelled = std::numbers::pi - angle;
            const double dz = p[2] - (-500 * travelled / std::numbers::pi);
            return std::hypot(std::hypot(p[0] - 500, p[1]) - 500, dz);
        });
        EXPECT_LE(dev, kApproximationTolerance + rounding_bound(3) + 0.05);
    }
    // Clockwise from (0,0) around (500,0) passes through the top (500, 500).
    double max_y = -1e9;
    for (const auto& s : r.path.segments)
        for (const auto& p : s.points) max_y = std::max<double>(max_y, p[1]);
    EXPECT_GT(max_y, 495);
}

TEST(Gcode, SlightRadiusMismatchIsASpiralWithinTolerance) {
    const Imported r = gcode("G0 X10\nG3 X0 Y10.004 I-10 J0\n");
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{0, 1000}));
    for (std::size_t i = 1; i < r.notes.size(); ++i) EXPECT_LE(*r.notes[i].approximation_error, kApproximationTolerance);
}

// ---- Splines ---------------------------------------------------------------------------------

TEST(Gcode, G5LinuxCncDocumentedCurvyN) {
    // LinuxCNC G-code reference, G5: "G90 G17 / G0 X0 Y0 / G5 I0 J3 P0 Q-3 X1 Y1", then a
    // second G5 without I J that continues smoothly: "G5 P0 Q-3 X2 Y2".
    const Imported r = gcode("G90 G17\nG0 X0 Y0\nG5 I0 J3 P0 Q-3 X1 Y1\nG5 P0 Q-3 X2 Y2\nM2\n");
    ASSERT_EQ(r.path.segments.size(), 2u);  // the G0 to the origin has no motion
    EXPECT_EQ(r.path.segments[0], seg({{0, 0}, {0, 300}, {100, -200}, {100, 100}}));
    // Implicit I J = -(P Q) of the previous G5 = (0, 3).
    EXPECT_EQ(r.path.segments[1], seg({{100, 100}, {100, 400}, {200, -100}, {200, 200}}));
    EXPECT_FALSE(r.notes[0].approximation_error);
}

TEST(Gcode, G5InInchesAndIncremental) {
    const Imported r = gcode("G20 G91\nG5 I1 J0 P0 Q1 X2 Y0\n", {{'X', 10}, {'Y', 10}});
    EXPECT_EQ(r.path.segments[0].points, (std::vector<Point>{{0, 0}, {254, 0}, {508, 254}, {508, 0}}));
}

TEST(Gcode, G51LinuxCncDocumentedQuadratic) {
    // LinuxCNC G-code reference, G5.1: "G90 G17 / G0 X-2 Y4 / G5.1 X2 I2 J-8 / M2".
    const Imported r = gcode("G90 G17\nG0 X-2 Y4\nG5.1 X2 I2 J-8\nM2\n");
    ASSERT_EQ(r.path.segments.size(), 2u);
    EXPECT_TRUE(r.path.segments[0].rapid);
    EXPECT_EQ(r.path.segments[1], seg({{-200, 400}, {0, -400}, {200, 400}}));
}

TEST(Gcode, G52PolynomialNurbsIsExactBezier) {
    // Order 3, five control points (current point + 4), all weights 1: LinuxCNC knots
    // 0 0 0 1 2 3 3 3 -> three quadratic Bezier pieces, exactly.
    const Imported r = gcode("G5.2 L3\nX0 Y10\nX10 Y10\nX10 Y0\nX20 Y0\nG5.3\n");
    ASSERT_EQ(r.path.segments.size(), 3u);
    for (const auto& s : r.path.segments) EXPECT_EQ(s.degree(), 2);
    for (const auto& n : r.notes) EXPECT_FALSE(n.approximation_error);
    // Boehm by hand: P0 (0,0) P1 (0,10) P2 (10,10) P3 (10,0) P4 (20,0), knots 0 0 0 1 2 3 3 3.
    // Insert 1: Q1 = P1, Q2 = (P1+P2)/2 = (5,10); insert 2: ... pieces join at
    // (P1+P2)/2 and (P2+P3)/2; interior controls P2-halfway, see expected points.
    EXPECT_EQ(r.path.segments[0], seg({{0, 0}, {0, 1000}, {500, 1000}}));
    EXPECT_EQ(r.path.segments[1], seg({{500, 1000}, {1000, 1000}, {1000, 500}}));
    EXPECT_EQ(r.path.segments[2], seg({{1000, 500}, {1000, 0}, {2000, 0}}));
}

TEST(Gcode, G52OrderL2IsOrder3AsInLinuxcnc) {
    // LinuxCNC's interpreter sends G5.2 L2 to NURBS_FEED as order 3 (the differential test of
    // the two readers found it); the builtin read it as order 2, a polyline.
    const Imported l2 = gcode("G5.2 L2\nX0 Y10\nX10 Y10\nX10 Y0\nX20 Y0\nG5.3\n");
    const Imported l3 = gcode("G5.2 L3\nX0 Y10\nX10 Y10\nX10 Y0\nX20 Y0\nG5.3\n");
    ASSERT_EQ(l2.path.segments.size(), 3u);
    EXPECT_EQ(l2.path.segments, l3.path.segments);
}

TEST(Gcode, G52LinuxCncDocumentedRationalExample) {
    // LinuxCNC G-code reference, G5.2 example (last weight 2: rational, approximated).
    const Imported r = gcode("G0 X0 Y0\nF10\nG5.2 P1 L3\nX0 Y1 P1\nX2 Y2 P1\nX2 Y0 P1\nX0 Y0 P2\nG5.3\nM2\n",
                             {{'X', 1000}, {'Y', 1000}});
    ASSERT_GE(r.path.segments.size(), 3u);
    EXPECT_EQ(r.path.segments.front().points.front(), (Point{0, 0}));
    EXPECT_EQ(r.path.segments.back().points.back(), (Point{0, 0}));
    expect_continuous(r.path);
    for (const auto& n : r.notes) {
        ASSERT_TRUE(n.approximation_error);
        EXPECT_LE(*n.approximation_error, kApproximationTolerance);
        EXPECT_NE(n.source.find("G5.2"), std::string::npos);
    }
    for (const auto& s : r.path.segments) ASSERT_TRUE(s.feed);
}

// ---- Errors ----------------------------------------------------------------------------------

TEST(GcodeErrors, UnsupportedWordNamesLineAndColumn) {
    const std::string e = gcode_error("G0 X1\nG1 X2\nM62 P1\n");
    EXPECT_NE(e.find("t.ngc:3:1"), std::string::npos) << e;
    EXPECT_NE(e.find("M62"), std::string::npos) << e;
    const std::string s = gcode_error("G1 X2 E1000\n");
    EXPECT_NE(s.find("t.ngc:1:7: unsupported word 'E'"), std::string::npos) << s;
    const std::string p = gcode_error("G64 P0.01 G1 X5\n");
    EXPECT_NE(p.find("t.ngc:1:1: put G4 or G64 on a line of its own"), std::string::npos) << p;
}

TEST(Gcode, MachineSettingsOfACamHeaderLeaveThePathAlone) {
    // Spindle, tool, coolant, path blending and dwell are accepted and change no segment.
    const std::string motion = "G0 X1 Y1\nG1 X3 Y1 F300\nG2 X5 Y3 I0 J2\n";
    const std::string header = "G21 G90 G17 G40 G49 G80 G54\nG64 P0.01 Q0.01\nG61\nT1 M6\nS12000 M3\nM8\nG4 P1.5\n";
    const std::string footer = "M5\nM9\nM1\nM30\n";
    EXPECT_EQ(gcode(header + motion + footer).path, gcode(motion).path);
}

TEST(GcodeErrors, UnsupportedCodes) {
    EXPECT_NE(gcode_error("G41 D1\n").find("t.ngc:1:1: unsupported G code G41"), std::string::npos);
    EXPECT_NE(gcode_error("G18\n").find("G17"), std::string::npos);
    EXPECT_NE(gcode_error("G0 X1 A5\n").find("unsupported word 'A'"), std::string::npos);
    EXPECT_NE(gcode_error("G2 X1 I1 K1\n").find("'K'"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X#1\n").find("parameters"), std::string::npos);
    EXPECT_NE(gcode_error("/G1 X1\n").find("block delete"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X1 Q2\n").find("'Q' is not allowed"), std::string::npos);
}

TEST(GcodeErrors, BadNumbersAndSyntax) {
    EXPECT_NE(gcode_error("G1 X-\n").find("t.ngc:1:5: bad number after 'X'"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X\n").find("bad number after 'X'"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X1.2.3\n").find("t.ngc:1:8: unexpected character '.'"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X1 (open\n").find("unclosed comment"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X1 X2\n").find("twice"), std::string::npos);
    EXPECT_NE(gcode_error("G0 G1 X1\n").find("two motion codes"), std::string::npos);
    EXPECT_NE(gcode_error("X1\n").find("without a motion mode"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X1 F0\n").find("F must be positive"), std::string::npos);
    EXPECT_NE(gcode_error("G1.5 X1\n").find("unsupported G code"), std::string::npos);
}

TEST(GcodeErrors, ArcErrors) {
    EXPECT_NE(gcode_error("G2 X10 Y0\n").find("needs I and/or J, or R"), std::string::npos);
    EXPECT_NE(gcode_error("G2 I5\n").find("at least one axis word"), std::string::npos);
    EXPECT_NE(gcode_error("G2 X10 R5 I5\n").find("R together with I or J"), std::string::npos);
    EXPECT_NE(gcode_error("G2 X0 Y0 R5\n").find("end point equal"), std::string::npos);
    EXPECT_NE(gcode_error("G2 X10 R2\n").find("smaller than half"), std::string::npos);
    EXPECT_NE(gcode_error("G2 X10 Y0 I3\n").find("radius to end of arc differs"), std::string::npos);
    EXPECT_NE(gcode_error("G2 X10 I5 P0\n").find("number of turns"), std::string::npos);
}

TEST(GcodeErrors, SplineErrors) {
    EXPECT_NE(gcode_error("G5 P1 Q1 X2 Y2\n").find("must follow another G5"), std::string::npos);
    EXPECT_NE(gcode_error("G5 I1 P1 Q1 X2 Y2\n").find("both I and J, or neither"), std::string::npos);
    EXPECT_NE(gcode_error("G5 I1 J1 X2 Y2\n").find("needs both P and Q"), std::string::npos);
    EXPECT_NE(gcode_error("G5 I1 J1 P1 Q1 X2 Y2 Z1\n").find("X and Y only"), std::string::npos);
    EXPECT_NE(gcode_error("G1 X1\nG5 P1 Q1 X2 Y2\n").find("must follow another G5"), std::string::npos);
    EXPECT_NE(gcode_error("G5.1 X2 Y2\n").find("not zero"), std::string::npos);
    EXPECT_NE(gcode_error("G5.1 X2 Y2 I0 J0\n").find("not zero"), std::string::npos);
    EXPECT_NE(gcode_error("G5.2 L3\nX1 Y1\nX2 Y0\n").find("missing G5.3"), std::string::npos);
    EXPECT_NE(gcode_error("G5.2 L4\nX1 Y1\nX2 Y0\nG5.3\n").find("t.ngc:4:1: NURBS block of order 4 needs at least 4"),
              std::string::npos);
    EXPECT_NE(gcode_error("G5.2 L17\n").find("from 2 to 16"), std::string::npos);
    EXPECT_NE(gcode_error("G5.2\nX1 Y1 P0\n").find("weight P must be positive"), std::string::npos);
    EXPECT_NE(gcode_error("G5.2\nG1 X1\n").find("inside a G5.2"), std::string::npos);
    EXPECT_NE(gcode_error("G5.3\n").find("without a G5.2"), std::string::npos);
    EXPECT_NE(gcode_error("G91 G5.2\n").find("G91"), std::string::npos);
}

TEST(GcodeErrors, RangeAndEmptyPrograms) {
    const std::string range = gcode_error("G0 X1\nG0 X100000\n");
    EXPECT_NE(range.find("line 2"), std::string::npos) << range;
    EXPECT_NE(range.find("2^23"), std::string::npos) << range;
    EXPECT_NE(gcode_error("(nothing)\nG21\n").find("no motion"), std::string::npos);
}

TEST(GcodeOptions, StepsPerMmParsing) {
    const auto m = parse_steps_per_mm("X=800,Y=800,z=400");
    EXPECT_EQ(m.at('X'), 800);
    EXPECT_EQ(m.at('Z'), 400);
    EXPECT_NE(input_error([] { parse_steps_per_mm("X=800,Q=1"); }).find("unknown axis"), std::string::npos);
    EXPECT_NE(input_error([] { parse_steps_per_mm("X=abc"); }).find("bad number"), std::string::npos);
    EXPECT_NE(input_error([] { parse_steps_per_mm("X=-1"); }).find("bad number"), std::string::npos);
    EXPECT_NE(input_error([] { parse_steps_per_mm("X800"); }).find("AXIS=NUMBER"), std::string::npos);
    EXPECT_NE(input_error([] { parse_steps_per_mm("X=1,X=2"); }).find("twice"), std::string::npos);
}
