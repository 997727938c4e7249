// test_linuxcnc.cpp -- the LinuxCNC G-code reader: its motions, notes and errors, and the
// differential test against the builtin reader (docs/import.md, "The two readers").
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "decas/formats/io.hpp"
#include "decas/import/import.hpp"
#include "decas/import/linuxcnc.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/run.hpp"

namespace decas::import {
namespace {

namespace fs = std::filesystem;

class LinuxcncReader : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("decas-linuxcnc-test-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p) << text;
        return p.string();
    }

    fs::path dir_;
};

std::vector<CanonicalMove> builtin_moves(const std::string& file) {
    std::vector<CanonicalMove> moves;
    GcodeOptions options;
    // The motions are in mm whatever the scale; 1 BLU/mm keeps the builtin's own conversion of
    // arcs and rational NURBS (which the comparison does not need) cheap.
    options.default_steps_per_mm = 1;
    options.on_move = [&moves](const CanonicalMove& m) { moves.push_back(m); };
    (void)import_gcode(read_text_file(file), file, options);
    return moves;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b);

// LinuxCNC sends a motion code without axis words ("G0" alone) as a line to where the tool is;
// the builtin reader only sets the mode. Neither makes a segment of it: left out of the
// comparison (within 1e-9 mm: after G20 LinuxCNC's position goes through inches and back).
std::vector<CanonicalMove> without_standstills(const std::vector<CanonicalMove>& moves) {
    std::vector<CanonicalMove> out;
    for (const CanonicalMove& m : moves)
        if (!(m.kind == CanonicalMove::Kind::Line && distance(m.start, m.end) <= 1e-9)) out.push_back(m);
    return out;
}

// "" when both readers read the same motions: end points within 1e-9 mm, arcs with the same
// centre and turns, splines with the same control points, weights and order.
std::string compare_moves(const std::vector<CanonicalMove>& builtin_all, const std::vector<CanonicalMove>& linuxcnc_all) {
    constexpr double kTolerance = 1e-9;
    const std::vector<CanonicalMove> builtin = without_standstills(builtin_all);
    const std::vector<CanonicalMove> linuxcnc = without_standstills(linuxcnc_all);
    std::ostringstream why;
    if (builtin.size() != linuxcnc.size()) {
        why << "builtin " << builtin.size() << " motions, LinuxCNC " << linuxcnc.size();
        return why.str();
    }
    for (std::size_t i = 0; i < builtin.size(); ++i) {
        const CanonicalMove& b = builtin[i];
        const CanonicalMove& l = linuxcnc[i];
        why << "motion " << i << " (line " << b.line << "): ";
        if (b.kind != l.kind || b.rapid != l.rapid) return why.str() + "kind differs";
        if (distance(b.end, l.end) > kTolerance) return why.str() + "end differs";
        if (b.feed.has_value() != l.feed.has_value() ||
            (b.feed && std::fabs(*b.feed - *l.feed) > 1e-12 * std::max(1.0, std::fabs(*l.feed))))
            return why.str() + "feed differs";
        if (b.kind == CanonicalMove::Kind::Arc) {
            if (distance(b.centre, l.centre) > kTolerance) return why.str() + "centre differs";
            if (b.rotation != l.rotation)
                return why.str() + "turns differ: " + std::to_string(b.rotation) + " vs " + std::to_string(l.rotation);
        }
        if (b.kind == CanonicalMove::Kind::Nurbs) {
            if (b.order != l.order || b.control.size() != l.control.size())
                return why.str() + "order or size differs: builtin " + std::to_string(b.order) + "/" +
                       std::to_string(b.control.size()) + ", LinuxCNC " + std::to_string(l.order) + "/" +
                       std::to_string(l.control.size()) + " (line " + std::to_string(l.line) + ")";
            for (std::size_t k = 0; k < b.control.size(); ++k) {
                if (distance(b.control[k], l.control[k]) > kTolerance) return why.str() + "control point differs";
                if (std::fabs(b.weights[k] - l.weights[k]) > kTolerance) return why.str() + "weight differs";
            }
        }
        why.str("");
    }
    return "";
}

// ---- The reader -----------------------------------------------------------------------------

TEST_F(LinuxcncReader, MotionsInMachineCoordinatesWithOffsetsFromLinuxcnc) {
    // G92 shifts the program origin: the motion stays continuous in machine coordinates.
    const std::string f = write("offsets.ngc", "G21 G90 F600\nG1 X10\nG92 X0\nG1 X5\nG55 G10 L2 P2 X100\nG0 X1\nM2\n");
    const CanonicalProgram p = interpret_with_linuxcnc(f, {});
    ASSERT_EQ(p.moves.size(), 3u);
    EXPECT_NEAR(p.moves[0].end[0], 10, 1e-12);
    EXPECT_NEAR(p.moves[1].start[0], 10, 1e-12);
    EXPECT_NEAR(p.moves[1].end[0], 15, 1e-12);  // G92: program X5 is machine X15
    EXPECT_NEAR(p.moves[2].end[0], 111, 1e-12);  // G55 origin at 100, G92 still 10
    EXPECT_TRUE(p.moves[2].rapid);
    ASSERT_TRUE(p.moves[0].feed.has_value());
    EXPECT_DOUBLE_EQ(*p.moves[0].feed, 600);
}

TEST_F(LinuxcncReader, ArcsInEveryPlaneWithTurns) {
    const std::string f = write("arcs.ngc",
                                "G21 G90 F100\nG17 G2 X0 Y0 I5 J0 P3\nG18 G3 X10 Z0 I5 K0\nG19 G2 Y4 Z0 J2 K0 X10\nM2\n");
    const CanonicalProgram p = interpret_with_linuxcnc(f, {});
    ASSERT_EQ(p.moves.size(), 3u);
    EXPECT_EQ(p.moves[0].plane, 17);
    EXPECT_EQ(p.moves[0].rotation, -3);
    EXPECT_NEAR(p.moves[0].centre[0], 5, 1e-12);
    EXPECT_EQ(p.moves[1].plane, 18);
    EXPECT_EQ(p.moves[1].rotation, 1);
    EXPECT_EQ(p.moves[2].plane, 19);
    const Imported imported = canonical_program_to_path(p, f, {});
    ASSERT_FALSE(imported.path.segments.empty());
    // The full circles of the first arc and the half circles: back at X10 Y4 Z0 in BLU.
    // The importer's default F = 8: the end is given in 2^-8 BLU, its lattice point is whole.
    ASSERT_EQ(imported.path.fraction_bits(), kImportFractionBits);
    const Point end = nearest_lattice_point(imported.path.segments.back().points.back(), kImportFractionBits);
    EXPECT_EQ(end, (Point{1000, 400, 0}));
}

namespace {

// A rational segment's own curve (its integers) at u, BLU, by Bernstein sums in long double.
std::vector<long double> rational_segment_at(const Segment& s, long double u) {
    const int d = s.degree();
    std::vector<long double> x(s.points.front().size(), 0);
    long double w = 0;
    for (int k = 0; k <= d; ++k) {
        long double b = std::pow(u, (long double)k) * std::pow(1 - u, (long double)(d - k));
        for (int j = 0; j < k; ++j) b = b * (d - j) / (j + 1);
        for (std::size_t a = 0; a < x.size(); ++a) x[a] += b * s.weights[k] * std::ldexp((long double)s.points[k][a], -s.fraction_bits);
        w += b * s.weights[k];
    }
    for (long double& c : x) c /= w;
    return x;
}

}  // namespace

// ARC_FEED in each plane becomes rational quadratics on the true circle (in its plane, 3D),
// and the run lands on the programmed end.
TEST_F(LinuxcncReader, ArcsInEveryPlaneAreRationalQuadraticsOnTheCircle) {
    const std::string f = write("arcs.ngc",
                                "G21 G90 F100\nG17 G2 X0 Y0 I5 J0 P3\nG18 G3 X10 Z0 I5 K0\nG19 G2 Y4 Z0 J2 K0 X10\nM2\n");
    const Imported imported = import_gcode_linuxcnc(f, {}, {});
    ASSERT_EQ(imported.path.segments.size(), 12u + 2u + 2u);
    struct Circle {
        std::array<long double, 3> centre;
        long double radius;
        int normal;
    };
    for (std::size_t i = 0; i < imported.path.segments.size(); ++i) {
        SCOPED_TRACE(i);
        const Segment& s = imported.path.segments[i];
        ASSERT_TRUE(s.rational());
        EXPECT_EQ(s.degree(), 2);
        const Circle c = i < 12 ? Circle{{500, 0, 0}, 500, 2} : i < 14 ? Circle{{500, 0, 0}, 500, 1} : Circle{{1000, 200, 0}, 200, 0};
        for (int j = 0; j <= 32; ++j) {
            const std::vector<long double> p = rational_segment_at(s, j / 32.0L);
            long double r2 = 0;
            for (int a = 0; a < 3; ++a) r2 += (p[a] - c.centre[a]) * (p[a] - c.centre[a]);
            EXPECT_NEAR((double)std::sqrt(r2), (double)c.radius, 5e-3);
            EXPECT_NEAR((double)p[c.normal], (double)c.centre[c.normal], 5e-3);
        }
    }
    const RunResult run = run_path(imported.path, RunOptions{});
    Point position = imported.path.start();
    for (const StepRecord& step : run.steps)
        for (int a = 0; a < 3; ++a) position[a] += step.step[a];
    EXPECT_EQ(position, (Point{1000, 400, 0}));
}

// G5.2 with unequal weights: rational Bezier spans from both readers alike.
TEST_F(LinuxcncReader, RationalNurbsAreTheSameRationalSpansAsTheBuiltinReaders) {
    const std::string program = "G21 G90 F100\nG0 X0 Y0\nG5.2 X0 Y0 P1 L3\nX1 Y3 P2.5\nX4 Y3 P0.5\nX5 Y0 P1\nX8 Y-1 P3\nG5.3\nM2\n";
    const std::string f = write("nurbs.ngc", program);
    const Imported linuxcnc = import_gcode_linuxcnc(f, {}, {});
    const Imported builtin = import_gcode(program, f, GcodeOptions{});
    EXPECT_EQ(linuxcnc.path, builtin.path);
    std::size_t rational = 0;
    for (const Segment& s : linuxcnc.path.segments) rational += s.rational() ? 1 : 0;
    EXPECT_EQ(rational, 4u);
}

TEST_F(LinuxcncReader, MachineCommandsAreNotesOfTheSegmentTheyPrecede) {
    const std::string f = write("notes.ngc", "G21 F100\nM3 S1200\nM8\nG1 X1\nG4 P0.5\n(MSG, hello)\nG1 X2\nM5 M9\nM2\n");
    const Imported imported = import_gcode_linuxcnc(f, {}, {});
    ASSERT_EQ(imported.notes.size(), 2u);
    auto joined = [](const std::vector<std::string>& v) {
        std::string s;
        for (const auto& x : v) s += x + "\n";
        return s;
    };
    const std::string first = joined(imported.notes[0].machine), second = joined(imported.notes[1].machine);
    EXPECT_NE(first.find("line 2: spindle 0 speed 1200 rpm"), std::string::npos) << first;
    EXPECT_NE(first.find("clockwise (M3)"), std::string::npos) << first;
    EXPECT_NE(first.find("line 3: flood coolant on"), std::string::npos) << first;
    EXPECT_NE(second.find("line 5: dwell 0.5 s"), std::string::npos) << second;
    EXPECT_NE(second.find("line 6: message: "), std::string::npos) << second;
    EXPECT_NE(second.find("hello"), std::string::npos) << second;
    EXPECT_NE(second.find("spindle 0 off"), std::string::npos) << second;  // after the last motion
    EXPECT_NE(second.find("flood coolant off"), std::string::npos) << second;
}

TEST_F(LinuxcncReader, RejectedProgramCarriesLinuxcncMessageFileAndLine) {
    const std::string f = write("bad.ngc", "G21\nG1 X1 F10\nG2 X3 Y0 R0.1\nM2\n");
    const std::string message = [&] {
        try {
            interpret_with_linuxcnc(f, {});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    }();
    EXPECT_NE(message.find(f + ":3: LinuxCNC: "), std::string::npos) << message;
    EXPECT_NE(message.find("adius"), std::string::npos) << message;  // LinuxCNC's own words
}

TEST_F(LinuxcncReader, SubroutinePathAndNothingWrittenNextToTheInput) {
    fs::create_directories(dir_ / "subs");
    write("subs/square.ngc", "o<square> sub\nG1 X#1\nG1 Y#1\no<square> endsub\nM2\n");
    const std::string f = write("main.ngc", "G21 F100\no<square> call [4]\nM2\n");
    EXPECT_THROW(interpret_with_linuxcnc(f, {}), InputError);  // not found without the path
    LinuxcncOptions options;
    options.subroutine_path = {(dir_ / "subs").string()};
    const CanonicalProgram p = interpret_with_linuxcnc(f, options);
    ASSERT_EQ(p.moves.size(), 2u);
    EXPECT_NEAR(p.moves[1].end[1], 4, 1e-12);
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"main.ngc", "subs"}));
}

