// gcode.cpp -- LinuxCNC G-code (G0 G1 G2 G3 G5 G5.1 G5.2/G5.3, G17 G20 G21 G90 G91 G90.1 G91.1,
// F, N, comments, M2 M30) to decas-path/1. See docs/import.md for the semantics followed.
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "decas/formats/number_format.hpp"
#include "decas/formats/text_position.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/import/geometry.hpp"

namespace decas::import {
namespace {

constexpr double kPi = std::numbers::pi;

struct Word {
    char letter;
    double value;
    int column;
};

struct Block {
    int line = 0;
    std::vector<Word> words;
    bool percent = false;  // a line holding only '%'
    bool empty = true;
};

std::string where(const std::string& file, int line, int column) {
    return format_position(file, TextPosition{line, column});
}

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& message) {
    throw InputError(where(file, line, column) + ": " + message);
}

// A word's number (`[+-]digits[.digits]`, as the tokenizer collected it), checked: a value
// beyond kMaxGcodeNumber (or a double) is an error at its column; one below the smallest double
// (0.000...1 with 400 zeros) is 0.
double word_number(const std::string& number, char letter, const std::string& file, int line, int column) {
    const char* begin = number.data();
    const char* end = number.data() + number.size();
    if (begin != end && *begin == '+') ++begin;  // from_chars takes '-' only
    double value = 0;
    auto parsed = std::from_chars(begin, end, value);
    const bool below_one = number.find_first_of("123456789") > number.find('.');
    if (parsed.ec == std::errc::result_out_of_range && below_one) parsed.ec = std::errc(), value = 0;
    if (parsed.ec != std::errc() || parsed.ptr != end || !(std::fabs(value) <= kMaxGcodeNumber)) {
        fail(file, line, column, std::string("number ") + excerpt(number) + " after '" + letter +
                                     "' is out of range (|value| <= " + format_number(kMaxGcodeNumber, 6) + ")");
    }
    return value;
}

Block tokenize(const std::string& text, int line, const std::string& file) {
    Block block;
    block.line = line;
    // Non-blank characters outside comments, with their 1-based columns (LinuxCNC ignores
    // spaces and tabs anywhere, even inside numbers).
    std::vector<std::pair<char, int>> chars;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        const int column = static_cast<int>(i) + 1;
        if (c == '(') {
            const std::size_t close = text.find(')', i);
            if (close == std::string::npos) fail(file, line, column, "unclosed comment '('");
            const std::size_t nested = text.find('(', i + 1);
            if (nested != std::string::npos && nested < close)
                fail(file, line, static_cast<int>(nested) + 1, "nested comment");
            i = close;
            continue;
        }
        if (c == ';') break;
        if (c == ' ' || c == '\t' || c == '\r') continue;
        chars.emplace_back(c, column);
    }
    if (chars.size() == 1 && chars[0].first == '%') {
        block.percent = true;
        return block;
    }
    std::size_t k = 0;
    while (k < chars.size()) {
        const auto [raw, column] = chars[k];
        if (k == 0 && raw == '/') fail(file, line, column, "block delete '/' is not supported");
        if (!std::isalpha(static_cast<unsigned char>(raw))) {
            fail(file, line, column, "unexpected character '" + excerpt(std::string(1, raw)) + "' (expected a word letter)");
        }
        const char letter = static_cast<char>(std::toupper(static_cast<unsigned char>(raw)));
        ++k;
        if (k < chars.size() && (chars[k].first == '[' || chars[k].first == '#'))
            fail(file, line, chars[k].second, "expressions and parameters ([...], #) are not supported");
        std::string number;
        const int number_column = k < chars.size() ? chars[k].second : column + 1;
        if (k < chars.size() && (chars[k].first == '+' || chars[k].first == '-')) number += chars[k++].first;
        bool digits = false, point = false;
        while (k < chars.size()) {
            const char c = chars[k].first;
            if (std::isdigit(static_cast<unsigned char>(c))) digits = true;
            else if (c == '.' && !point) point = true;
            else break;
            number += c;
            ++k;
        }
        if (!digits) fail(file, line, number_column, std::string("bad number after '") + letter + "'");
        Word word{letter, word_number(number, letter, file, line, number_column), column};
        for (const Word& other : block.words)
            if (other.letter == letter && letter != 'G' && letter != 'M')
                fail(file, line, column, std::string("word '") + letter + "' appears twice in one line");
        block.words.push_back(word);
    }
    block.empty = block.words.empty();
    return block;
}

enum class Motion { None, Rapid, Linear, ArcCw, ArcCcw, Cubic, Quadratic, Nurbs };

