// steps.cpp -- decas-steps/1 writing and parsing.
#include "decas/formats/steps.hpp"

#include <charconv>
#include <cstdio>
#include <sstream>

#include "decas/kernel/errors.hpp"

namespace decas {

StepFile make_step_file(const Path& path, const RunResult& run) {
    StepFile file;
    file.axes = path.axis_count();
    file.start = path.start();
    file.mode = run.mode;
    file.timings = run.segments;
    file.steps = run.steps;
    return file;
}

std::string format_step_file(const StepFile& file) {
    std::string out;
    out.reserve(64 + file.steps.size() * (12 + 3 * static_cast<std::size_t>(file.axes)));
    out += "# decas-steps/1 axes=" + std::to_string(file.axes) + " tick=iteration\n# start=";
    for (int a = 0; a < file.axes; ++a) out += (a ? "," : "") + std::to_string(file.start[a]);
    out += "\n";
    if (file.mode) out += std::string("# mode=") + mode_name(*file.mode) + "\n";
    for (std::size_t i = 0; i < file.timings.size(); ++i) {
        const SegmentTiming& t = file.timings[i];
        out += "# segment=" + std::to_string(i) + " degree=" + std::to_string(t.degree) + " m=" + std::to_string(t.m) +
               " first_tick=" + std::to_string(t.first_tick) + " iterations=" + std::to_string(t.iterations) + "\n";
    }
    char buffer[32];
    for (const StepRecord& record : file.steps) {
        auto r = std::to_chars(buffer, buffer + sizeof buffer, record.tick);
        out.append(buffer, r.ptr);
        out += ' ';
        r = std::to_chars(buffer, buffer + sizeof buffer, record.segment);
        out.append(buffer, r.ptr);
        for (int a = 0; a < file.axes; ++a) {
            const int d = record.step[a];
            out += d < 0 ? " -1" : (d > 0 ? " 1" : " 0");
        }
        out += '\n';
    }
    return out;
}

namespace {

struct LineReader {
    const std::string& source;
    std::size_t line = 0;
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError(source + ": line " + std::to_string(line) + ": " + message);
    }
};

template <class T>
bool parse_number(std::string_view text, T& value) {
    const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

std::vector<std::string_view> split_words(std::string_view line, char separator) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == separator || (separator == ' ' && line[i] == '\t'))) ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        while (j < line.size() && line[j] != separator && !(separator == ' ' && line[j] == '\t')) ++j;
        words.push_back(line.substr(i, j - i));
        i = j;
    }
    return words;
}

// "key=value" from a header word; false when the word has another key.
bool header_value(std::string_view word, std::string_view key, std::string_view& value) {
    if (word.size() <= key.size() || word.substr(0, key.size()) != key || word[key.size()] != '=') return false;
    value = word.substr(key.size() + 1);
    return true;
}

}  // namespace

StepFile parse_step_file(const std::string& text, const std::string& source) {
    StepFile file;
    LineReader reader{source};
    std::size_t position = 0;
    bool have_tick = false;
    std::uint64_t last_tick = 0;
    while (position < text.size()) {
        std::size_t end = text.find('\n', position);
        if (end == std::string::npos) end = text.size();
        std::string_view line(text.data() + position, end - position);
        position = end + 1;
        ++reader.line;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (reader.line == 1) {
            const auto words = split_words(line, ' ');
            std::string_view value;
            if (words.size() != 4 || words[0] != "#" || words[1] != "decas-steps/1" ||
                !header_value(words[2], "axes", value) || !parse_number(value, file.axes) || words[3] != "tick=iteration") {
                reader.fail("expected the header '# decas-steps/1 axes=N tick=iteration'");
            }
            if (file.axes < 1 || file.axes > kMaxAxes) reader.fail("axes must be 1.." + std::to_string(kMaxAxes));
            continue;
        }
        if (reader.line == 2) {
            const std::string_view prefix = "# start=";
            if (line.substr(0, prefix.size()) != prefix) reader.fail("expected '# start=X,Y,...'");
            for (auto word : split_words(line.substr(prefix.size()), ',')) {
                std::int64_t c = 0;
                if (!parse_number(word, c)) reader.fail("start coordinate '" + std::string(word) + "' is not an integer");
                file.start.push_back(c);
            }
            if (static_cast<int>(file.start.size()) != file.axes) {
                reader.fail("start has " + std::to_string(file.start.size()) + " coordinates, axes=" +
                            std::to_string(file.axes));
            }
            continue;
        }
        if (line.empty()) continue;
        if (line.front() == '#') {
            const auto words = split_words(line.substr(1), ' ');
            std::string_view value;
            if (words.size() == 1 && header_value(words[0], "mode", value)) {
                try {
                    file.mode = parse_mode(std::string(value).c_str());
                } catch (const InputError& error) {
                    reader.fail(error.what());
                }
            } else if (words.size() == 5 && header_value(words[0], "segment", value)) {
                SegmentTiming t;
                std::size_t index = 0;
                std::string_view v1, v2, v3, v4;
                if (!parse_number(value, index) || index != file.timings.size() || !header_value(words[1], "degree", v1) ||
                    !parse_number(v1, t.degree) || !header_value(words[2], "m", v2) || !parse_number(v2, t.m) ||
                    !header_value(words[3], "first_tick", v3) || !parse_number(v3, t.first_tick) ||
                    !header_value(words[4], "iterations", v4) || !parse_number(v4, t.iterations)) {
                    reader.fail("malformed segment timing line");
                }
                file.timings.push_back(t);
            }
            continue;  // other comment lines are allowed and ignored
        }
        const auto words = split_words(line, ' ');
        if (static_cast<int>(words.size()) != 2 + file.axes) {
            reader.fail("expected '<tick> <segment>' and " + std::to_string(file.axes) + " steps, got " +
                        std::to_string(words.size()) + " fields");
        }
        StepRecord record;
        if (!parse_number(words[0], record.tick)) reader.fail("tick '" + std::string(words[0]) + "' is not a non-negative integer");
        if (!parse_number(words[1], record.segment) || record.segment < 0) {
            reader.fail("segment '" + std::string(words[1]) + "' is not a non-negative integer");
        }
        for (int a = 0; a < file.axes; ++a) {
            int d = 0;
            if (!parse_number(words[2 + a], d) || d < -1 || d > 1) {
                reader.fail("step '" + std::string(words[2 + a]) + "' of axis " + std::to_string(a) + " is not -1, 0 or 1");
            }
            record.step[a] = static_cast<std::int8_t>(d);
        }
        if (have_tick && record.tick <= last_tick) {
            reader.fail("tick " + std::to_string(record.tick) + " does not increase (previous " + std::to_string(last_tick) + ")");
        }
        if (!file.steps.empty() && record.segment < file.steps.back().segment) {
            reader.fail("segment index " + std::to_string(record.segment) + " goes back");
        }
        have_tick = true;
        last_tick = record.tick;
        file.steps.push_back(record);
    }
    if (reader.line < 2) {
        reader.line = reader.line + 1;
        reader.fail("the file ends before its two header lines");
    }
    return file;
}

}  // namespace decas
