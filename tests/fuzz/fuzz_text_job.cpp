// fuzz_text_job.cpp -- libFuzzer target of decas::import::parse_text_job (decas-text/1) and, for
// an accepted job, import_text. The job is read as if it lay beside the test font, so that
// "font": "DejaVuSans.ttf" resolves; whatever font the job names, the text is drawn with the
// test font (DECAS_FUZZ_FONT): the fuzzing is of the job and the text, not of font files.
#include "decas/import/import.hpp"
#include "imported_checks.hpp"

#include <filesystem>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string job_file =
        (std::filesystem::path(DECAS_FUZZ_FONT).parent_path() / "fuzz-job.json").string();
    const std::string text = decas::fuzz::as_text(data, size);
    decas::fuzz::run_guarded([&] {
        decas::import::TextOptions options = decas::import::parse_text_job(text, job_file);
        options.font = DECAS_FUZZ_FONT;
        decas::fuzz::check_imported(decas::import::import_text(options));
    });
    return 0;
}
