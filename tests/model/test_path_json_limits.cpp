// decas-path/1 against hostile input: nesting that would overflow the stack when the document
// is printed or freed, numbers beyond a double, and messages that echo what the user wrote
// (bounded, printable). Also the excerpt and UTF-8 helpers of decas/formats/user_text.hpp.
#include <string>

#include <gtest/gtest.h>

#include "decas/formats/path_json.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {
namespace {

std::string path_error(const std::string& text) {
    try {
        parse_path_json(text, "in.json");
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

std::string with_feed(const std::string& feed) {
    return R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[1]],"feed":)" + feed + "}]}";
}

std::string nested(std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// 10^5 levels crashed the reader (stack overflow printing the value for the message).
TEST(PathJsonLimits, DeepNestingInACoordinateIsRefusedWithItsPosition) {
    const std::string prefix = R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[)";
    const std::string message = path_error(prefix + nested(100000) + "]]}]}");
    EXPECT_TRUE(contains(message, "in.json: line 1, column ")) << message;
    EXPECT_TRUE(contains(message, "nested deeper than " + std::to_string(kMaxJsonNesting))) << message;
    // The level that breaks the limit is named: the document, segments, a segment, bezier and
    // the point make 5; the coordinate's brackets start at column prefix.size() + 1.
    const std::size_t column = prefix.size() + 1 + (kMaxJsonNesting - 5);
    EXPECT_TRUE(contains(message, "column " + std::to_string(column) + ":")) << message;
}

TEST(PathJsonLimits, DeepNestingInFormatAndAxesIsRefused) {
    for (const std::string& text :
         {R"({"format":)" + nested(100000) + R"(,"axes":["X"],"segments":[]})",
          R"({"format":"decas-path/1","axes":[)" + nested(100000) + R"(],"segments":[]})",
          nested(100000)}) {
        const std::string message = path_error(text);
        EXPECT_TRUE(contains(message, "nested deeper than")) << message.substr(0, 200);
        EXPECT_TRUE(contains(message, "line 1, column")) << message.substr(0, 200);
    }
}

TEST(PathJsonLimits, NestingUpToTheLimitIsReadAndReportedBriefly) {
    // kMaxJsonNesting levels are not refused by the depth check; the coordinate is then not a
    // number, and the message shows a bounded excerpt of it.
    const std::string inner = nested(kMaxJsonNesting - 5);
    const std::string message =
        path_error(R"({"format":"decas-path/1","axes":["X"],"segments":[{"bezier":[[0],[)" + inner + "]]}]}");
    EXPECT_TRUE(contains(message, "is not a number")) << message;
    EXPECT_FALSE(contains(message, "nested deeper")) << message;
}

TEST(PathJsonLimits, BracketsInsideStringsDoNotCount) {
    const std::string axis = "\"" + std::string(1000, '[') + "\\\"" + std::string(1000, '{') + "\"";
    const std::string message = path_error(R"({"format":"decas-path/1","axes":[)" + axis +
                                           R"(],"segments":[{"bezier":[[0],[1]]}]})");
    EXPECT_FALSE(contains(message, "nested deeper")) << message.substr(0, 200);
}

// 1e999 escaped as an internal error (exit status 1).
TEST(PathJsonLimits, NumbersBeyondADoubleAreInputErrorsWithTheirPosition) {
    const std::string message = path_error("{\"format\":\"decas-path/1\",\"axes\":[\"X\"],\n\"segments\":[{\"bezier\":[[0],[1e999]]}]}");
    EXPECT_TRUE(contains(message, "in.json: line 2, column 29: number 1e999 is out of range")) << message;
    EXPECT_TRUE(contains(path_error(with_feed("-1.5E+400")), "number -1.5E+400 is out of range"));
    EXPECT_TRUE(contains(path_error(with_feed(std::string(400, '9'))), "is out of range"));
    EXPECT_TRUE(contains(path_error(with_feed("0.0000001e316")), "is out of range"));
}

TEST(PathJsonLimits, TinyNumbersAreNotOverflows) {
    // They read as 0 or a subnormal, as the parser reads them: a rule of the format refuses them.
    EXPECT_TRUE(contains(path_error(with_feed("1e-999")), "feed must be a positive number"));
    EXPECT_EQ(path_error(with_feed("1000e-310")), "");
    EXPECT_EQ(path_error(with_feed("0.5")), "");
}

TEST(PathJsonLimits, EchoedKeysAndValuesAreBoundedAndPrintable) {
    const std::string long_key = std::string(100000, 'k');
    std::string message = path_error(R"({"format":"decas-path/1","axes":["X"],"segments":[],")" + long_key + "\":1}");
    EXPECT_TRUE(contains(message, "unknown key '" + std::string(kExcerptBytes, 'k') + "...'")) << message;
    EXPECT_LT(message.size(), 200u);
    // A NUL byte does not end the message: it is shown escaped, with what follows it.
    message = path_error(R"({"format":"decas-path/1","axes":["X"],"segments":[],"ab\u0000cd":1})");
    EXPECT_TRUE(contains(message, "unknown key 'ab\\x00cd'")) << message;
    message = path_error(R"({"format":")" + long_key + R"(","axes":["X"],"segments":[]})");
    EXPECT_TRUE(contains(message, "format: expected")) << message;
    EXPECT_LT(message.size(), 200u);
    message = path_error(R"({"format":"decas-path/1","axes":[")" + long_key + R"(", 7],"segments":[]})");
    EXPECT_TRUE(contains(message, "axis names must be strings, got 7")) << message;
}

