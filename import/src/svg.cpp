// svg.cpp -- SVG drawings (path with every command, line, polyline, polygon, rect, circle,
// ellipse, groups, transforms, viewBox) to decas-path/1. Basic shapes are rewritten as path
// data (as the SVG specification defines them) and go through the one path parser.
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <set>
#include <sstream>

#include <pugixml.hpp>

#include "decas/formats/number_format.hpp"
#include "decas/formats/text_position.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/import/geometry.hpp"

namespace decas::import {
namespace {

constexpr double kPi = std::numbers::pi;

// Affine map x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    Affine operator*(const Affine& o) const {  // this after o
        return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d,
                a * o.e + c * o.f + e, b * o.e + d * o.f + f};
    }
    DPoint apply(double x, double y) const { return {a * x + c * y + e, b * x + d * y + f}; }
    DPoint linear(double x, double y) const { return {a * x + c * y, b * x + d * y}; }
};

// Reads numbers (and arc flags) from path data, points lists, transform argument lists.
class NumberScanner {
public:
    // Keeps its own copy: callers pass attribute values (const char*) that become temporaries.
    explicit NumberScanner(std::string s) : s_(std::move(s)) {}
    void skip_separators() {
        while (i_ < s_.size() && (std::isspace(static_cast<unsigned char>(s_[i_])) || s_[i_] == ',')) ++i_;
    }
    void skip_spaces() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    bool at_end() { skip_separators(); return i_ >= s_.size(); }
    std::size_t position() const { return i_; }
    char peek() { skip_separators(); return i_ < s_.size() ? s_[i_] : '\0'; }
    char take() { return s_[i_++]; }
    bool starts_number() {
        skip_separators();
        if (i_ >= s_.size()) return false;
        const char c = s_[i_];
        return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+';
    }
    // One number per SVG's grammar: sign, digits, fraction, exponent ("1.5.5" is 1.5 then .5).
    std::optional<double> number() {
        skip_separators();
        const std::size_t begin = i_;
        std::size_t k = i_;
        if (k < s_.size() && (s_[k] == '+' || s_[k] == '-')) ++k;
        bool digits = false;
        while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) ++k, digits = true;
        if (k < s_.size() && s_[k] == '.') {
            ++k;
            while (k < s_.size() && std::isdigit(static_cast<unsigned char>(s_[k]))) ++k, digits = true;
        }
        if (!digits) return std::nullopt;
        if (k < s_.size() && (s_[k] == 'e' || s_[k] == 'E')) {
            std::size_t m = k + 1;
            if (m < s_.size() && (s_[m] == '+' || s_[m] == '-')) ++m;
            if (m < s_.size() && std::isdigit(static_cast<unsigned char>(s_[m]))) {
                while (m < s_.size() && std::isdigit(static_cast<unsigned char>(s_[m]))) ++m;
                k = m;
            }
        }
        i_ = k;
        return std::strtod(s_.substr(begin, k - begin).c_str(), nullptr);
    }
    std::optional<bool> flag() {
        skip_separators();
        if (i_ < s_.size() && (s_[i_] == '0' || s_[i_] == '1')) return s_[i_++] == '1';
        return std::nullopt;
    }

private:
    std::string s_;
    std::size_t i_ = 0;
};

std::string fmt(double v) { return format_number(v, 17); }

// One path's data while it is drawn: where the scanner is, which command is being read, and
// the points the next command depends on.
struct PathCursor {
    PathCursor(const pugi::xml_node& n, const std::string& d, const Affine& m) : scan(d), node(n), ctm(m) {}
    NumberScanner scan;
    const pugi::xml_node& node;
    const Affine& ctm;
    double cx = 0, cy = 0, sx = 0, sy = 0;  // current point, subpath start (user space)
    double qx = 0, qy = 0;                  // last control point (for S and T)
    double ox = 0, oy = 0;                  // origin of this command's coordinates (cx cy if relative)
    char command = 0;                       // the command being read, as written (m, L, c, ...)
    char previous = 0;                      // the one before it, upper case (for S and T)
    bool any = false;                       // a moveto has been read
};

