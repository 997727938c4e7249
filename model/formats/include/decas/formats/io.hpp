// io.hpp -- file helpers: whole-file reads, and writes that never leave a half-written file.
#pragma once

#include <string>

namespace decas {

// Reads a whole file; throws InputError naming the file when it cannot be read.
std::string read_text_file(const std::string& filename);

// Writes `content` to a temporary file beside `filename`, then renames it into place, so a
// reader sees the old file or the complete new one. Throws OutputError (path and reason) on
// failure, leaving the old file in place.
void write_file_atomic(const std::string& filename, const std::string& content);

}  // namespace decas
