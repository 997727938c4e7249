// path_json.cpp -- decas-path/1 JSON (formats/path_json.hpp): reading, with errors that name
// the file, line or segment, and writing.
#include "decas/formats/path_json.hpp"

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "decas/formats/io.hpp"
#include "decas/formats/text_position.hpp"
#include "decas/kernel/defs.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {

namespace {

using nlohmann::json;

constexpr const char* kFormatTag = "decas-path/1";

std::string segment_prefix(const std::string& source, std::size_t index) {
    return source + ": segment " + std::to_string(index) + ": ";
}

void require_known_keys(const json& object, std::initializer_list<const char*> keys, const std::string& where) {
    for (const auto& item : object.items()) {
        if (std::none_of(keys.begin(), keys.end(), [&](const char* key) { return item.key() == key; })) {
            throw InputError(where + "unknown key '" + item.key() + "'");
        }
    }
}

std::int64_t read_coordinate(const json& value, const std::string& where) {
    if (value.is_number_integer()) {
        if (value.is_number_unsigned()) {
            const auto u = value.get<std::uint64_t>();
            if (u > static_cast<std::uint64_t>(kCoordLimit)) {
                throw InputError(where + "coordinate " + std::to_string(u) + " is out of range (|c| <= " +
                                 std::to_string(kCoordLimit) + ")");
            }
            return static_cast<std::int64_t>(u);
        }
        return value.get<std::int64_t>();
    }
    if (value.is_number_float()) throw InputError(where + "coordinate " + value.dump() + " is not an integer");
    throw InputError(where + "coordinate " + value.dump() + " is not a number");
}

}  // namespace

Path parse_path_json(const std::string& text, const std::string& source) {
    json document;
    try {
        document = json::parse(text);
    } catch (const json::parse_error& error) {
        const TextPosition at = LineIndex(text).at(static_cast<std::ptrdiff_t>(error.byte > 0 ? error.byte - 1 : 0));
        throw InputError(source + ": line " + std::to_string(at.line) + ", column " + std::to_string(at.column) +
                         ": malformed JSON: " + error.what());
    }
    if (!document.is_object()) throw InputError(source + ": the top level must be a JSON object");
    require_known_keys(document, {"format", "axes", "segments"}, source + ": ");
    if (!document.contains("format") || !document["format"].is_string() || document["format"] != kFormatTag) {
        throw InputError(source + ": format: expected \"" + kFormatTag + "\", got " +
                         (document.contains("format") ? document["format"].dump() : std::string("nothing")));
    }
    Path path;
    if (!document.contains("axes") || !document["axes"].is_array()) {
        throw InputError(source + ": axes: expected an array of axis names");
    }
    for (const auto& name : document["axes"]) {
        if (!name.is_string()) throw InputError(source + ": axes: axis names must be strings, got " + name.dump());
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
        require_known_keys(item, {"bezier", "feed", "rapid"}, where);
        if (!item.contains("bezier") || !item["bezier"].is_array()) {
            throw InputError(where + "bezier: expected an array of control points");
        }
        Segment segment;
        const auto& points = item["bezier"];
        for (std::size_t k = 0; k < points.size(); ++k) {
            const std::string at = where + "point " + std::to_string(k) + ": ";
            if (!points[k].is_array()) throw InputError(at + "a point must be an array of integers");
            Point point;
            for (const auto& c : points[k]) point.push_back(read_coordinate(c, at));
            segment.points.push_back(std::move(point));
        }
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
    out << "{\"format\": \"" << kFormatTag << "\", \"axes\": " << json(path.axes).dump() << ",\n \"segments\": [\n";
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        const Segment& segment = path.segments[i];
        json item;
        item["bezier"] = segment.points;
        if (segment.feed) item["feed"] = *segment.feed;
        if (segment.rapid) item["rapid"] = true;
        out << "  " << item.dump() << (i + 1 < path.segments.size() ? ",\n" : "\n");
    }
    out << "]}\n";
    return out.str();
}

}  // namespace decas