// An arc as path data gives it (SVG's endpoint parameterization), radii not negative.
struct ArcEndpoints {
    double x0 = 0, y0 = 0;  // start (the current point)
    double rx = 0, ry = 0, phi = 0;  // radii, x-axis rotation in radians
    bool large = false, sweep = false;
    double x = 0, y = 0;  // end
};

// The same arc in centre form: centre, radii (scaled up if too small), start angle and sweep.
struct ArcCenter {
    double cx, cy, rx, ry, cos_phi, sin_phi, theta1, dtheta;
};

// SVG 1.1 implementation notes F.6.5 (endpoint to center) and F.6.6 (radii).
ArcCenter arc_center(const ArcEndpoints& arc) {
    double rx = arc.rx, ry = arc.ry;
    const double cp = std::cos(arc.phi), sp = std::sin(arc.phi);
    const double dx2 = (arc.x0 - arc.x) / 2, dy2 = (arc.y0 - arc.y) / 2;
    const double x1p = cp * dx2 + sp * dy2, y1p = -sp * dx2 + cp * dy2;
    const double lambda = x1p * x1p / (rx * rx) + y1p * y1p / (ry * ry);
    if (lambda > 1) rx *= std::sqrt(lambda), ry *= std::sqrt(lambda);
    const double num2 = rx * rx * ry * ry - rx * rx * y1p * y1p - ry * ry * x1p * x1p;
    const double den = rx * rx * y1p * y1p + ry * ry * x1p * x1p;
    double coef = std::sqrt(std::max(0.0, num2 / den));
    if (arc.large == arc.sweep) coef = -coef;
    const double cxp = coef * rx * y1p / ry, cyp = -coef * ry * x1p / rx;
    const double ecx = cp * cxp - sp * cyp + (arc.x0 + arc.x) / 2;
    const double ecy = sp * cxp + cp * cyp + (arc.y0 + arc.y) / 2;
    auto angle = [](double ux, double uy, double vx, double vy) {
        return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);
    };
    const double theta1 = angle(1, 0, (x1p - cxp) / rx, (y1p - cyp) / ry);
    double dtheta = angle((x1p - cxp) / rx, (y1p - cyp) / ry, (-x1p - cxp) / rx, (-y1p - cyp) / ry);
    if (!arc.sweep && dtheta > 0) dtheta -= 2 * kPi;
    if (arc.sweep && dtheta < 0) dtheta += 2 * kPi;
    return {ecx, ecy, rx, ry, cp, sp, theta1, dtheta};
}

class SvgImporter {
public:
    SvgImporter(const std::string& text, const std::string& file, const SvgOptions& options)
        : text_(text), file_(file), options_(options), lines_(text), builder_({"X", "Y"}, file, options.fraction_bits) {}

    Imported run();

private:
    [[noreturn]] void fail(const pugi::xml_node& node, const std::string& message) const {
        const auto [line, column] = lines_.at(node.offset_debug());
        throw InputError(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": <" +
                         excerpt(node.name()) + ">: " + message);
    }
    std::string note(const pugi::xml_node& node, char command = 0) const {
        const auto [line, column] = lines_.at(node.offset_debug());
        (void)column;
        std::string s = "line " + std::to_string(line) + " <" + std::string(local_name(node)) + ">";
        if (command) s += std::string(" ") + command;
        return s;
    }
    static std::string local_name(const pugi::xml_node& node) {
        std::string name = node.name();
        if (name.rfind("svg:", 0) == 0) name = name.substr(4);
        return name;
    }
    double length(const pugi::xml_node& node, const char* name, double fallback, bool required = false) const;
    Affine parse_transform(const pugi::xml_node& node) const;
    // Draws the children of `node`, which is `depth` elements below the root.
    void walk(const pugi::xml_node& node, const Affine& ctm, int depth);
    void draw_path(const pugi::xml_node& node, const std::string& d, const Affine& ctm);
    void begin_path_command(PathCursor& path) const;
    void draw_path_command(PathCursor& path, char upper);
    [[noreturn]] void path_error(const PathCursor& path, const std::string& why) const;
    double path_number(PathCursor& path) const;
    bool path_flag(PathCursor& path) const;
    void add_path_bezier(const PathCursor& path, const std::vector<std::array<double, 2>>& pts);
    void path_moveto(PathCursor& path);
    void path_closepath(PathCursor& path);
    void path_lineto(PathCursor& path, char upper);
    std::array<double, 2> first_control_point(PathCursor& path, bool given, bool follows_same_kind) const;
    void path_cubic(PathCursor& path, char upper);
    void path_quadratic(PathCursor& path, char upper);
    void path_arc(PathCursor& path);
    void add_elliptical_arc(const PathCursor& path, const ArcCenter& arc, double x, double y);