TEST(PathJsonLimits, ParserMessagesAreBounded) {
    // An unterminated string: the parser's message quotes everything it read.
    const std::string message = path_error(R"({"format":"decas-path/1","axes":[")" + std::string(100000, 'x'));
    EXPECT_TRUE(contains(message, "malformed JSON")) << message.substr(0, 300);
    EXPECT_LT(message.size(), 400u);
}

TEST(UserText, ExcerptCutsAtACharacterAndEscapesControls) {
    EXPECT_EQ(excerpt("abc"), "abc");
    EXPECT_EQ(excerpt("abcdef", 3), "abc...");
    EXPECT_EQ(excerpt(std::string("a\0b\n\x7f", 5)), "a\\x00b\\x0a\\x7f");
    EXPECT_EQ(excerpt("back\\slash"), "back\\\\slash");
    EXPECT_EQ(excerpt("h\xc3\xb6he"), "h\xc3\xb6he");           // UTF-8 kept
    EXPECT_EQ(excerpt("h\xc3\xb6he", 2), "h...");                // not cut inside a character
    EXPECT_EQ(excerpt("a\xc0\xaf" "b"), "a\\xc0\\xafb");         // overlong '/': not UTF-8
    EXPECT_EQ(excerpt("\xc2\x85"), "\\xc2\\x85");                // C1 control U+0085
}

TEST(UserText, DecodeUtf8IsStrict) {
    const auto decode = [](const std::string& s) { return decode_utf8_at(s, 0); };
    ASSERT_TRUE(decode("a"));
    EXPECT_EQ(decode("\xe4\xb8\xad")->code_point, U'\u4e2d');
    EXPECT_EQ(decode("\xe4\xb8\xad")->length, 3u);
    EXPECT_EQ(decode("\xf4\x8f\xbf\xbf")->code_point, U'\U0010ffff');
    EXPECT_FALSE(decode("\xc0\xaf"));          // overlong '/'
    EXPECT_FALSE(decode("\xe0\x80\xaf"));      // overlong, three bytes
    EXPECT_FALSE(decode("\xf0\x80\x80\xaf"));  // overlong, four bytes
    EXPECT_FALSE(decode("\xed\xa0\x80"));      // U+D800, a surrogate
    EXPECT_FALSE(decode("\xed\xbf\xbf"));      // U+DFFF
    EXPECT_FALSE(decode("\xf4\x90\x80\x80"));  // U+110000
    EXPECT_FALSE(decode("\xf8\x88\x80\x80\x80"));
    EXPECT_FALSE(decode("\x80"));              // a continuation byte alone
    EXPECT_FALSE(decode("\xe4\xb8"));          // truncated
    EXPECT_FALSE(decode("\xe4" "a" "\xad"));   // not a continuation
    EXPECT_FALSE(decode_utf8_at("a", 1));      // past the end
}

}  // namespace
}  // namespace decas