struct Nurbs {
    std::vector<std::array<double, 3>> points;  // mm
    std::vector<double> weights;
    int order = 3;
    int line = 0;
    int column = 0;  // of G5.2
};

class Interpreter {
public:
    Interpreter(const std::string& file, const GcodeOptions& options, bool use_z)
        : file_(file), builder_(use_z ? std::vector<std::string>{"X", "Y", "Z"}
                                      : std::vector<std::string>{"X", "Y"}, file, options.fraction_bits),
          use_z_(use_z), on_move_(options.on_move), arcs_(options.arcs), max_m_(options.max_m) {
        const char letters[3] = {'X', 'Y', 'Z'};
        for (int a = 0; a < 3; ++a) {
            auto it = options.steps_per_mm.find(letters[a]);
            scale_[a] = it != options.steps_per_mm.end() ? it->second : options.default_steps_per_mm;
        }
        builder_.set_position(to_blu(pos_));
    }

    bool execute(const Block& block);  // false after M2/M30
    Imported finish(int last_line) {
        if (nurbs_) fail(file_, last_line, 1, "end of file inside a G5.2 NURBS block (missing G5.3)");
        return builder_.finish();
    }

private:
    using P3 = std::array<double, 3>;

    DPoint to_blu(const P3& p) const {
        DPoint out{p[0] * scale_[0], p[1] * scale_[1]};
        if (use_z_) out.push_back(p[2] * scale_[2]);
        return out;
    }

    std::optional<double> feed_for(const std::vector<DPoint>& blu) const {
        if (!feed_) return std::nullopt;
        return feed_along(blu, scale_, *feed_ * unit_ / 60.0);
    }

    void emit_bezier(const std::vector<P3>& mm, int line) {
        std::vector<DPoint> blu;
        for (const P3& p : mm) blu.push_back(to_blu(p));
        const auto feed = feed_for(blu);
        builder_.add(std::move(blu), false, feed, "line " + std::to_string(line));
    }

    void emit_smooth(const SmoothCurve& curve, int line, int column, const std::string& what) {
        const CubicApproximation approx = approximate(curve, line, column, what);
        for (const auto& piece : approx.pieces) {
            builder_.add(piece, false, feed_for(piece),
                         "line " + std::to_string(line) + " (" + what + ")", approx.error);
        }
    }

    // approximate_by_cubics, its refusal placed at the line.
    CubicApproximation approximate(const SmoothCurve& curve, int line, int column, const std::string& what) const {
        try {
            return approximate_by_cubics(curve, kApproximationTolerance);
        } catch (const InputError& e) {
            fail(file_, line, column, what + ": " + e.what());
        }
    }

    const Word* find(const Block& b, char letter) const {
        for (const Word& w : b.words)
            if (w.letter == letter) return &w;
        return nullptr;
    }

    P3 target(const Block& b) const {
        P3 t = pos_;
        const char letters[3] = {'X', 'Y', 'Z'};
        for (int a = 0; a < 3; ++a)
            if (const Word* w = find(b, letters[a])) t[a] = (absolute_ ? 0 : pos_[a]) + w->value * unit_;
        return t;
    }

    // Words that only belong to some motions.
    void reject_unused(const Block& b, const std::string& allowed, const std::string& context) const {
        for (const Word& w : b.words)
            if (std::string("IJPQRL").find(w.letter) != std::string::npos &&
                allowed.find(w.letter) == std::string::npos)
                fail(file_, b.line, w.column, std::string("word '") + w.letter + "' is not allowed " + context);
    }
    // What one line asks for, beyond the modal words read_words applies on the way.
    struct LineCodes {
        std::optional<Motion> motion;  // G0 G1 G2 G3 G5 G5.1 on this line
        bool nurbs_start = false, nurbs_stop = false;  // G5.2, G5.3
        int motion_column = 0;
        bool has_axis = false;
        bool end_program = false;  // M2 or M30
        std::string timing_words;  // P/Q that belong to G64 or G4 on this line
    };
    LineCodes read_words(const Block& b);
    void read_g_word(const Block& b, const Word& w, LineCodes& codes);
    bool read_motion_code(const Block& b, const Word& w, long code, LineCodes& codes) const;
    void set_motion(const Block& b, LineCodes& codes, Motion m, int column) const;
    void apply_modal_g_code(const Block& b, const Word& w, long code, LineCodes& codes);
    bool m_word_ends_program(const Block& b, const Word& w) const;
    void continue_nurbs_block(const Block& b, const LineCodes& codes);
    void start_nurbs_block(const Block& b, const LineCodes& codes);
    void run_motion(const Block& b, const LineCodes& codes);
    void dispatch_motion(const Block& b, bool has_axis);
    void straight(const Block& b, bool has_axis);
    void arc(const Block& b, bool clockwise);
    void cubic(const Block& b);
    void quadratic(const Block& b);
    void nurbs_point(const Block& b);
    double nurbs_weight(const Block& b, const Word& p) const;
    void nurbs_end(const Block& b);