    // Output: user space -> BLU.
    DPoint out(const Affine& ctm, double x, double y) const { return (root_ * ctm).apply(x, y); }
    void move_to(const DPoint& p, const std::string& where) {
        if (!builder_.has_position()) builder_.set_position(p);
        else builder_.line_to(p, true, std::nullopt, "pen up before " + where);
    }

    const std::string& text_;
    std::string file_;
    SvgOptions options_;
    LineIndex lines_;
    PathBuilder builder_;
    Affine root_;
};

double SvgImporter::length(const pugi::xml_node& node, const char* name, double fallback, bool required) const {
    const pugi::xml_attribute attr = node.attribute(name);
    if (!attr) {
        if (required) fail(node, std::string("missing attribute '") + name + "'");
        return fallback;
    }
    std::string v = attr.value();
    while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.pop_back();
    if (v.size() > 2 && v.compare(v.size() - 2, 2, "px") == 0) v.resize(v.size() - 2);
    NumberScanner scan(v);
    const auto n = scan.number();
    if (!n || !scan.at_end())
        fail(node, std::string("attribute ") + name + "=\"" + excerpt(attr.value()) +
                       "\": expected a number in user units (units such as mm or % are not supported)");
    return *n;
}

Affine SvgImporter::parse_transform(const pugi::xml_node& node) const {
    Affine m;
    const std::string t = node.attribute("transform").value();
    std::size_t i = 0;
    auto bad = [&](const std::string& why) { fail(node, "transform=\"" + excerpt(t) + "\": " + why); };
    while (true) {
        while (i < t.size() && (std::isspace(static_cast<unsigned char>(t[i])) || t[i] == ',')) ++i;
        if (i >= t.size()) break;
        std::size_t name_end = i;
        while (name_end < t.size() && std::isalpha(static_cast<unsigned char>(t[name_end]))) ++name_end;
        const std::string name = t.substr(i, name_end - i);
        std::size_t open = name_end;
        while (open < t.size() && std::isspace(static_cast<unsigned char>(t[open]))) ++open;
        if (name.empty() || open >= t.size() || t[open] != '(') bad("expected a transform function");
        const std::size_t close = t.find(')', open);
        if (close == std::string::npos) bad("missing ')'");
        const std::string args_text = t.substr(open + 1, close - open - 1);
        NumberScanner scan(args_text);
        std::vector<double> args;
        while (!scan.at_end()) {
            const auto n = scan.number();
            if (!n) bad("bad number in " + name + "(...)");
            args.push_back(*n);
        }
        auto need = [&](std::initializer_list<std::size_t> counts) {
            for (auto c : counts)
                if (args.size() == c) return;
            bad("wrong number of arguments to " + name);
        };
        Affine f;
        if (name == "matrix") {
            need({6});
            f = {args[0], args[1], args[2], args[3], args[4], args[5]};
        } else if (name == "translate") {
            need({1, 2});
            f.e = args[0];
            f.f = args.size() > 1 ? args[1] : 0;
        } else if (name == "scale") {
            need({1, 2});
            f.a = args[0];
            f.d = args.size() > 1 ? args[1] : args[0];
        } else if (name == "rotate") {
            need({1, 3});
            const double r = args[0] * kPi / 180;
            Affine rot{std::cos(r), std::sin(r), -std::sin(r), std::cos(r), 0, 0};
            if (args.size() == 3) {
                Affine to{1, 0, 0, 1, args[1], args[2]}, back{1, 0, 0, 1, -args[1], -args[2]};
                f = to * rot * back;
            } else {
                f = rot;
            }
        } else if (name == "skewX") {
            need({1});
            f.c = std::tan(args[0] * kPi / 180);
        } else if (name == "skewY") {
            need({1});
            f.b = std::tan(args[0] * kPi / 180);
        } else {
            bad("unknown transform function '" + excerpt(name) + "'");
        }
        m = m * f;
        i = close + 1;
    }
    return m;
}

