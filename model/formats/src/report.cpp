// report.cpp -- the decas-report/1 JSON writer (report.hpp).
#include "decas/formats/report.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace decas {
namespace {

// The `link` object both reports carry: what went over the host link.
nlohmann::ordered_json link_json(const CardReport& c) {
    return {{"frames", c.frames},           {"bytes", c.bytes},   {"crc_errors", c.crc_errors},
            {"retries", c.retries},         {"refused_pushes", c.refused_pushes},
            {"corrupted_frames", c.corrupted_frames}, {"pushes", c.pushes}, {"push_bytes", c.push_bytes}};
}

// The `override` object both reports carry: the feed override's settings and E at the end.
nlohmann::ordered_json override_json(const CardReport& c) {
    return {{"percent", c.override_percent},
            {"full", c.override_full},
            {"ramp_clocks", c.override_ramp},
            {"final_effective", c.final_override}};
}

}  // namespace

std::string stream_report_to_json(const StreamReport& r) {
    using nlohmann::ordered_json;
    ordered_json j;
    j["format"] = "decas-stream-report/1";
    j["command"] = "stream";
    j["input"] = r.input;
    j["device"] = r.device;
    j["card"] = {{"degree", r.degree},           {"axes", r.axes},
                 {"m_max", r.m_max},             {"frac_bits", r.frac_bits},
                 {"queue_entries", r.queue_entries}, {"timing_bits", r.timing_bits},
                 {"max_payload", r.max_payload}};
    j["clock_hz"] = r.clock_hz;
    j["feed"] = r.feed;
    j["accel"] = r.accel;
    j["segments"] = r.segments_read;
    j["pieces"] = r.pieces;
    j["entries"] = r.entries;
    const CardReport& c = r.card;
    j["link"] = link_json(c);
    j["link"]["polls"] = r.polls;
    j["underruns"] = c.underruns;
    j["override"] = override_json(c);
    j["start"] = r.start;
    j["final_positions"] = c.final_positions;
    j["final_state"] = r.final_state;
    j["estopped"] = c.estopped;
    return j.dump(2) + "\n";
}

std::string report_to_json(const Report& report) {
    using nlohmann::ordered_json;
    ordered_json j;
    j["format"] = "decas-report/1";
    j["command"] = report.command;
    j["mode"] = report.mode.empty() ? ordered_json(nullptr) : ordered_json(report.mode);
    if (!report.backend.empty()) j["backend"] = report.backend;
    j["interpolator"] = report.interpolator;
    if (report.chord_tolerance) j["chord_tolerance"] = *report.chord_tolerance;
    if (report.chords) j["chords"] = *report.chords;
    j["axes"] = report.axis_names;
    j["segments"] = report.per_segment.size();
    j["iterations"] = report.iterations;
    j["steps"] = report.steps;
    j["closure_error"] = report.closure_error;
    j["max_contour_error"] = report.max_contour_error;
    j["max_axis_error"] = report.max_axis_error ? ordered_json(*report.max_axis_error) : ordered_json(nullptr);
    j["lattice_bound"] = {{"axis", 0.5}, {"euclidean", 0.5 * std::sqrt(static_cast<double>(report.axes))}};
    if (report.subdivision) {
        const SubdivisionReport& s = *report.subdivision;
        j["subdivision"] = {{"m_max", s.m_max},
                            {"segments_read", s.segments_read},
                            {"split_segments", s.split_segments},
                            {"pieces", report.per_segment.size()},
                            {"rounding_bound", s.rounding_bound}};
    }
    if (report.clock_hz) j["clock_hz"] = *report.clock_hz;
    if (report.time_s) j["time_s"] = *report.time_s;
    if (report.feed) {
        const FeedReport& f = *report.feed;
        auto maybe = [](const std::optional<double>& v) { return v ? ordered_json(*v) : ordered_json(nullptr); };
        j["feed"] = f.feed;
        j["accel"] = f.accel;
        j["ideal_time_s"] = f.ideal_time_s;
        j["datapath"] = f.datapath;
        j["clocks_per_iteration"] = f.clocks_per_iteration;
        j["feed_window_length"] = f.window_length;
        j["feed_windows"] = f.windows;
        j["feed_windows_total"] = f.windows_total;
        j["feed_window_max_deviation"] = maybe(f.window_max_deviation);
        j["feed_window_rms_deviation"] = maybe(f.window_rms_deviation);
        j["max_path_accel"] = maybe(f.max_path_accel);
        ordered_json caps = ordered_json::array();
        for (const FeedCapReport& c : f.caps) {
            caps.push_back({{"segment", c.segment}, {"requested", c.requested}, {"capped", c.capped}});
        }
        j["feed_caps"] = caps;
    }
    if (report.card) {
        const CardReport& c = *report.card;
        j["link"] = link_json(c);
        j["underruns"] = c.underruns;
        j["override"] = override_json(c);
        j["final_positions"] = c.final_positions;
        j["card_clocks"] = c.clocks;
        j["estopped"] = c.estopped;
    }
    ordered_json segments = ordered_json::array();
    for (std::size_t i = 0; i < report.per_segment.size(); ++i) {
        const SegmentReport& s = report.per_segment[i];
        ordered_json item;
        item["segment"] = i;
        item["degree"] = s.degree;
        item["m"] = s.m ? ordered_json(*s.m) : ordered_json(nullptr);
        item["iterations"] = s.iterations ? ordered_json(*s.iterations) : ordered_json(nullptr);
        item["steps"] = s.steps;
        item["closure"] = s.closure;
        item["contour_error"] = s.contour_error;
        item["axis_error"] = s.axis_error ? ordered_json(*s.axis_error) : ordered_json(nullptr);
        item["rapid"] = s.rapid;
        item["approximation_error"] = s.approximation_error ? ordered_json(*s.approximation_error) : ordered_json(nullptr);
        if (!s.source.empty()) item["source"] = s.source;
        if (!s.machine.empty()) item["machine"] = s.machine;
        if (s.piece_of) item["piece_of"] = *s.piece_of;
        segments.push_back(item);
    }
    j["per_segment"] = segments;
    return j.dump(2) + "\n";
}

}  // namespace decas
