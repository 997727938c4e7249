// decas -- command line front end: run a toolpath through the cascade, check a step file.
//
// Exit status (docs/errors.md): 0 success, 2 bad input or usage, 1 an output could not be
// written or an internal failure.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <optional>
#include <filesystem>
#include <memory>
#include <iostream>
#include <string>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include "decas/analysis/analyse.hpp"
#include "decas/analysis/feed_measure.hpp"
#include "decas/analysis/plot.hpp"
#include "decas/baseline/chords.hpp"
#include "decas/formats/io.hpp"
#include "decas/formats/number_format.hpp"
#include "decas/formats/user_text.hpp"
#include "decas/formats/report.hpp"
#include "decas/formats/steps.hpp"
#include "decas/card/card.hpp"
#include "decas/governor/governor.hpp"
#include "decas/host/card_program.hpp"
#include "decas/host/card_session.hpp"
#include "decas/host/link_client.hpp"
#include "decas/host/pin_transport.hpp"
#include "decas/host/spidev_transport.hpp"
#include "decas/kernel/errors.hpp"
#include "decas/kernel/run.hpp"
#include "exit_status.hpp"
#include "toolpath_input.hpp"
#ifdef DECAS_HAVE_VERILATOR_BACKEND
#include "decas/sim/verilator_backend.hpp"
#endif
#ifdef DECAS_HAVE_SYSTEMC_BACKEND
#include "decas/sim/systemc_backend.hpp"
#endif