    // The motion as read (mm), for GcodeOptions::on_move.
    void report_move(CanonicalMove::Kind kind, int line, bool rapid, const P3& end,
                     std::vector<P3> control = {}, std::vector<double> weights = {}, int order = 0) const {
        if (!on_move_) return;
        CanonicalMove m;
        m.kind = kind;
        m.line = line;
        m.rapid = rapid;
        m.start = pos_;
        m.end = end;
        if (feed_ && !rapid) m.feed = *feed_ * unit_;
        m.control = std::move(control);
        m.weights = std::move(weights);
        m.order = order;
        on_move_(m);
    }

    std::string file_;
    PathBuilder builder_;
    bool use_z_;
    std::function<void(const CanonicalMove&)> on_move_;
    ArcForm arcs_;
    int max_m_;
    std::array<double, 3> scale_{};
    P3 pos_{0, 0, 0};
    double unit_ = 1.0;  // mm per program unit (G21: 1, G20: 25.4)
    bool absolute_ = true;
    bool arc_absolute_ = false;  // G90.1
    std::optional<double> feed_;  // F, program units per minute
    Motion motion_ = Motion::None;
    bool last_was_cubic_ = false;
    double last_p_ = 0, last_q_ = 0;  // previous G5's P Q (program units)
    std::optional<Nurbs> nurbs_;
};

bool Interpreter::execute(const Block& b) {
    const LineCodes codes = read_words(b);
    if (nurbs_) {
        continue_nurbs_block(b, codes);
    } else if (codes.nurbs_stop) {
        fail(file_, b.line, codes.motion_column, "G5.3 without a G5.2 NURBS block");
    } else if (codes.nurbs_start) {
        start_nurbs_block(b, codes);
    } else {
        run_motion(b, codes);
    }
    return !codes.end_program;
}

// Checks every word in line order and applies the modal ones (F, units, distance modes) at
// once, so a later word of the same line already sees them; the motion is only recorded.
Interpreter::LineCodes Interpreter::read_words(const Block& b) {
    LineCodes codes;
    for (const Word& w : b.words) {
        switch (w.letter) {
        case 'N': break;
        case 'X': case 'Y': case 'Z': codes.has_axis = true; break;
        case 'I': case 'J': case 'P': case 'Q': case 'R': case 'L': break;
        case 'F':
            if (w.value <= 0) fail(file_, b.line, w.column, "F must be positive");
            feed_ = w.value;
            break;
        case 'G': read_g_word(b, w, codes); break;
        case 'M':
            if (m_word_ends_program(b, w)) codes.end_program = true;
            break;
        case 'S': case 'T': break;  // spindle speed, tool number: machine settings, not geometry
        case 'K':
            fail(file_, b.line, w.column, "word 'K' is not supported (arcs are in the XY plane, G17)");
        default:
            fail(file_, b.line, w.column, std::string("unsupported word '") + w.letter + "'");
        }
    }
    return codes;
}

void Interpreter::read_g_word(const Block& b, const Word& w, LineCodes& codes) {
    if (!(w.value >= 0 && w.value < 1000)) fail(file_, b.line, w.column, "bad G code");
    const long code = std::lround(w.value * 10);  // tenths: G5.2 is 52
    if (std::fabs(w.value * 10 - static_cast<double>(code)) > 1e-6) fail(file_, b.line, w.column, "bad G code");
    if (!read_motion_code(b, w, code, codes)) apply_modal_g_code(b, w, code, codes);
}

// G0 G1 G2 G3 G5 G5.1 G5.2 G5.3: at most one of them per line. False for any other code.
bool Interpreter::read_motion_code(const Block& b, const Word& w, long code, LineCodes& codes) const {
    switch (code) {
    case 0: set_motion(b, codes, Motion::Rapid, w.column); return true;
    case 10: set_motion(b, codes, Motion::Linear, w.column); return true;
    case 20: set_motion(b, codes, Motion::ArcCw, w.column); return true;
    case 30: set_motion(b, codes, Motion::ArcCcw, w.column); return true;
    case 50: set_motion(b, codes, Motion::Cubic, w.column); return true;
    case 51: set_motion(b, codes, Motion::Quadratic, w.column); return true;
    case 52:
        if (codes.motion || codes.nurbs_stop) fail(file_, b.line, w.column, "two motion codes in one line");
        codes.nurbs_start = true;
        codes.motion_column = w.column;
        return true;
    case 53:
        if (codes.motion || codes.nurbs_start) fail(file_, b.line, w.column, "two motion codes in one line");
        codes.nurbs_stop = true;
        codes.motion_column = w.column;
        return true;
    default: return false;
    }
}

