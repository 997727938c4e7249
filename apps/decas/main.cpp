// decas -- command line front end: run a toolpath through the cascade, check a step file.
//
// Exit status (docs/errors.md): 0 success, 2 bad input or usage, 1 an output could not be
// written or an internal failure.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <filesystem>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "decas/analysis/analyse.hpp"
#include "decas/analysis/feed_measure.hpp"
#include "decas/analysis/plot.hpp"
#include "decas/baseline/chords.hpp"
#include "decas/formats/io.hpp"
#include "decas/formats/number_format.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/formats/report.hpp"
#include "decas/formats/steps.hpp"
#include "decas/governor/governor.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/run.hpp"
#include "exit_status.hpp"
#include "toolpath_input.hpp"
#ifdef DECAS_HAVE_VERILATOR_BACKEND
#include "decas/sim/verilator_backend.hpp"
#endif

namespace {

using decas::app::kExitInput;
using decas::app::kExitOk;

// The default of --max-steps: the step records a run may make (step_record_bound). Each costs
// about 28 bytes while the command runs (24 in the run, 4 for its contour error); 2^26 records
// (four full-range lines) measured 1.84 GB peak (docs/performance.md, "Memory").
constexpr std::uint64_t kDefaultMaxStepRecords = std::uint64_t{1} << 26;

struct OutputName {
    std::string value;
    bool given = false;  // an empty name given on purpose is an error, not the default
};

// --interpolator and --chord-tolerance (the chord baseline, decas/baseline/chords.hpp).
struct InterpolatorArgs {
    std::string name = "decas";
    std::optional<double> chord_tolerance;
    std::vector<std::string> cascade_options_given;  // --mode, --m, --backend if given
};

// --feed, --accel, --clock-hz, --rapid-feed, --junction-deviation, --normal-accel: a governed
// run (docs/feed.md). Empty when not given.
struct FeedArgs {
    std::optional<double> feed, accel, clock_hz, rapid_feed, junction_deviation, normal_accel;
    bool any() const { return feed || accel || clock_hz || rapid_feed || junction_deviation || normal_accel; }
    // The first feed option given, for messages.
    std::string first_given() const {
        return feed ? "--feed" : accel ? "--accel" : clock_hz ? "--clock-hz" : rapid_feed ? "--rapid-feed"
             : junction_deviation ? "--junction-deviation" : "--normal-accel";
    }
};

constexpr double kDefaultClockHz = 48e6;

struct RunArgs {
    std::string input;
    InterpolatorArgs interpolator;
    FeedArgs feed;
    std::string mode = "exact";
    int m = 0;
    std::string backend = "model";
    OutputName steps, report, plot;
    std::uint64_t max_steps = kDefaultMaxStepRecords;
    bool quiet = false;
    decas::app::ImportOptions import;
};

struct CheckArgs {
    std::string input;
    std::string steps;
    OutputName report;
    decas::app::ImportOptions import;
};

std::string output_name(const OutputName& name, const std::string& input, const std::string& suffix) {
    if (name.given) return name.value;
    return std::filesystem::path(input).stem().string() + suffix;
}

// The three files of a run: --steps, --report, --plot or their defaults from the input's stem.
struct RunOutputNames {
    std::string steps, report, plot;
};

// Names the run's outputs and adds them to `outputs` (a bad name fails here, before any work).
RunOutputNames add_run_outputs(const RunArgs& args, decas::OutputSet& outputs) {
    RunOutputNames names{output_name(args.steps, args.input, ".steps.txt"),
                         output_name(args.report, args.input, ".report.json"),
                         output_name(args.plot, args.input, ".plot.svg")};
    outputs.add("--steps", names.steps);
    outputs.add("--report", names.report);
    outputs.add("--plot", names.plot);
    return names;
}

// The summary goes to stdout unless an output already does ("-"), then to stderr.
void print_summary(std::FILE* out, const decas::Report& report, const std::string& steps_file) {
    std::int64_t total_steps = 0;
    for (auto s : report.steps) total_steps += s;
    // The chord baseline has no cascade mode: its interpolator is named instead.
    const std::string how = report.mode.empty() ? report.interpolator : report.mode + " mode";
    std::fprintf(out, "%s: %zu segments, %llu iterations, %lld steps (%s, %s backend)\n",
                 report.command.c_str(), report.per_segment.size(),
                 static_cast<unsigned long long>(report.iterations),
                 static_cast<long long>(total_steps), how.c_str(),
                 report.backend.empty() ? "-" : report.backend.c_str());
    std::fprintf(out, "closure error %.3f BLU, max contour error %.3f BLU", report.closure_error,
                 report.max_contour_error);
    if (report.max_axis_error) std::fprintf(out, ", max axis error %.3f BLU", *report.max_axis_error);
    std::fprintf(out, "\n");
    if (!steps_file.empty()) std::fprintf(out, "steps: %s\n", steps_file.c_str());
}

decas::OutputWriter text_writer(const std::string& text) {
    return [&text](decas::OutputStream& out) { out.write(text); };
}

// Plans the run and refuses one whose step records could exceed `max_steps` before any of it
// is held in memory. Returns the m of every segment and sets options.reserve_steps.
std::vector<int> plan_within_limit(const decas::Path& path, decas::RunOptions& options, std::uint64_t max_steps) {
    std::vector<int> ms = decas::plan_path(path, options.mode, options.m);
    const std::uint64_t bound = decas::step_record_bound(path, options.mode, decas::segment_timings(path, ms));
    if (bound > max_steps) {
        throw decas::InputError("the run may make up to " + std::to_string(bound) + " step records, more than --max-steps " +
                                std::to_string(max_steps) + " (each takes about 28 bytes of memory or more; "
                                "raise --max-steps if the memory is there)");
    }
    options.reserve_steps = static_cast<std::size_t>(bound);
    return ms;
}

int do_run_chords(const RunArgs& args);
int do_run_feed(const RunArgs& args);

// --backend: model, or verilator when this decas has the verilator backend. Throws InputError.
void check_backend(const std::string& backend) {
    if (backend != "model" && backend != "verilator") {
        throw decas::InputError("--backend: unknown backend " + decas::quoted_excerpt(backend) + " (expected model or verilator)");
    }
#ifndef DECAS_HAVE_VERILATOR_BACKEND
    if (backend == "verilator") {
        throw decas::InputError("--backend verilator: this decas was built without Verilator "
                                "(configure with verilator installed and DECAS_WITH_VERILATOR=ON)");
    }
#endif
}

#ifdef DECAS_HAVE_VERILATOR_BACKEND
// Cuts the segments whose m no verilated core takes into exact pieces that one does
// (docs/algorithm.md 4.8). `m_max_to_fit`: the backend's answer, 0 when the path runs as it is.
template <class Query>
void fit_to_backend(decas::app::LoadedToolpath& loaded, const std::string& input, Query m_max_to_fit) {
    int m_max = 0;
    try {
        m_max = m_max_to_fit();
    } catch (const decas::InputError& error) {
        throw decas::InputError(input + ": " + error.what());
    }
    if (m_max > 0) decas::app::fit_to_m_max(loaded, m_max, input);
}
#endif

int do_run(const RunArgs& args) {
    if (args.feed.any()) return do_run_feed(args);
    if (args.interpolator.name == "chords" || args.interpolator.chord_tolerance) return do_run_chords(args);
    check_backend(args.backend);
    // The outputs first: a bad name fails before any work, a missing folder too.
    decas::OutputSet outputs({args.input});
    const RunOutputNames names = add_run_outputs(args, outputs);

    decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, args.import);
    decas::RunOptions options;
    options.mode = decas::parse_mode(args.mode.c_str());
    options.m = args.m;
    options.progress = decas::app::terminal_progress("decas: running " + args.backend + ", iterations");

#ifdef DECAS_HAVE_VERILATOR_BACKEND
    if (args.backend == "verilator") {
        fit_to_backend(loaded, args.input, [&] { return decas::verilator_backend::m_max_to_fit(loaded.path, options); });
    }
#endif
    decas::RunResult run;
    try {  // the kernel names the segment, this names the file
        const std::vector<int> ms = plan_within_limit(loaded.path, options, args.max_steps);
        if (args.backend == "model") {
            run = decas::run_planned(loaded.path, ms, options);
        } else {
#ifdef DECAS_HAVE_VERILATOR_BACKEND
            run = decas::verilator_backend::run_planned(loaded.path, ms, options);
#endif
        }
    } catch (const decas::InputError& error) {
        throw decas::InputError(args.input + ": " + error.what());
    }

