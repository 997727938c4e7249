// detect.cpp -- input kinds by file type, decas-text/1 job files, and import_file.
#include <algorithm>
#include <cctype>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "decas/formats/path_json.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/formats/io.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/import/import.hpp"

namespace decas::import {

namespace fs = std::filesystem;

InputKind detect_input_kind(const std::string& filename, const std::string& content) {
    std::string ext = fs::path(filename).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".ngc" || ext == ".nc" || ext == ".gcode" || ext == ".tap") return InputKind::Gcode;
    if (ext == ".svg") return InputKind::Svg;
    if (ext == ".json") {
        check_json_limits(content, filename);  // before a document is built
        const nlohmann::json j = nlohmann::json::parse(content, nullptr, false);
        if (j.is_discarded() || !j.is_object()) return InputKind::PathJson;  // its reader reports why
        const auto it = j.find("format");
        if (it != j.end() && *it == "decas-text/1") return InputKind::TextJob;
        return InputKind::PathJson;  // decas-path/1, or the path reader names what is wrong
    }
    throw InputError(filename + ": unknown file type '" + excerpt(ext) +
                     "' (expected .json decas-path/1 or decas-text/1, .ngc/.nc/.gcode/.tap G-code, .svg)");
}

TextOptions parse_text_job(const std::string& json_text, const std::string& source) {
    check_json_limits(json_text, source);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(json_text);
    } catch (const nlohmann::json::exception& e) {
        // The parser's message ends with the token it read, which can be the rest of the file.
        throw InputError(source + ": not valid JSON: " + excerpt(e.what(), 200));
    }
    // find, not value(): value() throws a type_error when "format" is not a string.
    const auto format = j.is_object() ? j.find("format") : j.end();
    if (!j.is_object() || format == j.end() || !format->is_string() || *format != "decas-text/1")
        throw InputError(source + ": not a decas-text/1 job (\"format\": \"decas-text/1\" missing)");
    TextOptions options;
    options.source = source;
    for (auto it = j.begin(); it != j.end(); ++it) {
        const std::string& key = it.key();
        const nlohmann::json& v = it.value();
        auto number = [&]() {
            if (!v.is_number()) throw InputError(source + ": \"" + key + "\" must be a number");
            return v.get<double>();
        };
        if (key == "format") continue;
        if (key == "text") {
            if (!v.is_string()) throw InputError(source + ": \"text\" must be a string");
            options.text = v.get<std::string>();
        } else if (key == "font") {
            if (!v.is_string()) throw InputError(source + ": \"font\" must be a string (a font file)");
            options.font = v.get<std::string>();
        } else if (key == "height") {
            options.height = number();
        } else if (key == "lift") {
            options.lift = number();
        } else if (key == "x") {
            options.x = number();
        } else if (key == "y") {
            options.y = number();
        } else if (key == "line_spacing") {
            options.line_spacing = number();
        } else {
            throw InputError(source + ": unknown key \"" + excerpt(key) +
                             "\" (decas-text/1 has format, text, font, height, lift, x, y, line_spacing)");
        }
    }
    if (options.text.empty()) throw InputError(source + ": \"text\" is missing or empty");
    if (options.font.empty()) throw InputError(source + ": \"font\" is missing");
    if (!(options.height > 0)) throw InputError(source + ": \"height\" must be a positive number (BLU per em)");
    if (options.lift && !(*options.lift > 0)) throw InputError(source + ": \"lift\" must be positive");
    fs::path font(options.font);
    if (font.is_relative()) font = fs::path(source).parent_path() / font;
    std::error_code ec;
    if (!fs::is_regular_file(font, ec))
        throw InputError(source + ": font file not found: " + excerpt(font.string(), 200));
    options.font = font.string();
    return options;
}

Imported import_file(const std::string& filename, const ImportOptions& options) {
    const std::string content = read_text_file(filename);
    switch (detect_input_kind(filename, content)) {
    case InputKind::PathJson: {
        Imported result;
        result.path = parse_path_json(content, filename);
        return result;
    }
    case InputKind::TextJob: {
        TextOptions text = parse_text_job(content, filename);
        if (options.text_lift) text.lift = options.text_lift;
        if (options.text_height) text.height = *options.text_height;
        text.fraction_bits = options.text_fraction_bits;
        text.progress = options.progress;
        return import_text(text);
    }
    case InputKind::Gcode: {
        GcodeOptions gcode = options.gcode;
        if (!gcode.progress) gcode.progress = options.progress;
        return import_gcode(content, filename, gcode);
    }
    case InputKind::Svg: {
        SvgOptions svg = options.svg;
        if (!svg.progress) svg.progress = options.progress;
        return import_svg(content, filename, svg);
    }
    }
    throw std::logic_error("unreachable");
}

}  // namespace decas::import
