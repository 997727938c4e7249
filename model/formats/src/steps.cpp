// steps.cpp -- decas-steps/1 writing and parsing.
#include "decas/formats/steps.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <limits>
#include <system_error>

#include "decas/formats/user_text.hpp"
#include "decas/kernel/errors.hpp"

namespace decas {

namespace {

// The shortest text that reads back as the same double (0.1, not 0.10000000000000001).
std::string shortest_text(double value) {
    char buffer[32];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, r.ptr);
}

// The clock in plain decimals (48000000, not 4.8e+07), still the shortest that reads back.
std::string clock_text(double hz) {
    char buffer[400];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, hz, std::chars_format::fixed);
    return std::string(buffer, r.ptr);
}

StepFile step_file_header(const Path& path, const RunResult& run) {
    StepFile file;
    file.axes = path.axis_count();
    file.start = path.start();
    file.mode = run.mode;
    file.timings = run.segments;
    return file;
}

}  // namespace

StepFile make_step_file(const Path& path, const RunResult& run) {
    StepFile file = step_file_header(path, run);
    file.steps = run.steps;
    return file;
}

StepFile make_step_file(const Path& path, RunResult&& run) {
    StepFile file = step_file_header(path, run);
    file.steps = std::move(run.steps);
    run.steps.clear();
    return file;
}

void write_step_file(const StepFile& file, const std::function<void(std::string_view)>& sink) {
    constexpr std::size_t kPiece = std::size_t{1} << 16;
    std::string out;
    out.reserve(kPiece + 256);
    out += "# decas-steps/1 axes=" + std::to_string(file.axes) + (file.clock_ticks() ? " tick=clock" : " tick=iteration") +
           "\n# start=";
    for (int a = 0; a < file.axes; ++a) {
        if (a) out += ',';
        out += std::to_string(file.start[a]);
    }
    out += "\n";
    if (file.clock_hz) out += "# clock_hz=" + clock_text(*file.clock_hz) + "\n";
    if (file.mode) out += std::string("# mode=") + mode_name(*file.mode) + "\n";
    if (file.chords) {
        out += "# interpolator=chords chord_tolerance=" + shortest_text(file.chords->tolerance) +
               " chords=" + std::to_string(file.chords->chords) + "\n";
    }
    for (std::size_t i = 0; i < file.timings.size(); ++i) {
        const SegmentTiming& t = file.timings[i];
        out += "# segment=" + std::to_string(i) + " degree=" + std::to_string(t.degree) + " m=" + std::to_string(t.m) +
               " first_tick=" + std::to_string(t.first_tick) + " iterations=" + std::to_string(t.iterations) + "\n";
        if (out.size() >= kPiece) {
            sink(out);
            out.clear();
        }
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
        if (out.size() >= kPiece) {
            sink(out);
            out.clear();
        }
    }
    if (!out.empty()) sink(out);
}

