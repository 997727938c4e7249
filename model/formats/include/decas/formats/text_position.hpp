// text_position.hpp -- line and column of a byte offset in a text, for messages that point at
// the place in an input file. Throws nothing.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace decas {

struct TextPosition {
    int line = 1;    // from 1
    int column = 1;  // from 1, in bytes
};

// Indexes the line starts of a text once; at() is then a binary search.
class LineIndex {
public:
    explicit LineIndex(std::string_view text);
    // The position of byte `offset` (clamped to the text).
    TextPosition at(std::ptrdiff_t offset) const;

private:
    std::vector<std::size_t> starts_;
    std::size_t size_;
};

// "FILE:LINE:COLUMN", the form compilers use.
std::string format_position(const std::string& file, TextPosition position);

}  // namespace decas