    // The steps move from the run to the step file (the run keeps its timings for the analysis).
    const decas::StepFile step_file = decas::make_step_file(loaded.path, std::move(run));
    decas::AnalysisOptions analysis_options;
    analysis_options.run = &run;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report = decas::analyse(loaded.path, step_file, analysis_options);
    report.subdivision = loaded.subdivision;
    report.command = "run";
    report.backend = args.backend;

    // Everything is computed before anything is written; the step file is formatted straight
    // into its temporary, and all outputs are put in place together.
    const std::string report_text = decas::report_to_json(report);
    const std::string plot_text = decas::render_plot_svg(
        loaded.path, step_file, report,
        std::filesystem::path(args.input).filename().string() + " (" + report.mode + " mode)");
    const decas::OutputWriter steps_writer = [&step_file](decas::OutputStream& out) {
        decas::write_step_file(step_file, [&out](std::string_view piece) { out.write(piece); });
    };
    outputs.commit({steps_writer, text_writer(report_text), text_writer(plot_text)});
    if (!args.quiet) {
        std::FILE* out = outputs.uses_stdout() ? stderr : stdout;
        print_summary(out, report, names.steps);
        std::fprintf(out, "report: %s\nplot: %s\n", names.report.c_str(), names.plot.c_str());
    }
    return kExitOk;
}