void SvgImporter::draw_path(const pugi::xml_node& node, const std::string& d, const Affine& ctm) {
    PathCursor path(node, d, ctm);
    while (!path.scan.at_end()) {
        begin_path_command(path);
        const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(path.command)));
        draw_path_command(path, upper);
        path.previous = upper;
    }
}

// Reads a command letter, or accepts numbers without one as a repetition of the previous
// command; sets the origin that this command's coordinates are relative to.
void SvgImporter::begin_path_command(PathCursor& path) const {
    const char c = path.scan.peek();
    if (std::isalpha(static_cast<unsigned char>(c))) {
        if (std::string("MmLlHhVvCcSsQqTtAaZz").find(c) == std::string::npos)
            path_error(path, std::string("unknown path command '") + c + "'");
        path.command = path.scan.take();
        if (!path.any && path.command != 'M' && path.command != 'm')
            path_error(path, "path data must begin with a moveto (M or m)");
    } else if (path.command == 0) {
        path_error(path, "path data must begin with a moveto (M or m)");
    } else if (path.command == 'Z' || path.command == 'z') {
        path_error(path, "numbers after closepath (Z)");
    }
    // else: an implicit repetition of the previous command.
    const bool rel = std::islower(static_cast<unsigned char>(path.command));
    path.ox = rel ? path.cx : 0;
    path.oy = rel ? path.cy : 0;
}

void SvgImporter::draw_path_command(PathCursor& path, char upper) {
    switch (upper) {
    case 'M': path_moveto(path); break;
    case 'Z': path_closepath(path); break;
    case 'L': case 'H': case 'V': path_lineto(path, upper); break;
    case 'C': case 'S': path_cubic(path, upper); break;
    case 'Q': case 'T': path_quadratic(path, upper); break;
    case 'A': path_arc(path); break;
    }
}

void SvgImporter::path_error(const PathCursor& path, const std::string& why) const {
    fail(path.node, "path data at character " + std::to_string(path.scan.position() + 1) + ": " + why);
}

double SvgImporter::path_number(PathCursor& path) const {
    const auto n = path.scan.number();
    if (!n) path_error(path, "expected a number");
    return *n;
}

bool SvgImporter::path_flag(PathCursor& path) const {
    const auto f = path.scan.flag();
    if (!f) path_error(path, "expected an arc flag 0 or 1");
    return *f;
}

// One Bezier segment from user-space control points, noted with the command that drew it.
void SvgImporter::add_path_bezier(const PathCursor& path, const std::vector<std::array<double, 2>>& pts) {
    std::vector<DPoint> blu;
    for (const auto& p : pts) blu.push_back(out(path.ctm, p[0], p[1]));
    builder_.add(std::move(blu), false, std::nullopt, note(path.node, path.command));
}

// M: a new subpath (a pen-up move unless it is the first point); further pairs are lineto.
void SvgImporter::path_moveto(PathCursor& path) {
    const double x = path.ox + path_number(path), y = path.oy + path_number(path);
    move_to(out(path.ctm, x, y), note(path.node, path.command));
    path.cx = path.sx = x, path.cy = path.sy = y;
    path.any = true;
    path.command = std::islower(static_cast<unsigned char>(path.command)) ? 'l' : 'L';
}

// Z: a line back to the subpath's start, unless already there.
void SvgImporter::path_closepath(PathCursor& path) {
    if (path.cx != path.sx || path.cy != path.sy) add_path_bezier(path, {{path.cx, path.cy}, {path.sx, path.sy}});
    path.cx = path.sx, path.cy = path.sy;
}

