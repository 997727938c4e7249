// message_text.cpp -- bounded, printable echoes of user text (message_text.hpp).
#include "decas/formats/message_text.hpp"

namespace decas {

std::string quote_user_text(std::string_view text, std::size_t limit) {
    static const char kHex[] = "0123456789abcdef";
    std::string out = "'";
    const std::string_view shown = text.substr(0, limit);
    for (const char c : shown) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\\' || c == '\'') {
            out += '\\';
            out += c;
        } else if (byte < 0x20 || byte > 0x7e) {
            out += "\\x";
            out += kHex[byte >> 4];
            out += kHex[byte & 0xf];
        } else {
            out += c;
        }
    }
    if (shown.size() < text.size()) out += "...";
    out += "'";
    return out;
}

}  // namespace decas
