// `decas run --card` through the command (docs/card.md, "decas run --card"): the options' errors
// (exit 2, a message, nothing written), a run through the card model to the path's end whose
// step file `decas check` accepts and whose report says what the link did, the same step file
// with corrupted frames, and a small queue (refused pushes, the same path).
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decas/card/pin_timing.hpp"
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
        {l + " --feed 5000 --accel 5e6 --hold-at 10", "--hold-at applies only to --card"},
        {l + kFeed + " --hold-at 100", "--hold-at needs --resume-at"},
        {l + kFeed + " --resume-at 100", "--resume-at needs --hold-at"},
        {l + kFeed + " --hold-at 100 --resume-at 50", "--resume-at must come after --hold-at"},
        {l + " --feed 5000 --accel 5e6 --override 50", "--override applies only to --card"},
        {l + kFeed + " --override 0", "--override 0: must be 1 .. 200 (percent)"},
        {l + kFeed + " --override 150", "--override 150 is above --max-override 100"},
        {l + kFeed + " --max-override 250", "--max-override 250: must be 100 .. 200"},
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
    // each piece is 9 profile words and its image, 5 bytes an entry, in PUSH frames of 13 + 5 n bytes
    EXPECT_GT(report["link"]["push_bytes"].get<int>(), 3 * 9 * 5);
    EXPECT_LT(report["link"]["push_bytes"].get<int>(), report["link"]["bytes"].get<int>());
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

// The --pins VCD replayed clock by clock into the step/dir stage's independent timing checker.
struct PinReplay {
    std::uint64_t clocks = 0, pulses = 0;
    std::optional<std::string> violation;
};
PinReplay replay_pins(const std::string& vcd, const std::vector<decas::card::AxisTiming>& timing) {
    long long period = 0;
    const std::size_t at = vcd.find("period_ps=");
    if (at != std::string::npos) period = std::stoll(vcd.substr(at + 10));
    PinReplay out;
    if (period <= 0) {
        out.violation = "no period_ps in the VCD";
        return out;
    }
    decas::card::PinTimingChecker checker(timing);
    std::uint32_t step = 0, dir = 0;
    std::uint64_t clock = 0;
    std::istringstream in(vcd.substr(vcd.find("$enddefinitions")));
    std::string line;
    std::getline(in, line);
    const auto advance_to = [&](std::uint64_t target) {
        for (; clock < target; ++clock) checker.cycle(step, dir);
    };
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        if (line[0] == '#') {
            advance_to(static_cast<std::uint64_t>(std::stoll(line.substr(1)) / period));
        } else if (line.size() >= 3 && (line[1] == 's' || line[1] == 'd')) {
            const int axis = std::stoi(line.substr(2));
            std::uint32_t& pins = line[1] == 's' ? step : dir;
            pins = line[0] == '1' ? (pins | (1U << axis)) : (pins & ~(1U << axis));
        }
    }
    advance_to(clock + 64);  // the last pulse ends
    out.clocks = checker.cycles();
    out.pulses = checker.pulses();
    out.violation = checker.violation();
    return out;
}

// The issue's rule: the step timing is never violated, checked on the card's pins (the VCD) by
// the checker that shares no code with the stage; and a stricter timing than the card was given
// is found violated (the check can fail).
TEST_F(CliCard, ThePinsVcdKeepsTheStepTimingTheCardWasGiven) {
    const fs::path loop = write("loop.json", kLoop);
    const Result r = run("run " + loop.string() + kFeed + " --step-len 3 --step-space 4 --dir-setup 5,6,7 --dir-hold 2" +
                         outputs("pins") + " --pins " + (dir_ / "pins.vcd").string());
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string vcd = slurp(dir_ / "pins.vcd");
    ASSERT_NE(vcd.find("$var wire 1 s0 step_0 $end"), std::string::npos) << vcd.substr(0, 400);
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "pins.json"));
    std::uint64_t steps = 0;
    for (const auto& s : report["steps"]) steps += s.get<std::uint64_t>();
    std::vector<decas::card::AxisTiming> given(3);
    for (int a = 0; a < 3; ++a) given[static_cast<std::size_t>(a)] = {3, 4, static_cast<std::uint32_t>(5 + a), 2, false, false};
    const PinReplay ok = replay_pins(vcd, given);
    std::printf("pins: %llu clocks replayed, %llu pulses, %s\n", static_cast<unsigned long long>(ok.clocks),
                static_cast<unsigned long long>(ok.pulses), ok.violation ? ok.violation->c_str() : "no violation");
    EXPECT_FALSE(ok.violation) << *ok.violation;
    EXPECT_EQ(ok.pulses, steps);
    EXPECT_GT(ok.pulses, 0U);
    std::vector<decas::card::AxisTiming> stricter = given;
    for (auto& t : stricter) t.step_len = 4;  // the pulses are 3 clocks long
    EXPECT_TRUE(replay_pins(vcd, stricter).violation);
}