namespace {

using decas::app::kExitInput;
using decas::app::kExitOk;
using decas::app::kExitFailure;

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
constexpr int kSerialCoreMMax = 20;  // the M_MAX of `--datapath serial`'s core, unless a segment needs more

// --card and its options (docs/card.md, "decas run --card"): the run goes through the whole
// motion card, host library, link, queue, governor and step/dir stage.
struct CardArgs {
    bool card = false;
    std::vector<std::uint32_t> step_len, step_space, dir_setup, dir_hold;  // clocks: one value, or one per axis
    std::optional<std::uint32_t> queue_depth;                              // entries (model backend)
    int corrupt_frames = 0;
    std::uint64_t seed = 1;
    OutputName pins;  // --pins FILE.vcd
    std::optional<std::uint64_t> hold_at, resume_at, estop_at;  // clocks after the card's start
    std::optional<int> override_percent;  // --override P
    std::optional<int> max_override;      // --max-override FULL (default 100)
    // The first card option given without --card, for messages.
    std::string given_without_card() const {
        if (card) return "";
        if (!step_len.empty()) return "--step-len";
        if (!step_space.empty()) return "--step-space";
        if (!dir_setup.empty()) return "--dir-setup";
        if (!dir_hold.empty()) return "--dir-hold";
        if (queue_depth) return "--queue-depth";
        if (corrupt_frames) return "--corrupt-frames";
        if (pins.given) return "--pins";
        if (hold_at) return "--hold-at";
        if (resume_at) return "--resume-at";
        if (estop_at) return "--estop-at";
        if (override_percent) return "--override";
        if (max_override) return "--max-override";
        return "";
    }
};

struct RunArgs {
    std::string input;
    InterpolatorArgs interpolator;
    FeedArgs feed;
    CardArgs card;
    std::string mode = "exact";
    int m = 0;
    std::string backend = "model";
    std::optional<std::string> datapath;  // --datapath parallel|serial (a feed run)
    OutputName steps, report, plot;
    std::uint64_t max_steps = kDefaultMaxStepRecords;
    bool quiet = false;
    decas::app::ImportOptions import;
};

// `stream PATH --device DEV`: the path sent to a motion card through its host link.
struct StreamArgs {
    std::string input;
    std::string device;  // /dev/spidevB.C, or "model" (the card model behind its pins: a dry run)
    FeedArgs feed;
    CardArgs card;       // the step timing options only
    std::uint32_t speed_hz = 1'000'000;
    double poll_ms = 1.0;
    OutputName report;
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
int do_run_card(const RunArgs& args);

// The import options of a run that takes no rational segments (`who`: the feed governor, paper
// mode): arcs as cubics unless --arcs says otherwise, and --arcs rational
// refused. Throws InputError.
decas::app::ImportOptions polynomial_import(const decas::app::ImportOptions& given, const std::string& who) {
    decas::app::ImportOptions import = given;
    if (import.arcs.empty()) import.arcs = "cubic";
    if (decas::app::rational_arcs(import)) {
        throw decas::InputError("--arcs rational: " + who +
                                " takes no rational segments yet; use --arcs cubic (the default with it)");
    }
    return import;
}

// A decas-path/1 input with weights, for a run that takes none. Throws InputError.
void refuse_rational(const decas::Path& path, const std::string& input, const std::string& who) {
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        if (path.segments[i].rational())
            throw decas::InputError(input + ": segment " + std::to_string(i) + ": rational (\"weights\"): " + who +
                                    " takes no rational segments yet");
    }
}

// --backend: model, or verilator when this decas has the verilator backend. Throws InputError.
void check_backend(const std::string& backend, bool card = false) {
    if (backend == "systemc" && card) return;  // do_run_card finds the SystemC card
    if (backend == "systemc") {
        throw decas::InputError("--backend systemc: only with --card (the SystemC simulation is of the whole card)");
    }
    if (backend != "model" && backend != "verilator") {
        throw decas::InputError("--backend: unknown backend " + decas::quoted_excerpt(backend) +
                                " (expected model or verilator, or systemc with --card)");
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
    if (!args.card.given_without_card().empty()) {
        throw decas::InputError(args.card.given_without_card() + " applies only to --card");
    }
    if (args.datapath && (args.card.card || !args.feed.any())) {
        throw decas::InputError(std::string("--datapath applies only to a feed run without --card (--feed/--accel): ") +
                                (args.card.card ? "the card's governed core is decas_core" : "the ungoverned run iterates every clock"));
    }
    if (args.card.card) return do_run_card(args);
    if (args.feed.any()) return do_run_feed(args);
    if (args.interpolator.name == "chords" || args.interpolator.chord_tolerance) return do_run_chords(args);
    check_backend(args.backend);
    // The outputs first: a bad name fails before any work, a missing folder too.
    decas::OutputSet outputs({args.input});
    const RunOutputNames names = add_run_outputs(args, outputs);

    const decas::Mode mode = decas::parse_mode(args.mode.c_str());
    const decas::app::ImportOptions import =
        mode == decas::Mode::Paper ? polynomial_import(args.import, "paper mode (--mode paper)") : args.import;
    decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, import);
    decas::RunOptions options;
    options.mode = mode;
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
void check_feed_values(const FeedArgs& feed);
void check_feed_args(const RunArgs& args) {
    const FeedArgs& feed = args.feed;
    if (args.interpolator.name == "chords" || args.interpolator.chord_tolerance) {
        throw decas::InputError(feed.first_given() + " applies only to --interpolator decas (the chord baseline has no feed governor)");
    }
    if (args.mode != "exact") {
        throw decas::InputError(feed.first_given() + " needs --mode exact: the governor measures every iteration by exact "
                                "mode's first differences");
    }
    if (args.datapath == "serial" && args.backend != "model") {  // first: the same message in every build
        throw decas::InputError("--datapath serial needs --backend model: the verilator backend's governed cores are "
                                "decas_core (the serial one is compared with the model in lockstep.governed_serial)");
    }
    check_backend(args.backend, args.card.card);
    check_feed_values(feed);
}

// The serial core a `--datapath serial` run goes through: DEGREE, AXES and FRAC_BITS the path's
// largest, M_MAX 20 (what docs/synthesis.md measures) or the largest m if that is more.
decas::CoreConfig serial_core_for(const decas::Path& path, const std::vector<int>& ms) {
    decas::CoreConfig core;
    core.degree = 1;
    core.frac_bits = 0;
    core.axes = path.axis_count();
    core.m_max = kSerialCoreMMax;
    for (std::size_t i = 0; i < path.segments.size(); ++i) {
        core.degree = std::max(core.degree, path.segments[i].degree());
        core.frac_bits = std::max(core.frac_bits, path.segments[i].fraction_bits);
        core.m_max = std::max(core.m_max, ms[i]);
    }
    try {
        core.validate();
    } catch (const std::invalid_argument& error) {
        throw decas::InputError(std::string("--datapath serial: no serial core holds the path: ") + error.what());
    }
    return core;
}

// The feed options' values (any command that plans a feed). Throws InputError.
void check_feed_values(const FeedArgs& feed) {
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

// Writes the step file, the report and the plot of a run at a feed (tick = clock); `what` names
// the run in the plot's title.
void commit_clock_run(decas::OutputSet& outputs, const decas::Path& path, const decas::StepFile& step_file,
                      const decas::Report& report, const std::string& input, const std::string& what,
                      const decas::governor::FeedRequest& request, const std::vector<decas::OutputWriter>& more = {}) {
    const std::string report_text = decas::report_to_json(report);
    const std::string plot_text = decas::render_plot_svg(
        path, step_file, report,
        std::filesystem::path(input).filename().string() + " (" + what + ", feed " + decas::format_number(request.feed, 6) +
            " BLU/s, accel " + decas::format_number(request.accel, 6) + " BLU/s^2)");
    const decas::OutputWriter steps_writer = [&step_file](decas::OutputStream& out) {
        decas::write_step_file(step_file, [&out](std::string_view piece) { out.write(piece); });
    };
    std::vector<decas::OutputWriter> writers = {steps_writer, text_writer(report_text), text_writer(plot_text)};
    writers.insert(writers.end(), more.begin(), more.end());
    outputs.commit(writers);
}

// `run --feed F --accel A`: the governed model run (tick = clock), measured along the curve.
int do_run_feed(const RunArgs& args) {
    check_feed_args(args);
    decas::OutputSet outputs({args.input});
    const RunOutputNames names = add_run_outputs(args, outputs);

    const std::string governor = "the feed governor (" + args.feed.first_given() + ")";
    decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, polynomial_import(args.import, governor));
    refuse_rational(loaded.path, args.input, governor);
    decas::governor::FeedRequest request = feed_request(args.feed, loaded.path, args.input);
    const bool serial = args.datapath == "serial";
    decas::CoreConfig serial_core;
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
        if (serial) {
            serial_core = serial_core_for(loaded.path, ms);
            request.clocks_per_iteration = serial_core.serial_clocks_per_iteration();
        }
        plan = decas::governor::plan_governor(loaded.path, ms, config, request);
        decas::governor::GovernedRunOptions run_options;
        run_options.trace_iterations = true;
        if (serial) run_options.serial_core = &serial_core;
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
    feed.datapath = serial ? "serial" : "parallel";
    feed.clocks_per_iteration = request.clocks_per_iteration;
    for (const decas::governor::FeedCap& cap : plan.caps) feed.caps.push_back({cap.segment, cap.requested, cap.capped});
    report.feed = std::move(feed);

    commit_clock_run(outputs, loaded.path, step_file, report, args.input, serial ? "exact mode, serial core" : "exact mode",
                     request);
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
        if (serial) {
            std::fprintf(out, "serial core (DEGREE, AXES, M_MAX, FRAC_BITS) = (%d, %d, %d, %d): %d clocks per iteration\n",
                         serial_core.degree, serial_core.axes, serial_core.m_max, serial_core.frac_bits,
                         serial_core.serial_clocks_per_iteration());
        }
        if (!f.caps.empty()) std::fprintf(out, "feed capped on %zu segments (see the report's feed_caps)\n", f.caps.size());
        std::fprintf(out, "report: %s\nplot: %s\n", names.report.c_str(), names.plot.c_str());
    }
    return kExitOk;
}

// The card the run goes through (docs/card.md, "decas run --card"): (3, 3) with 8 fraction bits,
// as the verilated card of the verilator backend is built.
decas::card::CardConfig card_config(const CardArgs& args) {
    decas::card::CardConfig config;
    config.degree = DECAS_RUN_CARD_DEGREE;
    config.axes = DECAS_RUN_CARD_AXES;
    config.m_max = DECAS_RUN_CARD_M_MAX;
    config.frac_bits = DECAS_RUN_CARD_FRAC_BITS;
    config.queue_depth_log2 = DECAS_RUN_CARD_QUEUE_DEPTH_LOG2;
    config.timing_bits = DECAS_RUN_CARD_TIMING_BITS;
    config.max_payload = DECAS_RUN_CARD_MAX_PAYLOAD;
    if (args.queue_depth) {
        const std::uint32_t n = *args.queue_depth;
        int log2 = 0;
        while ((std::uint32_t{1} << log2) < n) ++log2;
        if ((std::uint32_t{1} << log2) != n || log2 < 2 || log2 > 14) {
            throw decas::InputError("--queue-depth " + std::to_string(n) + ": must be a power of two, 4 .. 16384 entries");
        }
        config.queue_depth_log2 = log2;
    }
    return config;
}

// One timing option: one value for every axis or one per axis, each below 2^TIMING_BITS.
std::vector<std::uint32_t> per_axis(const char* option, const std::vector<std::uint32_t>& values, int axes, int bits) {
    if (values.empty()) return std::vector<std::uint32_t>(static_cast<std::size_t>(axes), 0);
    if (values.size() != 1 && values.size() != static_cast<std::size_t>(axes)) {
        throw decas::InputError(std::string(option) + ": " + std::to_string(values.size()) + " values; give one, or one per axis (" +
                                std::to_string(axes) + ")");
    }
    for (std::uint32_t v : values) {
        if (v >= (std::uint32_t{1} << bits)) {
            throw decas::InputError(std::string(option) + " " + std::to_string(v) + ": the card's settings are " +
                                    std::to_string(bits) + " bits (at most " + std::to_string((1U << bits) - 1) + " clocks)");
        }
    }
    return values.size() == 1 ? std::vector<std::uint32_t>(static_cast<std::size_t>(axes), values[0]) : values;
}

// --override P and --max-override FULL (docs/card.md, "Feed override"). Throws InputError.
// The ranges are the card's registers' (decas::card::kOverride*).
void check_override_args(const CardArgs& c) {
    using namespace decas::card;
    const int full = c.max_override.value_or(kOverrideFullReset);
    if (full < static_cast<int>(kOverrideFullMin) || full > static_cast<int>(kOverrideFullMax)) {
        throw decas::InputError("--max-override " + std::to_string(full) + ": must be " + std::to_string(kOverrideFullMin) +
                                " .. " + std::to_string(kOverrideFullMax) + " (percent)");
    }
    const int percent = c.override_percent.value_or(kOverrideReset);
    if (percent < static_cast<int>(kOverrideMin) || percent > static_cast<int>(kOverrideMax)) {
        throw decas::InputError("--override " + std::to_string(percent) + ": must be " + std::to_string(kOverrideMin) + " .. " +
                                std::to_string(kOverrideMax) + " (percent)");
    }
    if (percent > full) {
        throw decas::InputError("--override " + std::to_string(percent) + " is above --max-override " + std::to_string(full) +
                                ": the card runs a program at most as fast as it was planned (plan for more with --max-override)");
    }
}
// The program planned for FULL (its feeds times FULL / 100), and FULL, RAMP and OVERRIDE for
// the card, when either option is given.
void apply_override_args(const CardArgs& c, decas::Path& path, decas::governor::FeedRequest& request,
                         decas::host::StreamOptions& options) {
    if (!c.override_percent && !c.max_override) return;
    const int full = c.max_override.value_or(decas::card::kOverrideFullReset);
    decas::host::plan_for_override(path, request, full);
    const double fastest = std::max(request.feed, request.rapid_feed.value_or(0));
    options.override_full = full;
    options.override_ramp = decas::host::override_ramp_clocks(fastest, request.clock_hz, full, request.accel);
    options.override_percent = c.override_percent.value_or(decas::card::kOverrideReset);
}

// The report's override object: what the session wrote (or the card's reset values) and E at the end.
void report_override(decas::CardReport& report, const decas::host::StreamOptions& options,
                     const decas::host::CardStatus& final_status) {
    report.override_percent = options.override_percent.value_or(decas::card::kOverrideReset);
    report.override_full = options.override_full.value_or(decas::card::kOverrideFullReset);
    report.override_ramp = options.override_ramp.value_or(decas::card::kOverrideRampReset);
    report.final_override = final_status.override_effective;
}

// The step timing of every axis from --step-len, --step-space, --dir-setup, --dir-hold.
std::vector<decas::card::AxisTiming> card_timing(const CardArgs& c, const decas::card::CardConfig& config) {
    std::vector<decas::card::AxisTiming> timing(static_cast<std::size_t>(config.axes));
    const auto len = per_axis("--step-len", c.step_len, config.axes, config.timing_bits);
    const auto space = per_axis("--step-space", c.step_space, config.axes, config.timing_bits);
    const auto setup = per_axis("--dir-setup", c.dir_setup, config.axes, config.timing_bits);
    const auto hold = per_axis("--dir-hold", c.dir_hold, config.axes, config.timing_bits);
    for (std::size_t a = 0; a < timing.size(); ++a) timing[a] = {len[a], space[a], setup[a], hold[a], false, false};
    return timing;
}

// The program for `config`: the path (no rational segments) cut into pieces that fit the card's
// M_MAX, as the host cuts them (docs/algorithm.md 4.8), planned and encoded. Throws InputError
// naming `input`.
decas::host::CardProgram card_program(decas::app::LoadedToolpath& loaded, const decas::card::CardConfig& config,
                                      const decas::governor::FeedRequest& request, const std::string& input,
                                      const std::string& who) {
    refuse_rational(loaded.path, input, who);
    decas::app::fit_to_m_max(loaded, config.m_max, input);
    try {
        return decas::host::plan_card_program(loaded.path, config, request);
    } catch (const decas::InputError& error) {
        throw decas::InputError(input + ": " + error.what());
    }
}

// The command line, for the hand-over to decas-systemc.
std::vector<char*> g_command_line;

#ifndef DECAS_HAVE_SYSTEMC_BACKEND
// `run --card --backend systemc` in the decas binary: the same command line runs in decas-systemc,
// the build of this command with the SystemC card, from the folder of this binary (Verilator's
// SystemC runtime and the verilator backend's cannot share one binary). Throws InputError when
// there is none.
[[noreturn]] void hand_over_to_systemc_command() {
#ifdef DECAS_SYSTEMC_COMMAND
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path other = self.parent_path() / DECAS_SYSTEMC_COMMAND;
    if (!error && std::filesystem::exists(other)) {
        std::fflush(nullptr);
        setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 0);  // libsystemc's banner is not the command's output
        execv(other.c_str(), g_command_line.data());
        throw decas::InternalError("--backend systemc: cannot run " + other.string() + ": " + std::strerror(errno));
    }
    throw decas::InputError("--backend systemc: " + other.string() + " is missing (the build of decas with the SystemC card)");
#else
    throw decas::InputError("--backend systemc: this decas was built without SystemC "
                            "(configure with libsystemc-dev installed and DECAS_WITH_SYSTEMC=ON)");
#endif
}
#endif