void Interpreter::set_motion(const Block& b, LineCodes& codes, Motion m, int column) const {
    if (codes.motion || codes.nurbs_start || codes.nurbs_stop)
        fail(file_, b.line, column, "two motion codes in one line");
    codes.motion = m;
    codes.motion_column = column;
}

// The non-motion G codes: plane, units, distance modes, and the accepted no-ops.
void Interpreter::apply_modal_g_code(const Block& b, const Word& w, long code, LineCodes& codes) {
    switch (code) {
    case 170: break;
    case 180: case 190:
        fail(file_, b.line, w.column, "only the XY plane (G17) is supported");
    case 200: unit_ = 25.4; break;
    case 210: unit_ = 1.0; break;
    case 900: absolute_ = true; break;
    case 910: absolute_ = false; break;
    case 901: arc_absolute_ = true; break;
    case 911: arc_absolute_ = false; break;
    case 940: case 400: case 490: case 540: break;  // the defaults decas already assumes
    // Path control (G61 exact stop, G61.1, G64 blending with P/Q tolerances) and dwell
    // (G4 P): timing of the machine, not geometry; the interpolated path is exact anyway.
    case 610: case 611: break;
    case 640: codes.timing_words = "PQ"; break;
    case 40: codes.timing_words = "P"; break;
    case 800: motion_ = Motion::None; break;
    default: {
        std::ostringstream s;
        s << "unsupported G code G" << w.value;
        fail(file_, b.line, w.column, s.str());
    }
    }
}

// True for M2 and M30; the machine-only M codes are accepted; any other M code is an error.
bool Interpreter::m_word_ends_program(const Block& b, const Word& w) const {
    const long code = std::lround(w.value);
    // Spindle (M3 M4 M5), tool change (M6), coolant (M7 M8 M9) and pauses (M0 M1) do not
    // change the toolpath; they are accepted and leave no trace in it.
    const bool machine_only = code == 0 || code == 1 || (code >= 3 && code <= 9);
    if (std::fabs(w.value - static_cast<double>(code)) > 1e-9 || (code != 2 && code != 30 && !machine_only)) {
        std::ostringstream s;
        s << "unsupported M code M" << w.value << " (supported: M0 M1 M2 M3-M9 M30)";
        fail(file_, b.line, w.column, s.str());
    }
    return !machine_only;
}

// Between G5.2 and G5.3 a line is a control point, the closing G5.3, or carries no geometry.
void Interpreter::continue_nurbs_block(const Block& b, const LineCodes& codes) {
    if (codes.motion || codes.nurbs_start)
        fail(file_, b.line, codes.motion_column, "motion code inside a G5.2 NURBS block (end it with G5.3)");
    if (codes.nurbs_stop) {
        nurbs_end(b);
    } else if (!b.words.empty() && (codes.has_axis || find(b, 'P'))) {
        nurbs_point(b);
    } else if (!b.words.empty()) {
        reject_unused(b, "P", "inside a NURBS block");
    }
}

// G5.2: the current point becomes the first control point; X Y P on the same line, if any,
// give the second one (or P alone the first one's weight).
void Interpreter::start_nurbs_block(const Block& b, const LineCodes& codes) {
    if (!absolute_) fail(file_, b.line, codes.motion_column, "G5.2 NURBS blocks in incremental mode (G91) are not supported");
    reject_unused(b, "PL", "with G5.2");
    Nurbs n;
    n.line = b.line;
    n.column = codes.motion_column;
    if (const Word* l = find(b, 'L')) {
        if (l->value != std::floor(l->value) || l->value < 2 || l->value > 16)
            fail(file_, b.line, l->column, "NURBS order L must be an integer from 2 to 16");
        n.order = static_cast<int>(l->value);
        if (n.order == 2) n.order = 3;  // LinuxCNC's interpreter reads L2 as order 3
    }
    if (const Word* z = find(b, 'Z')) fail(file_, b.line, z->column, "NURBS blocks take X and Y only");
    n.points.push_back(pos_);
    n.weights.push_back(1.0);
    motion_ = Motion::Nurbs;
    last_was_cubic_ = false;
    nurbs_ = std::move(n);
    if (codes.has_axis) {
        nurbs_point(b);  // the G5.2 line's X Y P give the second control point
    } else if (const Word* p = find(b, 'P')) {
        nurbs_->weights.front() = nurbs_weight(b, *p);  // weight of the current point
    }
}

