// user_text.hpp -- text that came from the user, in messages and as UTF-8: a bounded, printable
// excerpt for an error message (a 100 MB key or a NUL byte must not reach the terminal as it
// is), and strict UTF-8 decoding. Throws nothing.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace decas {

// Bytes of user text an excerpt keeps before it is cut.
constexpr std::size_t kExcerptBytes = 60;

// `text` for a message: at most `limit` bytes of it, then "..." when it was longer (cut at a
// character boundary); control characters (C0, DEL, C1) and bytes that are not valid UTF-8 are
// written as \xNN and a backslash as \\, other UTF-8 characters are kept as they are.
std::string excerpt(std::string_view text, std::size_t limit = kExcerptBytes);

// The excerpt in single quotes, as messages quote a word of the input.
inline std::string quoted_excerpt(std::string_view text, std::size_t limit = kExcerptBytes) {
    // Built by append: "'" + string trips GCC 12's -Wrestrict false positive (GCC bug 105329).
    return std::string("'").append(excerpt(text, limit)).append("'");
}

// One character decoded from UTF-8.
struct Utf8Character {
    char32_t code_point = 0;
    std::size_t length = 0;  // bytes, 1 to 4
};

// The character that starts at byte `offset` of `text`, or nothing when the bytes there are not
// valid UTF-8 (RFC 3629): a stray continuation byte, a truncated sequence, an overlong form
// (C0 AF for '/'), a surrogate (U+D800..U+DFFF) or a code point above U+10FFFF.
std::optional<Utf8Character> decode_utf8_at(std::string_view text, std::size_t offset);

}  // namespace decas