// L, H, V.
void SvgImporter::path_lineto(PathCursor& path, char upper) {
    double x = path.cx, y = path.cy;
    if (upper == 'L') {
        x = path.ox + path_number(path), y = path.oy + path_number(path);
    } else if (upper == 'H') {
        x = path.ox + path_number(path);
    } else {
        y = path.oy + path_number(path);
    }
    add_path_bezier(path, {{path.cx, path.cy}, {x, y}});
    path.cx = x, path.cy = y;
}

// The first control point of C/Q (given), or of S/T: the previous curve's last control point
// reflected about the current point when that curve was of the same kind, else the current point.
std::array<double, 2> SvgImporter::first_control_point(PathCursor& path, bool given, bool follows_same_kind) const {
    if (given) {
        const double x1 = path.ox + path_number(path), y1 = path.oy + path_number(path);
        return {x1, y1};
    }
    if (follows_same_kind) return {2 * path.cx - path.qx, 2 * path.cy - path.qy};
    return {path.cx, path.cy};
}

// C, S.
void SvgImporter::path_cubic(PathCursor& path, char upper) {
    const auto [x1, y1] = first_control_point(path, upper == 'C', path.previous == 'C' || path.previous == 'S');
    const double x2 = path.ox + path_number(path), y2 = path.oy + path_number(path);
    const double x = path.ox + path_number(path), y = path.oy + path_number(path);
    add_path_bezier(path, {{path.cx, path.cy}, {x1, y1}, {x2, y2}, {x, y}});
    path.qx = x2, path.qy = y2, path.cx = x, path.cy = y;
}

// Q, T: quadratic segments stay quadratic.
void SvgImporter::path_quadratic(PathCursor& path, char upper) {
    const auto [x1, y1] = first_control_point(path, upper == 'Q', path.previous == 'Q' || path.previous == 'T');
    const double x = path.ox + path_number(path), y = path.oy + path_number(path);
    add_path_bezier(path, {{path.cx, path.cy}, {x1, y1}, {x, y}});
    path.qx = x1, path.qy = y1, path.cx = x, path.cy = y;
}

// A: degenerate arcs as SVG says (nothing, or a line); the rest approximated by cubics.
void SvgImporter::path_arc(PathCursor& path) {
    ArcEndpoints arc;
    arc.x0 = path.cx, arc.y0 = path.cy;
    arc.rx = std::fabs(path_number(path)), arc.ry = std::fabs(path_number(path));
    arc.phi = path_number(path) * kPi / 180;
    arc.large = path_flag(path), arc.sweep = path_flag(path);
    arc.x = path.ox + path_number(path), arc.y = path.oy + path_number(path);
    if (arc.x == path.cx && arc.y == path.cy) return;  // SVG: an arc to the current point draws nothing
    if (arc.rx == 0 || arc.ry == 0) {
        add_path_bezier(path, {{path.cx, path.cy}, {arc.x, arc.y}});
    } else {
        add_elliptical_arc(path, arc_center(arc), arc.x, arc.y);
    }
    path.cx = arc.x, path.cy = arc.y;
}