// The step records of a step file without their ticks: the lattice path.
std::vector<std::string> lattice_path(const std::string& steps) {
    std::vector<std::string> out;
    std::istringstream in(steps);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        out.push_back(line.substr(line.find(' ') + 1));  // "tick segment d0 d1 ...": drop the tick
    }
    return out;
}

TEST_F(CliCard, AFeedHoldStopsAndResumesOnTheSameLatticePath) {
    const fs::path loop = write("loop.json", kLoop);
    ASSERT_EQ(run("run " + loop.string() + kFeed + outputs("plain")).status, 0);
    const Result r = run("run " + loop.string() + kFeed + " --hold-at 60000 --resume-at 200000" + outputs("held"));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string plain = slurp(dir_ / "plain.steps"), held = slurp(dir_ / "held.steps");
    EXPECT_NE(plain, held);  // the hold took time
    EXPECT_EQ(lattice_path(held), lattice_path(plain));
    EXPECT_GT(lattice_path(held).size(), 100U);
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "held.json"));
    EXPECT_EQ(report["final_positions"], (std::vector<std::int64_t>{40, -30}));
}

// The feed override (docs/card.md, "Feed override"): the same lattice path, its time stretched
// by FULL / E.
TEST_F(CliCard, TheFeedOverrideStretchesTheTimeAndKeepsTheLatticePath) {
    const fs::path loop = write("loop.json", kLoop);
    ASSERT_EQ(run("run " + loop.string() + kFeed + outputs("plain")).status, 0);
    Result r = run("run " + loop.string() + kFeed + " --override 50" + outputs("half"));
    ASSERT_EQ(r.status, 0) << r.output;
    // planned for 200 %, run at 100 %: the commanded feed, with the ramps a quarter as steep
    r = run("run " + loop.string() + kFeed + " --max-override 200 --override 100" + outputs("planned200"));
    ASSERT_EQ(r.status, 0) << r.output;
    const std::string plain = slurp(dir_ / "plain.steps");
    for (const char* name : {"half", "planned200"}) {
        const std::string steps = slurp(dir_ / (std::string(name) + ".steps"));
        EXPECT_EQ(lattice_path(steps), lattice_path(plain)) << name;
        const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / (std::string(name) + ".json")));
        EXPECT_EQ(report["final_positions"], (std::vector<std::int64_t>{40, -30})) << name;
    }
    // the report's override object: what was written, and E as the card's last status showed it
    const nlohmann::json half = nlohmann::json::parse(slurp(dir_ / "half.json"))["override"];
    EXPECT_EQ(half["percent"], 50);
    EXPECT_EQ(half["full"], 100);
    EXPECT_EQ(half["final_effective"], 50);
    const nlohmann::json planned = nlohmann::json::parse(slurp(dir_ / "planned200.json"))["override"];
    EXPECT_EQ(planned["full"], 200);
    EXPECT_EQ(planned["final_effective"], 100);
    EXPECT_GE(planned["ramp_clocks"].get<int>(), 1);
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "plain.json"))["override"]["final_effective"], 100);
    const auto clocks = [&](const char* name) {
        return nlohmann::json::parse(slurp(dir_ / (std::string(name) + ".json")))["card_clocks"].get<double>();
    };
    std::printf("card clocks: %.0f plain, %.0f at 50 %%, %.0f planned for 200 %% run at 100 %%\n", clocks("plain"),
                clocks("half"), clocks("planned200"));
    EXPECT_GT(clocks("half"), 1.8 * clocks("plain"));   // about twice the time at half the speed
    EXPECT_LT(clocks("half"), 2.2 * clocks("plain"));
    EXPECT_GT(clocks("planned200"), clocks("plain"));   // the same feed, gentler ramps
}

TEST_F(CliCard, AnEstopEndsTheRunWhereTheCardStoppedAndTheCountersAgree) {
    const fs::path loop = write("loop.json", kLoop);
    const Result r = run("run " + loop.string() + kFeed + " --estop-at 100000" + outputs("stop"));
    ASSERT_EQ(r.status, 0) << r.output;
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "stop.json"));
    EXPECT_EQ(report["estopped"], true);
    EXPECT_NE(report["final_positions"], (std::vector<std::int64_t>{40, -30}));  // stopped on the way
    // the command checked the counters against the steps' sums; the last step is before the e-stop
    const std::vector<std::string> path = lattice_path(slurp(dir_ / "stop.steps"));
    EXPECT_GT(path.size(), 10U);
    const std::string steps = slurp(dir_ / "stop.steps");
    const std::string last = steps.substr(steps.rfind('\n', steps.size() - 2) + 1);
    EXPECT_LT(std::stoull(last), 100000U + 3U) << last;  // synchronizer and stage: 3 clocks
}

// --- decas stream (docs/card.md, "decas stream")

class CliStream : public decas::test::CommandFolder {};

