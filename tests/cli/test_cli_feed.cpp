// `decas run --feed/--accel` through the command: the options' errors (exit 2, a message, no
// output), the tick=clock step file `decas check` accepts, the report's feed keys and the aims
// of issue 7 on bundled examples, the G-code F words as the feed.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decas/test/command.hpp"
#include "decas/test/command_folder.hpp"

namespace {

namespace fs = std::filesystem;

using Result = decas::test::CommandResult;  // status, stdout and stderr
using decas::test::slurp;

Result run(const std::string& arguments) {
    return decas::test::run_command(std::string(DECAS_BINARY) + " " + arguments + " 2>&1");
}

const std::string kExamples = DECAS_EXAMPLES_DIR;
const std::string kFlower = kExamples + "/paths/flower.json";
const std::string kShapes = kExamples + "/gcode/shapes.ngc";
// A clock of 1 MHz keeps the governed runs of the tests short (a few million clocks); the feeds
// stay far below one BLU per clock.
const std::string kClock = " --clock-hz 1000000";

class CliFeed : public decas::test::CommandFolder {};

TEST_F(CliFeed, BadFeedOptionsAreStatusTwoWithAMessageAndWriteNothing) {
    const fs::path fast = write("fast.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[1000]],"feed":2000000}]})");
    const fs::path rational = write("rational.json", R"({"format":"decas-path/1","axes":["X","Y"],"segments":[{"bezier":[[1000,0],[1000,1000],[0,1000]],"weights":[2,1,2]}]})");
    struct Case { std::string arguments, message; };
    const std::vector<Case> cases = {
        {kFlower + " --feed 5000", "--feed needs --accel A"},
        {kFlower + " --accel 50000", "flower.json: a feed run (--accel) needs --feed F (BLU/s): the path has no feed of its own"},
        {kFlower + " --clock-hz 1000000", "--clock-hz needs --feed F and --accel A"},
        {kFlower + " --rapid-feed 100 --accel 5", "needs --feed F (BLU/s): the path has no feed of its own"},
        {kFlower + " --feed 0 --accel 50000", "--feed 0: must be a number > 0 (BLU/s)"},
        {kFlower + " --feed -5 --accel 50000", "--feed -5: must be a number > 0"},
        {kFlower + " --feed nan --accel 50000", "--feed nan: must be a number > 0"},
        {kFlower + " --feed inf --accel 50000", "--feed inf: must be a number > 0"},
        {kFlower + " --feed 5000 --accel 0", "--accel 0: must be a number > 0 (BLU/s^2)"},
        {kFlower + " --feed 5000 --accel -1", "--accel -1: must be a number > 0"},
        {kFlower + " --feed 5000 --accel 50000 --clock-hz 0", "--clock-hz 0: must be a number > 0 (Hz)"},
        {kFlower + " --feed 5000 --accel 50000 --rapid-feed -3", "--rapid-feed -3: must be a number > 0"},
        {kFlower + " --feed 5000 --accel 50000 --clock-hz 4000", "--feed 5000: more than one BLU per clock"},
        {kFlower + " --feed 50000000 --accel 50000", "--feed 5e+07: more than one BLU per clock"},
        {kFlower + " --feed 500 --accel 50000 --clock-hz 4000 --rapid-feed 5000", "--rapid-feed 5000: more than one BLU per clock"},
        {fast.string() + " --accel 50000" + kClock, "segment 0: its feed 2e+06 BLU/s is more than one BLU per clock at 1000000 Hz"},
        {kFlower + " --feed 5000 --accel 50000 --interpolator chords", "--feed applies only to --interpolator decas"},
        {kFlower + " --accel 50000 --chord-tolerance 0.5", "--accel applies only to --interpolator decas"},
        {kFlower + " --feed 5000 --accel 50000 --mode paper", "--feed needs --mode exact"},
        // flower.json is of degree 7 on 2 axes: no governed core holds it (the (5, 2) one is the
        // 2-axis core), or this decas has no verilator backend at all; refused either way.
        {kFlower + " --feed 5000 --accel 50000 --backend verilator", "--backend verilator"},
        {kFlower + " --feed 5000 --accel 50000 --backend fpga", "--backend: unknown backend 'fpga'"},
        {kFlower + " --feed 5000 --accel 50000 --datapath serial --backend verilator", "--datapath serial needs --backend model"},
        {kFlower + " --datapath serial", "--datapath applies only to a feed run without --card"},
        {kFlower + " --feed 5000 --accel 50000 --datapath wide", "--datapath"},
        {kFlower + " --feed 5000 --accel 50000 --junction-deviation -1", "--junction-deviation -1: must be a finite number >= 0"},
        {kFlower + " --feed 5000 --accel 50000 --normal-accel 0", "--normal-accel 0: must be a number > 0 (BLU/s^2)"},
        {kFlower + " --junction-deviation 2", "--junction-deviation needs --feed F and --accel A"},
        // The governor takes no rational segments yet: arcs are cubics in a feed run, and
        // rational ones are refused, asked for or read.
        {kShapes + " --feed 5000 --accel 50000 --arcs rational", "--arcs rational: the feed governor (--feed) takes no rational segments yet"},
        {rational.string() + " --feed 5000 --accel 50000", "rational.json: segment 0: rational (\"weights\"): the feed governor (--feed)"},
        {kShapes + " --mode paper --arcs rational", "--arcs rational: paper mode (--mode paper)"},
        {kShapes + " --arcs circles", "--arcs: unknown form 'circles' (rational or cubic)"},
        // flower.json: at most 63702 step records, 70658 iterations, whose clocks the measurement keeps.
        {kFlower + " --feed 5000 --accel 50000 --max-steps 65000" + kClock,
         "a feed run keeps the clock of every iteration (8 bytes each) to measure the feed: 70658 iterations, more than --max-steps 65000"},
    };
    for (const Case& c : cases) {
        const Result r = run("run " + c.arguments + outputs("bad"));
        EXPECT_EQ(r.status, 2) << c.arguments << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << ": " << r.output;
        EXPECT_EQ(entries(), (std::vector<std::string>{"fast.json", "rational.json"})) << c.arguments;
    }
    // A value that is not a number is the option parser's usage error, status 2 too.
    const Result r = run("run " + kFlower + " --feed fast --accel 5" + outputs("bad"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("--feed"), std::string::npos) << r.output;
    EXPECT_EQ(entries(), (std::vector<std::string>{"fast.json", "rational.json"}));
}

TEST_F(CliFeed, AFeedRunWritesAClockStepFileThatCheckAccepts) {
    const Result r = run("run " + kFlower + " --feed 5000 --accel 50000" + kClock + outputs("flower"));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string steps = slurp(dir_ / "flower.steps");
    EXPECT_EQ(steps.rfind("# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=1000000\n# mode=exact\n", 0), 0U)
        << steps.substr(0, 200);
    const auto run_report = report("flower");
    EXPECT_EQ(run_report["closure_error"], 0.0);
    EXPECT_LE(run_report["max_contour_error"].get<double>(), 0.7072);
    EXPECT_LE(run_report["max_axis_error"].get<double>(), 0.5);

    const Result c = run("check " + kFlower + " " + (dir_ / "flower.steps").string() + " --report " + (dir_ / "check.json").string());
    ASSERT_EQ(c.status, 0) << c.output;
    const auto checked = report("check");
    EXPECT_EQ(checked["clock_hz"], 1e6);
    EXPECT_EQ(checked["time_s"], run_report["time_s"]);
    EXPECT_EQ(checked["iterations"], run_report["iterations"]);
    EXPECT_EQ(checked["steps"], run_report["steps"]);
    EXPECT_EQ(checked["max_contour_error"], run_report["max_contour_error"]);
    EXPECT_EQ(checked["closure_error"], 0.0);

    // A step moved past its segment's clocks is caught by check.
    const std::string timing = "# segment=1 ";
    const std::size_t at = steps.find(timing);
    ASSERT_NE(at, std::string::npos);
    const std::size_t first_tick = steps.find("first_tick=", at) + 11;
    const std::string broken = steps.substr(0, first_tick) + "1" + steps.substr(steps.find(' ', first_tick));
    write("broken.steps", broken);
    const Result b = run("check " + kFlower + " " + (dir_ / "broken.steps").string());
    EXPECT_EQ(b.status, 2) << b.output;
    EXPECT_NE(b.output.find("broken.steps: line 6: segment timing: first_tick=1 leaves segment 0 fewer clocks"), std::string::npos)
        << b.output;

    // Without a feed option nothing changes: tick=iteration, no clock keys.
    const Result plain = run("run " + kFlower + outputs("plain"));
    ASSERT_EQ(plain.status, 0) << plain.output;
    EXPECT_EQ(slurp(dir_ / "plain.steps").rfind("# decas-steps/1 axes=2 tick=iteration\n# start=0,0\n# mode=exact\n", 0), 0U);
    EXPECT_FALSE(report("plain").contains("clock_hz"));
    EXPECT_FALSE(report("plain").contains("feed_window_max_deviation"));
}

// The aims of issue 7 on bundled examples: the feed within 1 % (rms 0.3 %) of the commanded feed
// over the cruise windows, the run within 0.5 % of the planned time.
void expect_aims_met(const nlohmann::json& report, const std::string& what) {
    for (const char* key : {"clock_hz", "time_s", "ideal_time_s", "feed_window_max_deviation", "feed_window_rms_deviation",
                            "max_path_accel", "feed_windows", "feed_caps"}) {
        EXPECT_TRUE(report.contains(key)) << what << ": " << key;
    }
    ASSERT_TRUE(report["feed_window_max_deviation"].is_number()) << what;
    EXPECT_GT(report["feed_windows"].get<int>(), 20) << what;
    EXPECT_LE(report["feed_window_max_deviation"].get<double>(), 0.01) << what;
    EXPECT_LE(report["feed_window_rms_deviation"].get<double>(), 0.003) << what;
    const double time = report["time_s"].get<double>(), ideal = report["ideal_time_s"].get<double>();
    EXPECT_NEAR(time, ideal, 0.005 * ideal) << what;
    EXPECT_LE(report["max_path_accel"].get<double>(), 1.02 * report["accel"].get<double>()) << what;
    EXPECT_EQ(report["closure_error"], 0.0) << what;
}

TEST_F(CliFeed, TheFeedAimsAreMetOnBundledExamples) {
    Result r = run("run " + kFlower + " --feed 5000 --accel 50000" + kClock + outputs("flower"));
    ASSERT_EQ(r.status, 0) << r.output;
    expect_aims_met(report("flower"), "flower.json");
    EXPECT_NE(slurp(dir_ / "flower.svg").find("speed along the path"), std::string::npos);
    r = run("run " + kExamples + "/paths/helix3d.json --feed 3000 --accel 20000" + kClock + outputs("helix"));
    ASSERT_EQ(r.status, 0) << r.output;
    expect_aims_met(report("helix"), "helix3d.json");
}

TEST_F(CliFeed, TheSerialDatapathRunsItsOwnClockAndCap) {
    // flower.json (degree 7, 2 axes) on the serial core (7, 2, 20, 0): 44 clocks per iteration
    // (docs/governor.md 3.2). At 400 kHz the serial cap lowers five segments that one iteration
    // per clock does not; the run keeps its own plan, and the lattice path is the parallel run's.
    const std::string clock = " --clock-hz 400000";
    const Result r = run("run " + kFlower + " --feed 5000 --accel 50000 --datapath serial" + clock + outputs("serial"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("serial core (DEGREE, AXES, M_MAX, FRAC_BITS) = (7, 2, 20, 0): 44 clocks per iteration"),
              std::string::npos)
        << r.output;
    const auto serial = report("serial");
    EXPECT_EQ(serial["datapath"], "serial");
    EXPECT_EQ(serial["clocks_per_iteration"], 44);
    EXPECT_FALSE(serial["feed_caps"].empty());
    expect_aims_met(serial, "flower.json, serial");
    const Result p = run("run " + kFlower + " --feed 5000 --accel 50000" + clock + outputs("parallel"));
    ASSERT_EQ(p.status, 0) << p.output;
    const auto parallel = report("parallel");
    EXPECT_EQ(parallel["datapath"], "parallel");
    EXPECT_EQ(parallel["clocks_per_iteration"], 1);
    EXPECT_TRUE(parallel["feed_caps"].empty());
    EXPECT_GT(serial["ideal_time_s"].get<double>(), parallel["ideal_time_s"].get<double>());
    EXPECT_EQ(serial["steps"], parallel["steps"]);
    // The lattice path (the steps without their clocks) is the same.
    const auto moves = [](const std::string& text) {
        std::string out;
        std::istringstream in(text);
        for (std::string line; std::getline(in, line);) {
            if (line.empty() || line[0] == '#') continue;
            out += line.substr(line.find(' ') + 1) + "\n";
        }
        return out;
    };
    EXPECT_EQ(moves(slurp(dir_ / "serial.steps")), moves(slurp(dir_ / "parallel.steps")));
}

TEST_F(CliFeed, GcodeFeedWordsAreTheFeedWithOnlyAnAcceleration) {
    // shapes.ngc programs F1200 (mm/min) = 20 mm/s = 2000 BLU/s at 100 BLU/mm.
    const Result r = run("run " + kShapes + " --gcode builtin --accel 50000" + kClock + outputs("shapes"));
    ASSERT_EQ(r.status, 0) << r.output;
    const auto shapes = report("shapes");
    EXPECT_NEAR(shapes["feed"].get<double>(), 2000, 1e-6);
    expect_aims_met(shapes, "shapes.ngc");
    // --feed below the F words lowers every segment; the planned time grows accordingly.
    const Result slow = run("run " + kShapes + " --gcode builtin --accel 50000 --feed 1000" + kClock + outputs("slow"));
    ASSERT_EQ(slow.status, 0) << slow.output;
    EXPECT_EQ(report("slow")["feed"], 1000.0);
    EXPECT_GT(report("slow")["ideal_time_s"].get<double>(), 1.5 * shapes["ideal_time_s"].get<double>());
}

TEST_F(CliFeed, JunctionDeviationAndNormalAccelerationSlowThePlan) {
    // shapes.ngc has corners: a junction deviation of 0 stops at every one of them, a normal
    // acceleration limit slows its tight curves; both take longer than the defaults.
    const Result base = run("run " + kShapes + " --gcode builtin --accel 50000" + kClock + outputs("base"));
    ASSERT_EQ(base.status, 0) << base.output;
    const double ideal = report("base")["ideal_time_s"].get<double>();
    const Result stops = run("run " + kShapes + " --gcode builtin --accel 50000 --junction-deviation 0" + kClock + outputs("stops"));
    ASSERT_EQ(stops.status, 0) << stops.output;
    EXPECT_GT(report("stops")["ideal_time_s"].get<double>(), ideal);
    const Result curves = run("run " + kShapes + " --gcode builtin --accel 50000 --normal-accel 2000" + kClock + outputs("curves"));
    ASSERT_EQ(curves.status, 0) << curves.output;
    EXPECT_GT(report("curves")["ideal_time_s"].get<double>(), ideal);
    expect_aims_met(report("curves"), "shapes.ngc --normal-accel 2000");
}

TEST_F(CliFeed, SegmentsTooSlowForOneIterationPerClockAreCappedAndReported) {
    // At 8 kHz, 5000 BLU/s asks for 0.625 BLU per clock: more than the short iterations of some
    // flower.json segments give at one iteration per clock.
    const Result r = run("run " + kFlower + " --feed 5000 --accel 50000 --clock-hz 8000" + outputs("capped"));
    ASSERT_EQ(r.status, 0) << r.output;
    const auto capped = report("capped");
    ASSERT_TRUE(capped["feed_caps"].is_array());
    ASSERT_FALSE(capped["feed_caps"].empty());
    EXPECT_NE(r.output.find("feed capped on " + std::to_string(capped["feed_caps"].size()) + " segments"), std::string::npos)
        << r.output;
    for (const auto& cap : capped["feed_caps"]) {
        EXPECT_EQ(cap["requested"], 5000.0);
        EXPECT_GT(cap["capped"].get<double>(), 0.0);
        EXPECT_LT(cap["capped"].get<double>(), 5000.0);
        EXPECT_LT(cap["segment"].get<int>(), 8);
    }
    // The capped segments cruise at their caps, and the windows measure against those.
    expect_aims_met(capped, "flower.json at 8 kHz");
}

}  // namespace
