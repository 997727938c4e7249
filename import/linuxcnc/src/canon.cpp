// canon.cpp -- the canonical machining functions librs274 calls on its host program
// (LinuxCNC's canon.hh), implemented for decas: motions become CanonicalMove records in machine
// coordinates (mm), every other command that acts on the machine becomes a MachineEvent for the
// report, and the questions the interpreter asks (position, units, plane, offsets, ...) are
// answered from the session's world model. No INI file, no HAL, no tool table: a machine with
// X Y Z in mm, tool N in pocket N and a probe that reaches its programmed point without contact.
#include <Python.h>  // first, as Python asks

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <canon.hh>
#include <interp_base.hh>

#include "session.hpp"

namespace decas::import::linuxcnc_detail {

Session*& active_session() {
    static Session* session = nullptr;
    return session;
}

namespace {

void rotate(double& x, double& y, double degrees) {
    const double t = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(t), s = std::sin(t);
    const double xx = x * c - y * s, yy = x * s + y * c;
    x = xx;
    y = yy;
}

bool is_linear_axis(int a) { return a < 3 || a >= 6; }  // A B C (3..5) are angles

}  // namespace

std::array<double, 9> Session::to_machine(const std::array<double, 9>& program) const {
    std::array<double, 9> m{};
    for (int a = 0; a < 9; ++a) m[a] = program[a] * (is_linear_axis(a) ? mm_per_unit() : 1.0) + g92[a];
    rotate(m[0], m[1], xy_rotation);
    for (int a = 0; a < 9; ++a) m[a] += g5x[a] + tool[a];
    return m;
}

std::array<double, 9> Session::to_program(const std::array<double, 9>& machine_point) const {
    std::array<double, 9> p{};
    for (int a = 0; a < 9; ++a) p[a] = machine_point[a] - tool[a] - g5x[a];
    rotate(p[0], p[1], -xy_rotation);
    for (int a = 0; a < 9; ++a) p[a] = (p[a] - g92[a]) / (is_linear_axis(a) ? mm_per_unit() : 1.0);
    return p;
}

void Session::event(const std::string& text) {
    MachineEvent e;
    e.before_move = moves.size();
    e.line = interp ? interp->sequence_number() : 0;
    e.text = text;
    events.push_back(std::move(e));
}

}  // namespace decas::import::linuxcnc_detail

namespace {

using decas::import::CanonicalMove;
using decas::import::linuxcnc_detail::Session;
using Axes = std::array<double, 9>;

Session& S() {
    Session* s = decas::import::linuxcnc_detail::active_session();
    // librs274 only calls back while decas interprets a program (linuxcnc.cpp sets the session).
    if (!s) throw std::logic_error("LinuxCNC canonical call outside a decas session");
    return *s;
}

std::string num(double v) {
    std::ostringstream out;
    out.precision(10);
    out << v;
    return out.str();
}

Axes axes(double x, double y, double z, double a, double b, double c, double u, double v, double w) {
    return {x, y, z, a, b, c, u, v, w};
}

// Program units -> mm, for offsets (LinuxCNC's canon converts them when they are set).
Axes offsets_to_mm(const Session& s, const Axes& p) {
    Axes out = p;
    for (int a = 0; a < 9; ++a)
        if (a < 3 || a >= 6) out[a] *= s.mm_per_unit();
    return out;
}

std::array<double, 3> xyz(const Axes& m) { return {m[0], m[1], m[2]}; }

// A decas path has X Y Z only; motion of A B C U V W is reported once per program.
void note_other_axes(Session& s, const Axes& before, const Axes& after) {
    if (s.other_axes_moved) return;
    for (int a = 3; a < 9; ++a) {
        if (std::fabs(after[a] - before[a]) > 1e-12) {
            s.other_axes_moved = true;
            s.event("axes A B C U V W move here; the decas path keeps X Y Z only");
            return;
        }
    }
}

std::optional<double> feed_mm_per_minute(const Session& s) {
    if (!s.feed_set) return std::nullopt;
    return s.feed_rate * s.mm_per_unit();
}

void straight(int lineno, bool rapid, const Axes& program_target) {
    Session& s = S();
    const Axes target = s.to_machine(program_target);
    note_other_axes(s, s.machine, target);
    CanonicalMove m;
    m.kind = CanonicalMove::Kind::Line;
    m.line = lineno;
    m.rapid = rapid;
    m.start = xyz(s.machine);
    m.end = xyz(target);
    if (!rapid) m.feed = feed_mm_per_minute(s);
    s.moves.push_back(std::move(m));
    s.machine = target;
}

// The plane's (first, second, normal) axis indices: XY -> X Y Z, YZ -> Y Z X, XZ -> Z X Y.
std::array<int, 3> plane_axes(int plane) {
    switch (plane) {
    case CANON_PLANE_YZ: return {1, 2, 0};
    case CANON_PLANE_XZ: return {2, 0, 1};
    default: return {0, 1, 2};
    }
}

int plane_g_code(int plane) {
    switch (plane) {
    case CANON_PLANE_YZ: return 19;
    case CANON_PLANE_XZ: return 18;
    default: return 17;
    }
}

// The direction of program axis `axis` in machine coordinates (the XY rotation turns X and Y).
std::array<double, 3> machine_direction(const Session& s, int axis) {
    Axes zero{}, unit{};
    unit[axis] = 1.0;
    const Axes a = s.to_machine(zero), b = s.to_machine(unit);
    std::array<double, 3> d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double& c : d) c /= n;
    return d;
}

}  // namespace