// A feed option's value: a finite number > 0. Throws InputError naming the option.
double checked_feed_value(const char* option, double value, const char* unit) {
    if (!std::isfinite(value) || value <= 0) {
        throw decas::InputError(std::string(option) + " " + decas::format_number(value, 6) + ": must be a number > 0 (" +
                                unit + ")");
    }
    return value;
}

// What the governor is asked for: the options, or F from the path's own feeds (G-code F words)
// when --feed is not given. Throws InputError.
decas::governor::FeedRequest feed_request(const FeedArgs& feed, const decas::Path& path, const std::string& input) {
    decas::governor::FeedRequest request;
    request.clock_hz = feed.clock_hz.value_or(kDefaultClockHz);
    request.accel = *feed.accel;
    if (feed.feed) {
        request.feed = *feed.feed;
    } else {
        // The largest programmed feed: every segment with its own feed keeps it (the planner
        // lowers F to a segment's feed), segments without one run at it.
        std::optional<std::size_t> fastest;
        for (std::size_t i = 0; i < path.segments.size(); ++i) {
            const auto& f = path.segments[i].feed;
            if (f && (!fastest || *f > *path.segments[*fastest].feed)) fastest = i;
        }
        if (!fastest) {
            throw decas::InputError(input + ": a feed run (" + feed.first_given() +
                                    ") needs --feed F (BLU/s): the path has no feed of its own (no G-code F word, no "
                                    "segment \"feed\")");
        }
        request.feed = *path.segments[*fastest].feed;
        if (request.feed > request.clock_hz) {
            throw decas::InputError(input + ": segment " + std::to_string(*fastest) + ": its feed " +
                                    decas::format_number(request.feed, 6) + " BLU/s is more than one BLU per clock at " +
                                    decas::format_number(request.clock_hz, 9) + " Hz (--clock-hz)");
        }
    }
    request.rapid_feed = feed.rapid_feed;  // default: F, the largest feed
    if (feed.junction_deviation) request.junction_deviation = *feed.junction_deviation;
    request.normal_accel = feed.normal_accel;
    return request;
}