// `run --card`: the path streamed through the whole card at its pins (docs/card.md).
int do_run_card(const RunArgs& args) {
    const CardArgs& c = args.card;
    if (args.interpolator.name == "chords" || args.interpolator.chord_tolerance) {
        throw decas::InputError("--card runs the cascade (--interpolator decas), not the chord baseline");
    }
    if (args.mode != "exact") throw decas::InputError("--card needs --mode exact: the card's core is the exact-mode core");
    if (args.m != 0) throw decas::InputError("--m does not apply to --card: the host gives each piece its own m");
    if (!args.feed.any()) throw decas::InputError("--card needs --feed F and --accel A (the card's governor moves at a feed)");
    check_feed_args(args);
    if (c.corrupt_frames < 0) throw decas::InputError("--corrupt-frames must be >= 0");
    if (c.resume_at && !c.hold_at) throw decas::InputError("--resume-at needs --hold-at");
    if (c.hold_at && !c.resume_at) throw decas::InputError("--hold-at needs --resume-at (a card held never ends the path)");
    if (c.resume_at && *c.resume_at <= *c.hold_at) throw decas::InputError("--resume-at must come after --hold-at");
    check_override_args(c);
    decas::card::CardConfig config = card_config(c);
    if (args.backend != "model" && config.queue_depth_log2 != DECAS_RUN_CARD_QUEUE_DEPTH_LOG2) {
        throw decas::InputError("--queue-depth: the verilated card is built with " +
                                std::to_string(1U << DECAS_RUN_CARD_QUEUE_DEPTH_LOG2) + " entries");
    }
#ifndef DECAS_HAVE_SYSTEMC_BACKEND
    if (args.backend == "systemc") hand_over_to_systemc_command();  // does not return
#endif
    const std::vector<decas::card::AxisTiming> timing = card_timing(c, config);
    decas::OutputSet outputs({args.input});
    const RunOutputNames names = add_run_outputs(args, outputs);
    if (c.pins.given) outputs.add("--pins", c.pins.value);

    const std::string who = "the card (--card)";
    decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, polynomial_import(args.import, who));
    decas::governor::FeedRequest request = feed_request(args.feed, loaded.path, args.input);
    decas::host::StreamOptions stream_options;
    apply_override_args(c, loaded.path, request, stream_options);
    const decas::host::CardProgram program = card_program(loaded, config, request, args.input, who);
    std::unique_ptr<decas::card::CardDevice> card;