// ---- Motion ---------------------------------------------------------------------------------

void STRAIGHT_TRAVERSE(int lineno, double x, double y, double z, double a, double b, double c, double u, double v,
                       double w) {
    straight(lineno, true, axes(x, y, z, a, b, c, u, v, w));
}

void STRAIGHT_FEED(int lineno, double x, double y, double z, double a, double b, double c, double u, double v,
                   double w) {
    straight(lineno, false, axes(x, y, z, a, b, c, u, v, w));
}

void ARC_FEED(int lineno, double first_end, double second_end, double first_axis, double second_axis, int rotation,
              double axis_end_point, double a, double b, double c, double u, double v, double w) {
    Session& s = S();
    const auto [first, second, normal] = plane_axes(s.plane);
    const Axes start_program = s.to_program(s.machine);
    Axes end_program = axes(0, 0, 0, a, b, c, u, v, w);
    end_program[first] = first_end;
    end_program[second] = second_end;
    end_program[normal] = axis_end_point;
    Axes centre_program = start_program;
    centre_program[first] = first_axis;
    centre_program[second] = second_axis;
    const Axes end = s.to_machine(end_program);
    note_other_axes(s, s.machine, end);
    CanonicalMove m;
    m.kind = CanonicalMove::Kind::Arc;
    m.line = lineno;
    m.start = xyz(s.machine);
    m.end = xyz(end);
    m.feed = feed_mm_per_minute(s);
    m.plane = plane_g_code(s.plane);
    m.centre = xyz(s.to_machine(centre_program));
    m.u_axis = machine_direction(s, first);
    m.v_axis = machine_direction(s, second);
    m.rotation = rotation;
    s.moves.push_back(std::move(m));
    s.machine = end;
}

void NURBS_FEED(int lineno, std::vector<CONTROL_POINT> points, unsigned int order) {
    Session& s = S();
    const auto [first, second, normal] = plane_axes(s.plane);
    (void)normal;
    const Axes start_program = s.to_program(s.machine);
    CanonicalMove m;
    m.kind = CanonicalMove::Kind::Nurbs;
    m.line = lineno;
    m.start = xyz(s.machine);
    m.feed = feed_mm_per_minute(s);
    m.plane = plane_g_code(s.plane);
    m.order = static_cast<int>(order);
    Axes last = s.machine;
    for (const CONTROL_POINT& p : points) {
        Axes q = start_program;
        q[first] = p.X;
        q[second] = p.Y;
        last = s.to_machine(q);
        m.control.push_back(xyz(last));
        m.weights.push_back(p.W);
    }
    m.end = xyz(last);
    s.moves.push_back(std::move(m));
    s.machine = last;
}

void STRAIGHT_PROBE(int lineno, double x, double y, double z, double a, double b, double c, double u, double v,
                    double w, unsigned char probe_type) {
    S().event("probe move G38 (type " + std::to_string(probe_type) + "), taken as a feed to its end");
    straight(lineno, false, axes(x, y, z, a, b, c, u, v, w));
    Session& s = S();
    s.probe = s.to_program(s.machine);
}

void RIGID_TAP(int lineno, double x, double y, double z, double scale) {
    Session& s = S();
    s.event("rigid tap G33.1 (scale " + num(scale) + "): in and out at the feed");
    Axes start = s.to_program(s.machine);
    Axes bottom = start;
    bottom[0] = x, bottom[1] = y, bottom[2] = z;
    straight(lineno, false, bottom);
    straight(lineno, false, start);
}