TEST_F(LinuxcncReader, RejectedSplineBlockLeavesNothingForTheNextProgram) {
    // librs274 keeps G5.2 control points in a static: a program rejected at G5.3 (too few
    // points for the order) must not hand them to the next program of the process.
    const std::string bad = write("few.ngc", "G21 F100\nG5.2 L4 P1\nX1 Y1 P1\nG5.3\nM2\n");
    EXPECT_THROW(interpret_with_linuxcnc(bad, {}), InputError);
    const std::string missing_weight = write("weight.ngc", "G21 F100\nG5.2 L3 P1\nX1 Y1 P1\nX2 Y0\nX3 Y1 P1\nG5.3\nM2\n");
    EXPECT_THROW(interpret_with_linuxcnc(missing_weight, {}), InputError);
    const std::string good = write("good.ngc", "G21 F100\nG5.2 L3 P1\nX1 Y1 P1\nX2 Y0 P1\nG5.3\nM2\n");
    const CanonicalProgram p = interpret_with_linuxcnc(good, {});
    ASSERT_EQ(p.moves.size(), 1u);
    EXPECT_EQ(p.moves[0].control.size(), 3u);
}

TEST_F(LinuxcncReader, EndlessLoopIsRefused) {
    const std::string f = write("loop.ngc", "#1=0\no100 while [1]\n#1=[#1+1]\no100 endwhile\nM2\n");
    LinuxcncOptions options;
    options.max_blocks = 10000;  // the default (5e6) takes seconds
    const std::string message = [&] {
        try {
            interpret_with_linuxcnc(f, options);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    }();
    EXPECT_NE(message.find("runs beyond 10000 blocks"), std::string::npos) << message;
}

// ---- The differential test ------------------------------------------------------------------

TEST_F(LinuxcncReader, BundledExamplesReadAlikeByBothReaders) {
    int compared = 0;
    for (const auto& e : fs::directory_iterator(fs::path(DECAS_EXAMPLES_DIR) / "gcode")) {
        const std::string f = e.path().string();
        SCOPED_TRACE(f);
        EXPECT_EQ(compare_moves(builtin_moves(f), interpret_with_linuxcnc(f, {}).moves), "");
        ++compared;
    }
    std::printf("differential: %d bundled examples compared\n", compared);
    EXPECT_GT(compared, 0);
}

// LinuxCNC's shipped programs that both readers accept (the builtin reads few: no parameters,
// subroutines, other planes, ...).
TEST_F(LinuxcncReader, ShippedProgramsBothAcceptReadAlike) {
    const fs::path ncfiles = "/usr/share/linuxcnc/ncfiles";
    if (!fs::is_directory(ncfiles)) GTEST_SKIP() << "no " << ncfiles;
    int programs = 0, both = 0;
    for (const auto& e : fs::recursive_directory_iterator(ncfiles)) {
        if (!e.is_regular_file() || e.path().extension() != ".ngc") continue;
        ++programs;
        const std::string f = e.path().string();
        std::vector<CanonicalMove> builtin, linuxcnc;
        try {
            builtin = builtin_moves(f);
            LinuxcncOptions options;
            options.subroutine_path = {(ncfiles / "remap_lib" / "common_nc_subs").string()};
            linuxcnc = interpret_with_linuxcnc(f, options).moves;
        } catch (const InputError&) {
            continue;
        }
        SCOPED_TRACE(f);
        EXPECT_EQ(compare_moves(builtin, linuxcnc), "");
        ++both;
    }
    std::printf("differential: %d shipped programs, %d accepted by both readers and compared\n", programs, both);
    EXPECT_GT(both, 0);
}

// A random program in the builtin's subset: G0/G1, G2/G3 with I J or R and P turns (G17),
// G5 (with and without I J), G5.1, G5.2 blocks (weights on every point), G20/G21, G90/G91.
std::string random_program(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> coord(-50, 50), offset(-20, 20), weight(0.2, 5);
    std::uniform_int_distribution<int> pick(0, 9), turns(1, 3), order(2, 5), points(0, 5);
    std::ostringstream out;
    out.precision(6);
    out << std::fixed;
    bool inch = rng() % 2, incremental = false;
    out << (inch ? "G20" : "G21") << " G17 G90 F500\n";
    auto v = [&](double x) { return inch ? x / 25.4 : x; };
    double x = 0, y = 0;  // program units, absolute, tracked only in G90 for R arcs
    bool after_g5 = false;
    for (int n = 0; n < 12; ++n) {
        const int what = pick(rng);
        if (what == 0) {
            inch = !inch;
            out << (inch ? "G20\n" : "G21\n");
            x = 0, y = 0;
            out << "G90 G0 X0 Y0\n";
            incremental = false;
            after_g5 = false;
            continue;
        }
        if (what == 1) {
            incremental = !incremental;
            out << (incremental ? "G91\n" : "G90\n");
            continue;
        }
        const double tx = v(coord(rng)), ty = v(coord(rng));
        const double ex = incremental ? tx - x : tx, ey = incremental ? ty - y : ty;
        bool cubic = false;
        if (what <= 3) {
            out << (what == 2 ? "G0" : "G1") << " X" << ex << " Y" << ey << " Z" << (incremental ? 0.0 : v(coord(rng) / 10)) << "\n";
        } else if (what == 4) {  // I J arc around a centre, end on its circle
            const double cx = x + v(offset(rng)), cy = y + v(offset(rng));
            const double r = std::hypot(x - cx, y - cy), a = std::uniform_real_distribution<double>(0, 6.283)(rng);
            const double px = cx + r * std::cos(a), py = cy + r * std::sin(a);
            out << (rng() % 2 ? "G2" : "G3") << " X" << (incremental ? px - x : px) << " Y" << (incremental ? py - y : py)
                << " I" << cx - x << " J" << cy - y << " P" << turns(rng) << "\n";
            x = px, y = py;
            after_g5 = false;
            continue;
        } else if (what == 5) {  // R arc, radius well above half the chord
            const double d = std::hypot(tx - x, ty - y);
            if (d < 1e-3) continue;
            const double r = (d / 2) * std::uniform_real_distribution<double>(1.05, 3)(rng) * (rng() % 2 ? 1 : -1);
            out << (rng() % 2 ? "G2" : "G3") << " X" << ex << " Y" << ey << " R" << r << "\n";
        } else if (what == 6) {
            if (after_g5 && rng() % 2) {
                out << "G5 X" << ex << " Y" << ey << " P" << v(offset(rng)) << " Q" << v(offset(rng)) << "\n";
            } else {
                out << "G5 X" << ex << " Y" << ey << " I" << v(offset(rng)) << " J" << v(offset(rng)) << " P"
                    << v(offset(rng)) << " Q" << v(offset(rng)) << "\n";
            }
            cubic = true;
        } else if (what == 7) {
            out << "G5.1 X" << ex << " Y" << ey << " I" << v(offset(rng)) << " J" << v(offset(rng)) << "\n";
        } else {
            if (incremental) {
                out << "G90\n";
                incremental = false;
            }
            const int l = order(rng);
            const int count = std::max(l, 3) + points(rng);  // with the current one; L2 is order 3
            out << "G5.2 L" << l << " P" << weight(rng) << "\n";
            double px = x, py = y;
            for (int k = 1; k < count; ++k) {
                px = v(coord(rng)), py = v(coord(rng));
                out << "X" << px << " Y" << py << " P" << weight(rng) << "\n";
            }
            out << "G5.3\n";
            x = px, y = py;
            after_g5 = false;
            continue;
        }
        x = tx, y = ty;
        after_g5 = cubic;
    }
    out << "M2\n";
    return out.str();
}

TEST_F(LinuxcncReader, GeneratedProgramsReadAlikeByBothReaders) {
    std::mt19937_64 rng(20261215);  // fixed: the same corpus every run
    constexpr int kPrograms = 1000;
    int compared = 0, rejected_by_both = 0, motions = 0;
    for (int i = 0; i < kPrograms; ++i) {
        const std::string text = random_program(rng);
        const std::string f = write("random.ngc", text);
        std::vector<CanonicalMove> builtin, linuxcnc;
        std::string builtin_error, linuxcnc_error;
        try {
            builtin = builtin_moves(f);
        } catch (const InputError& e) {
            builtin_error = e.what();
        }
        try {
            linuxcnc = interpret_with_linuxcnc(f, {}).moves;
        } catch (const InputError& e) {
            linuxcnc_error = e.what();
        }
        if (!builtin_error.empty() || !linuxcnc_error.empty()) {
            EXPECT_FALSE(builtin_error.empty() != linuxcnc_error.empty())
                << "program " << i << ": builtin: " << builtin_error << "\nLinuxCNC: " << linuxcnc_error << "\n" << text;
            ++rejected_by_both;
            if (std::getenv("DECAS_SHOW_REJECTED")) std::printf("rejected %d: %s\n%s\n", i, linuxcnc_error.c_str(), text.c_str());
            continue;
        }
        const std::string why = compare_moves(builtin, linuxcnc);
        EXPECT_EQ(why, "") << "program " << i << ":\n" << text;
        if (!why.empty()) break;  // one program is enough to read
        ++compared;
        motions += static_cast<int>(builtin.size());
    }
    std::printf("differential: %d generated programs (seed 20261215), %d read alike (%d motions), %d rejected by both\n",
                kPrograms, compared, motions, rejected_by_both);
    EXPECT_GE(compared, 900);
}

}  // namespace
}  // namespace decas::import