#ifdef DECAS_HAVE_VERILATOR_BACKEND
    if (args.backend == "verilator") card = decas::verilator_backend::make_card();
#endif
#ifdef DECAS_HAVE_SYSTEMC_BACKEND
    if (args.backend == "systemc") card = decas::systemc_backend::make_card();
#endif
    if (!card) card = std::make_unique<decas::card::Card>(config);
    decas::host::PinTransport transport(*card, config.axes, request.clock_hz);
    transport.corrupt_frames(c.corrupt_frames, c.seed);
    if (c.pins.given) transport.record_pins();
    if (c.estop_at) transport.estop_at(*c.estop_at);
    decas::host::LinkClient client(transport);
    decas::host::CardSession session(client, transport, config);
    stream_options.timing = timing;
    bool hold_sent = false, resume_sent = false;
    stream_options.before_transaction = [&] {
        const std::optional<std::uint64_t> tick = transport.tick();
        if (!tick) return;
        if (c.hold_at && !hold_sent && *tick >= *c.hold_at) {
            hold_sent = true;
            session.hold();
        }
        if (c.resume_at && hold_sent && !resume_sent && *tick >= *c.resume_at) {
            resume_sent = true;
            session.resume();
        }
    };
    decas::host::StreamResult streamed;
    try {
        streamed = session.stream(program, stream_options);
    } catch (const std::runtime_error& error) {  // LinkError too: the card or the link failed
        throw decas::InternalError(args.input + ": the card run failed: " + error.what());
    }

    decas::StepFile step_file;
    step_file.axes = loaded.path.axis_count();
    step_file.start = loaded.path.start();
    step_file.mode = decas::Mode::Exact;
    step_file.clock_hz = request.clock_hz;
    step_file.steps = transport.take_steps();
    // The card's status must agree with the steps its pins made.
    for (int a = 0; a < config.axes; ++a) {
        std::int64_t sum = 0;
        for (const decas::StepRecord& r : step_file.steps) sum += r.step[static_cast<std::size_t>(a)];
        const std::int64_t status = streamed.final_status.positions[static_cast<std::size_t>(a)];
        if (status != sum) {
            throw decas::InternalError(args.input + ": axis " + std::to_string(a) + ": the card's position counter says " +
                                       std::to_string(status) + ", its step pins made " + std::to_string(sum));
        }
    }
    decas::AnalysisOptions analysis_options;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report = decas::analyse(loaded.path, step_file, analysis_options);
    report.subdivision = loaded.subdivision;
    report.command = "run";
    report.backend = args.backend;
    decas::CardReport card_report;
    const decas::host::LinkStats& link = client.stats();
    card_report.frames = link.frames;
    card_report.bytes = link.bytes;
    card_report.crc_errors = link.crc_errors;
    card_report.retries = link.retries;
    card_report.refused_pushes = link.refused_pushes;
    card_report.underruns = streamed.underruns;
    card_report.pushes = streamed.pushes;
    card_report.push_bytes = streamed.push_bytes;
    for (int a = 0; a < step_file.axes; ++a) {
        card_report.final_positions.push_back(step_file.start[static_cast<std::size_t>(a)] +
                                              streamed.final_status.positions[static_cast<std::size_t>(a)]);
    }
    card_report.clocks = transport.clocks();
    card_report.corrupted_frames = static_cast<std::uint64_t>(transport.corrupted());
    card_report.estopped = streamed.estopped;
    report_override(card_report, stream_options, streamed.final_status);
    report.card = card_report;

    std::vector<decas::OutputWriter> more;
    if (c.pins.given) {
        more.push_back([&transport, &config, &request](decas::OutputStream& out) {
            decas::host::write_pins_vcd(transport.pin_changes(), config.axes, request.clock_hz,
                                        [&out](std::string_view piece) { out.write(piece); });
        });
    }
    commit_clock_run(outputs, loaded.path, step_file, report, args.input, "the card", request, more);
    if (!args.quiet) {
        std::FILE* out = outputs.uses_stdout() ? stderr : stdout;
        print_summary(out, report, names.steps);
        std::fprintf(out, "card: %llu clocks, link %llu frames, %llu bytes, %llu CRC errors, %llu retries, %llu refused pushes, "
                          "%llu underruns\n",
                     static_cast<unsigned long long>(card_report.clocks), static_cast<unsigned long long>(link.frames),
                     static_cast<unsigned long long>(link.bytes), static_cast<unsigned long long>(link.crc_errors),
                     static_cast<unsigned long long>(link.retries), static_cast<unsigned long long>(link.refused_pushes),
                     static_cast<unsigned long long>(streamed.underruns));
        std::fprintf(out, "report: %s\nplot: %s\n", names.report.c_str(), names.plot.c_str());
    }
    return kExitOk;
}