// ---- Representation -------------------------------------------------------------------------

void INIT_CANON() {}

void SET_G5X_OFFSET(int origin, double x, double y, double z, double a, double b, double c, double u, double v,
                    double w) {
    Session& s = S();
    (void)origin;
    s.g5x = offsets_to_mm(s, axes(x, y, z, a, b, c, u, v, w));
}

void SET_G92_OFFSET(double x, double y, double z, double a, double b, double c, double u, double v, double w) {
    Session& s = S();
    s.g92 = offsets_to_mm(s, axes(x, y, z, a, b, c, u, v, w));
}

void SET_XY_ROTATION(double t) { S().xy_rotation = t; }

void CANON_UPDATE_END_POINT(double x, double y, double z, double a, double b, double c, double u, double v,
                            double w) {
    Session& s = S();
    s.machine = s.to_machine(axes(x, y, z, a, b, c, u, v, w));
}

void USE_LENGTH_UNITS(CANON_UNITS u) { S().units = u; }
void SELECT_PLANE(CANON_PLANE pl) { S().plane = pl; }
void SET_TRAVERSE_RATE(double rate) { S().traverse_rate = rate; }

void SET_FEED_RATE(double rate) {
    Session& s = S();
    s.feed_rate = rate;
    s.feed_set = true;
}

void SET_FEED_REFERENCE(CANON_FEED_REFERENCE) {}

void SET_FEED_MODE(int spindle, int mode) {
    Session& s = S();
    if (mode != s.feed_mode)
        s.event(std::string("feed mode ") + (mode == 1 ? "G95 per revolution" : mode == 2 ? "G93 inverse time" : "G94 per minute") +
                " (spindle " + std::to_string(spindle) + ")");
    s.feed_mode = mode;
}

void SET_MOTION_CONTROL_MODE(CANON_MOTION_MODE mode, double tolerance) {
    Session& s = S();
    s.motion_mode = mode;
    s.motion_tolerance = tolerance;
}

void SET_NAIVECAM_TOLERANCE(double tolerance) { S().naivecam_tolerance = tolerance; }
void SET_CUTTER_RADIUS_COMPENSATION(double) {}
void START_CUTTER_RADIUS_COMPENSATION(int) {}
void STOP_CUTTER_RADIUS_COMPENSATION() {}

void START_SPEED_FEED_SYNCH(int spindle, double feed_per_revolution, bool velocity_mode) {
    S().event("spindle-synchronised motion (spindle " + std::to_string(spindle) + ", " + num(feed_per_revolution) +
              " per revolution" + (velocity_mode ? ", velocity mode" : "") + ")");
}
void STOP_SPEED_FEED_SYNCH() { S().event("end of spindle-synchronised motion"); }

// ---- Machine commands: kept in the report ---------------------------------------------------

void STOP() { S().event("stop"); }
void DWELL(double seconds) { S().event("dwell " + num(seconds) + " s"); }
void SET_SPINDLE_MODE(int spindle, double mode) {
    S().event("spindle " + std::to_string(spindle) + " mode " + num(mode));
}
void SPINDLE_RETRACT_TRAVERSE() { S().event("spindle retract traverse"); }

void START_SPINDLE_CLOCKWISE(int spindle, int) {
    Session& s = S();
    s.spindle_direction = CANON_CLOCKWISE;
    s.event("spindle " + std::to_string(spindle) + " on clockwise (M3), " + num(s.spindle_speed) + " rpm");
}
void START_SPINDLE_COUNTERCLOCKWISE(int spindle, int) {
    Session& s = S();
    s.spindle_direction = CANON_COUNTERCLOCKWISE;
    s.event("spindle " + std::to_string(spindle) + " on counterclockwise (M4), " + num(s.spindle_speed) + " rpm");
}
void SET_SPINDLE_SPEED(int spindle, double r) {
    Session& s = S();
    if (r != s.spindle_speed) s.event("spindle " + std::to_string(spindle) + " speed " + num(r) + " rpm");
    s.spindle_speed = r;
}
void STOP_SPINDLE_TURNING(int spindle) {
    Session& s = S();
    if (s.spindle_direction != CANON_STOPPED) s.event("spindle " + std::to_string(spindle) + " off (M5)");
    s.spindle_direction = CANON_STOPPED;
}
void SPINDLE_RETRACT() { S().event("spindle retract"); }
void ORIENT_SPINDLE(int spindle, double orientation, int mode) {
    S().event("spindle " + std::to_string(spindle) + " orient to " + num(orientation) + " (mode " + std::to_string(mode) + ")");
}
void WAIT_SPINDLE_ORIENT_COMPLETE(int, double) {}
void LOCK_SPINDLE_Z() {}
void USE_SPINDLE_FORCE() {}
void USE_NO_SPINDLE_FORCE() {}