// Outside a NURBS block: the line's motion code (or the modal one) moves to its axis words.
void Interpreter::run_motion(const Block& b, const LineCodes& codes) {
    if (codes.motion) motion_ = *codes.motion;
    const bool moves = codes.has_axis || codes.motion;
    if (moves && !codes.timing_words.empty()) {
        fail(file_, b.line, b.words.front().column,
             "put G4 or G64 on a line of its own: their P/Q would be read as the motion's");
    }
    if (moves) {
        dispatch_motion(b, codes.has_axis);
    } else {
        reject_unused(b, codes.timing_words, "without a motion");
    }
}

void Interpreter::dispatch_motion(const Block& b, bool has_axis) {
    switch (motion_) {
    case Motion::None:
        if (has_axis) fail(file_, b.line, b.words.front().column, "axis words without a motion mode (G0, G1, ...)");
        break;
    case Motion::Rapid:
    case Motion::Linear:
        straight(b, has_axis);
        last_was_cubic_ = false;
        break;
    case Motion::ArcCw: case Motion::ArcCcw:
        arc(b, motion_ == Motion::ArcCw);
        last_was_cubic_ = false;
        break;
    case Motion::Cubic: cubic(b); break;
    case Motion::Quadratic: quadratic(b); last_was_cubic_ = false; break;
    case Motion::Nurbs:
        fail(file_, b.line, b.words.front().column, "axis words after G5.3 need a motion code");
    }
}

// G0/G1. A motion code without axis words only sets the mode (and draws nothing).
void Interpreter::straight(const Block& b, bool has_axis) {
    const bool rapid = motion_ == Motion::Rapid;
    reject_unused(b, "", rapid ? "with G0" : "with G1");
    const P3 t = target(b);
    if (!has_axis) return;
    report_move(CanonicalMove::Kind::Line, b.line, rapid, t);
    std::vector<DPoint> blu{to_blu(pos_), to_blu(t)};
    const auto feed = rapid ? std::nullopt : feed_for(blu);
    builder_.add(std::move(blu), rapid, feed, "line " + std::to_string(b.line));
    pos_ = t;
}

