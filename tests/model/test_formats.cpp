// decas-path/1 and decas-steps/1: round trips, and every bad-input case named in the spec;
// outputs written all together or not at all; user text in messages.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "decas/formats/io.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/formats/path_json.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/path.hpp"
#include "decas/kernel/run.hpp"
#include "decas/formats/steps.hpp"

namespace decas {
namespace {

const char* kGood = R"({"format": "decas-path/1", "axes": ["X", "Y", "Z"],
 "segments": [{"bezier": [[0,0,0],[100,200,0],[300,200,5],[400,0,10]]},
              {"bezier": [[400,0,10],[500,0,10]], "feed": 1500.5, "rapid": true}]})";

// The message of the InputError that `text` raises, or "" when it parses.
std::string path_error(const std::string& text) {
    try {
        parse_path_json(text, "in.json");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

std::string with_segments(const std::string& segments, const std::string& axes = R"(["X","Y"])") {
    return R"({"format":"decas-path/1","axes":)" + axes + R"(,"segments":)" + segments + "}";
}

TEST(PathFormat, ParsesTheSpecExample) {
    const Path path = parse_path_json(kGood, "in.json");
    ASSERT_EQ(path.axis_count(), 3);
    ASSERT_EQ(path.segments.size(), 2U);
    EXPECT_EQ(path.segments[0].degree(), 3);
    EXPECT_EQ(path.segments[1].degree(), 1);
    EXPECT_EQ(path.segments[1].feed, 1500.5);
    EXPECT_TRUE(path.segments[1].rapid);
    EXPECT_FALSE(path.segments[0].rapid);
    EXPECT_EQ(path.start(), (Point{0, 0, 0}));
}

TEST(PathFormat, RoundTrip) {
    const Path path = parse_path_json(kGood, "in.json");
    const Path again = parse_path_json(path_to_json(path), "again.json");
    EXPECT_EQ(path, again);
}

TEST(PathFormat, RationalSegmentsRoundTripWithTheirWeights) {
    const std::string text = with_segments(
        R"([{"bezier":[[1000,0],[1000,1000],[0,1000]],"weights":[4294967295,3037000500,1]},{"bezier":[[0,1000],[5,5]]}])");
    const Path path = parse_path_json(text, "in.json");
    EXPECT_EQ(path.segments[0].weights, (std::vector<std::int64_t>{4294967295, 3037000500, 1}));
    EXPECT_FALSE(path.segments[1].rational());
    const std::string written = path_to_json(path);
    EXPECT_NE(written.find("\"weights\":[4294967295,3037000500,1]"), std::string::npos) << written;
    EXPECT_EQ(written.find("weights", written.find("[0,1000],[5,5]")), std::string::npos) << written;
    EXPECT_EQ(parse_path_json(written, "again.json"), path);
}

TEST(PathFormat, BadWeightsNameSegmentWeightAndProblem) {
    struct Case { std::string weights, expected; };
    const std::vector<Case> cases = {
        {"3", "in.json: segment 0: weights: expected an array of integers 1 to 4294967295 (2^32 - 1), one per point"},
        {"[1,1]", "in.json: segment 0: weights: 2 weights for 3 control points (one per point)"},
        {"[1,1,1,1]", "in.json: segment 0: weights: 4 weights for 3 control points"},
        {"[1,0,1]", "in.json: segment 0: weight 1: 0 is out of range (weights are 1 to 4294967295 (2^32 - 1))"},
        {"[1,-2,1]", "in.json: segment 0: weight 1: -2 is out of range"},
        {"[1,1,4294967296]", "in.json: segment 0: weight 2: 4294967296 is out of range"},
        {"[1,1,18446744073709551615]", "in.json: segment 0: weight 2: 18446744073709551615 is out of range"},
        {"[1,1.5,1]", "in.json: segment 0: weight 1: 1.5 is not an integer"},
        {"[1,\"2\",1]", "in.json: segment 0: weight 1: \"2\" is not a number"},
        {"[1,null,1]", "in.json: segment 0: weight 1: null is not a number"},
    };
    for (const Case& c : cases) {
        const std::string message =
            path_error(with_segments(R"([{"bezier":[[1000,0],[1000,1000],[0,1000]],"weights":)" + c.weights + "}]"));
        EXPECT_NE(message.find(c.expected), std::string::npos) << c.weights << "\nmessage: " << message;
    }
}

TEST(PathFormat, AllEqualPointsAreNoMotionNotAnError) {
    EXPECT_EQ(path_error(with_segments(R"([{"bezier":[[1,1],[1,1],[1,1]]}])")), "");
}

TEST(PathFormat, BadInputNamesTheProblem) {
    struct Case { std::string text; std::string expected; };
    const std::vector<Case> cases = {
        {"{\"format\": \"decas-path/1\",\n \"axes\": [\"X\"\n", "in.json: line 3"},
        {"[1,2]", "top level must be a JSON object"},
        {R"({"format":"decas-path/2","axes":["X"],"segments":[]})", "format: expected \"decas-path/1\""},
        {R"({"axes":["X"],"segments":[]})", "format: expected"},
        {R"({"format":"decas-path/1","axes":["X"],"segments":[],"extra":1})", "unknown key 'extra'"},
        {with_segments("[]"), "at least one segment"},
        {with_segments(R"([{"bezier":[[0,0],[1,1]]}])", "[]"), "0 axes given"},
        {with_segments(R"([{"bezier":[[0,0,0,0,0,0,0],[1,1,1,1,1,1,1]]}])", R"(["A","B","C","D","E","F","G"])"), "7 axes given"},
        {with_segments(R"([{"bezier":[[0,0],[1,1]]}])", R"(["X","X"])"), "axis 'X' appears twice"},
        {with_segments(R"([{"bezier":[[0,0],[1,1]]},{"bezier":[[1,2],[3,3]]}])"), "segment 1: does not start where segment 0 ends"},
        {with_segments(R"([{"bezier":[[0,0]]}])"), "segment 0: a segment needs at least 2 points, got 1"},
        {with_segments(R"([{"bezier":[[0,0],[1]]}])"), "segment 0: point 1: expected 2 coordinates"},
        {with_segments(R"([{"bezier":[[0,0],[1.5,1]]}])"), "segment 0: point 1: coordinate 1.5 is not an integer"},
        {with_segments(R"([{"bezier":[[0,0],["1",1]]}])"), "is not a number"},
        {with_segments(R"([{"bezier":[[0,0],[8388609,1]]}])"), "coordinate 8388609 is out of range"},
        {with_segments(R"([{"bezier":[[0,0],[-8388609,1]]}])"), "coordinate -8388609 is out of range"},
        {with_segments(R"([{"bezier":[[0,0],[1,1]],"speed":3}])"), "segment 0: unknown key 'speed'"},
        {with_segments(R"([{"bezier":[[0,0],[1,1]],"feed":-3}])"), "feed must be a positive number"},
        {with_segments(R"([{"bezier":[[0,0],[1,1]],"rapid":1}])"), "rapid must be true or false"},
        {with_segments(R"([{"points":[[0,0],[1,1]]}])"), "unknown key 'points'"},
        {with_segments(R"([[0,0],[1,1]])"), "segment 0: a segment must be an object"},
        {with_segments(R"([{"bezier":[[0,0],[1,1],[0,0],[1,1],[0,0],[1,1],[0,0],[1,1],[0,0],[1,1],[0,0],[1,1],[0,0],[1,1],[0,0],[1,1],[0,0]]}])"), "degree 16 exceeds"},
    };
    for (const Case& c : cases) {
        const std::string message = path_error(c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "input: " << c.text << "\nmessage: " << message;
        EXPECT_EQ(message.rfind("in.json", 0), 0U) << message;
    }
}

TEST(StepFormat, RoundTripOfARun) {
    const Path path = parse_path_json(kGood, "in.json");
    const RunResult run = run_path(path, RunOptions{});
    const StepFile file = make_step_file(path, run);
    const std::string text = format_step_file(file);
    EXPECT_EQ(text.rfind("# decas-steps/1 axes=3 tick=iteration\n# start=0,0,0\n", 0), 0U);
    const StepFile parsed = parse_step_file(text, "s.txt");
    EXPECT_EQ(parsed.axes, 3);
    EXPECT_EQ(parsed.start, file.start);
    EXPECT_EQ(parsed.steps, file.steps);
    ASSERT_EQ(parsed.timings.size(), 2U);
    EXPECT_EQ(parsed.timings[1].first_tick, run.segments[1].first_tick);
    EXPECT_EQ(format_step_file(parsed), text);
}

std::string step_error(const std::string& text) {
    try {
        parse_step_file(text, "s.txt");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

TEST(StepFormat, BadInputNamesTheLine) {
    const std::string head = "# decas-steps/1 axes=2 tick=iteration\n# start=0,0\n";
    struct Case { std::string text; std::string expected; };
    const std::vector<Case> cases = {
        {"", "line 1: the file ends before"},
        {"# decas-steps/2 axes=2 tick=iteration\n# start=0,0\n", "line 1: expected the header"},
        {"# decas-steps/1 axes=9 tick=iteration\n# start=0,0\n", "line 1: axes must be"},
        {"# decas-steps/1 axes=2 tick=iteration\nstart=0,0\n", "line 2: expected '# start="},
        {"# decas-steps/1 axes=2 tick=iteration\n# start=0\n", "line 2: start has 1 coordinates"},
        {"# decas-steps/1 axes=2 tick=iteration\n# start=0,x\n", "line 2: start coordinate 'x'"},
        {head + "0 0 1\n", "line 3: expected '<tick> <segment>' and 2 steps, got 3 fields"},
        {head + "0 0 1 2\n", "line 3: step '2' of axis 1"},
        {head + "x 0 1 0\n", "line 3: tick 'x'"},
        {head + "0 -1 1 0\n", "line 3: segment '-1'"},
        {head + "5 0 1 0\n5 0 1 0\n", "line 4: tick 5 does not increase"},
        {head + "5 1 1 0\n6 0 1 0\n", "line 4: segment index 0 goes back"},
        {head + "# mode=fast\n", "line 3: unknown mode 'fast'"},
        {head + "# segment=1 degree=1 m=1 first_tick=0 iterations=2\n", "line 3: malformed segment timing"},
    };
    for (const Case& c : cases) {
        const std::string message = step_error(c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "input: " << c.text << "\nmessage: " << message;
    }
    EXPECT_EQ(step_error(head + "# any comment\n\n3 0 -1 1\r\n"), "");
}


TEST(StepFormat, NumbersTimingsAndTicksOutOfRangeAreErrorsNamingTheLine) {
    const std::string head = "# decas-steps/1 axes=2 tick=iteration\n# start=0,0\n";
    const std::string timing0 = "# segment=0 degree=1 m=1 first_tick=0 iterations=2\n";
    struct Case { std::string text; std::string expected; };
    const std::vector<Case> cases = {
        // 2^64 - 1 would wrap the iteration count (last tick + 1) to 0; 2^64 does not parse.
        {head + "18446744073709551615 0 1 0\n", "s.txt: line 3: tick 18446744073709551615 is too large"},
        {head + "18446744073709551616 0 1 0\n", "s.txt: line 3: tick '18446744073709551616' is out of range"},
        {head + "0 99999999999 1 0\n", "s.txt: line 3: segment '99999999999' is out of range"},
        {"# decas-steps/1 axes=2 tick=iteration\n# start=0,99999999999999999999\n", "line 2: start coordinate '99999999999999999999' is out of range"},
        {head + "# segment=0 degree=1 m=99 first_tick=0 iterations=2\n", "s.txt: line 3: segment timing: m=99 is outside the model's range 1..32"},
        {head + "# segment=0 degree=1 m=0 first_tick=0 iterations=1\n", "line 3: segment timing: m=0 is outside"},
        {head + "# segment=0 degree=1 m=1 first_tick=0 iterations=18446744073709551615\n", "line 3: segment timing: iterations=18446744073709551615 is not 2^m = 2"},
        {head + "# segment=0 degree=1 m=1 first_tick=0 iterations=18446744073709551616\n", "line 3: segment timing: iterations='18446744073709551616' is out of range"},
        {head + "# segment=0 degree=1 m=1 first_tick=18446744073709551615 iterations=2\n", "line 3: segment timing: first_tick=18446744073709551615, expected 0"},
        {head + timing0 + "# segment=1 degree=1 m=1 first_tick=5 iterations=2\n", "line 4: segment timing: first_tick=5, expected 2"},
        {head + "# segment=0 degree=16 m=1 first_tick=0 iterations=2\n", "line 3: segment timing: degree=16 is outside 1..15"},
        {head + "# segment=0 degree=1 m=1\n", "line 3: malformed segment timing line"},
        {head + "# segment=0 degree=1 m=x first_tick=0 iterations=2\n", "line 3: segment timing: m='x' is not"},
        {head + timing0 + "0 0 1 0\n# segment=1 degree=1 m=1 first_tick=2 iterations=2\n", "line 5: segment timing line after the first step line"},
        {head + timing0 + "2 0 1 0\n", "line 4: tick 2 is outside segment 0's ticks 0..1"},
        {head + timing0 + "1 1 1 0\n", "line 4: segment 1 has no timing line (the file times 1 segments)"},
    };
    for (const Case& c : cases) {
        const std::string message = step_error(c.text);
        EXPECT_NE(message.find(c.expected), std::string::npos) << "input: " << c.text << "\nmessage: " << message;
    }
    // Timings as decas writes them, across two segments, parse.
    EXPECT_EQ(step_error(head + timing0 + "# segment=1 degree=1 m=2 first_tick=2 iterations=4\n1 0 1 0\n5 1 0 1\n"), "");
}

TEST(StepFormat, EchoedUserTextIsBoundedAndPrintable) {
    const std::string head = "# decas-steps/1 axes=1 tick=iteration\n# start=0\n";
    // A NUL byte inside a word: escaped, and nothing after it is lost.
    const std::string with_nul = step_error(head + std::string("1x\0yz 0 1\n", 11));
    EXPECT_EQ(with_nul.find('\0'), std::string::npos);
    EXPECT_NE(with_nul.find("tick '1x\\x00yz' is not a non-negative integer"), std::string::npos) << with_nul;
    const std::string mode = step_error(head + std::string("# mode=fa\0st\n", 14));
    EXPECT_NE(mode.find("unknown mode 'fa\\x00st'"), std::string::npos) << mode;
    // A megabyte word is cut to kExcerptBytes bytes.
    const std::string huge(1 << 20, '7');
    const std::string message = step_error(head + "0 0 " + huge + "\n");
    EXPECT_NE(message.find("step '" + std::string(kExcerptBytes, '7') + "...' of axis 0"), std::string::npos) << message.substr(0, 200);
    EXPECT_LT(message.size(), 200U);
}

TEST(MessageText, QuotesEscapesAndCuts) {
    EXPECT_EQ(quoted_excerpt("fast"), "'fast'");
    EXPECT_EQ(quoted_excerpt("abcdef", 3), "'abc...'");
    EXPECT_EQ(quoted_excerpt("abc", 3), "'abc'");
    const std::string control = quoted_excerpt(std::string("a\0b\n\x7f", 5));
    EXPECT_EQ(control.find('\0'), std::string::npos);
    EXPECT_EQ(control.find('\n'), std::string::npos);
}

TEST(StepFormat, WriteStepFileStreamsPiecesOfTheSameText) {
    const Path path = parse_path_json(with_segments(R"([{"bezier":[[0,0],[40000,-30000]]},{"bezier":[[40000,-30000],[0,0],[9,9]]}])"), "in.json");
    RunResult run = run_path(path, RunOptions{});
    const StepFile copied = make_step_file(path, run);
    const std::string whole = format_step_file(copied);
    std::string joined;
    std::size_t pieces = 0, largest = 0;
    write_step_file(copied, [&](std::string_view piece) {
        joined.append(piece);
        ++pieces;
        largest = std::max(largest, piece.size());
    });
    EXPECT_EQ(joined, whole);
    EXPECT_GT(pieces, 1U);                       // the text is not built as one string
    EXPECT_LE(largest, (std::size_t{1} << 16) + 64);  // a piece is about 64 KiB
    // Moving the steps out of the run gives the same file and leaves the timings.
    const std::size_t records = run.steps.size();
    const StepFile moved = make_step_file(path, std::move(run));
    EXPECT_EQ(moved.steps.size(), records);
    EXPECT_EQ(moved.steps, copied.steps);
    EXPECT_TRUE(run.steps.empty());
    EXPECT_EQ(run.segments.size(), 2U);
    EXPECT_EQ(format_step_file(moved), whole);
}

// ---- OutputSet: all or nothing ----------------------------------------------------------------

namespace fs = std::filesystem;

class Outputs : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("decas-io-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string put(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name) << text;
        return (dir_ / name).string();
    }
    std::string slurp(const std::string& name) {
        std::ifstream in(dir_ / name);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    std::vector<std::string> entries() {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    fs::path dir_;
};

OutputWriter text(const std::string& content) {
    return [content](OutputStream& out) { out.write(content); };
}

TEST_F(Outputs, AllAreReplacedTogether) {
    const std::string a = put("a.txt", "old a"), b = (dir_ / "b.txt").string();
    OutputSet outputs;
    outputs.add("--a", a);
    outputs.add("--b", b);
    // The temporaries exist from add() on, hidden beside their targets.
    EXPECT_EQ(entries().size(), 3U);
    EXPECT_EQ(slurp("a.txt"), "old a");
    outputs.commit({text("new a"), text("new b")});
    EXPECT_EQ(slurp("a.txt"), "new a");
    EXPECT_EQ(slurp("b.txt"), "new b");
    EXPECT_EQ(entries(), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST_F(Outputs, AFailingWriterLeavesEveryOldFileAndNoTemporary) {
    const std::string a = put("a.txt", "old a"), b = put("b.txt", "old b");
    OutputSet outputs;
    outputs.add("--a", a);
    outputs.add("--b", b);
    const OutputWriter failing = [](OutputStream& out) {
        out.write("half");
        throw OutputError("b.txt: write failed: No space left on device");
    };
    EXPECT_THROW(outputs.commit({text("new a"), failing}), OutputError);
    EXPECT_EQ(slurp("a.txt"), "old a");  // written to its temporary already, but not renamed
    EXPECT_EQ(slurp("b.txt"), "old b");
    EXPECT_EQ(entries(), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST_F(Outputs, AnOutputThatCannotBePreparedFailsBeforeAnyWrite) {
    const std::string a = put("a.txt", "old a");
    {
        OutputSet outputs;
        outputs.add("--a", a);
        EXPECT_THROW(outputs.add("--b", (dir_ / "missing" / "b.txt").string()), OutputError);
        EXPECT_THROW(outputs.add("--c", dir_.string()), OutputError);  // a folder
    }  // the destructor removes a's temporary
    EXPECT_EQ(slurp("a.txt"), "old a");
    EXPECT_EQ(entries(), (std::vector<std::string>{"a.txt"}));
}

TEST_F(Outputs, BadNamesAreInputErrors) {
    const std::string input = put("in.json", "{}");
    fs::create_symlink(dir_ / "in.json", dir_ / "link.json");
    fs::create_hard_link(dir_ / "in.json", dir_ / "hard.json");
    OutputSet outputs({input});
    EXPECT_THROW(outputs.add("--steps", ""), InputError);
    EXPECT_THROW(outputs.add("--steps", input), InputError);
    EXPECT_THROW(outputs.add("--steps", (dir_ / "link.json").string()), InputError);
    EXPECT_THROW(outputs.add("--steps", (dir_ / "hard.json").string()), InputError);
    outputs.add("--steps", (dir_ / "x.txt").string());
    EXPECT_THROW(outputs.add("--plot", (dir_ / "." / "x.txt").string()), InputError);
    outputs.add("--report", "-");
    EXPECT_THROW(outputs.add("--plot", "-"), InputError);
    try {
        outputs.add("--plot", (dir_ / "x.txt").string());
        ADD_FAILURE() << "no error for a second output on one path";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("--plot and --steps name the same file"), std::string::npos) << error.what();
    }
}

TEST_F(Outputs, NewFilesHonourTheUmaskReplacedFilesKeepTheirMode) {
    const std::string kept = put("kept.txt", "old");
    ::chmod(kept.c_str(), 0600);
    const mode_t previous = ::umask(027);
    {
        OutputSet outputs;
        outputs.add("--a", kept);
        outputs.add("--b", (dir_ / "new.txt").string());
        outputs.commit({text("a"), text("b")});
    }
    ::umask(previous);
    struct stat info {};
    ASSERT_EQ(::stat(kept.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600U);
    ASSERT_EQ(::stat((dir_ / "new.txt").c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0640U);
}

TEST_F(Outputs, SymbolicLinksAreFollowed) {
    put("target.txt", "old");
    fs::create_symlink("target.txt", dir_ / "link.txt");             // relative, to an existing file
    fs::create_symlink(dir_ / "fresh.txt", dir_ / "dangling.txt");   // to a file not there yet
    write_file_atomic((dir_ / "link.txt").string(), "new");
    write_file_atomic((dir_ / "dangling.txt").string(), "fresh");
    EXPECT_TRUE(fs::is_symlink(dir_ / "link.txt"));
    EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.txt"));
    EXPECT_EQ(slurp("target.txt"), "new");
    EXPECT_EQ(slurp("fresh.txt"), "fresh");
    EXPECT_EQ(entries(), (std::vector<std::string>{"dangling.txt", "fresh.txt", "link.txt", "target.txt"}));
}

TEST_F(Outputs, CommitChecksItsWriters) {
    OutputSet outputs;
    outputs.add("--a", (dir_ / "a.txt").string());
    EXPECT_THROW(outputs.commit({}), std::invalid_argument);
}

}  // namespace
}  // namespace decas