std::string format_step_file(const StepFile& file) {
    std::string out;
    out.reserve(64 + file.steps.size() * (12 + 3 * static_cast<std::size_t>(file.axes)));
    write_step_file(file, [&out](std::string_view piece) { out.append(piece); });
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

enum class Parsed { Ok, NotANumber, OutOfRange };

template <class T>
Parsed parse_number(std::string_view text, T& value) {
    const char* end = text.data() + text.size();
    const auto r = std::from_chars(text.data(), end, value);
    if (text.empty() || r.ptr != end) return Parsed::NotANumber;
    if (r.ec == std::errc::result_out_of_range) return Parsed::OutOfRange;
    return r.ec == std::errc() ? Parsed::Ok : Parsed::NotANumber;
}

// A number that must parse: `what` ("tick ", "m=") and the echoed text name it in the message.
template <class T>
T required_number(const LineReader& reader, std::string_view text, const std::string& what, const char* expected) {
    T value{};
    switch (parse_number(text, value)) {
        case Parsed::Ok: return value;
        case Parsed::OutOfRange: reader.fail(what + quoted_excerpt(text) + " is out of range");
        case Parsed::NotANumber: break;
    }
    reader.fail(what + quoted_excerpt(text) + " is not " + expected);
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

constexpr std::uint64_t kMaxTick = std::numeric_limits<std::uint64_t>::max();

// "# segment=K degree=D m=M first_tick=T iterations=I": the timing of the next segment.
SegmentTiming parse_timing(const LineReader& reader, const std::vector<std::string_view>& words,
                           const std::vector<SegmentTiming>& earlier, bool clock_ticks) {
    static const char* const kKeys[] = {"segment", "degree", "m", "first_tick", "iterations"};
    std::string_view values[5];
    if (words.size() != 5) {
        reader.fail("malformed segment timing line (expected '# segment=K degree=D m=M first_tick=T iterations=I')");
    }
    for (int k = 0; k < 5; ++k) {
        if (!header_value(words[k], kKeys[k], values[k])) {
            reader.fail(std::string("malformed segment timing line: expected ") + kKeys[k] + "=, got " + quoted_excerpt(words[k]));
        }
    }
    const char* const kCount = "a non-negative integer";
    const auto index = required_number<std::uint64_t>(reader, values[0], "segment timing: segment=", kCount);
    SegmentTiming t;
    t.degree = required_number<int>(reader, values[1], "segment timing: degree=", kCount);
    t.m = required_number<int>(reader, values[2], "segment timing: m=", kCount);
    t.first_tick = required_number<std::uint64_t>(reader, values[3], "segment timing: first_tick=", kCount);
    t.iterations = required_number<std::uint64_t>(reader, values[4], "segment timing: iterations=", kCount);
    if (index != earlier.size()) {
        reader.fail("malformed segment timing line: segment=" + std::to_string(index) + " out of order, expected segment=" +
                    std::to_string(earlier.size()));
    }
    if (t.degree < 1 || t.degree > kMaxDegree) {
        reader.fail("segment timing: degree=" + std::to_string(t.degree) + " is outside 1.." + std::to_string(kMaxDegree));
    }
    if (t.m < kMinM || t.m > kModelMaxM) {
        reader.fail("segment timing: m=" + std::to_string(t.m) + " is outside the model's range " + std::to_string(kMinM) +
                    ".." + std::to_string(kModelMaxM));
    }
    if (t.iterations != std::uint64_t{1} << t.m) {
        reader.fail("segment timing: iterations=" + std::to_string(t.iterations) + " is not 2^m = " +
                    std::to_string(std::uint64_t{1} << t.m));
    }
    const std::uint64_t expected_first = earlier.empty() ? 0 : earlier.back().first_tick + earlier.back().iterations;
    if (clock_ticks) {
        // At most one iteration per clock: a segment needs at least as many clocks as iterations.
        if (t.first_tick < expected_first) {
            reader.fail("segment timing: first_tick=" + std::to_string(t.first_tick) + " leaves segment " +
                        std::to_string(earlier.size() - 1) + " fewer clocks than its iterations (at least " +
                        std::to_string(expected_first) + " expected: one iteration per clock at most)");
        }
    } else if (t.first_tick != expected_first) {
        reader.fail("segment timing: first_tick=" + std::to_string(t.first_tick) + ", expected " +
                    std::to_string(expected_first) + " (ticks count every iteration from 0)");
    }
    if (t.iterations > kMaxTick - t.first_tick) reader.fail("segment timing: first_tick + iterations overflows 64 bits");
    return t;
}

// "# interpolator=decas" (says nothing more than a mode line) or
// "# interpolator=chords chord_tolerance=T chords=N".
std::optional<ChordHeader> parse_interpolator(const LineReader& reader, const std::vector<std::string_view>& words,
                                              std::string_view name) {
    if (name == "decas" && words.size() == 1) return std::nullopt;
    if (name != "chords") {
        reader.fail("unknown interpolator " + quoted_excerpt(name) + " (expected decas or chords)");
    }
    std::string_view tolerance_text, chords_text;
    if (words.size() != 3 || !header_value(words[1], "chord_tolerance", tolerance_text) ||
        !header_value(words[2], "chords", chords_text)) {
        reader.fail("malformed interpolator line (expected '# interpolator=chords chord_tolerance=T chords=N')");
    }
    ChordHeader header;
    const std::string tolerance_string(tolerance_text);
    char* end = nullptr;
    header.tolerance = std::strtod(tolerance_string.c_str(), &end);
    if (end != tolerance_string.c_str() + tolerance_string.size() || !std::isfinite(header.tolerance) ||
        header.tolerance <= 0) {
        reader.fail("chord_tolerance=" + quoted_excerpt(tolerance_text) + " is not a number > 0");
    }
    header.chords = required_number<std::uint64_t>(reader, chords_text, "chords=", "a non-negative integer");
    return header;
}

// "# clock_hz=H", the third line of a tick=clock file: H a finite number > 0.
double parse_clock_line(const LineReader& reader, std::string_view line) {
    const auto words = split_words(line.substr(line.empty() ? 0 : 1), ' ');
    std::string_view value;
    if (line.empty() || line.front() != '#' || words.size() != 1 || !header_value(words[0], "clock_hz", value)) {
        reader.fail("expected '# clock_hz=H' (the third line of a tick=clock file)");
    }
    const std::string text(value);
    char* end = nullptr;
    const double hz = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(hz) || hz <= 0) {
        reader.fail("clock_hz=" + quoted_excerpt(value) + " is not a number > 0");
    }
    return hz;
}

}  // namespace