void Interpreter::arc(const Block& b, bool clockwise) {
    const char* name = clockwise ? "G2" : "G3";
    reject_unused(b, "IJRP", std::string("with ") + name);
    if (!find(b, 'X') && !find(b, 'Y') && !find(b, 'Z'))
        fail(file_, b.line, b.words.front().column, std::string(name) + " needs at least one axis word");
    const Word* wi = find(b, 'I');
    const Word* wj = find(b, 'J');
    const Word* wr = find(b, 'R');
    const Word* wp = find(b, 'P');
    const P3 start = pos_;
    const P3 end = target(b);
    int turns = 1;
    if (wp) {
        if (wp->value != std::floor(wp->value) || wp->value < 1 || wp->value > kMaxArcTurns)
            fail(file_, b.line, wp->column, "P (number of turns) must be an integer from 1 to " +
                                                std::to_string(kMaxArcTurns));
        turns = static_cast<int>(wp->value);
    }
    double cx, cy;
    if (wr) {
        if (wi || wj) fail(file_, b.line, wr->column, "R together with I or J");
        const double r = wr->value * unit_;
        const double dx = end[0] - start[0], dy = end[1] - start[1];
        const double d = std::hypot(dx, dy);
        if (d < 1e-9) fail(file_, b.line, wr->column, "R-form arc with end point equal to start point");
        if (r == 0) fail(file_, b.line, wr->column, "R must not be zero");
        double h2 = r * r - d * d / 4;
        if (h2 < 0) {
            if (std::sqrt(-h2) > 1e-6 * std::max(1.0, std::fabs(r)) && std::fabs(r) < d / 2 - 0.0005 * unit_)
                fail(file_, b.line, wr->column, "arc radius R is smaller than half the distance to the end point");
            h2 = 0;
        }
        const double h = std::sqrt(h2);
        double side = clockwise ? -1.0 : 1.0;  // center left of the chord for G3, positive R
        if (r < 0) side = -side;
        cx = (start[0] + end[0]) / 2 + side * h * (-dy / d);
        cy = (start[1] + end[1]) / 2 + side * h * (dx / d);
    } else {
        if (!wi && !wj) fail(file_, b.line, b.words.front().column, std::string(name) + " needs I and/or J, or R (center offsets missing)");
        const double i = wi ? wi->value * unit_ : 0, j = wj ? wj->value * unit_ : 0;
        cx = arc_absolute_ ? i : start[0] + i;
        cy = arc_absolute_ ? j : start[1] + j;
    }
    const double r0 = std::hypot(start[0] - cx, start[1] - cy);
    const double r1 = std::hypot(end[0] - cx, end[1] - cy);
    if (r0 < 1e-9) fail(file_, b.line, b.words.front().column, "arc with zero radius (center at start point)");
    // LinuxCNC's rule: end radius may differ by at most 0.5 mm (0.05 in), and by at most
    // 0.005 mm (0.0005 in) unless that is within 0.1% of the radius.
    const double diff = std::fabs(r1 - r0);
    const double inch = unit_ != 1.0;
    if (diff > (inch ? 0.05 * 25.4 : 0.5) || (diff > (inch ? 0.0005 * 25.4 : 0.005) && diff > 0.001 * r0)) {
        std::ostringstream s;
        s << "radius to end of arc differs from radius to start (" << r0 / unit_ << " vs " << r1 / unit_ << ")";
        fail(file_, b.line, b.words.front().column, s.str());
    }
    const double a0 = std::atan2(start[1] - cy, start[0] - cx);
    const double a1 = std::atan2(end[1] - cy, end[0] - cx);
    double sweep;
    if (clockwise) {
        sweep = a0 - a1;
        while (sweep <= 1e-12) sweep += 2 * kPi;
        sweep = -sweep;
        sweep -= 2 * kPi * (turns - 1);
    } else {
        sweep = a1 - a0;
        while (sweep <= 1e-12) sweep += 2 * kPi;
        sweep += 2 * kPi * (turns - 1);
    }
    const double z0 = start[2], z1 = end[2];
    const double e0 = end[0], e1 = end[1];
    SmoothCurve curve;
    curve.t0 = 0;
    curve.t1 = sweep;
    curve.angular = true;
    curve.max_piece = kPi / 2;
    auto mm_at = [=](double t) {
        const double f = t / sweep;
        if (f >= 1) return P3{e0, e1, z1};
        const double r = r0 + (r1 - r0) * f;
        return P3{cx + r * std::cos(a0 + t), cy + r * std::sin(a0 + t), z0 + (z1 - z0) * f};
    };
    auto mm_d = [=](double t) {
        const double f = t / sweep;
        const double r = r0 + (r1 - r0) * f, dr = (r1 - r0) / sweep;
        const double c = std::cos(a0 + t), s = std::sin(a0 + t);
        return P3{dr * c - r * s, dr * s + r * c, (z1 - z0) / sweep};
    };
    if (on_move_) {
        CanonicalMove m;
        m.kind = CanonicalMove::Kind::Arc;
        m.line = b.line;
        m.start = start;
        m.end = end;
        if (feed_) m.feed = *feed_ * unit_;
        m.centre = {cx, cy, start[2]};
        m.rotation = clockwise ? -turns : turns;
        on_move_(m);
    }
    const char* what = clockwise ? "G2 arc" : "G3 arc";
    if (arcs_ == ArcForm::Rational && z0 == z1) {
        // The circle through the start (the end may be off it by LinuxCNC's tolerance: the last
        // piece ends at the programmed end); a helix has no rational quadratic form.
        EllipticArc circle;
        circle.centre = to_blu({cx, cy, z0});
        circle.u = to_blu({r0, 0, 0});
        circle.v = to_blu({0, r0, 0});
        circle.t0 = a0;
        circle.sweep = sweep;
        builder_.add_arc(circle, to_blu(end), [this](const std::vector<DPoint>& blu) { return feed_for(blu); },
                         "line " + std::to_string(b.line) + " (" + what + ")", max_m_);
        pos_ = end;
        return;
    }
    curve.at = [this, mm_at](double t) { return to_blu(mm_at(t)); };
    curve.derivative = [this, mm_d](double t) { return to_blu(mm_d(t)); };
    emit_smooth(curve, b.line, b.words.front().column, what);
    pos_ = end;
}

