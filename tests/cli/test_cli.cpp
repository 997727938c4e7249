// The decas command end to end: outputs, exit status, error messages, nothing half written.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "decas/test/command.hpp"

// GCC says __SANITIZE_ADDRESS__, Clang __has_feature (which GCC 12 lacks: test it apart).
#if defined(__SANITIZE_ADDRESS__)
#define DECAS_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DECAS_TEST_ASAN 1
#endif
#endif
#ifdef DECAS_TEST_ASAN
constexpr bool kBuiltWithAddressSanitizer = true;
#else
constexpr bool kBuiltWithAddressSanitizer = false;
#endif

namespace {

namespace fs = std::filesystem;

using Result = decas::test::CommandResult;  // status, stdout (and stderr with 2>&1)

// Runs `decas ARGUMENTS` through the shell; `redirect` replaces the default "2>&1" (stdout and
// stderr together), e.g. "2>/dev/null" for stdout alone; `prefix` runs before (cd, umask).
Result run(const std::string& arguments, const std::string& redirect = "2>&1", const std::string& prefix = "") {
    return decas::test::run_command(prefix + std::string(DECAS_BINARY) + " " + arguments + " " + redirect);
}

using decas::test::slurp;

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("decas-cli-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name) << text;
        return dir_ / name;
    }
    std::string outputs(const std::string& stem) {
        return "--steps " + (dir_ / (stem + ".steps")).string() + " --report " + (dir_ / (stem + ".json")).string() +
               " --plot " + (dir_ / (stem + ".svg")).string();
    }
    // The names in the test's folder, sorted: no temporary (.NAME.XXXXXX) may be among them.
    std::vector<std::string> entries(const fs::path& folder) {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    std::vector<std::string> entries() { return entries(dir_); }
    // Built by append: "'" + string trips GCC 12's -Wrestrict false positive (GCC bug 105329).
    static std::string quote(const fs::path& path) { return std::string("'").append(path.string()).append("'"); }
    fs::path dir_;
};

const std::string kFlower = std::string(DECAS_EXAMPLES_DIR) + "/paths/flower.json";
const std::string kLine = R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[10]]}]})";
// One line across the whole coordinate range: 2^24 iterations and step records, a few seconds.
const std::string kLongLine = R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[-8388608],[8388608]]}]})";

