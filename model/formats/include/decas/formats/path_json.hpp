// path_json.hpp -- the decas-path/1 JSON file format (README, "Formats").
//
// Errors: parse_path_json and read_path_file throw InputError naming the source, the line and
// column or the segment; path_to_json throws nothing.
#pragma once

#include <string>

#include "decas/kernel/path.hpp"

namespace decas {

// Parses decas-path/1 JSON text and checks every rule (validate_path).
Path parse_path_json(const std::string& text, const std::string& source);
Path read_path_file(const std::string& filename);

// Serialises a valid path as decas-path/1 JSON (one segment per line).
std::string path_to_json(const Path& path);

}  // namespace decas
