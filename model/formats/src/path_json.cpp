// path_json.cpp -- decas-path/1 JSON (formats/path_json.hpp): reading, with errors that name
// the file, line or segment, and writing.
#include "decas/formats/path_json.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>

#include <nlohmann/json.hpp>

#include "decas/formats/io.hpp"
#include "decas/formats/text_position.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {

namespace {

using nlohmann::json;

constexpr const char* kFormatTag = "decas-path/1";
// The parser's messages end with the token it read, which can be the rest of the file.
constexpr std::size_t kParserMessageBytes = 200;

[[noreturn]] void fail_at(const std::string& text, std::size_t offset, const std::string& source,
                          const std::string& message) {
    const TextPosition at = LineIndex(text).at(static_cast<std::ptrdiff_t>(offset));
    throw InputError(source + ": line " + std::to_string(at.line) + ", column " + std::to_string(at.column) + ": " +
                     message);
}

// True when a JSON number that std::from_chars found out of range is too large (rather than
// too small, which the parser reads as 0 or a subnormal): the decimal exponent of its first
// significant digit is positive.
bool json_number_overflows(std::string_view number) {
    std::size_t i = number.empty() || number[0] != '-' ? 0 : 1;
    long long first_digit_exponent = 0;
    bool significant = false;
    long long integer_digits = 0;
    for (; i < number.size() && number[i] >= '0' && number[i] <= '9'; ++i) {
        if (number[i] != '0' && !significant) significant = true, first_digit_exponent = -integer_digits;
        ++integer_digits;
    }
    if (significant) first_digit_exponent += integer_digits - 1;
    if (i < number.size() && number[i] == '.') {
        for (long long k = 1; ++i < number.size() && number[i] >= '0' && number[i] <= '9'; ++k)
            if (number[i] != '0' && !significant) significant = true, first_digit_exponent = -k;
    }
    if (!significant) return false;
    long long exponent = 0;
    if (i < number.size() && (number[i] == 'e' || number[i] == 'E')) {
        ++i;
        const bool negative = i < number.size() && number[i] == '-';
        if (i < number.size() && (number[i] == '-' || number[i] == '+')) ++i;
        for (; i < number.size() && number[i] >= '0' && number[i] <= '9'; ++i)
            exponent = std::min(exponent * 10 + (number[i] - '0'), 1'000'000'000LL);  // saturates
        if (negative) exponent = -exponent;
    }
    return first_digit_exponent + exponent > 0;
}

// The value, bounded for a message.
std::string shown(const json& value) { return excerpt(value.dump()); }

std::string segment_prefix(const std::string& source, std::size_t index) {
    return source + ": segment " + std::to_string(index) + ": ";
}

void require_known_keys(const json& object, std::initializer_list<const char*> keys, const std::string& where) {
    for (const auto& item : object.items()) {
        if (std::none_of(keys.begin(), keys.end(), [&](const char* key) { return item.key() == key; })) {
            throw InputError(where + "unknown key '" + excerpt(item.key()) + "'");
        }
    }
}

// `limit`: kCoordLimit in the path's units (2^-F BLU).
std::int64_t read_coordinate(const json& value, const std::string& where, std::int64_t limit) {
    if (value.is_number_integer()) {
        if (value.is_number_unsigned()) {
            const auto u = value.get<std::uint64_t>();
            if (u > static_cast<std::uint64_t>(limit)) {
                throw InputError(where + "coordinate " + std::to_string(u) + " is out of range (|c| <= " +
                                 std::to_string(limit) + ")");
            }
            return static_cast<std::int64_t>(u);
        }
        return value.get<std::int64_t>();
    }
    if (value.is_number_float()) throw InputError(where + "coordinate " + shown(value) + " is not an integer");
    throw InputError(where + "coordinate " + shown(value) + " is not a number");
}

// A rational segment's "weights": one integer 1 .. kMaxWeight per control point.
std::vector<std::int64_t> read_weights(const json& value, std::size_t point_count, const std::string& where) {
    const std::string range = "1 to " + std::to_string(kMaxWeight) + " (2^" + std::to_string(kMaxWeightBits) + " - 1)";
    if (!value.is_array()) throw InputError(where + "weights: expected an array of integers " + range + ", one per point");
    if (value.size() != point_count) {
        throw InputError(where + "weights: " + std::to_string(value.size()) + " weights for " + std::to_string(point_count) +
                         " control points (one per point)");
    }
    std::vector<std::int64_t> weights;
    for (std::size_t k = 0; k < value.size(); ++k) {
        const json& w = value[k];
        const std::string at = where + "weight " + std::to_string(k) + ": ";
        if (!w.is_number()) throw InputError(at + shown(w) + " is not a number");
        if (!w.is_number_integer()) throw InputError(at + shown(w) + " is not an integer");
        const bool in_range = w.is_number_unsigned() ? w.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMaxWeight)
                                                     : w.get<std::int64_t>() >= 1 && w.get<std::int64_t>() <= kMaxWeight;
        if (!in_range || (w.is_number_unsigned() && w.get<std::uint64_t>() == 0))
            throw InputError(at + shown(w) + " is out of range (weights are " + range + ")");
        weights.push_back(w.get<std::int64_t>());
    }
    return weights;
}

}  // namespace

