// fuzz_path_json.cpp -- libFuzzer target of decas::parse_path_json (decas-path/1).
// An accepted path must survive path_to_json -> parse_path_json unchanged (what `decas convert`
// writes must read back), and planning it in exact mode may only reject it with InputError.
// A rational segment's m comes from exact dry runs (docs/algorithm.md 7.3) that cost up to
// 2^(m+1) iterations: paths whose derivative bound allows m > 20 are not planned (a legitimate
// input, only too slow for a fuzz iteration).
#include <algorithm>

#include "decas/formats/path_json.hpp"
#include "decas/kernel/plan.hpp"
#include "decas/kernel/setup.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = decas::fuzz::as_text(data, size);
    decas::fuzz::run_guarded([&] {
        const decas::Path path = decas::parse_path_json(text, "fuzz.json");
        const std::string written = decas::path_to_json(path);
        decas::Path again;
        try {
            again = decas::parse_path_json(written, "rewritten.json");
        } catch (const decas::InputError& error) {
            decas::fuzz::finding(std::string("an accepted path does not read back after path_to_json: ") +
                                 error.what() + "\n" + written);
        }
        FUZZ_CHECK(again == path, "path_to_json/parse_path_json round trip changed the path:\n" + written);
        const bool quick = std::none_of(path.segments.begin(), path.segments.end(), [](const decas::Segment& s) {
            return s.rational() && decas::rational_bound_m(s) > 20;
        });
        if (quick) decas::plan_path(path, decas::Mode::Exact, 0);
    });
    return 0;
}
