// linuxcnc.cpp -- runs LinuxCNC's interpreter (librs274) on a G-code file and turns the canonical
// motions it produces (canon.cpp) into a decas path.
#include "decas/import/linuxcnc.hpp"

#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>

#include <interp_base.hh>
#include <interp_return.hh>

#include "decas/formats/io.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/import/geometry.hpp"
#include "decas/kernel/errors.hpp"
#include "session.hpp"

#include <emctool.h>

// libtooldata (linuxcnc-uspace) has no header: the calls a host makes to set up the
// interpreter's tool table, as the library exports them.
struct EMC_TOOL_STAT;
int tool_mmap_creator(EMC_TOOL_STAT const* status, int random_toolchanger);
void tooldata_init(bool random_toolchanger);
void tooldata_reset();
int tooldata_put(CANON_TOOL_TABLE entry, int index);

namespace decas::import {
namespace {

namespace fs = std::filesystem;
using linuxcnc_detail::Session;

// A folder of its own for the interpreter's parameter file and INI, removed with everything in
// it when the interpretation ends (also by an exception, and by the decas command's signal
// handlers: the folder and the files the interpreter makes in it are SignalTemporary).
class TemporaryFolder {
public:
    TemporaryFolder() {
        std::string pattern = (fs::temp_directory_path() / "decas-linuxcnc-XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw InternalError("cannot create a temporary folder for LinuxCNC's interpreter");
        path_ = pattern;
        for (const char* name : {"", "decas.ini", "decas.var", "decas.var.bak", ".tool.mmap"})
            on_signal_.push_back(std::make_unique<SignalTemporary>((path_ / name).string()));
    }
    ~TemporaryFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
    std::vector<std::unique_ptr<SignalTemporary>> on_signal_;
};

// INI_FILE_NAME names the session's INI while the interpreter runs (Interp::init and the
// #<_ini[...]> parameters read it from the environment); the previous value comes back after.
class ScopedIniVariable {
public:
    explicit ScopedIniVariable(const std::string& value) {
        if (const char* old = getenv("INI_FILE_NAME")) previous_ = old;
        setenv("INI_FILE_NAME", value.c_str(), 1);
    }
    ~ScopedIniVariable() {
        if (previous_) setenv("INI_FILE_NAME", previous_->c_str(), 1);
        else unsetenv("INI_FILE_NAME");
    }
    ScopedIniVariable(const ScopedIniVariable&) = delete;
    ScopedIniVariable& operator=(const ScopedIniVariable&) = delete;

private:
    std::optional<std::string> previous_;
};

class ActiveSession {
public:
    explicit ActiveSession(Session& s) { linuxcnc_detail::active_session() = &s; }
    ~ActiveSession() { linuxcnc_detail::active_session() = nullptr; }
    ActiveSession(const ActiveSession&) = delete;
    ActiveSession& operator=(const ActiveSession&) = delete;
};

// The tool table lives in a memory-mapped file that libtooldata creates once per process as
// $HOME/.tool.mmap; HOME names the first session's temporary folder meanwhile, so the file is
// made there (and removed with it; the mapping stays). Every session starts from the same
// table: tool N in pocket N (1..1000), no offsets, diameter 0, no tool in the spindle, like
// LinuxCNC's standalone interpreter without a tool table file.
void prepare_tool_table(const fs::path& folder) {
    static bool created = false;
    if (!created) {
        std::optional<std::string> home;
        if (const char* h = getenv("HOME")) home = h;
        setenv("HOME", folder.c_str(), 1);
        tool_mmap_creator(nullptr, 0);
        if (home) setenv("HOME", home->c_str(), 1);
        else unsetenv("HOME");
        tooldata_init(false);
        created = true;
    }
    tooldata_reset();
    for (int pocket = 0; pocket < CANON_POCKETS_MAX; ++pocket) {
        CANON_TOOL_TABLE entry{};
        entry.toolno = pocket;  // 0: the spindle, empty
        entry.pocketno = pocket;
        tooldata_put(entry, pocket);
    }
}

std::mutex& interpreter_mutex() {
    static std::mutex m;
    return m;
}

bool is_error(int status) { return status > INTERP_MIN_ERROR; }

// librs274 keeps the control points of a G5.2 block in a static of its own, emptied only by a
// G5.3 that succeeds; a program rejected inside a block (or at a G5.3 with too few points)
// leaves them for the next program of the process. A block with more points than any order
// needs, closed by G5.3, empties it (the motions go to the rejected session; errors of these
// blocks are of no interest).
void flush_spline_points(InterpBase& interp) {
    interp.execute("G5.3");
    interp.execute("G90 G5.2 P1 L3");
    for (int i = 0; i < 20; ++i) interp.execute("X0 Y0 P1");
    interp.execute("G5.3");
}

std::string linuxcnc_message(InterpBase& interp, int status, const Session& session) {
    char text[1024] = {0};
    interp.error_text(status, text, sizeof text);
    std::string message = text[0] ? text : "error " + std::to_string(status);
    if (!session.canon_error.empty()) message += " (" + session.canon_error + ")";
    return excerpt(message, 400);
}

[[noreturn]] void reject(InterpBase& interp, int status, Session& session, const std::string& filename) {
    const std::string message = linuxcnc_message(interp, status, session);
    char file[4096] = {0};
    interp.file_name(file, sizeof file);
    // The block may be in a subroutine file; the message names the file the block is in.
    std::string where = file[0] ? std::string(file) : filename;
    const int line = interp.sequence_number();
    if (line > 0) where += ":" + std::to_string(line);
    flush_spline_points(interp);
    throw InputError(where + ": LinuxCNC: " + message);
}

void write_ini(const fs::path& ini, const fs::path& parameter_file, const std::vector<std::string>& subroutine_path) {
    std::ofstream out(ini);
    out << "[RS274NGC]\n";
    out << "PARAMETER_FILE = " << parameter_file.string() << "\n";
    if (!subroutine_path.empty()) {
        out << "SUBROUTINE_PATH = ";
        for (std::size_t i = 0; i < subroutine_path.size(); ++i)
            out << (i ? ":" : "") << fs::absolute(subroutine_path[i]).string();
        out << "\n";
    }
    if (!out) throw InternalError("cannot write the INI file for LinuxCNC's interpreter in " + ini.parent_path().string());
}

}  // namespace

CanonicalProgram interpret_with_linuxcnc(const std::string& filename, const LinuxcncOptions& options) {
    (void)read_text_file(filename);  // decas's own message for a file that is missing or unreadable
    for (const std::string& folder : options.subroutine_path) {
        std::error_code ec;
        if (!fs::is_directory(folder, ec))
            throw InputError("--subroutine-path: not a folder: " + excerpt(folder, 200));
    }
    std::lock_guard<std::mutex> lock(interpreter_mutex());
    TemporaryFolder folder;
    const fs::path ini = folder.path() / "decas.ini";
    Session session;
    session.parameter_file = (folder.path() / "decas.var").string();
    write_ini(ini, session.parameter_file, options.subroutine_path);
    // An empty parameter file: all parameters start at 0, and LinuxCNC's save at the end (it
    // keeps the previous file as .bak) finds one to replace.
    std::ofstream(session.parameter_file).flush();
    ScopedIniVariable ini_variable(ini.string());
    ActiveSession active(session);

    prepare_tool_table(folder.path());
    std::unique_ptr<InterpBase> interp(makeInterp());
    if (!interp) throw InternalError("LinuxCNC's interpreter (librs274) could not be created");
    session.interp = interp.get();
    int status = interp->init();
    if (is_error(status))
        throw InternalError("LinuxCNC's interpreter did not start: " + linuxcnc_message(*interp, status, session));
    status = interp->open(filename.c_str());
    if (is_error(status)) reject(*interp, status, session, filename);

    long blocks = 0;
    while (true) {
        status = interp->read();
        if (status == INTERP_ENDFILE) break;  // the end of the file without M2/M30: accepted
        if (is_error(status)) reject(*interp, status, session, filename);
        status = interp->execute();
        if (is_error(status)) reject(*interp, status, session, filename);
        if (status == INTERP_EXIT) break;  // M2, M30, or a % line's end
        ++blocks;
        if (options.progress && blocks % 1000 == 0) options.progress(static_cast<std::size_t>(blocks), 0);
        if (blocks > options.max_blocks || static_cast<long>(session.moves.size()) > kMaxLinuxcncMoves) {
            throw InputError(filename + ":" + std::to_string(interp->sequence_number()) +
                             ": the program runs beyond " + std::to_string(options.max_blocks) + " blocks or " +
                             std::to_string(kMaxLinuxcncMoves) + " motions (an endless loop?)");
        }
    }
    interp->close();
    session.interp = nullptr;
    CanonicalProgram program;
    program.moves = std::move(session.moves);
    program.events = std::move(session.events);
    return program;
}

// ---- Canonical motions to a decas path ------------------------------------------------------

namespace {

using P3 = std::array<double, 3>;

double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 sub(const P3& a, const P3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
P3 cross(const P3& a, const P3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

class PathWriter {
public:
    PathWriter(const std::string& filename, const GcodeOptions& options, bool use_z)
        : file_(filename), builder_(use_z ? std::vector<std::string>{"X", "Y", "Z"} : std::vector<std::string>{"X", "Y"},
                                    filename, options.fraction_bits),
          use_z_(use_z), arcs_(options.arcs), max_m_(options.max_m) {
        const char letters[3] = {'X', 'Y', 'Z'};
        for (int a = 0; a < 3; ++a) {
            auto it = options.steps_per_mm.find(letters[a]);
            scale_[a] = it != options.steps_per_mm.end() ? it->second : options.default_steps_per_mm;
        }
    }

    std::size_t segment_count() const { return builder_.segment_count(); }
    void start_at(const P3& p) { builder_.set_position(to_blu(p)); }

    void move(const CanonicalMove& m) {
        switch (m.kind) {
        case CanonicalMove::Kind::Line: line(m); break;
        case CanonicalMove::Kind::Arc: arc(m); break;
        case CanonicalMove::Kind::Nurbs: nurbs(m); break;
        }
    }

    Imported finish() { return builder_.finish(); }

private:
    DPoint to_blu(const P3& p) const {
        DPoint out{p[0] * scale_[0], p[1] * scale_[1]};
        if (use_z_) out.push_back(p[2] * scale_[2]);
        return out;
    }

    // BLU per second along the polygon of `blu`, from the feed in mm per minute.
    std::optional<double> feed_for(const std::vector<DPoint>& blu, std::optional<double> mm_per_minute) const {
        if (!mm_per_minute || *mm_per_minute <= 0) return std::nullopt;
        return feed_along(blu, scale_, *mm_per_minute / 60.0);
    }

    static std::string where(const CanonicalMove& m, const char* what = nullptr) {
        std::string w = "line " + std::to_string(m.line);
        if (what) w += std::string(" (") + what + ")";
        return w;
    }

    void line(const CanonicalMove& m) {
        std::vector<DPoint> blu{to_blu(m.start), to_blu(m.end)};
        const auto feed = m.rapid ? std::nullopt : feed_for(blu, m.feed);
        builder_.add(std::move(blu), m.rapid, feed, where(m));
    }

    void smooth(const SmoothCurve& curve, const CanonicalMove& m, const char* what) {
        CubicApproximation approx;
        try {
            approx = approximate_by_cubics(curve, kApproximationTolerance);
        } catch (const InputError& e) {
            throw InputError(file_ + ":" + std::to_string(m.line) + ": " + what + ": " + e.what());
        }
        for (const auto& piece : approx.pieces) builder_.add(piece, false, feed_for(piece, m.feed), where(m, what), approx.error);
    }

    // A helix about the plane's normal through the centre; the radius changes linearly from
    // start to end when they differ (LinuxCNC accepts a small difference).
    void arc(const CanonicalMove& m) {
        constexpr double kPi = std::numbers::pi;
        const P3 u = m.u_axis, v = m.v_axis, n = cross(u, v);
        const P3 c = m.centre;
        const P3 s = sub(m.start, c), e = sub(m.end, c);
        const double r0 = std::hypot(dot(s, u), dot(s, v));
        const double r1 = std::hypot(dot(e, u), dot(e, v));
        const double a0 = std::atan2(dot(s, v), dot(s, u));
        const double a1 = std::atan2(dot(e, v), dot(e, u));
        const double h0 = dot(s, n), h1 = dot(e, n);
        const int turns = std::max(1, std::abs(m.rotation));
        double sweep;
        if (m.rotation < 0) {
            sweep = a0 - a1;
            while (sweep <= 1e-12) sweep += 2 * kPi;
            sweep = -(sweep + 2 * kPi * (turns - 1));
        } else {
            sweep = a1 - a0;
            while (sweep <= 1e-12) sweep += 2 * kPi;
            sweep += 2 * kPi * (turns - 1);
        }
        if (r0 < 1e-12 || m.rotation == 0) {  // no arc: LinuxCNC's rotation 0 is a straight move
            CanonicalMove straight = m;
            straight.kind = CanonicalMove::Kind::Line;
            line(straight);
            return;
        }
        const P3 end = m.end;
        auto mm_at = [=](double t) {
            const double f = t / sweep;
            if (f >= 1) return end;
            const double r = r0 + (r1 - r0) * f, h = h0 + (h1 - h0) * f;
            const double cu = r * std::cos(a0 + t), cv = r * std::sin(a0 + t);
            return P3{c[0] + cu * u[0] + cv * v[0] + h * n[0], c[1] + cu * u[1] + cv * v[1] + h * n[1],
                      c[2] + cu * u[2] + cv * v[2] + h * n[2]};
        };
        auto mm_d = [=](double t) {
            const double f = t / sweep;
            const double r = r0 + (r1 - r0) * f, dr = (r1 - r0) / sweep, dh = (h1 - h0) / sweep;
            const double co = std::cos(a0 + t), si = std::sin(a0 + t);
            const double du = dr * co - r * si, dv = dr * si + r * co;
            return P3{du * u[0] + dv * v[0] + dh * n[0], du * u[1] + dv * v[1] + dh * n[1], du * u[2] + dv * v[2] + dh * n[2]};
        };
        const char* what = m.rotation < 0 ? "G2 arc" : "G3 arc";
        if (arcs_ == ArcForm::Rational && std::fabs(h1 - h0) < 1e-9) {  // mm: offsets' round-off only
            // The circle through the start, in its plane; the last piece ends at the programmed
            // end. A helix (h moving) has no rational quadratic form: cubics below.
            EllipticArc circle;
            circle.centre = to_blu(P3{c[0] + h0 * n[0], c[1] + h0 * n[1], c[2] + h0 * n[2]});
            circle.u = to_blu(P3{r0 * u[0], r0 * u[1], r0 * u[2]});
            circle.v = to_blu(P3{r0 * v[0], r0 * v[1], r0 * v[2]});
            circle.t0 = a0;
            circle.sweep = sweep;
            const auto feed = m.feed;
            builder_.add_arc(circle, to_blu(end),
                             [this, feed](const std::vector<DPoint>& blu) { return feed_for(blu, feed); }, where(m, what),
                             max_m_);
            return;
        }
        SmoothCurve curve;
        curve.t0 = 0;
        curve.t1 = sweep;
        curve.angular = true;
        curve.max_piece = kPi / 2;
        curve.at = [this, mm_at](double t) { return to_blu(mm_at(t)); };
        curve.derivative = [this, mm_d](double t) { return to_blu(mm_d(t)); };
        smooth(curve, m, what);
    }

    void nurbs(const CanonicalMove& m) {
        const int count = static_cast<int>(m.control.size());
        if (m.order < 2 || count < m.order)
            throw InputError(file_ + ":" + std::to_string(m.line) + ": NURBS of order " + std::to_string(m.order) +
                             " with " + std::to_string(count) + " control points");
        std::vector<DPoint> blu;
        for (const P3& p : m.control) blu.push_back(to_blu(p));
        bool polynomial = true;
        for (double w : m.weights)
            if (w != m.weights.front()) polynomial = false;
        const char* what = count == 4 && m.order == 4 ? "G5 cubic" : count == 3 && m.order == 3 ? "G5.1 quadratic" : "G5.2 NURBS";
        const auto pieces = nurbs_to_bezier(blu, m.weights, linuxcnc_knots(count, m.order), m.order - 1);
        for (const RationalBezier& piece : pieces) {
            if (polynomial) {
                builder_.add(piece.points, false, feed_for(piece.points, m.feed), where(m, what));
                continue;
            }
            if (arcs_ == ArcForm::Rational) {
                const auto feed = m.feed;
                builder_.add_rational_fitted(piece, [this, feed](const std::vector<DPoint>& blu) { return feed_for(blu, feed); },
                                             where(m, "G5.2 NURBS rational"), max_m_);
                continue;
            }
            SmoothCurve curve;
            curve.max_pieces = kRationalPieceBudget / m.order;
            curve.at = [piece](double t) { return rational_point(piece, t); };
            curve.derivative = [piece](double t) {
                const double h = 1e-6;
                const double lo = std::max(0.0, t - h), hi = std::min(1.0, t + h);
                DPoint a = rational_point(piece, lo), b = rational_point(piece, hi);
                for (std::size_t k = 0; k < a.size(); ++k) a[k] = (b[k] - a[k]) / (hi - lo);
                return a;
            };
            smooth(curve, m, "G5.2 NURBS rational");
        }
    }

    std::string file_;
    PathBuilder builder_;
    bool use_z_;
    ArcForm arcs_;
    int max_m_;
    std::array<double, 3> scale_{};
};

}  // namespace

Imported canonical_program_to_path(const CanonicalProgram& program, const std::string& filename,
                                   const GcodeOptions& options) {
    bool use_z = options.steps_per_mm.count('Z') > 0;
    for (const CanonicalMove& m : program.moves) {
        if (m.start[2] != 0 || m.end[2] != 0) use_z = true;
        if (m.kind == CanonicalMove::Kind::Arc && (m.u_axis[2] != 0 || m.v_axis[2] != 0)) use_z = true;  // G18, G19
        for (const P3& p : m.control)
            if (p[2] != 0) use_z = true;
    }
    PathWriter writer(filename, options, use_z);
    if (!program.moves.empty()) writer.start_at(program.moves.front().start);
    // first_segment[i]: the index of the first segment made by move i or a later one.
    std::vector<std::size_t> first_segment(program.moves.size() + 1);
    for (std::size_t i = 0; i < program.moves.size(); ++i) {
        first_segment[i] = writer.segment_count();
        if (options.on_move) options.on_move(program.moves[i]);
        if (options.progress && i % 1000 == 0) options.progress(i, program.moves.size());
        writer.move(program.moves[i]);
    }
    first_segment[program.moves.size()] = writer.segment_count();
    Imported imported = writer.finish();
    // Each event goes to the segment it precedes; the ones after the last segment to the last.
    for (const MachineEvent& e : program.events) {
        std::size_t segment = first_segment[std::min(e.before_move, program.moves.size())];
        if (segment >= imported.notes.size()) segment = imported.notes.size() - 1;
        imported.notes[segment].machine.push_back("line " + std::to_string(e.line) + ": " + e.text);
    }
    if (options.progress) options.progress(program.moves.size(), program.moves.size());
    return imported;
}

Imported import_gcode_linuxcnc(const std::string& filename, const GcodeOptions& gcode, const LinuxcncOptions& options) {
    LinuxcncOptions run = options;
    if (!run.progress) run.progress = gcode.progress;
    return canonical_program_to_path(interpret_with_linuxcnc(filename, run), filename, gcode);
}

}  // namespace decas::import
