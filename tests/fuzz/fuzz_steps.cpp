// fuzz_steps.cpp -- libFuzzer target of decas::parse_step_file (decas-steps/1), and of what
// `decas check` does with an accepted file: analyse() against a fixed path (the path of the
// seeds in seeds/steps/), and report_to_json. format_step_file of an accepted file must parse
// back to the same file.
#include "decas/analysis/analyse.hpp"
#include "decas/formats/report.hpp"
#include "decas/formats/steps.hpp"
#include "fuzz_common.hpp"

namespace {

// A quadratic and a line on 2 axes, and a cubic on 3: the seeds are their `decas run` step files.
const decas::Path& fixed_path(int axes) {
    static const decas::Path two{{"X", "Y"},
                                 {decas::Segment{{{0, 0}, {3, 5}, {7, 2}}, 1000.0, false},
                                  decas::Segment{{{7, 2}, {0, 0}}, std::nullopt, true}}};
    static const decas::Path three{{"X", "Y", "Z"}, {decas::Segment{{{0, 0, 0}, {4, 0, 1}, {4, 4, 2}, {0, 4, 3}}, std::nullopt, false}}};
    return axes == 3 ? three : two;
}

bool same_file(const decas::StepFile& a, const decas::StepFile& b) {
    if (a.axes != b.axes || a.start != b.start || a.mode != b.mode || a.clock_hz != b.clock_hz || a.steps != b.steps) return false;
    if (a.timings.size() != b.timings.size()) return false;
    for (std::size_t i = 0; i < a.timings.size(); ++i) {
        const auto& x = a.timings[i];
        const auto& y = b.timings[i];
        if (x.degree != y.degree || x.m != y.m || x.first_tick != y.first_tick || x.iterations != y.iterations)
            return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = decas::fuzz::as_text(data, size);
    decas::fuzz::run_guarded([&] {
        const decas::StepFile file = decas::parse_step_file(text, "fuzz.steps.txt");
        const std::string written = decas::format_step_file(file);
        decas::StepFile again;
        try {
            again = decas::parse_step_file(written, "rewritten.steps.txt");
        } catch (const decas::InputError& error) {
            decas::fuzz::finding(std::string("an accepted step file does not read back after format_step_file: ") +
                                 error.what() + "\n" + written);
        }
        FUZZ_CHECK(same_file(file, again), "format_step_file/parse_step_file round trip changed the file:\n" + written);
        const decas::Report report = decas::analyse(fixed_path(file.axes), file, {});
        decas::report_to_json(report);
    });
    return 0;
}
