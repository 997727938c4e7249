// plot.cpp -- SVG plot of a run: exact curves, control polygons, the stepped lattice path,
// and the contour error along the path. Strokes do not scale, so the picture stays readable
// when zoomed in far enough to see single steps.
#include "decas/analysis/plot.hpp"

#include "decas/analysis/curve_distance.hpp"
#include "decas/formats/number_format.hpp"
#include "decas/geometry/bezier.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace decas {

namespace {

std::string fmt(double value) { return format_number(value, 6); }

std::string xml_escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

struct Projector {
    int ya;  // axis drawn vertically (1, or none for a 1-axis path)
    double x(const std::vector<double>& p) const { return p[0]; }
    double y(const std::vector<double>& p) const { return ya >= 0 ? -p[ya] : 0.0; }  // SVG y grows down
};

// Stroke widths are screen pixels: every path stroke has vector-effect="non-scaling-stroke"
// (SVG 2, honoured by browsers and Inkscape), so zooming in shows single steps with thin lines.
std::string px(double pixels) { return fmt(pixels); }

constexpr double kWidth = 1000, kPathHeight = 700, kErrorHeight = 220, kFeedHeight = 240;

struct Box {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
};

// Bounding box of everything drawn in the path panel (the control points hold the curves), with
// a margin.
Box path_box(const Path& path, const Projector& proj) {
    Box box;
    for (const auto& segment : path.segments) {
        for (const auto& p : to_dpoints(segment)) {  // in BLU (fraction bits applied)
            box.x0 = std::min(box.x0, proj.x(p));
            box.x1 = std::max(box.x1, proj.x(p));
            box.y0 = std::min(box.y0, proj.y(p));
            box.y1 = std::max(box.y1, proj.y(p));
        }
    }
    const double margin = std::max({(box.x1 - box.x0) * 0.03, (box.y1 - box.y0) * 0.03, 2.0});
    box.x0 -= margin; box.x1 += margin; box.y0 -= margin; box.y1 += margin;
    return box;
}

// The document head: title, the summary figures, the legend.
std::string plot_header(const Path& path, const Report& report, const std::string& title) {
    const double width = kWidth, path_height = kPathHeight, error_height = kErrorHeight;
    std::string svg;
    svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    const double feed_height = report.feed ? kFeedHeight : 0.0;
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt(width) + "\" height=\"" +
           fmt(path_height + error_height + feed_height + 80) + "\" font-family=\"DejaVu Sans, sans-serif\" font-size=\"13\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    svg += "<text x=\"10\" y=\"20\" font-size=\"15\" font-weight=\"bold\">" + xml_escape(title) + "</text>\n";
    svg += "<text x=\"10\" y=\"38\">closure error " + fmt(report.closure_error) + " BLU, max contour error " +
           fmt(report.max_contour_error) + " BLU" +
           (report.max_axis_error ? ", max axis error " + fmt(*report.max_axis_error) + " BLU" : std::string()) +
           "; axes " + xml_escape(path.axes[0]) + (path.axis_count() > 1 ? " (right), " + xml_escape(path.axes[1]) + " (up)" : std::string(" (right)")) +
           "</text>\n";
    // Legend.
    svg += "<g transform=\"translate(10,56)\">"
           "<line x1=\"0\" y1=\"0\" x2=\"24\" y2=\"0\" stroke=\"#1f5fbf\" stroke-width=\"2\"/><text x=\"30\" y=\"4\">exact curve</text>"
           "<line x1=\"130\" y1=\"0\" x2=\"154\" y2=\"0\" stroke=\"#d62728\" stroke-width=\"1\"/><text x=\"160\" y=\"4\">stepped path</text>"
           "<line x1=\"270\" y1=\"0\" x2=\"294\" y2=\"0\" stroke=\"#888\" stroke-dasharray=\"4 3\"/><text x=\"300\" y=\"4\">control polygon</text>"
           "<line x1=\"420\" y1=\"0\" x2=\"444\" y2=\"0\" stroke=\"#ff9f1c\" stroke-width=\"2\" stroke-dasharray=\"6 3\"/><text x=\"450\" y=\"4\">rapid / pen-up</text>"
           "</g>\n";

    return svg;
}

// Control polygons (grey, dashed), then the exact curves (blue; rapid moves orange, dashed).
std::string curve_layers(const Path& path, const Projector& proj) {
    std::string svg;
    for (const auto& segment : path.segments) {
        std::string polygon;
        for (const auto& v : to_dpoints(segment)) polygon += fmt(proj.x(v)) + "," + fmt(proj.y(v)) + " ";
        svg += "<polyline points=\"" + polygon + "\" stroke=\"#888\" stroke-width=\"" + px(0.8) + "\" stroke-dasharray=\"" + px(4) + " " + px(3) + "\" vector-effect=\"non-scaling-stroke\"/>\n";
    }
    for (const auto& segment : path.segments) {
        const CurveDistance curve(segment, 0.05);
        std::string line;
        for (const auto& v : curve.polyline()) line += fmt(proj.x(v)) + "," + fmt(proj.y(v)) + " ";
        svg += std::string("<polyline points=\"") + line + "\" stroke=\"" + (segment.rapid ? "#ff9f1c" : "#1f5fbf") +
               "\" stroke-width=\"" + px(2) + "\"" + (segment.rapid ? " stroke-dasharray=\"" + px(6) + " " + px(3) + "\"" : "") +
               " vector-effect=\"non-scaling-stroke\"/>\n";
    }
    return svg;
}

// Stepped path: lattice points after every step; runs of equal steps collapse to one vertex.
// Beyond kMaxVertices the path is thinned to every k-th vertex (and `thinned_note` says so), so
// that a browser can still open the file. The vertices are walked twice (count, then draw)
// rather than stored: a long run has one per step record.
template <class Visit>
void for_each_stepped_vertex(const Path& path, const StepFile& steps, Visit&& visit) {
    std::vector<double> position(steps.start.begin(), steps.start.end());
    visit(position);
    StepVector previous{};
    bool have_previous = false;
    for (const StepRecord& record : steps.steps) {
        if (have_previous && record.step != previous) visit(position);
        for (int a = 0; a < path.axis_count(); ++a) position[a] += record.step[a];
        previous = record.step;
        have_previous = true;
    }
    visit(position);
}

std::string stepped_path_layer(const Path& path, const StepFile& steps, const Projector& proj,
                               std::string& thinned_note) {
    constexpr std::size_t kMaxVertices = 400000;
    std::size_t count = 0;
    for_each_stepped_vertex(path, steps, [&count](const std::vector<double>&) { ++count; });
    const std::size_t stride = (count + kMaxVertices - 1) / kMaxVertices;
    std::string line;
    std::size_t index = 0;
    for_each_stepped_vertex(path, steps, [&](const std::vector<double>& vertex) {
        if (index % stride == 0) line += fmt(proj.x(vertex)) + "," + fmt(proj.y(vertex)) + " ";
        if (++index == count) line += fmt(proj.x(vertex)) + "," + fmt(proj.y(vertex));  // the last vertex, always
    });
    std::string svg = "<polyline points=\"" + line + "\" stroke=\"#d62728\" stroke-width=\"" + px(1) +
                      "\" stroke-linejoin=\"miter\" vector-effect=\"non-scaling-stroke\"/>\n";
    if (stride > 1) thinned_note = "stepped path thinned to every " + std::to_string(stride) + "th of " + std::to_string(count) + " vertices";
    return svg;
}

// The lower panel: contour error along the path (one sample per step), and the lattice limit.
std::string contour_error_panel(const Path& path, const Report& report) {
    const double width = kWidth, path_height = kPathHeight, error_height = kErrorHeight;
    std::string svg;
    const double top = 70 + path_height + 20;
    const double plot_left = 70, plot_width = width - 90;
    const double bound = 0.5 * std::sqrt(static_cast<double>(path.axis_count()));
    const double ymax = std::max({report.max_contour_error, bound}) * 1.1;
    svg += "<g transform=\"translate(0," + fmt(top) + ")\">\n";
    svg += "<text x=\"10\" y=\"0\">contour error (BLU) along the path, one sample per stepping iteration</text>\n";
    svg += "<rect x=\"" + fmt(plot_left) + "\" y=\"10\" width=\"" + fmt(plot_width) + "\" height=\"" + fmt(error_height - 40) +
           "\" fill=\"none\" stroke=\"#444\"/>\n";
    const double h = error_height - 40;
    auto ypix = [&](double e) { return 10 + h - h * e / ymax; };
    svg += "<line x1=\"" + fmt(plot_left) + "\" x2=\"" + fmt(plot_left + plot_width) + "\" y1=\"" + fmt(ypix(bound)) + "\" y2=\"" +
           fmt(ypix(bound)) + "\" stroke=\"#2ca02c\" stroke-dasharray=\"5 3\"/>\n";
    svg += "<text x=\"" + fmt(plot_left + plot_width - 250) + "\" y=\"" + fmt(ypix(bound) - 4) +
           "\" fill=\"#2ca02c\">lattice limit 0.5&#8730;" + std::to_string(path.axis_count()) + " = " + fmt(bound) + "</text>\n";
    svg += "<text x=\"" + fmt(plot_left - 6) + "\" y=\"" + fmt(ypix(0) + 4) + "\" text-anchor=\"end\">0</text>\n";
    svg += "<text x=\"" + fmt(plot_left - 6) + "\" y=\"" + fmt(ypix(ymax / 1.1) + 4) + "\" text-anchor=\"end\">" + fmt(ymax / 1.1) + "</text>\n";
    const std::size_t n = report.contour_trace.size();
    if (n > 0) {
        // At most ~4000 columns; each column shows the largest error it covers.
        const std::size_t columns = std::min<std::size_t>(n, 4000);
        std::string line;
        for (std::size_t c = 0; c < columns; ++c) {
            const std::size_t begin = c * n / columns, end = std::max(begin + 1, (c + 1) * n / columns);
            float worst = 0;
            for (std::size_t i = begin; i < end; ++i) worst = std::max(worst, report.contour_trace[i]);
            line += fmt(plot_left + plot_width * (static_cast<double>(c) + 0.5) / static_cast<double>(columns)) + "," +
                    fmt(ypix(worst)) + " ";
        }
        svg += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"#d62728\" stroke-width=\"1\"/>\n";
    }
    svg += "<text x=\"" + fmt(plot_left) + "\" y=\"" + fmt(h + 28) + "\">step 0</text>\n";
    svg += "<text x=\"" + fmt(plot_left + plot_width) + "\" y=\"" + fmt(h + 28) + "\" text-anchor=\"end\">step " + std::to_string(n) + "</text>\n";
    svg += "</g>\n";
    return svg;
}

// The third panel of a feed run: the speed along the path, measured over each window of arc
// length (red dots), against the planned profile (blue line) and the planned window means
// (blue circles), over arc length.
std::string feed_panel(const FeedReport& feed) {
    std::string svg;
    const double top = 70 + kPathHeight + 20 + kErrorHeight;
    const double plot_left = 70, plot_width = kWidth - 90, h = kFeedHeight - 50;
    const double length = feed.profile_s.empty() ? 0.0 : feed.profile_s.back();
    double vmax = 0;
    for (double v : feed.profile_speed) vmax = std::max(vmax, v);
    for (double v : feed.window_speed) vmax = std::max(vmax, v);
    vmax = vmax > 0 ? vmax * 1.1 : 1.0;
    auto xpix = [&](double s) { return plot_left + (length > 0 ? plot_width * s / length : 0.0); };
    auto ypix = [&](double v) { return 20 + h - h * v / vmax; };
    svg += "<g transform=\"translate(0," + fmt(top) + ")\">\n";
    svg += "<text x=\"10\" y=\"0\">speed along the path (BLU/s) over arc length: measured per " + fmt(feed.window_length) +
           " BLU window (red), planned profile (blue)";
    if (feed.window_max_deviation) {
        svg += "; cruise windows " + std::to_string(feed.windows) + ", max deviation " + fmt(100 * *feed.window_max_deviation) +
               " %, rms " + fmt(100 * *feed.window_rms_deviation) + " %";
    }
    svg += "</text>\n";
    svg += "<rect x=\"" + fmt(plot_left) + "\" y=\"20\" width=\"" + fmt(plot_width) + "\" height=\"" + fmt(h) +
           "\" fill=\"none\" stroke=\"#444\"/>\n";
    svg += "<text x=\"" + fmt(plot_left - 6) + "\" y=\"" + fmt(ypix(0) + 4) + "\" text-anchor=\"end\">0</text>\n";
    svg += "<text x=\"" + fmt(plot_left - 6) + "\" y=\"" + fmt(ypix(vmax / 1.1) + 4) + "\" text-anchor=\"end\">" +
           fmt(vmax / 1.1) + "</text>\n";
    std::string line;
    for (std::size_t k = 0; k < feed.profile_s.size(); ++k) {
        line += fmt(xpix(feed.profile_s[k])) + "," + fmt(ypix(feed.profile_speed[k])) + " ";
    }
    svg += "<polyline points=\"" + line + "\" fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"1.5\"/>\n";
    // At most ~4000 marks: windows beyond that are shown every k-th.
    const std::size_t n = feed.window_centre.size();
    const std::size_t stride = std::max<std::size_t>(1, (n + 3999) / 4000);
    for (std::size_t w = 0; w < n; w += stride) {
        svg += "<circle cx=\"" + fmt(xpix(feed.window_centre[w])) + "\" cy=\"" + fmt(ypix(feed.window_planned[w])) +
               "\" r=\"2.5\" fill=\"none\" stroke=\"#1f5fbf\"/>";
        svg += "<circle cx=\"" + fmt(xpix(feed.window_centre[w])) + "\" cy=\"" + fmt(ypix(feed.window_speed[w])) +
               "\" r=\"1.5\" fill=\"#d62728\"/>\n";
    }
    svg += "<text x=\"" + fmt(plot_left) + "\" y=\"" + fmt(h + 38) + "\">0 BLU</text>\n";
    svg += "<text x=\"" + fmt(plot_left + plot_width) + "\" y=\"" + fmt(h + 38) + "\" text-anchor=\"end\">" + fmt(length) +
           " BLU of arc length</text>\n";
    svg += "</g>\n";
    return svg;
}

}  // namespace