// `stream PATH --device DEV` (docs/card.md, "decas stream"): asks the card what it is
// (READ_INFO), plans the path for it, and streams it with flow control until the card is idle.
// The toolpath and the options are checked before the device is opened, so bad input never
// reaches the card. A device or card failure is a DeviceError; the report is written only at
// the end of a program that ran (to its end, or to an e-stop).
int do_stream(const StreamArgs& args) {
    const bool dry_run = args.device == "model";
    if (!args.feed.accel) {
        throw decas::InputError("stream needs --accel A, and --feed F unless the G-code has F words (the card's governor "
                                "moves at a feed)");
    }
    check_feed_values(args.feed);
    if (!dry_run && !args.feed.clock_hz) {
        throw decas::InputError("--device " + args.device + ": give --clock-hz, the card's clock (the card does not report it; "
                                "the feed is planned in its clocks)");
    }
    if (args.speed_hz == 0) throw decas::InputError("--speed-hz must be > 0");
    const double card_clock = args.feed.clock_hz.value_or(kDefaultClockHz);
    if (!dry_run && args.speed_hz > card_clock / 4) {
        throw decas::InputError("--speed-hz " + std::to_string(args.speed_hz) + ": above a quarter of the card's clock (" +
                                decas::format_number(card_clock / 4, 9) + " Hz at --clock-hz " +
                                decas::format_number(card_clock, 9) + "): the card's link would miss bits");
    }
    if (!std::isfinite(args.poll_ms) || args.poll_ms <= 0 || args.poll_ms > 1000) {
        throw decas::InputError("--poll-ms " + decas::format_number(args.poll_ms, 6) + ": must be > 0 and at most 1000");
    }
    check_override_args(args.card);
    decas::OutputSet outputs({args.input});
    if (args.report.given) outputs.add("--report", args.report.value);
    const std::string who = "the card (stream)";
    decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, polynomial_import(args.import, who));
    decas::governor::FeedRequest request = feed_request(args.feed, loaded.path, args.input);
    decas::host::StreamOptions options;
    apply_override_args(args.card, loaded.path, request, options);
    const std::size_t segments_read = loaded.path.segments.size();

    const std::string where = dry_run ? std::string("the card model (--device model)") : args.device;
    std::unique_ptr<decas::card::Card> model;
    std::unique_ptr<decas::host::Transport> transport;
    try {
        if (dry_run) {
            model = std::make_unique<decas::card::Card>(card_config(CardArgs{}));
            transport = std::make_unique<decas::host::PinTransport>(*model, model->config().axes, request.clock_hz);
        } else {
            transport = std::make_unique<decas::host::SpidevTransport>(args.device, args.speed_hz);
        }
    } catch (const std::system_error& error) {
        throw decas::DeviceError(error.what());
    }
    decas::host::LinkClient client(*transport);
    decas::card::CardConfig config;
    try {
        config = decas::host::read_card_config(client);
    } catch (const std::runtime_error& error) {  // LinkError, std::system_error
        throw decas::DeviceError(where + ": " + error.what());
    }
    const std::vector<decas::card::AxisTiming> timing = card_timing(args.card, config);
    const decas::host::CardProgram program = card_program(loaded, config, request, args.input, who);

    decas::host::CardSession session(client, *transport, config);
    options.timing = timing;
    options.poll_seconds = args.poll_ms / 1000;
    decas::host::StreamResult streamed;
    std::vector<std::int64_t> counted_from;  // the card's counters before the program (it stands at the path's start)
    try {
        counted_from = session.status().positions;
        streamed = session.stream(program, options);
    } catch (const std::runtime_error& error) {
        throw decas::DeviceError(where + ": " + error.what() + " (" + std::to_string(client.stats().frames) +
                                 " frames sent; the card keeps its position counters: READ_STATUS reads them)");
    }

    decas::StreamReport report;
    report.input = args.input;
    report.device = args.device;
    report.degree = config.degree;
    report.axes = config.axes;
    report.m_max = config.m_max;
    report.frac_bits = config.frac_bits;
    report.queue_entries = 1 << config.queue_depth_log2;
    report.timing_bits = config.timing_bits;
    report.max_payload = config.max_payload;
    report.clock_hz = request.clock_hz;
    report.feed = request.feed;
    report.accel = request.accel;
    report.segments_read = segments_read;
    report.pieces = program.entries.size();
    report.entries = program.entry_count();
    report.start = loaded.path.start();
    const decas::host::LinkStats& link = client.stats();
    decas::CardReport& c = report.card;
    c.frames = link.frames;
    c.bytes = link.bytes;
    c.crc_errors = link.crc_errors;
    c.retries = link.retries;
    c.refused_pushes = link.refused_pushes;
    c.underruns = streamed.underruns;
    c.pushes = streamed.pushes;
    c.push_bytes = streamed.push_bytes;
    for (std::size_t a = 0; a < streamed.final_status.positions.size(); ++a) {
        c.final_positions.push_back((a < report.start.size() ? report.start[a] : 0) + streamed.final_status.positions[a] -
                                    counted_from.at(a));
    }
    c.estopped = streamed.estopped;
    report_override(c, options, streamed.final_status);
    report.polls = streamed.polls;
    report.final_state = streamed.final_status.state;
    if (args.report.given) outputs.commit({text_writer(decas::stream_report_to_json(report))});
    if (!args.quiet) {
        std::FILE* out = outputs.uses_stdout() ? stderr : stdout;
        std::fprintf(out, "stream: %zu segments as %zu pieces to %s (%s)\n", segments_read, program.entries.size(),
                     where.c_str(), decas::host::describe(config).c_str());
        std::fprintf(out, "link: %llu frames, %llu bytes, %llu CRC errors, %llu retries, %llu refused pushes; %llu underruns\n",
                     static_cast<unsigned long long>(link.frames), static_cast<unsigned long long>(link.bytes),
                     static_cast<unsigned long long>(link.crc_errors), static_cast<unsigned long long>(link.retries),
                     static_cast<unsigned long long>(link.refused_pushes), static_cast<unsigned long long>(streamed.underruns));
        std::string positions;
        for (std::int64_t p : c.final_positions) positions += (positions.empty() ? "" : ", ") + std::to_string(p);
        std::fprintf(out, "%s at (%s)\n", streamed.estopped ? "e-stop: the card stopped" : "done: the card stands",
                     positions.c_str());
        if (args.report.given) std::fprintf(out, "report: %s\n", args.report.value.c_str());
    }
    return streamed.estopped ? kExitFailure : kExitOk;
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
void add_override_options(CLI::App& command, CardArgs& card, const std::string& prefix) {
    command.add_option_function<int>("--override", [&card](int v) { card.override_percent = v; },
                                     prefix + "feed override, percent (1 .. 200; above 100 needs --max-override)");
    command.add_option_function<int>("--max-override", [&card](int v) { card.max_override = v; },
                                     prefix + "plan for overrides up to FULL percent (100 .. 200): the feeds times FULL / 100, "
                                              "which the card runs at override / FULL of their speed");
}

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