void SET_TOOL_TABLE_ENTRY(int pocket, int toolno, EmcPose, double, double, double, int) {
    S().event("tool table entry: tool " + std::to_string(toolno) + " in pocket " + std::to_string(pocket));
}

void USE_TOOL_LENGTH_OFFSET(EmcPose offset) {
    Session& s = S();
    s.tool = offsets_to_mm(s, axes(offset.tran.x, offset.tran.y, offset.tran.z, offset.a, offset.b, offset.c,
                                   offset.u, offset.v, offset.w));
    s.event("tool length offset Z " + num(s.tool[2]) + " mm");
}

void CHANGE_TOOL(int slot) {
    Session& s = S();
    s.loaded_pocket = slot;
    s.event("tool change (M6) to pocket " + std::to_string(slot));
}
void SELECT_TOOL(int tool) {
    Session& s = S();
    s.selected_pocket = tool;
    s.event("tool select T" + std::to_string(tool));
}
void CHANGE_TOOL_NUMBER(int number) { S().event("tool number set to " + std::to_string(number) + " (M61)"); }
void RELOAD_TOOLDATA() {}
void START_CHANGE() {}
void CLAMP_AXIS(CANON_AXIS axis) { S().event("clamp axis " + std::to_string(static_cast<int>(axis))); }
void UNCLAMP_AXIS(CANON_AXIS axis) { S().event("unclamp axis " + std::to_string(static_cast<int>(axis))); }

void COMMENT(const char* s) { S().event(std::string("comment: ") + s); }
void MESSAGE(char* s) { S().event(std::string("message: ") + s); }
// LinuxCNC's (LOG...) comments write files; decas writes nothing but its own outputs.
void LOG(char* s) { S().event(std::string("log (not written): ") + s); }
void LOGOPEN(char* s) { S().event(std::string("log file (not opened): ") + s); }
void LOGAPPEND(char* s) { S().event(std::string("log file (not opened): ") + s); }
void LOGCLOSE() {}

void DISABLE_ADAPTIVE_FEED() {}
void ENABLE_ADAPTIVE_FEED() {}
void DISABLE_FEED_OVERRIDE() {}
void ENABLE_FEED_OVERRIDE() {}
void DISABLE_SPEED_OVERRIDE(int) {}
void ENABLE_SPEED_OVERRIDE(int) {}
void DISABLE_FEED_HOLD() {}
void ENABLE_FEED_HOLD() {}

void FLOOD_OFF() {
    Session& s = S();
    if (s.flood) s.event("flood coolant off (M9)");
    s.flood = false;
}
void FLOOD_ON() {
    Session& s = S();
    s.flood = true;
    s.event("flood coolant on (M8)");
}
void MIST_OFF() {
    Session& s = S();
    if (s.mist) s.event("mist coolant off (M9)");
    s.mist = false;
}
void MIST_ON() {
    Session& s = S();
    s.mist = true;
    s.event("mist coolant on (M7)");
}
void PALLET_SHUTTLE() { S().event("pallet shuttle (M60)"); }
void TURN_PROBE_OFF() {}
void TURN_PROBE_ON() {}

void SET_BLOCK_DELETE(bool enabled) { S().block_delete = enabled; }
bool GET_BLOCK_DELETE() { return S().block_delete; }
void OPTIONAL_PROGRAM_STOP() { S().event("optional program stop (M1)"); }
void SET_OPTIONAL_PROGRAM_STOP(bool state) { S().optional_stop = state; }
bool GET_OPTIONAL_PROGRAM_STOP() { return S().optional_stop; }
void PROGRAM_END() { S().event("program end"); }
void PROGRAM_STOP() { S().event("program stop (M0)"); }

