// `decas run --interpolator chords` end to end: the chord baseline's step file, report and
// plot, `check` measuring its step file like the cascade's, and the option errors (exit 2,
// nothing written).
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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

const std::string kFlower = std::string(DECAS_EXAMPLES_DIR) + "/paths/flower.json";
const std::string kShapes = std::string(DECAS_EXAMPLES_DIR) + "/gcode/shapes.ngc";

class CliChords : public decas::test::CommandFolder {};

TEST_F(CliChords, RunWritesTheSameFilesAndCheckMeasuresThemAlike) {
    for (const std::string& input : {kFlower, kShapes}) {
        const Result r = run("run " + input + " --interpolator chords --chord-tolerance 0.25 " + outputs("c"));
        ASSERT_EQ(r.status, 0) << r.output;
        EXPECT_NE(r.output.find("(chords, model backend)"), std::string::npos) << r.output;
        const auto report = nlohmann::json::parse(slurp(dir_ / "c.json"));
        EXPECT_EQ(report["interpolator"], "chords");
        EXPECT_TRUE(report["mode"].is_null());
        EXPECT_EQ(report["chord_tolerance"], 0.25);
        EXPECT_GT(report["chords"].get<int>(), 10);
        EXPECT_EQ(report["closure_error"], 0.0);
        // Bresenham (0.5 per minor axis) + rounded chord ends (0.5 per axis) + the tolerance.
        const double axes = static_cast<double>(report["axes"].size());
        EXPECT_LE(report["max_contour_error"].get<double>(), 0.5 * std::sqrt(axes - 1) + 0.5 * std::sqrt(axes) + 0.25);
        EXPECT_NE(slurp(dir_ / "c.steps").find("\n# interpolator=chords chord_tolerance=0.25 chords="), std::string::npos);
        EXPECT_NE(slurp(dir_ / "c.svg").find("chords, tolerance 0.25 BLU"), std::string::npos);

        // The chord run reads arcs as rational segments, as check does by default.
        const Result c = run("check " + input + " " + (dir_ / "c.steps").string() + " --report " +
                             (dir_ / "k.json").string());
        ASSERT_EQ(c.status, 0) << c.output;
        const auto checked = nlohmann::json::parse(slurp(dir_ / "k.json"));
        EXPECT_EQ(checked["interpolator"], "chords");
        EXPECT_EQ(checked["chords"], report["chords"]);
        EXPECT_EQ(checked["closure_error"], report["closure_error"]);
        EXPECT_EQ(checked["max_contour_error"], report["max_contour_error"]);
        EXPECT_EQ(checked["steps"], report["steps"]);
        EXPECT_EQ(checked["iterations"], report["iterations"]);
    }
}

TEST_F(CliChords, DefaultIsTheCascadeAndTheDefaultToleranceIsATenth) {
    Result r = run("run " + kFlower + " " + outputs("d"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "d.json"))["interpolator"], "decas");
    EXPECT_EQ(slurp(dir_ / "d.steps").find("interpolator"), std::string::npos);
    r = run("run " + kFlower + " --interpolator chords " + outputs("c"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "c.json"))["chord_tolerance"], 0.1);
}

TEST_F(CliChords, OptionErrorsExitTwoAndWriteNothing) {
    const struct {
        std::string options, message;
    } cases[] = {
        {"--interpolator chords --chord-tolerance 0", "--chord-tolerance 0: must be a number > 0"},
        {"--interpolator chords --chord-tolerance -0.5", "--chord-tolerance -0.5: must be a number > 0"},
        {"--interpolator chords --chord-tolerance nan", "must be a number > 0"},
        {"--interpolator chords --chord-tolerance 1e-300", "--chord-tolerance 1e-300: finer than the finest taken, 0.001 BLU"},
        {"--interpolator chords --chord-tolerance abc", "--chord-tolerance"},
        {"--chord-tolerance 0.1", "--chord-tolerance applies only to --interpolator chords"},
        {"--interpolator decas --chord-tolerance 0.1", "--chord-tolerance applies only to --interpolator chords"},
        {"--interpolator chords --mode exact", "--mode applies only to --interpolator decas"},
        {"--interpolator chords --m 12", "--m applies only to --interpolator decas"},
        {"--interpolator chords --backend verilator", "--backend applies only to --interpolator decas"},
        {"--interpolator lines", "--interpolator"},
    };
    for (const auto& c : cases) {
        const Result r = run("run " + kFlower + " " + c.options + " " + outputs("e"));
        EXPECT_EQ(r.status, 2) << c.options << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.options << ": " << r.output;
        EXPECT_TRUE(empty()) << c.options;
    }
}

TEST_F(CliChords, MaxStepsLimitsTheChordRun) {
    const Result r = run("run " + kFlower + " --interpolator chords --max-steps 100 " + outputs("m"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("more than --max-steps 100"), std::string::npos) << r.output;
    EXPECT_TRUE(empty());
}

}  // namespace