void Interpreter::cubic(const Block& b) {
    reject_unused(b, "IJPQ", "with G5");
    if (const Word* z = find(b, 'Z')) fail(file_, b.line, z->column, "G5 takes X and Y only (no Z)");
    const Word* wi = find(b, 'I');
    const Word* wj = find(b, 'J');
    const Word* wp = find(b, 'P');
    const Word* wq = find(b, 'Q');
    if (!wp || !wq) fail(file_, b.line, b.words.front().column, "G5 needs both P and Q");
    double i, j;
    if (wi && wj) {
        i = wi->value, j = wj->value;
    } else if (wi || wj) {
        fail(file_, b.line, (wi ? wi : wj)->column, "G5 needs both I and J, or neither");
    } else {
        if (!last_was_cubic_)
            fail(file_, b.line, b.words.front().column,
                 "G5 without I and J must follow another G5 (I J missing in the first G5 of a series)");
        i = -last_p_, j = -last_q_;
    }
    const P3 start = pos_;
    const P3 end = target(b);
    const P3 c1{start[0] + i * unit_, start[1] + j * unit_, start[2]};
    const P3 c2{end[0] + wp->value * unit_, end[1] + wq->value * unit_, end[2]};
    report_move(CanonicalMove::Kind::Nurbs, b.line, false, end, {start, c1, c2, end}, {1, 1, 1, 1}, 4);
    emit_bezier({start, c1, c2, end}, b.line);
    pos_ = end;
    last_was_cubic_ = true;
    last_p_ = wp->value;
    last_q_ = wq->value;
}

void Interpreter::quadratic(const Block& b) {
    reject_unused(b, "IJ", "with G5.1");
    if (const Word* z = find(b, 'Z')) fail(file_, b.line, z->column, "G5.1 takes X and Y only (no Z)");
    const Word* wi = find(b, 'I');
    const Word* wj = find(b, 'J');
    const double i = wi ? wi->value : 0, j = wj ? wj->value : 0;
    if (i == 0 && j == 0)
        fail(file_, b.line, b.words.front().column, "G5.1 needs an I or J offset that is not zero");
    const P3 start = pos_;
    const P3 end = target(b);
    const P3 c{start[0] + i * unit_, start[1] + j * unit_, start[2]};
    report_move(CanonicalMove::Kind::Nurbs, b.line, false, end, {start, c, end}, {1, 1, 1}, 3);
    emit_bezier({start, c, end}, b.line);
    pos_ = end;
}

void Interpreter::nurbs_point(const Block& b) {
    for (const Word& w : b.words) {
        if (w.letter == 'L' && b.line != nurbs_->line)
            fail(file_, b.line, w.column, "L (NURBS order) is only allowed on the G5.2 line");
        if (w.letter == 'Z') fail(file_, b.line, w.column, "NURBS blocks take X and Y only");
        if (std::string("IJQR").find(w.letter) != std::string::npos)
            fail(file_, b.line, w.column, std::string("word '") + w.letter + "' is not allowed inside a NURBS block");
    }
    P3 p = nurbs_->points.back();
    if (const Word* x = find(b, 'X')) p[0] = x->value * unit_;
    if (const Word* y = find(b, 'Y')) p[1] = y->value * unit_;
    double weight = 1.0;
    if (const Word* w = find(b, 'P')) weight = nurbs_weight(b, *w);
    if (nurbs_->points.size() >= static_cast<std::size_t>(kMaxNurbsControlPoints))
        fail(file_, b.line, b.words.front().column, "NURBS block with more than " +
                                                        std::to_string(kMaxNurbsControlPoints) +
                                                        " control points (end it with G5.3 and start another)");
    nurbs_->points.push_back(p);
    nurbs_->weights.push_back(weight);
}

// A control point's weight P, in the range that keeps rational pieces approximable in bounded
// time (docs/import.md, "Limits").
double Interpreter::nurbs_weight(const Block& b, const Word& p) const {
    if (p.value <= 0) fail(file_, b.line, p.column, "NURBS weight P must be positive");
    if (!(p.value >= kMinNurbsWeight && p.value <= kMaxNurbsWeight)) {
        fail(file_, b.line, p.column, "NURBS weight P must be from " + format_number(kMinNurbsWeight, 6) + " to " +
                                          format_number(kMaxNurbsWeight, 6));
    }
    return p.value;
}