TEST_F(Cli, RunWritesStepsReportAndPlotAndCheckAgrees) {
    const std::string example = std::string(DECAS_EXAMPLES_DIR) + "/paths/flower.json";
    const Result r = run("run " + example + " " + outputs("flower"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("closure error 0.000"), std::string::npos) << r.output;
    const auto report = nlohmann::json::parse(slurp(dir_ / "flower.json"));
    EXPECT_EQ(report["mode"], "exact");
    EXPECT_EQ(report["closure_error"], 0.0);
    EXPECT_LE(report["max_contour_error"].get<double>(), 0.7072);
    EXPECT_LE(report["max_axis_error"].get<double>(), 0.5);
    EXPECT_EQ(report["per_segment"].size(), 8U);
    EXPECT_NE(slurp(dir_ / "flower.svg").find("<svg"), std::string::npos);

    const Result c = run("check " + example + " " + (dir_ / "flower.steps").string() + " --report " +
                         (dir_ / "check.json").string());
    ASSERT_EQ(c.status, 0) << c.output;
    const auto checked = nlohmann::json::parse(slurp(dir_ / "check.json"));
    EXPECT_EQ(checked["closure_error"], report["closure_error"]);
    EXPECT_EQ(checked["max_contour_error"], report["max_contour_error"]);
    EXPECT_EQ(checked["steps"], report["steps"]);
    EXPECT_EQ(checked["iterations"], report["iterations"]);
    EXPECT_EQ(checked["mode"], "exact");
}

TEST_F(Cli, PaperModeShowsThePublishedFlaws) {
    const std::string example = std::string(DECAS_EXAMPLES_DIR) + "/paths/flower.json";
    const Result r = run("run " + example + " --mode paper " + outputs("paper"));
    ASSERT_EQ(r.status, 0) << r.output;
    const auto report = nlohmann::json::parse(slurp(dir_ / "paper.json"));
    EXPECT_EQ(report["mode"], "paper");
    EXPECT_GT(report["closure_error"].get<double>(), 0.0);
    EXPECT_GT(report["max_axis_error"].get<double>(), 0.5);
}

TEST_F(Cli, BadInputFailsWithStatusTwoAndWritesNothing) {
    struct Case { std::string name, text, message; };
    const std::vector<Case> cases = {
        {"malformed.json", "{\"format\": \"decas-path/1\",\n  \"axes\": [\"X\",\n", "malformed.json: line 3"},
        {"tag.json", R"({"format":"decas-path/9","axes":["X"],"segments":[{"bezier":[[0],[1]]}]})", "format: expected"},
        {"gap.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[1]]},{"bezier":[[2],[3]]}]})", "segment 1: does not start"},
        {"short.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0]]}]})", "segment 0: a segment needs at least 2 points"},
        {"arity.json", R"({"format":"decas-path/1","axes":["X","Y"],"segments":[{"bezier":[[0,0],[1]]}]})", "point 1: expected 2 coordinates"},
        {"float.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[0.5]]}]})", "is not an integer"},
        {"range.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[9000000]]}]})", "out of range"},
    };
    const fs::path steps = write("old.steps", "keep me");
    for (const Case& c : cases) {
        const fs::path input = write(c.name, c.text);
        const Result r = run("run " + input.string() + " --steps " + steps.string() + " --report " +
                             (dir_ / "r.json").string() + " --plot " + (dir_ / "p.svg").string());
        EXPECT_EQ(r.status, 2) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.name << ": " << r.output;
        EXPECT_NE(r.output.find(c.name), std::string::npos) << r.output;
        EXPECT_EQ(slurp(steps), "keep me");
        EXPECT_FALSE(fs::exists(dir_ / "r.json"));
        EXPECT_FALSE(fs::exists(dir_ / "p.svg"));
    }
    // Only the three inputs-to-be and the untouched step file: no temporary left behind.
    for (const auto& entry : fs::directory_iterator(dir_)) EXPECT_NE(entry.path().filename().string()[0], '.');
}

TEST_F(Cli, TooSmallMIsAnErrorNamingTheSegment) {
    const fs::path input = write("p.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[10]]},{"bezier":[[10],[500],[0]]}]})");
    const Result r = run("run " + input.string() + " --m 5 " + outputs("m"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("segment 1: m = 5 is too small"), std::string::npos) << r.output;
}

TEST_F(Cli, BadStepFileNamesItsLine) {
    const fs::path input = write("p.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[10]]}]})");
    const fs::path steps = write("s.txt", "# decas-steps/1 axes=1 tick=iteration\n# start=0\n0 0 1\n1 0 7\n");
    const Result r = run("check " + input.string() + " " + steps.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("s.txt: line 4: step '7'"), std::string::npos) << r.output;
}

// ---- Output names (#12, defect 8) ------------------------------------------------------------

TEST_F(Cli, EmptyOutputNamesAreUsageErrors) {
    const fs::path input = write("p.json", kLine);
    const fs::path steps = write("s.txt", "# decas-steps/1 axes=1 tick=iteration\n# start=0\n");
    const std::vector<std::string> commands = {
        "run " + quote(input) + " --steps ''",
        "run " + quote(input) + " --report ''",
        "run " + quote(input) + " --plot ''",
        "check " + quote(input) + " " + quote(steps) + " --report ''",
        "convert " + quote(input) + " -o ''",
        "text x --font /nonexistent.ttf --height 10 -o ''",
    };
    for (const std::string& command : commands) {
        const Result r = run(command, "2>&1", "cd " + quote(dir_) + " && ");
        EXPECT_EQ(r.status, 2) << command << ": " << r.output;
        EXPECT_NE(r.output.find("the file name is empty"), std::string::npos) << command << ": " << r.output;
    }
    // Nothing written: not the defaults either.
    EXPECT_EQ(entries(), (std::vector<std::string>{"p.json", "s.txt"}));
}

// ---- All or nothing (defect 9) -------------------------------------------------------------------

TEST_F(Cli, AReportThatCannotBeWrittenLeavesTheOtherOutputsAlone) {
    const fs::path steps = write("old.steps", "keep me");
    const fs::path plot = write("old.svg", "keep plot");
    const fs::path report = dir_ / "missing" / "r.json";
    const Result r = run("run " + kFlower + " --steps " + quote(steps) + " --report " + quote(report) + " --plot " + quote(plot));
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("decas: cannot write: " + report.string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("No such file or directory"), std::string::npos) << r.output;
    EXPECT_EQ(slurp(steps), "keep me");
    EXPECT_EQ(slurp(plot), "keep plot");
    EXPECT_EQ(entries(), (std::vector<std::string>{"old.steps", "old.svg"}));
}

TEST_F(Cli, AFullDiskIsAnOutputErrorAndReplacesNothing) {
    const fs::path full = dir_ / "full";
    fs::create_directories(full);
    if (::mount("tmpfs", full.c_str(), "tmpfs", 0, "size=64k") != 0) {
        GTEST_SKIP() << "cannot mount a 64 KiB tmpfs here (" << std::strerror(errno) << "; needs root)";
    }
    std::ofstream(full / "p.svg") << "old plot";
    const fs::path steps = write("old.steps", "old steps");
    const fs::path report = write("old.json", "old report");
    // The plot (404 KB) is the last output and cannot fit: the step file and the report, written
    // before it, must not be replaced either.
    const Result r = run("run " + kFlower + " --steps " + quote(steps) + " --report " + quote(report) + " --plot " +
                         quote(full / "p.svg"));
    const std::vector<std::string> left = entries(full);
    const std::string kept = slurp(full / "p.svg");
    ::umount(full.c_str());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("decas: cannot write: " + (full / "p.svg").string() + ": write failed: No space left on device"),
              std::string::npos) << r.output;
    EXPECT_EQ(kept, "old plot");
    EXPECT_EQ(left, (std::vector<std::string>{"p.svg"}));
    EXPECT_EQ(slurp(steps), "old steps");
    EXPECT_EQ(slurp(report), "old report");
    EXPECT_EQ(entries(), (std::vector<std::string>{"full", "old.json", "old.steps"}));
}

// ---- Outputs that are not regular files (defect 10) -------------------------------------------

TEST_F(Cli, ACharacterDeviceIsWrittenNotReplaced) {
    // A null device of our own: the test never puts the system's /dev/null at risk.
    const fs::path null = dir_ / "null";
    if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
        GTEST_SKIP() << "cannot make a device node here (" << std::strerror(errno) << "; needs root)";
    }
    const Result r = run("run " + kFlower + " --steps " + quote(null) + " --report " + quote(null) + " --plot " + quote(dir_ / "p.svg"));
    EXPECT_EQ(r.status, 0) << r.output;
    struct stat info {};
    ASSERT_EQ(::lstat(null.c_str(), &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode));
    EXPECT_EQ(entries(), (std::vector<std::string>{"null", "p.svg"}));
}

