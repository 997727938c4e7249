// Fractional control points and exact subdivision through the command (docs/algorithm.md 4.7,
// 4.8): --fraction-bits on imports and decas-path/1 inputs, --m-max on run and check.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decas/test/command.hpp"
#include "decas/test/command_folder.hpp"

namespace {

using decas::test::slurp;

decas::test::CommandResult run(const std::string& arguments) {
    return decas::test::run_command(std::string(DECAS_BINARY) + " " + arguments + " 2>&1");
}

const std::string kExamples = DECAS_EXAMPLES_DIR;
const std::string kDrawing = kExamples + "/svg/drawing.svg";
const std::string kFlower = kExamples + "/paths/flower.json";

class CliFraction : public decas::test::CommandFolder {};

TEST_F(CliFraction, ImportsKeepEightFractionBitsUnlessTold) {
    const auto fine = dir_ / "fine.json";
    ASSERT_EQ(run("convert " + kDrawing + " -o " + fine.string()).status, 0);
    EXPECT_NE(slurp(fine).find("\"fraction_bits\": 8"), std::string::npos);
    const auto whole = dir_ / "whole.json";
    ASSERT_EQ(run("convert " + kDrawing + " --fraction-bits 0 -o " + whole.string()).status, 0);
    EXPECT_EQ(slurp(whole).find("fraction_bits"), std::string::npos);
    // Refused before anything is written.
    const auto bad = run("convert " + kDrawing + " --fraction-bits 17 -o " + (dir_ / "bad.json").string());
    EXPECT_EQ(bad.status, 2);
    EXPECT_NE(bad.output.find("--fraction-bits"), std::string::npos) << bad.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad.json"));
}

// Arcs as cubics (--arcs cubic): the report's contour error does not yet measure a rational
// segment against its rational curve (model/analysis reads the control points as a polynomial
// Bezier); RationalArcsRunAndCheckLandingExactly covers the default.
TEST_F(CliFraction, AFractionalRunIsWithinTheLatticeLimitOfTheDrawingAndLandsExactly) {
    ASSERT_EQ(run("run " + kDrawing + " --arcs cubic" + outputs("fine")).status, 0);
    const nlohmann::json report = this->report("fine");
    EXPECT_EQ(report["closure_error"], 0.0);
    EXPECT_LE(report["max_contour_error"].get<double>(), 0.5 * std::sqrt(2.0) + 1e-9);
    // The step file checks against the fractional path it came from.
    ASSERT_EQ(run("convert " + kDrawing + " --arcs cubic -o " + (dir_ / "fine.json").string()).status, 0);
    const auto check = run("check " + (dir_ / "fine.json").string() + " " + (dir_ / "fine.steps").string() + " --report " +
                           (dir_ / "check.json").string());
    EXPECT_EQ(check.status, 0) << check.output;
}

TEST_F(CliFraction, RationalArcsRunAndCheckLandingExactly) {
    // The default: the drawing's arcs and circles are rational segments ("weights").
    const auto rational = dir_ / "rational.path.json", cubic = dir_ / "cubic.path.json";
    ASSERT_EQ(run("convert " + kDrawing + " -o " + rational.string()).status, 0);
    ASSERT_EQ(run("convert " + kDrawing + " --arcs cubic -o " + cubic.string()).status, 0);
    EXPECT_NE(slurp(rational).find("\"weights\":[1073741824,"), std::string::npos);
    EXPECT_EQ(slurp(cubic).find("weights"), std::string::npos);
    ASSERT_EQ(run("run " + kDrawing + outputs("rational")).status, 0);
    // Bound to a name: a range-for over a member of the temporary report would read freed memory.
    const nlohmann::json report = this->report("rational");
    EXPECT_EQ(report["closure_error"], 0.0);
    for (const auto& segment : report["per_segment"]) EXPECT_EQ(segment["closure"], 0.0);
    const auto check = run("check " + rational.string() + " " + (dir_ / "rational.steps").string());
    EXPECT_EQ(check.status, 0) << check.output;
}

TEST_F(CliFraction, AWholeBluPathShiftedUpWritesTheSameStepFile) {
    ASSERT_EQ(run("run " + kFlower + outputs("whole")).status, 0);
    ASSERT_EQ(run("run " + kFlower + " --fraction-bits 8" + outputs("fine")).status, 0);
    EXPECT_FALSE(slurp(dir_ / "whole.steps").empty());
    EXPECT_EQ(slurp(dir_ / "whole.steps"), slurp(dir_ / "fine.steps"));
}

TEST_F(CliFraction, MMaxCutsSegmentsIntoExactPiecesThatCheckMeasuresAlike) {
    ASSERT_EQ(run("run " + kFlower + " --m-max 8" + outputs("cut")).status, 0);
    const nlohmann::json report = this->report("cut");
    ASSERT_TRUE(report.contains("subdivision"));
    const nlohmann::json& subdivision = report["subdivision"];
    EXPECT_EQ(subdivision["m_max"], 8);
    EXPECT_GT(subdivision["split_segments"].get<int>(), 0);
    EXPECT_GT(subdivision["pieces"].get<int>(), subdivision["segments_read"].get<int>());
    EXPECT_EQ(subdivision["rounding_bound"].get<double>(), 0.5 * std::sqrt(2.0));  // flower.json is whole BLU
    EXPECT_EQ(report["closure_error"], 0.0);
    for (const auto& segment : report["per_segment"]) {
        EXPECT_LE(segment["m"].get<int>(), 8);
        EXPECT_TRUE(segment.contains("piece_of"));
    }
    const auto check = run("check " + kFlower + " " + (dir_ / "cut.steps").string() + " --m-max 8 --report " +
                           (dir_ / "check.json").string());
    ASSERT_EQ(check.status, 0) << check.output;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "check.json"))["max_contour_error"], report["max_contour_error"]);
    // Without the same --m-max the step file does not fit the path: a clear error, exit 2.
    const auto mismatch = run("check " + kFlower + " " + (dir_ / "cut.steps").string());
    EXPECT_EQ(mismatch.status, 2) << mismatch.output;
    EXPECT_NE(mismatch.output.find("does not fit"), std::string::npos) << mismatch.output;
}

TEST_F(CliFraction, MMaxOutOfRangeIsRefused) {
    const auto result = run("run " + kFlower + " --m-max 0" + outputs("x"));
    EXPECT_EQ(result.status, 2);
    EXPECT_NE(result.output.find("--m-max"), std::string::npos) << result.output;
    EXPECT_TRUE(empty());
}

}  // namespace
