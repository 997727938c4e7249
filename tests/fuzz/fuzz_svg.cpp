// fuzz_svg.cpp -- libFuzzer target of decas::import::import_svg, with the default options
// (1 BLU per user unit) and with --flip-y, and the checks of imported_checks.hpp.
#include "imported_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = decas::fuzz::as_text(data, size);
    for (const bool flip_y : {false, true}) {
        decas::fuzz::run_guarded([&] {
            decas::import::SvgOptions options;
            options.flip_y = flip_y;
            decas::fuzz::check_imported(decas::import::import_svg(text, "fuzz.svg", options));
        });
    }
    return 0;
}
