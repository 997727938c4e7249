// user_text.cpp -- bounded excerpts of user text and strict UTF-8 decoding (user_text.hpp).
#include "decas/formats/user_text.hpp"

#include <cstdio>

namespace decas {

std::optional<Utf8Character> decode_utf8_at(std::string_view text, std::size_t offset) {
    if (offset >= text.size()) return std::nullopt;
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[offset + k]); };
    const unsigned char lead = byte(0);
    if (lead < 0x80) return Utf8Character{lead, 1};
    std::size_t length;
    char32_t code_point;
    char32_t smallest;  // below it the sequence is an overlong form
    if ((lead & 0xe0) == 0xc0) length = 2, code_point = lead & 0x1f, smallest = 0x80;
    else if ((lead & 0xf0) == 0xe0) length = 3, code_point = lead & 0x0f, smallest = 0x800;
    else if ((lead & 0xf8) == 0xf0) length = 4, code_point = lead & 0x07, smallest = 0x10000;
    else return std::nullopt;  // a continuation byte, or F8..FF
    if (text.size() - offset < length) return std::nullopt;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(k) & 0xc0) != 0x80) return std::nullopt;
        code_point = (code_point << 6) | (byte(k) & 0x3f);
    }
    if (code_point < smallest || code_point > 0x10ffff || (code_point >= 0xd800 && code_point <= 0xdfff))
        return std::nullopt;
    return Utf8Character{code_point, length};
}

std::string excerpt(std::string_view text, std::size_t limit) {
    std::string out;
    std::size_t i = 0;
    while (i < text.size()) {
        const auto character = decode_utf8_at(text, i);
        const std::size_t length = character ? character->length : 1;
        if (i + length > limit) break;
        const unsigned char c = static_cast<unsigned char>(text[i]);
        const bool control = !character || c < 0x20 || c == 0x7f ||
                             (character->code_point >= 0x80 && character->code_point < 0xa0);  // C1 controls
        if (control) {
            for (std::size_t k = 0; k < length; ++k) {
                char escaped[5];
                std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(text[i + k]));
                out += escaped;
            }
        } else if (c == '\\') {
            out += "\\\\";
        } else {
            out.append(text.substr(i, length));
        }
        i += length;
    }
    if (i < text.size()) out += "...";
    return out;
}

}  // namespace decas