void SET_MOTION_OUTPUT_BIT(int index) { S().event("digital output " + std::to_string(index) + " on, with motion (M62)"); }
void CLEAR_MOTION_OUTPUT_BIT(int index) { S().event("digital output " + std::to_string(index) + " off, with motion (M63)"); }
void SET_AUX_OUTPUT_BIT(int index) { S().event("digital output " + std::to_string(index) + " on (M64)"); }
void CLEAR_AUX_OUTPUT_BIT(int index) { S().event("digital output " + std::to_string(index) + " off (M65)"); }
void SET_MOTION_OUTPUT_VALUE(int index, double value) {
    S().event("analog output " + std::to_string(index) + " = " + num(value) + ", with motion (M67)");
}
void SET_AUX_OUTPUT_VALUE(int index, double value) {
    S().event("analog output " + std::to_string(index) + " = " + num(value) + " (M68)");
}
int WAIT(int index, int input_type, int wait_type, double timeout) {
    S().event(std::string("wait on ") + (input_type == 1 ? "digital" : "analog") + " input " + std::to_string(index) +
              " (mode " + std::to_string(wait_type) + ", timeout " + num(timeout) + " s) (M66)");
    return 0;
}
int UNLOCK_ROTARY(int, int) { return 0; }
int LOCK_ROTARY(int, int) { return 0; }

void PLUGIN_CALL(int, const char*) {}
void IO_PLUGIN_CALL(int, const char*) {}
void UPDATE_TAG(StateTag) {}
void FINISH() {}
void ON_RESET() {}

void CANON_ERROR(const char* fmt, ...) {
    char buffer[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buffer, sizeof buffer, fmt, args);
    va_end(args);
    S().canon_error = buffer;
}

// ---- The world model the interpreter reads --------------------------------------------------

double GET_EXTERNAL_ANGLE_UNIT_FACTOR() { return 1.0; }
double GET_EXTERNAL_FEED_RATE() { return S().feed_rate; }
int GET_EXTERNAL_FLOOD() { return S().flood; }
double GET_EXTERNAL_LENGTH_UNIT_FACTOR() { return 1.0 / S().mm_per_unit(); }
double GET_EXTERNAL_LENGTH_UNITS() { return 1.0; }  // the machine is in mm
double GET_EXTERNAL_ANGLE_UNITS() { return 1.0; }   // and degrees
CANON_UNITS GET_EXTERNAL_LENGTH_UNIT_TYPE() { return static_cast<CANON_UNITS>(S().units); }
int GET_EXTERNAL_MIST() { return S().mist; }
CANON_MOTION_MODE GET_EXTERNAL_MOTION_CONTROL_MODE() { return static_cast<CANON_MOTION_MODE>(S().motion_mode); }
double GET_EXTERNAL_MOTION_CONTROL_TOLERANCE() { return S().motion_tolerance; }
double GET_EXTERNAL_MOTION_CONTROL_NAIVECAM_TOLERANCE() { return S().naivecam_tolerance; }

void GET_EXTERNAL_PARAMETER_FILE_NAME(char* filename, int max_size) {
    const std::string& name = S().parameter_file;
    if (max_size <= 0) return;
    std::snprintf(filename, static_cast<std::size_t>(max_size), "%s", name.c_str());
}
void SET_PARAMETER_FILE_NAME(const char*) {}  // the session's own file, in its temporary folder

CANON_PLANE GET_EXTERNAL_PLANE() { return static_cast<CANON_PLANE>(S().plane); }

namespace {
double program_position(int axis) {
    Session& s = S();
    return s.to_program(s.machine)[axis];
}
double probe_position(int axis) { return S().probe[axis]; }
}  // namespace

double GET_EXTERNAL_POSITION_X() { return program_position(0); }
double GET_EXTERNAL_POSITION_Y() { return program_position(1); }
double GET_EXTERNAL_POSITION_Z() { return program_position(2); }
double GET_EXTERNAL_POSITION_A() { return program_position(3); }
double GET_EXTERNAL_POSITION_B() { return program_position(4); }
double GET_EXTERNAL_POSITION_C() { return program_position(5); }
double GET_EXTERNAL_POSITION_U() { return program_position(6); }
double GET_EXTERNAL_POSITION_V() { return program_position(7); }
double GET_EXTERNAL_POSITION_W() { return program_position(8); }
double GET_EXTERNAL_PROBE_POSITION_X() { return probe_position(0); }
double GET_EXTERNAL_PROBE_POSITION_Y() { return probe_position(1); }
double GET_EXTERNAL_PROBE_POSITION_Z() { return probe_position(2); }
double GET_EXTERNAL_PROBE_POSITION_A() { return probe_position(3); }
double GET_EXTERNAL_PROBE_POSITION_B() { return probe_position(4); }
double GET_EXTERNAL_PROBE_POSITION_C() { return probe_position(5); }
double GET_EXTERNAL_PROBE_POSITION_U() { return probe_position(6); }
double GET_EXTERNAL_PROBE_POSITION_V() { return probe_position(7); }
double GET_EXTERNAL_PROBE_POSITION_W() { return probe_position(8); }
double GET_EXTERNAL_PROBE_VALUE() { return 0.0; }
int GET_EXTERNAL_PROBE_TRIPPED_VALUE() { return 0; }  // #5070: no contact (rs274 alike)
int GET_EXTERNAL_QUEUE_EMPTY() { return 1; }
double GET_EXTERNAL_SPEED(int) { return S().spindle_speed; }
CANON_DIRECTION GET_EXTERNAL_SPINDLE(int) { return static_cast<CANON_DIRECTION>(S().spindle_direction); }

