// fuzz_gcode.cpp -- libFuzzer target of decas::import::import_gcode (LinuxCNC G-code), with the
// default options (100 BLU/mm on every axis), and the checks of imported_checks.hpp.
#include "imported_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = decas::fuzz::as_text(data, size);
    decas::fuzz::run_guarded([&] {
        const decas::import::GcodeOptions options;
        decas::fuzz::check_imported(decas::import::import_gcode(text, "fuzz.ngc", options));
    });
    return 0;
}
