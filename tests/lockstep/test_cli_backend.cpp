// test_cli_backend.cpp -- `decas run <path> --backend verilator` against `--backend model`:
// the step files must be identical byte for byte. Runs the bundled examples (every file under
// examples/ that `decas run --backend model` accepts) and random paths of degrees 1..7 in both
// modes. Usage: decas_cli_backend_tests --decas <binary> --examples <dir> --workdir <dir>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "decas/formats/path_json.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;

namespace {

std::string g_decas;
fs::path g_examples;
fs::path g_workdir;

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

struct Outcome {
    int status = -1;
    std::string steps;
    std::string log;
};

// extra: more options (a feed run's --feed, --accel, --clock-hz).
Outcome run_decas(const fs::path& input, const std::string& backend, const std::string& mode, const std::string& tag,
                  const std::string& extra = "") {
    const fs::path steps = g_workdir / (tag + "." + backend + ".steps.txt");
    const fs::path log = g_workdir / (tag + "." + backend + ".log");
    fs::remove(steps);
    const std::string command = quote(g_decas) + " run " + quote(input.string()) + " --backend " + backend +
                                " --mode " + mode + " --steps " + quote(steps.string()) + " --report " +
                                quote((g_workdir / (tag + "." + backend + ".report.json")).string()) + " --plot " +
                                quote((g_workdir / (tag + "." + backend + ".plot.svg")).string()) + " --quiet " + extra + " > " +
                                quote(log.string()) + " 2>&1";
    const int raw = std::system(command.c_str());
    Outcome outcome;
    outcome.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    if (fs::exists(steps)) outcome.steps = slurp(steps);
    outcome.log = slurp(log);
    return outcome;
}

// Compares both backends on `input`. Returns false when the verilator backend has no core for
// it (exit 2, "no verilated core"), after checking that this is the reason.
bool compare_backends(const fs::path& input, const std::string& mode, const std::string& tag, bool must_fit,
                      const std::string& extra = "") {
    const Outcome model = run_decas(input, "model", mode, tag, extra);
    if (model.status != 0) {
        EXPECT_FALSE(must_fit) << tag << ": the model rejects it: " << model.log;
        return false;
    }
    const Outcome rtl = run_decas(input, "verilator", mode, tag, extra);
    if (rtl.status == 2 && rtl.log.find("no verilated") != std::string::npos && !must_fit) {
        std::printf("  %s (%s): no verilated core: %s", tag.c_str(), mode.c_str(), rtl.log.c_str());
        return false;
    }
    EXPECT_EQ(rtl.status, 0) << tag << " (" << mode << "): " << rtl.log;
    EXPECT_FALSE(model.steps.empty()) << tag;
    EXPECT_TRUE(rtl.steps == model.steps) << tag << " (" << mode << "): step files differ; see "
                                          << (g_workdir / (tag + ".*.steps.txt")).string();
    return true;
}

TEST(CliBackend, BundledExamples) {
    int compared = 0, skipped = 0;
    std::error_code ec;
    if (!fs::is_directory(g_examples, ec)) GTEST_SKIP() << "no examples directory";
    for (const auto& entry : fs::recursive_directory_iterator(g_examples)) {
        if (!entry.is_regular_file()) continue;
        const std::string ext = entry.path().extension().string();
        if (ext != ".json" && ext != ".gcode" && ext != ".nc" && ext != ".ngc" && ext != ".svg") continue;
        const std::string tag = "example_" + fs::relative(entry.path(), g_examples).string();
        std::string safe = tag;
        for (char& c : safe) {
            if (c == '/' || c == '.') c = '_';
        }
        for (const char* mode : {"exact", "paper"}) {
            if (compare_backends(entry.path(), mode, safe + "_" + mode, false)) {
                ++compared;
            } else {
                ++skipped;
            }
        }
    }
    std::printf("examples: %d runs compared byte for byte, %d skipped\n", compared, skipped);
    if (compared == 0) GTEST_SKIP() << "no bundled example runs on both backends yet";
}

// Feed runs (tick = clock, the governed cores): the bundled examples whose axes a governed core
// has. A slow clock keeps the runs short: 0.25 BLU per clock at the feed (the host caps the
// segments whose iterations are shorter).
TEST(CliBackend, BundledExamplesWithAFeed) {
    int compared = 0, skipped = 0;
    std::error_code ec;
    if (!fs::is_directory(g_examples, ec)) GTEST_SKIP() << "no examples directory";
    for (const auto& entry : fs::recursive_directory_iterator(g_examples)) {
        if (!entry.is_regular_file()) continue;
        const std::string ext = entry.path().extension().string();
        if (ext != ".json" && ext != ".ngc" && ext != ".svg") continue;
        std::string safe = "feed_" + fs::relative(entry.path(), g_examples).string();
        for (char& c : safe) {
            if (c == '/' || c == '.') c = '_';
        }
        if (compare_backends(entry.path(), "exact", safe, false, "--feed 10000 --accel 4000000 --clock-hz 40000")) {
            ++compared;
        } else {
            ++skipped;
        }
    }
    std::printf("examples with a feed: %d runs compared byte for byte, %d skipped\n", compared, skipped);
    EXPECT_GE(compared, 2) << "the svg drawing and a G-code program should run on the governed cores";
}

TEST(CliBackend, RandomPathsDegrees1To7) {
    // Every path must fit a core of the default DECAS_VCORE_SETS; a reduced build skips (and
    // counts) those it has no core for.
    constexpr bool must_fit = DECAS_VCORE_SETS_ARE_DEFAULT != 0;
    std::mt19937_64 rng(424242);
    int compared = 0, skipped = 0;
    for (const char* mode : {"exact", "paper"}) {
        const decas::Mode m = std::string(mode) == "exact" ? decas::Mode::Exact : decas::Mode::Paper;
        for (int degree = 1; degree <= 7; ++degree) {
            const int axes = 1 + degree % 3;
            const decas::Path path = decas::tb::test::random_path(rng, degree, axes, 5, m, 8, 20, degree);
            const std::string tag = std::string("random_") + mode + "_d" + std::to_string(degree);
            const fs::path file = g_workdir / (tag + ".json");
            std::ofstream(file) << decas::path_to_json(path);
            (compare_backends(file, mode, tag, must_fit) ? compared : skipped) += 1;
        }
        // A mixed-degree path, 6 axes (only the (3, 6) core holds it when degrees <= 3).
        const decas::Path mixed = decas::tb::test::random_path(rng, 3, 6, 8, m, 8);
        const fs::path file = g_workdir / (std::string("random_") + mode + "_mixed6.json");
        std::ofstream(file) << decas::path_to_json(mixed);
        (compare_backends(file, mode, std::string("random_") + mode + "_mixed6", must_fit) ? compared : skipped) += 1;
    }
    std::printf("random paths: %d runs compared byte for byte, %d skipped (no core in this build)\n", compared,
                skipped);
    EXPECT_GT(compared, 0);
    if (must_fit) {
        EXPECT_EQ(skipped, 0);
    }
}

// `--card` (docs/card.md): the path through the whole card, the card model against the verilated
// decas_card, each driven by the host library at its pins; the step files (ticks from the card's
// start, segments from its o_tag) must be identical byte for byte, with and without frames
// corrupted on the link, with per-axis step timing, a feed hold and resume, and an e-stop.
TEST(CliBackend, TheCardModelTheVerilatedAndTheSystemcCardMakeTheSameSteps) {
    std::mt19937_64 rng(2026);
    int compared = 0;
    const int backends = DECAS_HAVE_SYSTEMC_COMMAND ? 3 : 2;
    for (int axes = 2; axes <= 3; ++axes) {
        const decas::Path path = decas::tb::test::random_path(rng, 3, axes, 6, decas::Mode::Exact, 8);
        const std::string tag = "card_random_a" + std::to_string(axes);
        const fs::path file = g_workdir / (tag + ".json");
        std::ofstream(file) << decas::path_to_json(path);
        const std::vector<std::pair<std::string, std::string>> runs = {
            {"", ""},
            {"_corrupt", " --corrupt-frames 8 --seed 3"},
            {"_timing", " --step-len 3 --step-space 5 --dir-setup 4,2,7 --dir-hold 2"},
            {"_hold", " --hold-at 60000 --resume-at 200000"},
            {"_estop", " --estop-at 100000"}};
        for (const auto& [suffix, extra] : runs) {
            const std::string safe = tag + suffix;
            const std::string options = "--card --feed 400000 --accel 4000000000" + extra;
            compare_backends(file, "exact", safe, true, options);
            if (DECAS_HAVE_SYSTEMC_COMMAND) {  // decas hands the run to decas-systemc
                const Outcome systemc = run_decas(file, "systemc", "exact", safe, options);
                EXPECT_EQ(systemc.status, 0) << safe << ": " << systemc.log;
                EXPECT_FALSE(systemc.steps.empty()) << safe;
                EXPECT_TRUE(systemc.steps == slurp(g_workdir / (safe + ".model.steps.txt")))
                    << safe << ": the systemc card's step file differs; see " << (g_workdir / (safe + ".*.steps.txt")).string();
            }
            ++compared;
        }
    }
    std::printf("card: %d runs compared byte for byte on %d backends\n", compared, backends);
}

TEST(CliBackend, ModeRationalRunsOnTheRationalCore) {
    // `--mode rational` (docs/algorithm.md 7): every segment through the rational cascade, on
    // the verilated rational core (3,3,20, F = 8): the same step files as the model backend.
    // (Paths with weights are compared in process, lockstep.VerilatorBackend.RationalPaths*,
    // until decas-path/1 files carry weights.)
    constexpr bool must_fit = DECAS_VCORE_SETS_ARE_DEFAULT != 0;
    std::mt19937_64 rng(777);
    int compared = 0;
    for (int degree = 1; degree <= 3; ++degree) {
        const decas::Path path = decas::tb::test::random_path(rng, degree, 3, 4, decas::Mode::Exact, 8, 20, 0, 8);
        const std::string tag = "rational_mode_d" + std::to_string(degree);
        const fs::path file = g_workdir / (tag + ".json");
        std::ofstream(file) << decas::path_to_json(path);
        compared += compare_backends(file, "rational", tag, must_fit) ? 1 : 0;
    }
    std::printf("--mode rational: %d paths compared byte for byte\n", compared);
    if (must_fit) {
        EXPECT_EQ(compared, 3);
    }
}

TEST(CliBackend, SegmentsBeyondEveryMMaxAreCutAsMMaxCutsThem) {
    // docs/algorithm.md 4.8: 4 axes, degree 5, 8 fraction bits, m up to 12: only the (9, 4) core
    // with M_MAX 8 holds it, so the verilator backend cuts it for M_MAX 8, which is what the
    // model backend does with --m-max 8: byte-identical step files.
    std::mt19937_64 rng(4242);
    const decas::Path path = decas::tb::test::random_path(rng, 5, 4, 3, decas::Mode::Exact, 12, 32, 5, 8);
    const fs::path file = g_workdir / "cut_d5_a4.json";
    std::ofstream(file) << decas::path_to_json(path);
    const Outcome rtl = run_decas(file, "verilator", "exact", "cut_d5_a4");
    if (DECAS_VCORE_SETS_ARE_DEFAULT == 0 && rtl.status == 2) GTEST_SKIP() << "no core for it in this build: " << rtl.log;
    ASSERT_EQ(rtl.status, 0) << rtl.log;
    const Outcome model = run_decas(file, "model", "exact", "cut_d5_a4", "--m-max 8");
    ASSERT_EQ(model.status, 0) << model.log;
    EXPECT_FALSE(model.steps.empty());
    EXPECT_TRUE(rtl.steps == model.steps) << "step files differ; see " << (g_workdir / "cut_d5_a4.*.steps.txt").string();
    const std::string report = slurp(g_workdir / "cut_d5_a4.verilator.report.json");
    EXPECT_NE(report.find("\"subdivision\""), std::string::npos) << report.substr(0, 2000);
    EXPECT_NE(report.find("\"m_max\": 8"), std::string::npos);
    std::printf("cut for M_MAX 8: %zu bytes of step file, equal on both backends\n", model.steps.size());
}

TEST(CliBackend, NoCoreIsExitStatus2) {
    std::mt19937_64 rng(99);
    const decas::Path path = decas::tb::test::random_path(rng, 12, 2, 2, decas::Mode::Exact, 6, 20, 12);
    const fs::path file = g_workdir / "degree12.json";
    std::ofstream(file) << decas::path_to_json(path);
    const Outcome rtl = run_decas(file, "verilator", "exact", "degree12");
    EXPECT_EQ(rtl.status, 2) << rtl.log;
    EXPECT_NE(rtl.log.find("no verilated core holds degree 12 with 2 axes"), std::string::npos) << rtl.log;
}

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        if (key == "--decas") g_decas = argv[i + 1];
        else if (key == "--examples") g_examples = argv[i + 1];
        else if (key == "--workdir") g_workdir = argv[i + 1];
        else {
            std::fprintf(stderr, "unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if (g_decas.empty() || g_workdir.empty()) {
        std::fprintf(stderr, "usage: %s --decas <binary> --examples <dir> --workdir <dir>\n", argv[0]);
        return 2;
    }
    fs::create_directories(g_workdir);
    return RUN_ALL_TESTS();
}