TEST_F(Cli, AFifoIsWrittenDirectly) {
    const fs::path fifo = dir_ / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const fs::path reference = dir_ / "reference.steps";
    ASSERT_EQ(run("run " + kFlower + " --quiet " + outputs("reference")).status, 0);
    // Read the FIFO while decas writes it; stop at end of data once decas has finished.
    const int fd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
    std::atomic<bool> finished{false};
    std::string received;
    std::thread reader([&] {
        char buffer[65536];
        for (;;) {
            pollfd wait_for{fd, POLLIN, 0};
            ::poll(&wait_for, 1, 50);
            const ssize_t n = ::read(fd, buffer, sizeof buffer);
            if (n > 0) received.append(buffer, static_cast<std::size_t>(n));
            else if (finished) break;
        }
    });
    const Result r = run("run " + kFlower + " --steps " + quote(fifo) + " --report " + quote(dir_ / "r.json") +
                         " --plot " + quote(dir_ / "p.svg"));
    finished = true;
    reader.join();
    ::close(fd);
    EXPECT_EQ(r.status, 0) << r.output;
    struct stat info {};
    ASSERT_EQ(::lstat(fifo.c_str(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode));
    EXPECT_EQ(received, slurp(reference));
}

TEST_F(Cli, DashIsStandardOutputAndOnlyOnce) {
    ASSERT_EQ(run("run " + kFlower + " --quiet " + outputs("reference")).status, 0);
    const Result r = run("run " + kFlower + " --steps - --report " + quote(dir_ / "r.json") + " --plot " + quote(dir_ / "p.svg"),
                         "2>/dev/null", "cd " + quote(dir_) + " && ");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.output, slurp(dir_ / "reference.steps"));  // the summary went to stderr
    EXPECT_FALSE(fs::exists(dir_ / "-"));
    const Result report = run("check " + kFlower + " " + quote(dir_ / "reference.steps") + " --report -", "2>/dev/null");
    EXPECT_EQ(report.status, 0);
    EXPECT_EQ(nlohmann::json::parse(report.output)["command"], "check");
    const Result twice = run("run " + kFlower + " --steps - --report - --plot " + quote(dir_ / "p2.svg"));
    EXPECT_EQ(twice.status, 2) << twice.output;
    EXPECT_NE(twice.output.find("only one output can be standard output"), std::string::npos) << twice.output;
    EXPECT_FALSE(fs::exists(dir_ / "p2.svg"));
}