// The cubic approximation of an arc in centre form, ending exactly at (x, y).
void SvgImporter::add_elliptical_arc(const PathCursor& path, const ArcCenter& arc, double x, double y) {
    const Affine total = root_ * path.ctm;
    const double ex = x, ey = y;
    const double rx = arc.rx, ry = arc.ry, cp = arc.cos_phi, sp = arc.sin_phi, ecx = arc.cx, ecy = arc.cy;
    if (options_.arcs == ArcForm::Rational) {
        // The affine image of a circle: the ellipse's axes through the transform.
        EllipticArc image;
        image.centre = total.apply(ecx, ecy);
        image.u = total.linear(cp * rx, sp * rx);
        image.v = total.linear(-sp * ry, cp * ry);
        image.t0 = arc.theta1;
        image.sweep = arc.dtheta;
        try {
            builder_.add_arc(image, total.apply(ex, ey), [](const std::vector<DPoint>&) { return std::optional<double>(); },
                             note(path.node, path.command), options_.max_m);
        } catch (const InputError& e) {
            path_error(path, std::string("arc: ") + e.what());
        }
        return;
    }
    SmoothCurve curve;
    curve.t0 = arc.theta1;
    curve.t1 = arc.theta1 + arc.dtheta;
    curve.angular = true;
    curve.max_piece = kPi / 2;
    const double end_t = curve.t1;
    curve.at = [=](double t) {
        if (t == end_t) return total.apply(ex, ey);
        const double ux = rx * std::cos(t), uy = ry * std::sin(t);
        return total.apply(cp * ux - sp * uy + ecx, sp * ux + cp * uy + ecy);
    };
    curve.derivative = [=](double t) {
        const double ux = -rx * std::sin(t), uy = ry * std::cos(t);
        return total.linear(cp * ux - sp * uy, sp * ux + cp * uy);
    };
    CubicApproximation approx;
    try {
        approx = approximate_by_cubics(curve, kApproximationTolerance);
    } catch (const InputError& e) {
        path_error(path, std::string("arc: ") + e.what());
    }
    for (const auto& piece : approx.pieces)
        builder_.add(piece, false, std::nullopt, note(path.node, path.command), approx.error);
}

void SvgImporter::walk(const pugi::xml_node& node, const Affine& parent, int depth) {
    static const std::set<std::string> kNotDrawn = {
        "defs", "title", "desc", "metadata", "style", "symbol", "clipPath", "mask", "marker",
        "pattern", "linearGradient", "radialGradient", "filter", "script"};
    for (pugi::xml_node child : node.children()) {
        if (child.type() != pugi::node_element) continue;
        const std::string raw = child.name();
        if (raw.find(':') != std::string::npos && raw.rfind("svg:", 0) != 0) continue;  // other namespaces (editor data)
        const std::string name = local_name(child);
        if (kNotDrawn.count(name)) continue;
        // The walk recurses per level: bounded so that a hostile file cannot exhaust the stack.
        if (depth + 1 > kMaxSvgDepth)
            fail(child, "elements nested deeper than " + std::to_string(kMaxSvgDepth) + " levels");
        const Affine ctm = parent * parse_transform(child);
        if (name == "g" || name == "a") {
            walk(child, ctm, depth + 1);
        } else if (name == "path") {
            if (!child.attribute("d")) fail(child, "missing attribute 'd'");
            draw_path(child, child.attribute("d").value(), ctm);
        } else if (name == "line") {
            draw_path(child, "M" + fmt(length(child, "x1", 0)) + "," + fmt(length(child, "y1", 0)) + " L" +
                                 fmt(length(child, "x2", 0)) + "," + fmt(length(child, "y2", 0)), ctm);
        } else if (name == "polyline" || name == "polygon") {
            const std::string pts = child.attribute("points").value();
            NumberScanner scan(pts);
            std::vector<double> v;
            while (!scan.at_end()) {
                const auto n = scan.number();
                if (!n) fail(child, "bad number in points=\"" + excerpt(pts) + "\"");
                v.push_back(*n);
            }
            if (v.size() % 2) fail(child, "points has an odd number of coordinates");
            if (v.size() < 4) continue;  // fewer than two points: nothing is drawn (SVG 1.1)
            std::string d = "M";
            for (std::size_t k = 0; k < v.size(); k += 2) d += fmt(v[k]) + "," + fmt(v[k + 1]) + " ";
            if (name == "polygon") d += "Z";
            draw_path(child, d, ctm);
        } else if (name == "rect") {
            const double x = length(child, "x", 0), y = length(child, "y", 0);
            const double w = length(child, "width", 0, true), h = length(child, "height", 0, true);
            if (w < 0 || h < 0) fail(child, "negative width or height");
            if (w == 0 || h == 0) continue;  // SVG: rendering disabled
            const bool has_rx = child.attribute("rx"), has_ry = child.attribute("ry");
            double rx = has_rx ? length(child, "rx", 0) : 0, ry = has_ry ? length(child, "ry", 0) : 0;
            if (rx < 0 || ry < 0) fail(child, "negative rx or ry");
            if (has_rx && !has_ry) ry = rx;
            if (has_ry && !has_rx) rx = ry;
            rx = std::min(rx, w / 2), ry = std::min(ry, h / 2);
            std::string d;
            if (rx == 0 || ry == 0) {
                d = "M" + fmt(x) + "," + fmt(y) + " H" + fmt(x + w) + " V" + fmt(y + h) + " H" + fmt(x) + " Z";
            } else {
                const std::string a = " A" + fmt(rx) + "," + fmt(ry) + " 0 0 1 ";
                d = "M" + fmt(x + rx) + "," + fmt(y) + " H" + fmt(x + w - rx) + a + fmt(x + w) + "," + fmt(y + ry) +
                    " V" + fmt(y + h - ry) + a + fmt(x + w - rx) + "," + fmt(y + h) + " H" + fmt(x + rx) + a +
                    fmt(x) + "," + fmt(y + h - ry) + " V" + fmt(y + ry) + a + fmt(x + rx) + "," + fmt(y) + " Z";
            }
            draw_path(child, d, ctm);
        } else if (name == "circle" || name == "ellipse") {
            const double cx = length(child, "cx", 0), cy = length(child, "cy", 0);
            double rx, ry;
            if (name == "circle") {
                rx = ry = length(child, "r", 0, true);
            } else {
                rx = length(child, "rx", 0, true), ry = length(child, "ry", 0, true);
            }
            if (rx < 0 || ry < 0) fail(child, "negative radius");
            if (rx == 0 || ry == 0) continue;  // SVG: rendering disabled
            const std::string a = " A" + fmt(rx) + "," + fmt(ry) + " 0 0 1 ";
            const std::string d = "M" + fmt(cx + rx) + "," + fmt(cy) + a + fmt(cx) + "," + fmt(cy + ry) + a +
                                  fmt(cx - rx) + "," + fmt(cy) + a + fmt(cx) + "," + fmt(cy - ry) + a +
                                  fmt(cx + rx) + "," + fmt(cy) + " Z";
            draw_path(child, d, ctm);
        } else {
            fail(child, "unsupported element (decas draws path, line, polyline, polygon, rect, circle, "
                        "ellipse, g and a; convert text and images to paths first)");
        }
        if (options_.progress) options_.progress(builder_.segment_count(), 0);
    }
}