#ifdef DECAS_HAVE_SYSTEMC_BACKEND
// decas-systemc is a SystemC program: libsystemc's main() starts the kernel and calls sc_main.
extern "C" int sc_main(int argc, char** argv) {
#else
int main(int argc, char** argv) {
#endif
    g_command_line.assign(argv, argv + argc);
    g_command_line.push_back(nullptr);
    CLI::App app{"decas: cascaded de Casteljau DDA interpolation of Bezier toolpaths"};
    app.require_subcommand(1);
    decas::remove_temporaries_on_signal();
    int exit_status = kExitOk;

    RunArgs run_args;
    CLI::App* run = app.add_subcommand("run", "run a toolpath through the cascade and write steps, report and plot");
    run->add_option("path", run_args.input, "toolpath: decas-path/1 JSON, G-code, SVG")->required();
    run->add_option("--mode", run_args.mode,
                    "exact (default), paper, or rational (every segment through the rational arithmetic, as a "
                    "rational core runs it; the steps of exact mode)")
        ->check(CLI::IsMember({"exact", "paper", "rational"}));
    run->add_option("--m", run_args.m, "iterations per segment = 2^M (default: smallest valid per segment)")
        ->check(CLI::Range(1, 64));
    run->add_option("--backend", run_args.backend, "model (default) or verilator; with --card also systemc");
    run->add_option_function<std::string>("--datapath", [&](const std::string& v) { run_args.datapath = v; },
                                          "feed run, model backend: the core behind the governor, parallel (decas_core, "
                                          "default) or serial (decas_serial_core, several clocks per iteration)")
        ->check(CLI::IsMember({"parallel", "serial"}));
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
    run->add_flag("--card", run_args.card.card,
                  "run through the whole motion card (host library, SPI link, queue, governor, step/dir stage; "
                  "needs --feed and --accel)");
    run->add_option("--step-len", run_args.card.step_len, "--card: step pulse length, clocks (one value, or one per axis)")
        ->delimiter(',');
    run->add_option("--step-space", run_args.card.step_space, "--card: least clocks between step pulses")->delimiter(',');
    run->add_option("--dir-setup", run_args.card.dir_setup, "--card: dir stable before a step pulse, clocks")->delimiter(',');
    run->add_option("--dir-hold", run_args.card.dir_hold, "--card: dir stable after a step pulse, clocks")->delimiter(',');
    run->add_option_function<std::uint32_t>("--queue-depth", [&](std::uint32_t v) { run_args.card.queue_depth = v; },
                                            "--card, model backend: segment queue entries (a power of two)");
    run->add_option("--corrupt-frames", run_args.card.corrupt_frames,
                    "--card: flip a bit in K requests on the simulated link (the result must not change)");
    run->add_option("--seed", run_args.card.seed, "--card: seed of --corrupt-frames");
    add_output_option(*run, "--pins", run_args.card.pins, "--card: the card's step, dir and enable pins as a VCD to write");
    run->add_option_function<std::uint64_t>("--hold-at", [&](std::uint64_t v) { run_args.card.hold_at = v; },
                                            "--card: send HOLD at this clock after the card's start (the steps' tick)");
    run->add_option_function<std::uint64_t>("--resume-at", [&](std::uint64_t v) { run_args.card.resume_at = v; },
                                            "--card: send RESUME at this clock (after --hold-at)");
    add_override_options(*run, run_args.card, "--card: ");
    run->add_option_function<std::uint64_t>("--estop-at", [&](std::uint64_t v) { run_args.card.estop_at = v; },
                                            "--card: raise the e-stop pin at this clock; the run ends where the card stops");

    StreamArgs stream_args;
    CLI::App* stream = app.add_subcommand("stream", "send a toolpath to a motion card over SPI (docs/card.md, \"decas stream\")");
    stream->add_option("path", stream_args.input, "toolpath: decas-path/1 JSON, G-code, SVG")->required();
    stream->add_option("--device", stream_args.device,
                       "the card's spidev device (/dev/spidevB.C), or model: the card model behind its pins (a dry run)")
        ->required();
    stream->add_option("--speed-hz", stream_args.speed_hz, "SPI clock, Hz (default 1000000; at most a quarter of the card's clock)");
    stream->add_option("--poll-ms", stream_args.poll_ms, "wait between status reads while the queue is full, ms (default 1)");
    add_feed_options(*stream, stream_args.feed);
    add_override_options(*stream, stream_args.card, "");
    stream->add_option("--step-len", stream_args.card.step_len, "step pulse length, card clocks (one value, or one per axis)")
        ->delimiter(',');
    stream->add_option("--step-space", stream_args.card.step_space, "least card clocks between step pulses")->delimiter(',');
    stream->add_option("--dir-setup", stream_args.card.dir_setup, "dir stable before a step pulse, card clocks")->delimiter(',');
    stream->add_option("--dir-hold", stream_args.card.dir_hold, "dir stable after a step pulse, card clocks")->delimiter(',');
    add_output_option(*stream, "--report", stream_args.report, "JSON report to write (decas-stream-report/1; - for stdout)");
    stream->add_flag("--quiet", stream_args.quiet, "print nothing on success");
    decas::app::add_import_options(*stream, stream_args.import);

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
    stream->callback([&] { exit_status = decas::app::run_guarded([&] { return do_stream(stream_args); }); });
    decas::app::register_import_commands(app, exit_status);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        const int status = app.exit(error);
        return status == 0 ? kExitOk : kExitInput;
    }
    return exit_status;
}