TEST_F(Cli, SymbolicLinksAreFollowedAndStay) {
    const fs::path target = write("target.steps", "old");
    fs::create_symlink("target.steps", dir_ / "link.steps");
    fs::create_symlink(dir_ / "fresh.json", dir_ / "dangling.json");
    const Result r = run("run " + kFlower + " --steps " + quote(dir_ / "link.steps") + " --report " +
                         quote(dir_ / "dangling.json") + " --plot " + quote(dir_ / "p.svg"));
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::is_symlink(dir_ / "link.steps"));
    EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.json"));
    EXPECT_EQ(slurp(target).rfind("# decas-steps/1", 0), 0U);
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "fresh.json"))["command"], "run");
}

TEST_F(Cli, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
    const fs::path input = write("p.json", kLine);
    fs::create_symlink("p.json", dir_ / "link.json");
    const fs::path steps = write("s.txt", "# decas-steps/1 axes=1 tick=iteration\n# start=0\n");
    struct Case { std::string arguments, message; };
    // Run from the test's folder, so that the default outputs would land there too.
    const std::vector<Case> cases = {
        {"run " + quote(input) + " --steps " + quote(input), "--steps " + input.string() + ": is the input file"},
        {"run " + quote(input) + " --plot " + quote(dir_ / "link.json"), "--plot " + (dir_ / "link.json").string() + ": is the input file"},
        {"run " + quote(input) + " --steps " + quote(dir_ / "a") + " --report " + quote(dir_ / "." / "a"), "--report and --steps name the same file"},
        {"check " + quote(input) + " " + quote(steps) + " --report " + quote(steps), "--report " + steps.string() + ": is the input file"},
        {"convert " + quote(input) + " -o " + quote(input), "-o " + input.string() + ": is the input file"},
    };
    for (const Case& c : cases) {
        const Result r = run(c.arguments, "2>&1", "cd " + quote(dir_) + " && ");
        EXPECT_EQ(r.status, 2) << c.arguments << ": " << r.output;
        EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << ": " << r.output;
    }
    EXPECT_EQ(slurp(input), kLine);
    EXPECT_EQ(entries(), (std::vector<std::string>{"link.json", "p.json", "s.txt"}));
}