// Refuses, before any work, the feed options that cannot run. Throws InputError.
void check_feed_args(const RunArgs& args) {
    const FeedArgs& feed = args.feed;
    if (args.interpolator.name == "chords" || args.interpolator.chord_tolerance) {
        throw decas::InputError(feed.first_given() + " applies only to --interpolator decas (the chord baseline has no feed governor)");
    }
    if (args.mode != "exact") {
        throw decas::InputError(feed.first_given() + " needs --mode exact: the governor measures every iteration by exact "
                                "mode's first differences");
    }
    check_backend(args.backend);
    if (feed.feed) checked_feed_value("--feed", *feed.feed, "BLU/s");
    if (feed.accel) checked_feed_value("--accel", *feed.accel, "BLU/s^2");
    if (feed.clock_hz) checked_feed_value("--clock-hz", *feed.clock_hz, "Hz");
    if (feed.rapid_feed) checked_feed_value("--rapid-feed", *feed.rapid_feed, "BLU/s");
    if (feed.normal_accel) checked_feed_value("--normal-accel", *feed.normal_accel, "BLU/s^2");
    if (feed.junction_deviation && !(*feed.junction_deviation >= 0 && std::isfinite(*feed.junction_deviation))) {
        throw decas::InputError("--junction-deviation " + decas::format_number(*feed.junction_deviation, 6) +
                                ": must be a finite number >= 0 (BLU; 0 stops at every corner)");
    }
    if (!feed.accel) {
        throw decas::InputError(feed.first_given() + (feed.feed ? " needs --accel A" : " needs --feed F and --accel A") +
                                " (the path acceleration limit, BLU/s^2; G-code with F words needs only --accel)");
    }
    const double clock = feed.clock_hz.value_or(kDefaultClockHz);
    for (const auto& [option, value] : {std::pair{"--feed", feed.feed}, std::pair{"--rapid-feed", feed.rapid_feed}}) {
        if (value && *value > clock) {
            throw decas::InputError(std::string(option) + " " + decas::format_number(*value, 6) +
                                    ": more than one BLU per clock (at most " + decas::format_number(clock, 9) +
                                    " BLU/s at --clock-hz " + decas::format_number(clock, 9) + ")");
        }
    }
}

// `run --feed F --accel A`: the governed model run (tick = clock), measured along the curve.
int do_run_feed(const RunArgs& args) {
    check_feed_args(args);
    decas::OutputSet outputs({args.input});
    const RunOutputNames names = add_run_outputs(args, outputs);

    decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, args.import);
    const decas::governor::FeedRequest request = feed_request(args.feed, loaded.path, args.input);
#ifdef DECAS_HAVE_VERILATOR_BACKEND
    if (args.backend == "verilator" && args.m == 0) {
        fit_to_backend(loaded, args.input, [&] { return decas::verilator_backend::governed_m_max_to_fit(loaded.path); });
    }