StepFile parse_step_file(const std::string& text, const std::string& source) {
    StepFile file;
    LineReader reader{source};
    std::size_t position = 0;
    bool have_tick = false;
    bool clock_header = false;
    std::uint64_t last_tick = 0;
    std::uint64_t segment_records = 0;  // step lines of the current segment (tick=clock check)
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
                !header_value(words[2], "axes", value) || parse_number(value, file.axes) != Parsed::Ok ||
                (words[3] != "tick=iteration" && words[3] != "tick=clock")) {
                reader.fail("expected the header '# decas-steps/1 axes=N tick=iteration' (or tick=clock)");
            }
            clock_header = words[3] == "tick=clock";
            if (file.axes < 1 || file.axes > kMaxAxes) reader.fail("axes must be 1.." + std::to_string(kMaxAxes));
            continue;
        }
        if (reader.line == 2) {
            const std::string_view prefix = "# start=";
            if (line.substr(0, prefix.size()) != prefix) reader.fail("expected '# start=X,Y,...'");
            for (auto word : split_words(line.substr(prefix.size()), ',')) {
                file.start.push_back(required_number<std::int64_t>(reader, word, "start coordinate ", "an integer"));
            }
            if (static_cast<int>(file.start.size()) != file.axes) {
                reader.fail("start has " + std::to_string(file.start.size()) + " coordinates, axes=" +
                            std::to_string(file.axes));
            }
            continue;
        }
        if (reader.line == 3 && clock_header) {
            file.clock_hz = parse_clock_line(reader, line);
            continue;
        }
        if (line.empty()) continue;
        if (line.front() == '#') {
            const auto words = split_words(line.substr(1), ' ');
            std::string_view value;
            if (!words.empty() && header_value(words[0], "clock_hz", value)) {
                reader.fail(file.clock_ticks() ? "a second '# clock_hz=' line"
                                               : "'# clock_hz=' in a tick=iteration file (only tick=clock files have a clock)");
            }
            if (words.size() == 1 && header_value(words[0], "mode", value)) {
                if (value == mode_name(Mode::Exact)) {
                    file.mode = Mode::Exact;
                } else if (value == mode_name(Mode::Paper)) {
                    file.mode = Mode::Paper;
                } else if (value == mode_name(Mode::Rational)) {
                    file.mode = Mode::Rational;
                } else {
                    reader.fail("unknown mode " + quoted_excerpt(value) + " (expected exact, paper or rational)");
                }
            } else if (!words.empty() && header_value(words[0], "interpolator", value)) {
                file.chords = parse_interpolator(reader, words, value);
            } else if (!words.empty() && header_value(words[0], "segment", value)) {
                if (!file.steps.empty()) reader.fail("segment timing line after the first step line");
                file.timings.push_back(parse_timing(reader, words, file.timings, file.clock_ticks()));
            }
            continue;  // other comment lines are allowed and ignored
        }
        const auto words = split_words(line, ' ');
        if (static_cast<int>(words.size()) != 2 + file.axes) {
            reader.fail("expected '<tick> <segment>' and " + std::to_string(file.axes) + " steps, got " +
                        std::to_string(words.size()) + " fields");
        }
        StepRecord record;
        record.tick = required_number<std::uint64_t>(reader, words[0], "tick ", "a non-negative integer");
        record.segment = required_number<int>(reader, words[1], "segment ", "a non-negative integer");
        if (record.segment < 0) reader.fail("segment " + quoted_excerpt(words[1]) + " is not a non-negative integer");
        for (int a = 0; a < file.axes; ++a) {
            int d = 0;
            if (parse_number(words[2 + a], d) != Parsed::Ok || d < -1 || d > 1) {
                reader.fail("step " + quoted_excerpt(words[2 + a]) + " of axis " + std::to_string(a) + " is not -1, 0 or 1");
            }
            record.step[a] = static_cast<std::int8_t>(d);
        }
        if (record.tick == kMaxTick) {
            reader.fail("tick " + std::to_string(record.tick) + " is too large: the iteration count would overflow 64 bits");
        }
        if (have_tick && record.tick <= last_tick) {
            reader.fail("tick " + std::to_string(record.tick) + " does not increase (previous " + std::to_string(last_tick) + ")");
        }
        if (!file.steps.empty() && record.segment < file.steps.back().segment) {
            reader.fail("segment index " + std::to_string(record.segment) + " goes back");
        }
        if (!file.timings.empty()) {
            if (static_cast<std::size_t>(record.segment) >= file.timings.size()) {
                reader.fail("segment " + std::to_string(record.segment) + " has no timing line (the file times " +
                            std::to_string(file.timings.size()) + " segments)");
            }
            const std::size_t index = static_cast<std::size_t>(record.segment);
            const SegmentTiming& t = file.timings[index];
            if (file.clock_ticks()) {
                const bool last = index + 1 == file.timings.size();
                const std::uint64_t next_first = last ? kMaxTick : file.timings[index + 1].first_tick;
                if (record.tick < t.first_tick || record.tick >= next_first) {
                    reader.fail("tick " + std::to_string(record.tick) + " is outside segment " + std::to_string(record.segment) +
                                "'s clocks " + std::to_string(t.first_tick) + ".." +
                                (last ? std::string() : std::to_string(next_first - 1)));
                }
                segment_records = (!file.steps.empty() && file.steps.back().segment == record.segment) ? segment_records + 1 : 1;
                if (segment_records > t.iterations) {
                    reader.fail("segment " + std::to_string(record.segment) + " has more step lines than its " +
                                std::to_string(t.iterations) + " iterations");
                }
            } else if (record.tick < t.first_tick || record.tick - t.first_tick >= t.iterations) {
                reader.fail("tick " + std::to_string(record.tick) + " is outside segment " + std::to_string(record.segment) +
                            "'s ticks " + std::to_string(t.first_tick) + ".." + std::to_string(t.first_tick + t.iterations - 1));
            }
        }
        have_tick = true;
        last_tick = record.tick;
        file.steps.push_back(record);
    }
    if (reader.line < 2) {
        reader.line = reader.line + 1;
        reader.fail("the file ends before its two header lines");
    }
    if (clock_header && !file.clock_hz) {
        reader.line = reader.line + 1;
        reader.fail("a tick=clock file ends before its '# clock_hz=H' line");
    }
    return file;
}

}  // namespace decas
