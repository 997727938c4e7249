// message_text.hpp -- user text echoed in an error message: bounded and printable, so that a
// 1 MB word or a NUL byte in a file cannot flood or cut the message.
// Throws nothing (barring std::bad_alloc).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace decas {

constexpr std::size_t kEchoLimit = 60;  // bytes of user text a message repeats

// `text` in single quotes: at most `limit` bytes of it, then "..." when cut; bytes outside
// printable ASCII as \xHH, a backslash as \\ and a quote as \'.
std::string quote_user_text(std::string_view text, std::size_t limit = kEchoLimit);

}  // namespace decas