TEST_F(CliStream, BadStreamOptionsAreStatusTwoAndReachNoDevice) {
    const fs::path loop = write("loop.json", kLoop);
    const std::string l = loop.string();
    const std::string report = " --report " + (dir_ / "bad.json").string();
    struct Case {
        std::string arguments, message;
    };
    // a device that does not exist: an input error must be found before it is opened
    const std::string absent = " --device " + (dir_ / "spidev9.9").string();
    const std::vector<Case> cases = {
        {l + " --feed 400000 --accel 4e9", "--device is required"},
        {l + " --device model --feed 400000", "stream needs --accel A"},
        {l + " --device model", "stream needs --accel A"},
        {l + absent + " --feed 400000 --accel 4e9", "give --clock-hz, the card's clock"},
        {l + absent + " --feed 400000 --accel 4e9 --clock-hz 12e6 --speed-hz 4000000",
         "--speed-hz 4000000: above a quarter of the card's clock (3000000 Hz at --clock-hz 12000000)"},
        {l + " --device model --feed 400000 --accel 4e9 --speed-hz 0", "--speed-hz must be > 0"},
        {l + " --device model --feed 400000 --accel 4e9 --poll-ms 0", "--poll-ms 0: must be > 0"},
        {l + " --device model --feed -3 --accel 4e9", "--feed -3: must be a number > 0"},
        {l + " --device model --feed 400000 --accel 4e9 --step-len 70000", "--step-len 70000: the card's settings are 16 bits"},
        {kExamples + "/paths/helix3d.json --device model --feed 400000 --accel 4e9", "segment 5: degree 5, the card's DEGREE is 3"},
        {(dir_ / "missing.json").string() + absent + " --feed 400000 --accel 4e9 --clock-hz 48e6", "missing.json"},
    };
    for (const Case& c : cases) {
        const Result r = run("stream " + c.arguments + report);
        EXPECT_EQ(r.status, 2) << c.arguments << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << ": " << r.output;
        EXPECT_EQ(entries(), (std::vector<std::string>{"loop.json"})) << c.arguments;
    }
}

TEST_F(CliStream, ADeviceThatIsNotASpiCardIsACardErrorNamingItAndWritesNothing) {
    const fs::path loop = write("loop.json", kLoop);
    const std::string args = " --feed 400000 --accel 4e9 --clock-hz 48e6 --report " + (dir_ / "r.json").string();
    const std::string absent = (dir_ / "spidev9.9").string();
    Result r = run("stream " + loop.string() + " --device " + absent + args);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("decas: card: " + absent), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("No such file or directory"), std::string::npos) << r.output;
    // /dev/null opens, but is not a spidev: the first SPI setting fails
    r = run("stream " + loop.string() + " --device /dev/null" + args);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("decas: card: /dev/null"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("SPI_IOC_WR_MODE"), std::string::npos) << r.output;
    EXPECT_EQ(entries(), (std::vector<std::string>{"loop.json"}));
}

TEST_F(CliStream, TheModelDeviceTakesThePathToItsEndAsRunCardDoes) {
    const fs::path loop = write("loop.json", kLoop);
    // polled as often as run --card polls its simulated card (every 100 us)
    const Result r = run("stream " + loop.string() + " --device model --feed 400000 --accel 4e9 --step-len 2 --poll-ms 0.1 --report " +
                         (dir_ / "stream.json").string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("stream: 3 segments as 3 pieces to the card model (--device model) (degree 3, 3 axes, M_MAX 20, "
                            "FRAC_BITS 8, 512 queue entries, 16 timing bits, payload 255)"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("done: the card stands at (40, -30, 0)"), std::string::npos) << r.output;
    const nlohmann::json report = nlohmann::json::parse(slurp(dir_ / "stream.json"));
    EXPECT_EQ(report["format"], "decas-stream-report/1");
    EXPECT_EQ(report["device"], "model");
    EXPECT_EQ(report["card"]["m_max"], 20);
    EXPECT_EQ(report["card"]["queue_entries"], 512);
    EXPECT_EQ(report["final_positions"], (std::vector<std::int64_t>{40, -30, 0}));  // the path's end (and the unused axis)
    EXPECT_EQ(report["estopped"], false);
    EXPECT_EQ(report["pieces"], 3);
    // the same host library and card as run --card: the same pushes on the link, and two frames
    // more before them (READ_INFO to plan, READ_STATUS for the counters at the start)
    ASSERT_EQ(run("run " + loop.string() + kFeed + " --step-len 2" + outputs("card")).status, 0);
    const nlohmann::json card = nlohmann::json::parse(slurp(dir_ / "card.json"));
    for (const char* field : {"pushes", "push_bytes", "refused_pushes", "crc_errors", "retries"})
        EXPECT_EQ(report["link"][field], card["link"][field]) << field;
    EXPECT_EQ(report["link"]["frames"].get<int>(), card["link"]["frames"].get<int>() + 2);
    EXPECT_GT(report["link"]["frames"].get<int>(), 0);
}

}  // namespace