void check_json_limits(const std::string& text, const std::string& source) {
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '"') {  // strings may hold any bracket: skipped, with their escapes
            for (++i; i < text.size() && text[i] != '"'; ++i)
                if (text[i] == '\\') ++i;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxJsonNesting)
                fail_at(text, i, source, "arrays and objects nested deeper than " + std::to_string(kMaxJsonNesting) +
                                             " levels (decas formats need at most 5)");
        } else if (c == ']' || c == '}') {
            if (depth > 0) --depth;
        } else if (c == '-' || (c >= '0' && c <= '9')) {
            std::size_t end = i;
            while (end < text.size() && std::string_view("0123456789+-.eE").find(text[end]) != std::string_view::npos)
                ++end;
            const std::string_view number(text.data() + i, end - i);
            double value = 0;
            const auto parsed = std::from_chars(number.data(), number.data() + number.size(), value);
            if (parsed.ec == std::errc::result_out_of_range && json_number_overflows(number))
                fail_at(text, i, source, "number " + excerpt(number) + " is out of range (beyond a double, about 1.8e308)");
            i = end - 1;
        }
    }
}

Path parse_path_json(const std::string& text, const std::string& source) {
    check_json_limits(text, source);
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& error) {
        fail_at(text, error.byte > 0 ? error.byte - 1 : 0, source, "malformed JSON: " + excerpt(error.what(), kParserMessageBytes));
    } catch (const json::exception& error) {  // what check_json_limits let through, without a position
        throw InputError(source + ": malformed JSON: " + excerpt(error.what(), kParserMessageBytes));
    }
    if (!document.is_object()) throw InputError(source + ": the top level must be a JSON object");
    require_known_keys(document, {"format", "axes", "segments", "fraction_bits"}, source + ": ");
    if (!document.contains("format") || !document["format"].is_string() || document["format"] != kFormatTag) {
        throw InputError(source + ": format: expected \"" + kFormatTag + "\", got " +
                         (document.contains("format") ? shown(document["format"]) : std::string("nothing")));
    }
    Path path;
    int fraction_bits = 0;
    if (document.contains("fraction_bits")) {
        const json& value = document["fraction_bits"];
        if (!value.is_number_integer() || value.get<std::int64_t>() < 0 || value.get<std::int64_t>() > kMaxFractionBits) {
            throw InputError(source + ": fraction_bits: expected an integer 0 to " + std::to_string(kMaxFractionBits) +
                             ", got " + shown(value));
        }
        fraction_bits = value.get<int>();
    }
    if (!document.contains("axes") || !document["axes"].is_array()) {
        throw InputError(source + ": axes: expected an array of axis names");
    }
    for (const auto& name : document["axes"]) {
        if (!name.is_string()) throw InputError(source + ": axes: axis names must be strings, got " + shown(name));
        path.axes.push_back(name.get<std::string>());
    }
    if (!document.contains("segments") || !document["segments"].is_array()) {
        throw InputError(source + ": segments: expected an array of segments");
    }
    const auto& segments = document["segments"];
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const json& item = segments[i];
        const std::string where = segment_prefix(source, i);
        if (!item.is_object()) throw InputError(where + "a segment must be an object with a \"bezier\" key");
        require_known_keys(item, {"bezier", "feed", "rapid", "weights"}, where);
        if (!item.contains("bezier") || !item["bezier"].is_array()) {
            throw InputError(where + "bezier: expected an array of control points");
        }
        Segment segment;
        segment.fraction_bits = fraction_bits;
        const auto& points = item["bezier"];
        for (std::size_t k = 0; k < points.size(); ++k) {
            const std::string at = where + "point " + std::to_string(k) + ": ";
            if (!points[k].is_array()) throw InputError(at + "a point must be an array of integers");
            Point point;
            for (const auto& c : points[k]) point.push_back(read_coordinate(c, at, kCoordLimit << fraction_bits));
            segment.points.push_back(std::move(point));
        }
        if (item.contains("weights")) segment.weights = read_weights(item["weights"], segment.points.size(), where);
        if (item.contains("feed")) {
            if (!item["feed"].is_number()) throw InputError(where + "feed must be a positive number");
            segment.feed = item["feed"].get<double>();
        }
        if (item.contains("rapid")) {
            if (!item["rapid"].is_boolean()) throw InputError(where + "rapid must be true or false");
            segment.rapid = item["rapid"].get<bool>();
        }
        path.segments.push_back(std::move(segment));
    }
    validate_path(path, source);
    return path;
}

Path read_path_file(const std::string& filename) { return parse_path_json(read_text_file(filename), filename); }

std::string path_to_json(const Path& path) {
    std::ostringstream out;
    out << "{\"format\": \"" << kFormatTag << "\", \"axes\": " << json(path.axes).dump();
    // Written only when set, so that a whole-BLU path is written as before.
    if (path.fraction_bits() != 0) out << ", \"fraction_bits\": " << path.fraction_bits();
    out << ",\n \"segments\": [\n";
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& segment = path.segments[i];
        json item;
        item["bezier"] = segment.points;
        if (segment.rational()) item["weights"] = segment.weights;
        if (segment.feed) item["feed"] = *segment.feed;
        if (segment.rapid) item["rapid"] = true;
        out << "  " << item.dump() << (i + 1 < path.segments.size() ? ",\n" : "\n");
    }
    out << "]}\n";
    return out.str();
}

}  // namespace decas