void Interpreter::nurbs_end(const Block& b) {
    for (const Word& w : b.words)
        if (w.letter != 'G' && w.letter != 'N' && w.letter != 'F' && w.letter != 'M')
            fail(file_, b.line, w.column, std::string("word '") + w.letter + "' is not allowed with G5.3");
    Nurbs n = std::move(*nurbs_);
    nurbs_.reset();
    motion_ = Motion::None;
    const int count = static_cast<int>(n.points.size());
    if (count < n.order) {
        fail(file_, b.line, 1, "NURBS block of order " + std::to_string(n.order) + " needs at least " +
                                   std::to_string(n.order) + " control points (has " + std::to_string(count) +
                                   ", counting the start point)");
    }
    const int degree = n.order - 1;
    report_move(CanonicalMove::Kind::Nurbs, n.line, false, n.points.back(), n.points, n.weights, n.order);
    std::vector<DPoint> blu;
    for (const P3& p : n.points) blu.push_back(to_blu(p));
    bool polynomial = true;
    for (double w : n.weights)
        if (w != n.weights.front()) polynomial = false;
    const auto pieces = nurbs_to_bezier(blu, n.weights, linuxcnc_knots(count, n.order), degree);
    const std::string note = "line " + std::to_string(n.line) + " (G5.2 NURBS)";
    for (const RationalBezier& piece : pieces) {
        if (polynomial) {
            builder_.add(piece.points, false, feed_for(piece.points), note);
            continue;
        }
        if (arcs_ == ArcForm::Rational) {
            builder_.add_rational_fitted(piece, [this](const std::vector<DPoint>& blu) { return feed_for(blu); },
                                         note + " rational", max_m_);
            continue;
        }
        SmoothCurve curve;
        curve.max_pieces = kRationalPieceBudget / n.order;
        curve.at = [piece](double t) { return rational_point(piece, t); };
        curve.derivative = [piece](double t) {
            const double h = 1e-6;
            const double lo = std::max(0.0, t - h), hi = std::min(1.0, t + h);
            DPoint a = rational_point(piece, lo), c = rational_point(piece, hi);
            for (std::size_t k = 0; k < a.size(); ++k) a[k] = (c[k] - a[k]) / (hi - lo);
            return a;
        };
        const CubicApproximation approx = approximate(curve, n.line, n.column, "G5.2 NURBS");
        for (const auto& cubic_piece : approx.pieces)
            builder_.add(cubic_piece, false, feed_for(cubic_piece), note + " rational", approx.error);
    }
    // The clamped curve ends at its last control point.
    pos_ = n.points.back();
}

}  // namespace

std::map<char, double> parse_steps_per_mm(const std::string& text) {
    std::map<char, double> result;
    std::stringstream list(text);
    std::string item;
    while (std::getline(list, item, ',')) {
        const auto eq = item.find('=');
        if (eq != 1 || item.size() < 3)
            throw InputError("--steps-per-mm: expected AXIS=NUMBER items like X=800,Y=800,Z=400, got '" + excerpt(item) + "'");
        const char axis = static_cast<char>(std::toupper(static_cast<unsigned char>(item[0])));
        if (axis != 'X' && axis != 'Y' && axis != 'Z')
            throw InputError("--steps-per-mm: unknown axis '" + excerpt(item.substr(0, 1)) + "' (X, Y or Z)");
        std::size_t used = 0;
        double value = 0;
        try {
            value = std::stod(item.substr(2), &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != item.size() - 2 || !(value > 0) || !std::isfinite(value))
            throw InputError("--steps-per-mm: bad number in '" + excerpt(item) + "' (expected a positive number)");
        if (result.count(axis)) throw InputError(std::string("--steps-per-mm: axis ") + axis + " given twice");
        result[axis] = value;
    }
    if (result.empty()) throw InputError("--steps-per-mm: empty list");
    return result;
}

Imported import_gcode(const std::string& text, const std::string& source, const GcodeOptions& options) {
    std::vector<Block> blocks;
    std::size_t begin = 0;
    int line = 0;
    int percents_seen = 0;
    bool uses_z = options.steps_per_mm.count('Z') > 0;
    while (begin <= text.size()) {
        std::size_t end = text.find('\n', begin);
        if (end == std::string::npos) end = text.size();
        ++line;
        if (!(begin == text.size() && end == text.size())) {
            Block block = tokenize(text.substr(begin, end - begin), line, source);
            bool stop = false;
            for (const Word& w : block.words) {
                if (w.letter == 'Z') uses_z = true;
                if (w.letter == 'M' && (w.value == 2 || w.value == 30)) stop = true;
            }
            if (block.percent && ++percents_seen == 2) stop = true;
            blocks.push_back(std::move(block));
            // Nothing after M2/M30 or the closing '%' is read (LinuxCNC ignores it).
            if (stop) break;
        }
        begin = end + 1;
    }
    Interpreter interp(source, options, uses_z);
    int percents = 0;
    int last_line = line;
    for (std::size_t k = 0; k < blocks.size(); ++k) {
        const Block& block = blocks[k];
        if (options.progress && k % 1000 == 0) options.progress(k, blocks.size());
        if (block.percent) {
            if (++percents == 2) break;  // the closing '%': the rest of the file is ignored
            continue;
        }
        if (block.empty) continue;
        last_line = block.line;
        if (!interp.execute(block)) break;
    }
    if (options.progress) options.progress(blocks.size(), blocks.size());
    return interp.finish(last_line);
}

}  // namespace decas::import
