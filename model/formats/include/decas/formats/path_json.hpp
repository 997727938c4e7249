// path_json.hpp -- the decas-path/1 JSON file format (README, "Formats").
//
// Errors: parse_path_json, read_path_file and check_json_limits throw InputError naming the
// source, the line and column or the segment; path_to_json throws nothing.
#pragma once

#include <string>

#include "decas/kernel/path.hpp"

namespace decas {

// Deepest nesting of arrays and objects a decas JSON input may have. decas-path/1 needs 5
// (document, segments, segment, bezier, point), decas-text/1 needs 1; the margin is for future
// formats, the bound is for the reader (documents are freed and printed recursively).
constexpr int kMaxJsonNesting = 32;

// What every decas JSON reader checks before it builds a document (docs/import.md, "Limits"):
// arrays and objects nested at most kMaxJsonNesting deep, and numbers that fit in a double
// (1e999 does not). Only these; other syntax errors are left to the parser.
// Throws InputError "SOURCE: line L, column C: ...".
void check_json_limits(const std::string& text, const std::string& source);

// Parses decas-path/1 JSON text and checks every rule (validate_path).
Path parse_path_json(const std::string& text, const std::string& source);
Path read_path_file(const std::string& filename);

// Serialises a valid path as decas-path/1 JSON (one segment per line).
std::string path_to_json(const Path& path);

}  // namespace decas