TEST_F(Cli, NewFilesHonourTheUmaskAndReplacedFilesKeepTheirMode) {
    const fs::path kept = write("kept.steps", "old");
    fs::permissions(kept, fs::perms::owner_read | fs::perms::owner_write);
    const Result r = run("run " + kFlower + " --steps " + quote(kept) + " --report " + quote(dir_ / "r.json") + " --plot " +
                         quote(dir_ / "p.svg"), "2>&1", "umask 027 && ");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(fs::status(kept).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
    EXPECT_EQ(fs::status(dir_ / "r.json").permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

// Starts decas with `arguments` (no shell); returns its pid.
pid_t spawn_decas(const std::vector<std::string>& arguments) {
    std::vector<std::string> all = {DECAS_BINARY};
    all.insert(all.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = -1;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);  // opened for writing, never replaced
    // SIGINT and SIGQUIT are ignored in commands a non-interactive shell starts with '&': give
    // decas the default dispositions, as a terminal would.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t defaults;
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    if (::posix_spawn(&pid, DECAS_BINARY, &actions, &attributes, argv.data(), environ) != 0) pid = -1;
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

TEST_F(Cli, ASignalDuringTheRunRemovesTheTemporaries) {
    const fs::path input = write("line.json", kLongLine);
    for (int signal : {SIGTERM, SIGINT}) {
        const pid_t pid = spawn_decas({"run", input.string(), "--steps", (dir_ / "o.steps").string(), "--report",
                                       (dir_ / "o.json").string(), "--plot", (dir_ / "o.svg").string()});
        ASSERT_GT(pid, 0);
        // Wait until a temporary is there (the outputs are prepared before the run), then signal.
        bool seen = false;
        int status = 0;
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (!seen && std::chrono::steady_clock::now() < give_up) {
            for (const std::string& name : entries()) seen |= name.rfind(".o.", 0) == 0;
            if (!seen && ::waitpid(pid, &status, WNOHANG) == pid) break;  // finished without one
            if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        if (!seen) {
            ADD_FAILURE() << "signal " << signal << ": no temporary seen while decas ran";
            ::kill(pid, SIGKILL);
        } else {
            ::kill(pid, signal);
        }
        ::waitpid(pid, &status, 0);
        if (seen) {
            EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "status " << status;
        }
        EXPECT_EQ(entries(), (std::vector<std::string>{"line.json"})) << "signal " << signal;
    }
}

// ---- Memory: bounded step records (defect 11) -----------------------------------------------

TEST_F(Cli, ARunThatMayMakeTooManyStepRecordsIsRefusedBeforeItStarts) {
    // 0 .. 100 makes at most 101 records (exact mode); the limit is checked before the run.
    const fs::path input = write("p.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[100]]}]})");
    const Result refused = run("run " + quote(input) + " --max-steps 100 " + outputs("small"));
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_NE(refused.output.find(input.string() + ": the run may make up to 101 step records, more than --max-steps 100"),
              std::string::npos) << refused.output;
    EXPECT_EQ(run("run " + quote(input) + " --max-steps 101 --quiet " + outputs("small")).status, 0);
    // Five full-range lines: 5 * 2^24 records, about 2.3 GB, above the default limit of 2^26.
    std::string lines = R"({"format":"decas-path/1","axes":["X"],"segments":[)";
    for (int k = 0; k < 5; ++k) {
        lines += std::string(k ? "," : "") + (k % 2 ? R"({"bezier":[[8388608],[-8388608]]})" : R"({"bezier":[[-8388608],[8388608]]})");
    }
    const fs::path big = write("lines.json", lines + "]}");
    const auto start = std::chrono::steady_clock::now();
    const Result r = run("run " + quote(big) + " " + outputs("big"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("83886080 step records, more than --max-steps 67108864"), std::string::npos) << r.output;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));  // refused, not run
    for (const std::string& name : entries()) EXPECT_EQ(name.rfind("big.", 0), std::string::npos) << name;
}

TEST_F(Cli, AFullRangeLineNeedsAboutTwentyEightBytesPerStepRecord) {
    if (kBuiltWithAddressSanitizer) {
        GTEST_SKIP() << "AddressSanitizer's shadow memory and redzones make peak RSS meaningless here";
    }
    // 2^24 step records. Before: the steps twice (run and step file, 24 bytes each) and the step
    // file as one string (12), 1.06 GB peak; now 24 + 4 (its contour error), 0.46 GB.
    const fs::path input = write("line.json", kLongLine);
    const pid_t pid = spawn_decas({"run", input.string(), "--quiet", "--steps", (dir_ / "o.steps").string(), "--report",
                                   (dir_ / "o.json").string(), "--plot", (dir_ / "o.svg").string()});
    ASSERT_GT(pid, 0);
    int status = 0;
    rusage usage {};
    ASSERT_EQ(::wait4(pid, &status, 0, &usage), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
    const double bytes_per_record = static_cast<double>(usage.ru_maxrss) * 1024.0 / static_cast<double>(1 << 24);
    EXPECT_LT(bytes_per_record, 36.0) << "peak " << usage.ru_maxrss << " KiB";
    EXPECT_EQ(fs::file_size(dir_ / "o.steps"), 206992825U);
}

TEST_F(Cli, RunningOutOfMemoryIsSaidSoAndLeavesNoTemporary) {
    if (kBuiltWithAddressSanitizer) {
        GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: ulimit -v cannot model memory here";
    }
    // 2^24 records need about 470 MB; give the process 300 MB of address space.
    const fs::path input = write("line.json", kLongLine);
    const Result r = run("run " + quote(input) + " " + outputs("o"), "2>&1", "ulimit -v 300000 && ");
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("decas: out of memory"), std::string::npos) << r.output;
    EXPECT_EQ(entries(), (std::vector<std::string>{"line.json"}));
}

// ---- Messages name the file (defect 12) ---------------------------------------------------------

TEST_F(Cli, CheckMismatchesAndRunErrorsNameTheFiles) {
    const fs::path input = write("p.json", kLine);
    const fs::path steps = write("s.txt", "# decas-steps/1 axes=2 tick=iteration\n# start=0,0\n");
    const Result r = run("check " + quote(input) + " " + quote(steps));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(steps.string() + ": does not fit " + input.string() + ": step file has 2 axes"), std::string::npos)
        << r.output;
    const fs::path wrong_m = write("wrong_m.json", R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[500]]}]})");
    const Result m = run("run " + quote(wrong_m) + " --m 5 " + outputs("m"));
    EXPECT_EQ(m.status, 2) << m.output;
    EXPECT_NE(m.output.find(wrong_m.string() + ": segment 0: m = 5 is too small"), std::string::npos) << m.output;
    const fs::path timing = write("t.txt", "# decas-steps/1 axes=1 tick=iteration\n# start=0\n# segment=0 degree=1 m=99 first_tick=0 iterations=2\n");
    const Result t = run("check " + quote(input) + " " + quote(timing));
    EXPECT_EQ(t.status, 2) << t.output;
    EXPECT_NE(t.output.find(timing.string() + ": line 3: segment timing: m=99 is outside"), std::string::npos) << t.output;
}

TEST_F(Cli, EchoedWordsAreCut) {
    const Result r = run("run " + kFlower + " --backend " + std::string(200, 'v') + " " + outputs("b"));
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("unknown backend '" + std::string(60, 'v') + "...'"), std::string::npos) << r.output;
}

TEST_F(Cli, UsageErrorsAreStatusTwo) {
    EXPECT_EQ(run("").status, 2);
    EXPECT_EQ(run("run").status, 2);
    EXPECT_EQ(run("run x.json --mode fast").status, 2);
    EXPECT_EQ(run("frobnicate").status, 2);
    EXPECT_EQ(run("run /nonexistent/x.json").status, 2);
    EXPECT_EQ(run("--help").status, 0);
}

}  // namespace