#endif
    decas::RunOptions options;
    options.mode = decas::Mode::Exact;
    options.m = args.m;

    decas::governor::GovernorPlan plan;
    decas::governor::GovernedRun governed;
    try {  // the planner and the governor name the option or the segment, this names the file
        const std::vector<int> ms = plan_within_limit(loaded.path, options, args.max_steps);
        std::uint64_t iterations = 0;
        for (const decas::SegmentTiming& t : decas::segment_timings(loaded.path, ms)) iterations += t.iterations;
        if (iterations > args.max_steps) {  // the measurement keeps one clock per iteration
            throw decas::InputError("a feed run keeps the clock of every iteration (8 bytes each) to measure the feed: " +
                                    std::to_string(iterations) + " iterations, more than --max-steps " +
                                    std::to_string(args.max_steps));
        }
        decas::governor::GovernorConfig config;
        config.axes = loaded.path.axis_count();
        plan = decas::governor::plan_governor(loaded.path, ms, config, request);
        decas::governor::GovernedRunOptions run_options;
        run_options.trace_iterations = true;
#ifdef DECAS_HAVE_VERILATOR_BACKEND
        if (args.backend == "verilator") {
            governed = decas::verilator_backend::run_governed(loaded.path, ms, plan, run_options);
        } else
#endif
        {
            governed = decas::governor::run_governed(loaded.path, ms, plan, run_options);
        }
    } catch (const decas::InputError& error) {
        throw decas::InputError(args.input + ": " + error.what());
    }

    decas::StepFile step_file = decas::make_step_file(loaded.path, std::move(governed.run));
    step_file.clock_hz = request.clock_hz;
    decas::AnalysisOptions analysis_options;
    analysis_options.run = &governed.run;
    analysis_options.iteration_clocks = &governed.iteration_clocks;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report = decas::analyse(loaded.path, step_file, analysis_options);
    report.subdivision = loaded.subdivision;
    report.command = "run";
    report.backend = args.backend;
    decas::FeedReport feed = decas::measure_feed(plan.plan, governed.run.segments, governed.iteration_clocks, request.clock_hz);
    feed.feed = request.feed;
    feed.accel = request.accel;
    for (const decas::governor::FeedCap& cap : plan.caps) feed.caps.push_back({cap.segment, cap.requested, cap.capped});
    report.feed = std::move(feed);

    const std::string report_text = decas::report_to_json(report);
    const std::string plot_text = decas::render_plot_svg(
        loaded.path, step_file, report,
        std::filesystem::path(args.input).filename().string() + " (exact mode, feed " + decas::format_number(request.feed, 6) +
            " BLU/s, accel " + decas::format_number(request.accel, 6) + " BLU/s^2)");
    const decas::OutputWriter steps_writer = [&step_file](decas::OutputStream& out) {
        decas::write_step_file(step_file, [&out](std::string_view piece) { out.write(piece); });
    };
    outputs.commit({steps_writer, text_writer(report_text), text_writer(plot_text)});
    if (!args.quiet) {
        std::FILE* out = outputs.uses_stdout() ? stderr : stdout;
        print_summary(out, report, names.steps);
        const decas::FeedReport& f = *report.feed;
        std::fprintf(out, "feed %s BLU/s, accel %s BLU/s^2, clock %s Hz: time %.6f s (planned %.6f s)",
                     decas::format_number(f.feed, 6).c_str(), decas::format_number(f.accel, 6).c_str(),
                     decas::format_number(request.clock_hz, 9).c_str(), report.time_s.value_or(0.0), f.ideal_time_s);
        if (f.window_max_deviation) {
            std::fprintf(out, ", feed deviation max %.3f %%, rms %.3f %% over %llu windows", 100 * *f.window_max_deviation,
                         100 * *f.window_rms_deviation, static_cast<unsigned long long>(f.windows));
        }
        std::fprintf(out, "\n");
        if (!f.caps.empty()) std::fprintf(out, "feed capped on %zu segments (see the report's feed_caps)\n", f.caps.size());
        std::fprintf(out, "report: %s\nplot: %s\n", names.report.c_str(), names.plot.c_str());
    }
    return kExitOk;
}

