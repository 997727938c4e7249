// decas-path/1 and decas-steps/1: round trips, and every bad-input case named in the spec.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace decas
