// defs.cpp -- mode names (defs.hpp).
#include "decas/kernel/defs.hpp"

#include <string>

#include "decas/kernel/errors.hpp"

namespace decas {

const char* mode_name(Mode mode) { return mode == Mode::Exact ? "exact" : "paper"; }

Mode parse_mode(const char* text) {
    const std::string name(text);
    if (name == "exact") return Mode::Exact;
    if (name == "paper") return Mode::Paper;
    throw InputError("unknown mode '" + name + "' (expected exact or paper)");
}

}  // namespace decas