Imported SvgImporter::run() {
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_buffer(text_.data(), text_.size(), pugi::parse_default);
    if (!parsed) {
        const auto [line, column] = lines_.at(parsed.offset);
        throw InputError(file_ + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": malformed XML: " + parsed.description());
    }
    const pugi::xml_node svg = doc.document_element();
    if (local_name(svg) != "svg") fail(svg, "the root element is not <svg>");
    double height = 0;
    Affine view;
    if (pugi::xml_attribute vb = svg.attribute("viewBox")) {
        NumberScanner scan(vb.value());
        std::vector<double> v;
        while (!scan.at_end()) {
            const auto n = scan.number();
            if (!n) fail(svg, "bad viewBox \"" + excerpt(vb.value()) + "\"");
            v.push_back(*n);
        }
        if (v.size() != 4 || v[2] <= 0 || v[3] <= 0)
            fail(svg, "viewBox must be 4 numbers with positive width and height, got \"" + excerpt(vb.value()) + "\"");
        view.e = -v[0];
        view.f = -v[1];
        height = v[3];
    } else if (svg.attribute("height")) {
        height = length(svg, "height", 0);
    }
    Affine output{options_.scale, 0, 0, options_.scale, 0, 0};
    if (options_.flip_y) output = output * Affine{1, 0, 0, -1, 0, height};
    root_ = output * view;
    walk(svg, parse_transform(svg), 0);
    if (builder_.segment_count() == 0)
        throw InputError(file_ + ": the drawing has nothing to draw (no path or shape with length)");
    return builder_.finish();
}

}  // namespace

Imported import_svg(const std::string& text, const std::string& source, const SvgOptions& options) {
    if (!(options.scale > 0) || !std::isfinite(options.scale))
        throw InputError("--scale must be a positive number (BLU per SVG user unit)");
    SvgImporter importer(text, source, options);
    return importer.run();
}

}  // namespace decas::import
