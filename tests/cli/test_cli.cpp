// The decas command end to end: outputs, exit status, error messages, nothing half written.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Result {
    int status = -1;
    std::string output;  // stdout and stderr
};

Result run(const std::string& arguments) {
    const std::string command = std::string(DECAS_BINARY) + " " + arguments + " 2>&1";
    Result result;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return result;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) result.output.append(buffer, n);
    const int raw = pclose(pipe);
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return result;
}

std::string slurp(const fs::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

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
    fs::path dir_;
};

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

TEST_F(Cli, UsageErrorsAreStatusTwo) {
    EXPECT_EQ(run("").status, 2);
    EXPECT_EQ(run("run").status, 2);
    EXPECT_EQ(run("run x.json --mode fast").status, 2);
    EXPECT_EQ(run("frobnicate").status, 2);
    EXPECT_EQ(run("run /nonexistent/x.json").status, 2);
    EXPECT_EQ(run("--help").status, 0);
}

}  // namespace
