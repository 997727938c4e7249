// `decas run --card` through the command (docs/card.md, "decas run --card"): the options' errors
// (exit 2, a message, nothing written), a run through the card model to the path's end whose
// step file `decas check` accepts and whose report says what the link did, the same step file
// with corrupted frames, and a small queue (refused pushes, the same path).
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decas/test/command.hpp"
#include "decas/test/command_folder.hpp"

namespace {

namespace fs = std::filesystem;
using Result = decas::test::CommandResult;
using decas::test::slurp;

Result run(const std::string& arguments) {
    return decas::test::run_command(std::string(DECAS_BINARY) + " " + arguments + " 2>&1");
}

const std::string kExamples = DECAS_EXAMPLES_DIR;
// Three cubics on two axes, a closed loop from (0, 0).
const std::string kLoop =
    R"({"format":"decas-path/1","axes":["X","Y"],"segments":[{"bezier":[[0,0],[300,100],[500,400],[600,700]]},)"
    R"({"bezier":[[600,700],[700,1000],[400,1100],[200,1000]]},{"bezier":[[200,1000],[100,950],[0,500],[40,-30]]}]})";
const std::string kFeed = " --card --feed 400000 --accel 4e9";

class CliCard : public decas::test::CommandFolder {};

TEST_F(CliCard, BadCardOptionsAreStatusTwoWithAMessageAndWriteNothing) {
    const fs::path loop = write("loop.json", kLoop);
    const std::string l = loop.string();
    struct Case {
        std::string arguments, message;
    };
    const std::vector<Case> cases = {
        {l + " --step-len 2", "--step-len applies only to --card"},
        {l + " --feed 5000 --accel 5e6 --corrupt-frames 3", "--corrupt-frames applies only to --card"},
        {l + " --card", "--card needs --feed F and --accel A"},
        {l + " --card --feed 5000", "--feed needs --accel A"},
        {l + kFeed + " --mode paper", "--card needs --mode exact"},
        {l + kFeed + " --m 6", "--m does not apply to --card"},
        {l + kFeed + " --interpolator chords", "--card runs the cascade"},
        {l + kFeed + " --queue-depth 100", "--queue-depth 100: must be a power of two, 4 .. 16384 entries"},
        {l + kFeed + " --queue-depth 2", "--queue-depth 2: must be a power of two"},
        {l + kFeed + " --step-len 70000", "--step-len 70000: the card's settings are 16 bits"},
        {l + kFeed + " --dir-hold 1,2", "--dir-hold: 2 values; give one, or one per axis (3)"},
        {l + kFeed + " --corrupt-frames -1", "--corrupt-frames must be >= 0"},
        {l + kFeed + " --backend fpga", "--backend: unknown backend 'fpga'"},
        {kExamples + "/paths/helix3d.json" + kFeed, "helix3d.json: segment 5: degree 5, the card's DEGREE is 3"},
    };
    for (const Case& c : cases) {
        const Result r = run("run " + c.arguments + outputs("bad"));
        EXPECT_EQ(r.status, 2) << c.arguments << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << ": " << r.output;
        EXPECT_EQ(entries(), (std::vector<std::string>{"loop.json"})) << c.arguments;
    }
}

TEST_F(CliCard, TheCardModelRunsThePathToItsEndAndCheckAcceptsTheSteps) {
    const fs::path loop = write("loop.json", kLoop);
    const Result r = run("run " + loop.string() + kFeed + " --step-len 2 --step-space 2 --dir-setup 3 --dir-hold 1" + outputs("card"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("card: "), std::string::npos) << r.output;
    const std::string steps = slurp(dir_ / "card.steps");
    EXPECT_EQ(steps.rfind("# decas-steps/1 axes=2 tick=clock\n# start=0,0\n# clock_hz=48000000\n# mode=exact\n", 0), 0U)
        << steps.substr(0, 200);
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "card.json"));
    EXPECT_EQ(report["backend"], "model");
    EXPECT_EQ(report["final_positions"], (std::vector<std::int64_t>{40, -30}));  // the path's end
    EXPECT_EQ(report["closure_error"], 0.0);
    EXPECT_GT(report["link"]["frames"].get<int>(), 0);
    EXPECT_EQ(report["link"]["crc_errors"], 0);
    EXPECT_GT(report["card_clocks"].get<std::uint64_t>(), 0U);
    EXPECT_EQ(report["segments"], 3);
    const Result check = run("check " + loop.string() + " " + (dir_ / "card.steps").string());
    EXPECT_EQ(check.status, 0) << check.output;
}

TEST_F(CliCard, CorruptedFramesAreRetriedAndTheStepsDoNotChange) {
    const fs::path loop = write("loop.json", kLoop);
    ASSERT_EQ(run("run " + loop.string() + kFeed + outputs("clean")).status, 0);
    const Result r = run("run " + loop.string() + kFeed + " --corrupt-frames 12 --seed 5" + outputs("noisy"));
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "noisy.json"));
    EXPECT_EQ(report["link"]["corrupted_frames"], 12);
    EXPECT_EQ(report["link"]["crc_errors"], 12);
    EXPECT_EQ(report["link"]["retries"], 12);
    // ticks count from the start: the retries before it and while the queue is full change nothing
    EXPECT_EQ(slurp(dir_ / "noisy.steps"), slurp(dir_ / "clean.steps"));
    const nlohmann::json clean = nlohmann::json::parse(slurp(dir_ / "clean.json"));
    EXPECT_EQ(report["final_positions"], clean["final_positions"]);
    EXPECT_EQ(report["steps"], clean["steps"]);
    EXPECT_EQ(report["max_contour_error"], clean["max_contour_error"]);
}

TEST_F(CliCard, ASmallQueueRefusesPushesAndTheCardStillEndsThere) {
    const fs::path loop = write("loop.json", kLoop);
    const Result r = run("run " + loop.string() + kFeed + " --queue-depth 16" + outputs("small"));
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "small.json"));
    EXPECT_GT(report["link"]["refused_pushes"].get<int>(), 0);
    EXPECT_EQ(report["final_positions"], (std::vector<std::int64_t>{40, -30}));
}

}  // namespace