// `run --interpolator chords`: the host's chords within the tolerance, stepped by a line
// interpolator, written and measured like the cascade's steps.
int do_run_chords(const RunArgs& args) {
    const InterpolatorArgs& interpolator = args.interpolator;
    if (interpolator.name != "chords") {
        throw decas::InputError("--chord-tolerance applies only to --interpolator chords");
    }
    if (!interpolator.cascade_options_given.empty()) {
        throw decas::InputError(interpolator.cascade_options_given.front() +
                                " applies only to --interpolator decas (the chord baseline has no cascade "
                                "mode, no m and runs only on the model)");
    }
    const double tolerance = interpolator.chord_tolerance.value_or(decas::kDefaultChordTolerance);
    if (!std::isfinite(tolerance) || tolerance <= 0) {
        throw decas::InputError("--chord-tolerance " + decas::format_number(tolerance, 6) + ": must be a number > 0 (BLU)");
    }
    if (tolerance < decas::kMinChordTolerance) {
        throw decas::InputError("--chord-tolerance " + decas::format_number(tolerance, 6) + ": finer than the finest taken, " +
                                decas::format_number(decas::kMinChordTolerance, 6) + " BLU");
    }
    decas::OutputSet outputs({args.input});
    const RunOutputNames names = add_run_outputs(args, outputs);

    const decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, args.import);
    std::vector<decas::ChordLine> lines = decas::path_chord_lines(loaded.path, tolerance);
    const std::uint64_t records = decas::chord_step_records(loaded.path, lines);
    if (records > args.max_steps) {
        throw decas::InputError(args.input + ": the chords make " + std::to_string(records) +
                                " step records, more than --max-steps " + std::to_string(args.max_steps) +
                                " (raise --max-steps if the memory is there)");
    }
    decas::ChordRun run = decas::step_chord_lines(loaded.path, std::move(lines), tolerance, records);

    decas::StepFile step_file;
    step_file.axes = loaded.path.axis_count();
    step_file.start = loaded.path.start();
    step_file.chords = decas::ChordHeader{tolerance, run.lines.size()};
    step_file.steps = std::move(run.steps);
    decas::AnalysisOptions analysis_options;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report = decas::analyse(loaded.path, step_file, analysis_options);
    report.subdivision = loaded.subdivision;
    report.command = "run";
    report.backend = "model";

    const std::string report_text = decas::report_to_json(report);
    const std::string plot_text = decas::render_plot_svg(
        loaded.path, step_file, report,
        std::filesystem::path(args.input).filename().string() + " (chords, tolerance " +
            decas::format_number(tolerance, 6) + " BLU)");
    const decas::OutputWriter steps_writer = [&step_file](decas::OutputStream& out) {
        decas::write_step_file(step_file, [&out](std::string_view piece) { out.write(piece); });
    };
    outputs.commit({steps_writer, text_writer(report_text), text_writer(plot_text)});
    if (!args.quiet) {
        std::FILE* out = outputs.uses_stdout() ? stderr : stdout;
        std::fprintf(out, "chords: %llu lines within %s BLU\n", static_cast<unsigned long long>(run.lines.size()),
                     decas::format_number(tolerance, 6).c_str());
        print_summary(out, report, names.steps);
        std::fprintf(out, "report: %s\nplot: %s\n", names.report.c_str(), names.plot.c_str());
    }
    return kExitOk;
}

// The interpolator options of `run`; which cascade options were given is read after parsing.
void add_interpolator_options(CLI::App& run, InterpolatorArgs& args) {
    run.add_option("--interpolator", args.name, "decas (default: the cascade) or chords (the chord baseline)")
        ->check(CLI::IsMember({"decas", "chords"}));
    run.add_option_function<double>(
        "--chord-tolerance", [&args](double value) { args.chord_tolerance = value; },
        "chords only: largest distance of a chord from the curve, BLU (default 0.1)");
}

// The feed options of `run` (docs/feed.md): with any of them the run is governed.
void add_feed_options(CLI::App& run, FeedArgs& args) {
    run.add_option_function<double>("--feed", [&args](double v) { args.feed = v; },
                                    "feed along the path, BLU/s: a governed run (tick = clock); needs --accel");
    run.add_option_function<double>("--accel", [&args](double v) { args.accel = v; },
                                    "path acceleration limit, BLU/s^2 (with --feed, or alone when the G-code has F words)");
    run.add_option_function<double>("--clock-hz", [&args](double v) { args.clock_hz = v; },
                                    "clock of the core, Hz (default 48000000)");
    run.add_option_function<double>("--rapid-feed", [&args](double v) { args.rapid_feed = v; },
                                    "feed of rapid (G0, pen-up) segments, BLU/s (default: the feed)");
    run.add_option_function<double>("--junction-deviation", [&args](double v) { args.junction_deviation = v; },
                                    "junction deviation of the corner rule, BLU (default 1; 0 stops at every corner)");
    run.add_option_function<double>("--normal-accel", [&args](double v) { args.normal_accel = v; },
                                    "caps each segment at sqrt(A_n r), r its smallest radius of curvature, BLU/s^2 (default off)");
}

