// decas -- command line front end: run a toolpath through the cascade, check a step file.
//
// Exit status (docs/errors.md): 0 success, 2 bad input or usage, 1 an output could not be
// written or an internal failure.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "decas/analysis/analyse.hpp"
#include "decas/analysis/plot.hpp"
#include "decas/formats/io.hpp"
#include "decas/formats/report.hpp"
#include "decas/formats/steps.hpp"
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

struct RunArgs {
    std::string input;
    std::string mode = "exact";
    int m = 0;
    std::string backend = "model";
    std::string steps;
    std::string report;
    std::string plot;
    bool quiet = false;
    decas::app::ImportOptions import;
};

struct CheckArgs {
    std::string input;
    std::string steps;
    std::string report;
    decas::app::ImportOptions import;
};

std::string default_output(const std::string& input, const std::string& suffix) {
    return std::filesystem::path(input).stem().string() + suffix;
}

void print_summary(const decas::Report& report, const std::string& steps_file) {
    std::int64_t total_steps = 0;
    for (auto s : report.steps) total_steps += s;
    std::printf("%s: %zu segments, %llu iterations, %lld steps (%s mode, %s backend)\n",
                report.command.c_str(), report.per_segment.size(),
                static_cast<unsigned long long>(report.iterations),
                static_cast<long long>(total_steps), report.mode.c_str(),
                report.backend.empty() ? "-" : report.backend.c_str());
    std::printf("closure error %.3f BLU, max contour error %.3f BLU", report.closure_error,
                report.max_contour_error);
    if (report.max_axis_error) std::printf(", max axis error %.3f BLU", *report.max_axis_error);
    std::printf("\n");
    if (!steps_file.empty()) std::printf("steps: %s\n", steps_file.c_str());
}

int do_run(const RunArgs& args) {
    const decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, args.import);
    decas::RunOptions options;
    options.mode = decas::parse_mode(args.mode.c_str());
    options.m = args.m;
    options.progress = decas::app::terminal_progress("decas: running " + args.backend + ", iterations");

    decas::RunResult run;
    if (args.backend == "model") {
        run = decas::run_path(loaded.path, options);
    } else if (args.backend == "verilator") {
#ifdef DECAS_HAVE_VERILATOR_BACKEND
        run = decas::verilator_backend::run_path(loaded.path, options);
#else
        throw decas::InputError("--backend verilator: this decas was built without Verilator "
                                "(configure with verilator installed and DECAS_WITH_VERILATOR=ON)");
#endif
    } else {
        throw decas::InputError("--backend: unknown backend '" + args.backend +
                                "' (expected model or verilator)");
    }

    const decas::StepFile step_file = decas::make_step_file(loaded.path, run);
    decas::AnalysisOptions analysis_options;
    analysis_options.run = &run;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report = decas::analyse(loaded.path, step_file, analysis_options);
    report.command = "run";
    report.backend = args.backend;

    // Everything is computed before anything is written, and each file is written atomically.
    const std::string steps_name = args.steps.empty() ? default_output(args.input, ".steps.txt") : args.steps;
    const std::string report_name = args.report.empty() ? default_output(args.input, ".report.json") : args.report;
    const std::string plot_name = args.plot.empty() ? default_output(args.input, ".plot.svg") : args.plot;
    const std::string steps_text = decas::format_step_file(step_file);
    const std::string report_text = decas::report_to_json(report);
    const std::string plot_text = decas::render_plot_svg(
        loaded.path, step_file, report,
        std::filesystem::path(args.input).filename().string() + " (" + report.mode + " mode)");
    decas::write_file_atomic(steps_name, steps_text);
    decas::write_file_atomic(report_name, report_text);
    decas::write_file_atomic(plot_name, plot_text);
    if (!args.quiet) {
        print_summary(report, steps_name);
        std::printf("report: %s\nplot: %s\n", report_name.c_str(), plot_name.c_str());
    }
    return kExitOk;
}

int do_check(const CheckArgs& args) {
    const decas::app::LoadedToolpath loaded = decas::app::load_toolpath(args.input, args.import);
    const decas::StepFile step_file =
        decas::parse_step_file(decas::read_text_file(args.steps), args.steps);
    decas::AnalysisOptions analysis_options;
    analysis_options.progress = decas::app::terminal_progress("decas: measuring steps");
    if (!loaded.notes.empty()) analysis_options.notes = &loaded.notes;
    decas::Report report = decas::analyse(loaded.path, step_file, analysis_options);
    report.command = "check";
    const std::string report_text = decas::report_to_json(report);
    if (!args.report.empty()) decas::write_file_atomic(args.report, report_text);
    print_summary(report, "");
    return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"decas: cascaded de Casteljau DDA interpolation of Bezier toolpaths"};
    app.require_subcommand(1);
    int exit_status = kExitOk;

    RunArgs run_args;
    CLI::App* run = app.add_subcommand("run", "run a toolpath through the cascade and write steps, report and plot");
    run->add_option("path", run_args.input, "toolpath: decas-path/1 JSON, G-code, SVG")->required();
    run->add_option("--mode", run_args.mode, "exact (default) or paper")->check(CLI::IsMember({"exact", "paper"}));
    run->add_option("--m", run_args.m, "iterations per segment = 2^M (default: smallest valid per segment)")
        ->check(CLI::Range(1, 64));
    run->add_option("--backend", run_args.backend, "model (default) or verilator");
    run->add_option("--steps", run_args.steps, "step file to write (default: <stem>.steps.txt)");
    run->add_option("--report", run_args.report, "JSON report to write (default: <stem>.report.json)");
    run->add_option("--plot", run_args.plot, "SVG plot to write (default: <stem>.plot.svg)");
    run->add_flag("--quiet", run_args.quiet, "print nothing on success");
    decas::app::add_import_options(*run, run_args.import);

    CheckArgs check_args;
    CLI::App* check = app.add_subcommand("check", "measure a step file made anywhere against its toolpath");
    check->add_option("path", check_args.input, "toolpath the steps should follow")->required();
    check->add_option("steps", check_args.steps, "decas-steps/1 file")->required()->check(CLI::ExistingFile);
    check->add_option("--report", check_args.report, "JSON report to write");
    decas::app::add_import_options(*check, check_args.import);

    run->callback([&] { exit_status = decas::app::run_guarded([&] { return do_run(run_args); }); });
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
