// text_position.cpp -- line/column look-up (text_position.hpp).
#include "decas/formats/text_position.hpp"

#include <algorithm>

namespace decas {

LineIndex::LineIndex(std::string_view text) : size_(text.size()) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\n') starts_.push_back(i + 1);
    }
}

TextPosition LineIndex::at(std::ptrdiff_t offset) const {
    if (offset < 0) offset = 0;
    const auto byte = std::min(static_cast<std::size_t>(offset), size_);
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), byte);
    const auto line = static_cast<std::size_t>(it - starts_.begin());
    return TextPosition{static_cast<int>(line), static_cast<int>(byte - starts_[line - 1]) + 1};
}

std::string format_position(const std::string& file, TextPosition position) {
    return file + ":" + std::to_string(position.line) + ":" + std::to_string(position.column);
}

}  // namespace decas