void note_cascade_options(const CLI::App& run, InterpolatorArgs& args) {
    for (const char* name : {"--mode", "--m", "--backend"}) {
        if (run.count(name) > 0) args.cascade_options_given.push_back(name);
    }
}

int do_check(const CheckArgs& args) {
    decas::OutputSet outputs({args.input, args.steps});
    if (args.report.given) outputs.add("--report", args.report.value);
    const decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, args.import);
    const decas::StepFile step_file =
        decas::parse_step_file(decas::read_text_file(args.steps), args.steps);
    decas::AnalysisOptions analysis_options;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report;
    try {
        report = decas::analyse(loaded.path, step_file, analysis_options);
        report.subdivision = loaded.subdivision;
    } catch (const decas::InputError& error) {
        throw decas::InputError(args.steps + ": does not fit " + args.input + ": " + error.what());
    }
    report.command = "check";
    const std::string report_text = decas::report_to_json(report);
    if (args.report.given) outputs.commit({text_writer(report_text)});
    print_summary(outputs.uses_stdout() ? stderr : stdout, report, "");
    return kExitOk;
}

// Records in `name` whether the option was given at all (an empty value is then an error).
CLI::Option* add_output_option(CLI::App& command, const std::string& flag, OutputName& name, const std::string& help) {
    return command.add_option_function<std::string>(
        flag,
        [&name](const std::string& value) {
            name.value = value;
            name.given = true;
        },
        help);
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"decas: cascaded de Casteljau DDA interpolation of Bezier toolpaths"};
    app.require_subcommand(1);
    decas::remove_temporaries_on_signal();
    int exit_status = kExitOk;

    RunArgs run_args;
    CLI::App* run = app.add_subcommand("run", "run a toolpath through the cascade and write steps, report and plot");
    run->add_option("path", run_args.input, "toolpath: decas-path/1 JSON, G-code, SVG")->required();
    run->add_option("--mode", run_args.mode, "exact (default), paper or rational")->check(CLI::IsMember({"exact", "paper", "rational"}));
    run->add_option("--m", run_args.m, "iterations per segment = 2^M (default: smallest valid per segment)")
        ->check(CLI::Range(1, 64));
    run->add_option("--backend", run_args.backend, "model (default) or verilator");
    add_output_option(*run, "--steps", run_args.steps, "step file to write (default: <stem>.steps.txt; - for stdout)");
    add_output_option(*run, "--report", run_args.report, "JSON report to write (default: <stem>.report.json; - for stdout)");
    add_output_option(*run, "--plot", run_args.plot, "SVG plot to write (default: <stem>.plot.svg; - for stdout)");
    run->add_option("--max-steps", run_args.max_steps,
                    "refuse a run that may make more step records than this (default " +
                        std::to_string(kDefaultMaxStepRecords) + ", about 1.9 GB of memory)")
        ->check(CLI::PositiveNumber);
    run->add_flag("--quiet", run_args.quiet, "print nothing on success");
    decas::app::add_import_options(*run, run_args.import);
    add_interpolator_options(*run, run_args.interpolator);
    add_feed_options(*run, run_args.feed);

    CheckArgs check_args;
    CLI::App* check = app.add_subcommand("check", "measure a step file made anywhere against its toolpath");
    check->add_option("path", check_args.input, "toolpath the steps should follow")->required();
    check->add_option("steps", check_args.steps, "decas-steps/1 file")->required()->check(CLI::ExistingFile);
    add_output_option(*check, "--report", check_args.report, "JSON report to write (- for stdout)");
    decas::app::add_import_options(*check, check_args.import);

    run->callback([&] {
        note_cascade_options(*run, run_args.interpolator);
        exit_status = decas::app::run_guarded([&] { return do_run(run_args); });
    });
    check->callback([&] { exit_status = decas::app::run_guarded([&] { return do_check(check_args); }); });
    decas::app::register_import_commands(app, exit_status);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int status = app.exit(error);
        return status == 0 ? kExitOk : kExitInput;
    }
    return exit_status;
}
