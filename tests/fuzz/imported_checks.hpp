// imported_checks.hpp -- the properties every importer result must have, checked by the G-code,
// SVG and text fuzz targets: one note per segment, a valid path (validate_path), and a path
// that `decas convert` can write and read back unchanged.
#pragma once

#include "decas/formats/path_json.hpp"
#include "decas/import/import.hpp"
#include "fuzz_common.hpp"

namespace decas::fuzz {

inline void check_imported(const decas::import::Imported& imported) {
    FUZZ_CHECK(imported.notes.size() == imported.path.segments.size(), "not one note per segment");
    try {
        decas::validate_path(imported.path, "imported");
    } catch (const decas::InputError& error) {
        finding(std::string("an importer returned a path that breaks the rules: ") + error.what());
    }
    const std::string written = decas::path_to_json(imported.path);
    decas::Path again;
    try {
        again = decas::parse_path_json(written, "converted.json");
    } catch (const decas::InputError& error) {
        finding(std::string("an imported path does not read back after path_to_json: ") + error.what() + "\n" + written);
    }
    FUZZ_CHECK(again == imported.path, "path_to_json/parse_path_json round trip changed the imported path");
}

}  // namespace decas::fuzz