std::string render_plot_svg(const Path& path, const StepFile& steps, const Report& report, const std::string& title) {
    const Projector proj{path.axis_count() > 1 ? 1 : -1};
    const Box box = path_box(path, proj);
    std::string svg = plot_header(path, report, title);
    // Path panel: user units are BLU; non-scaling strokes keep lines thin at any zoom.
    svg += "<svg x=\"0\" y=\"70\" width=\"" + fmt(kWidth) + "\" height=\"" + fmt(kPathHeight) + "\" viewBox=\"" +
           fmt(box.x0) + " " + fmt(box.y0) + " " + fmt(box.x1 - box.x0) + " " + fmt(box.y1 - box.y0) +
           "\" preserveAspectRatio=\"xMidYMid meet\">\n";
    svg += "<g fill=\"none\" vector-effect=\"non-scaling-stroke\">\n";
    svg += curve_layers(path, proj);
    std::string thinned_note;
    svg += stepped_path_layer(path, steps, proj, thinned_note);
    svg += "</g>\n</svg>\n";
    if (!thinned_note.empty()) svg += "<text x=\"10\" y=\"" + fmt(70 + kPathHeight) + "\" fill=\"#d62728\">" + thinned_note + "</text>\n";
    svg += contour_error_panel(path, report);
    if (report.feed) svg += feed_panel(*report.feed);
    svg += "</svg>\n";
    return svg;
}

}  // namespace decas