namespace {
double tool_offset_program_units(int axis) {
    Session& s = S();
    const bool linear = axis < 3 || axis >= 6;
    return s.tool[axis] / (linear ? s.mm_per_unit() : 1.0);
}
}  // namespace

double GET_EXTERNAL_TOOL_LENGTH_XOFFSET() { return tool_offset_program_units(0); }
double GET_EXTERNAL_TOOL_LENGTH_YOFFSET() { return tool_offset_program_units(1); }
double GET_EXTERNAL_TOOL_LENGTH_ZOFFSET() { return tool_offset_program_units(2); }
double GET_EXTERNAL_TOOL_LENGTH_AOFFSET() { return tool_offset_program_units(3); }
double GET_EXTERNAL_TOOL_LENGTH_BOFFSET() { return tool_offset_program_units(4); }
double GET_EXTERNAL_TOOL_LENGTH_COFFSET() { return tool_offset_program_units(5); }
double GET_EXTERNAL_TOOL_LENGTH_UOFFSET() { return tool_offset_program_units(6); }
double GET_EXTERNAL_TOOL_LENGTH_VOFFSET() { return tool_offset_program_units(7); }
double GET_EXTERNAL_TOOL_LENGTH_WOFFSET() { return tool_offset_program_units(8); }
int GET_EXTERNAL_TOOL_SLOT() { return S().loaded_pocket; }
int GET_EXTERNAL_SELECTED_TOOL_SLOT() { return S().selected_pocket; }

CANON_TOOL_TABLE GET_EXTERNAL_TOOL_TABLE(int pocket) {
    CANON_TOOL_TABLE entry{};
    entry.toolno = -1;
    entry.pocketno = pocket;
    return entry;
}

int GET_EXTERNAL_TC_FAULT() { return 0; }
int GET_EXTERNAL_TC_REASON() { return 0; }
double GET_EXTERNAL_TRAVERSE_RATE() { return S().traverse_rate; }
int GET_EXTERNAL_FEED_OVERRIDE_ENABLE() { return 1; }
int GET_EXTERNAL_SPINDLE_OVERRIDE_ENABLE(int) { return 1; }
int GET_EXTERNAL_ADAPTIVE_FEED_ENABLE() { return 0; }
int GET_EXTERNAL_FEED_HOLD_ENABLE() { return 1; }
int GET_EXTERNAL_DIGITAL_INPUT(int, int def) { return def; }
double GET_EXTERNAL_ANALOG_INPUT(int, double def) { return def; }
int GET_EXTERNAL_AXIS_MASK() { return 0x1ff; }  // all nine axes: A B C U V W are noted, not kept
int GET_EXTERNAL_OFFSET_APPLIED() { return 0; }
EmcPose GET_EXTERNAL_OFFSETS() { return EmcPose{}; }

// Globals a host of librs274 provides: M1xx user functions (none), the "running inside
// LinuxCNC's task" flag (no), and the Python modules built into the host: the interpreter
// starts its embedded Python and exports itself as the module "interpreter" (both modules
// are librs274's own).
USER_DEFINED_FUNCTION_TYPE USER_DEFINED_FUNCTION[USER_DEFINED_FUNCTION_NUM];
int _task = 0;
extern "C" PyObject* PyInit_interpreter(void);
extern "C" PyObject* PyInit_emccanon(void);
struct _inittab builtin_modules[] = {
    {"interpreter", PyInit_interpreter}, {"emccanon", PyInit_emccanon}, {nullptr, nullptr}};
