// defs.cpp -- mode names (defs.hpp).
#include "decas/kernel/defs.hpp"

#include <string>

#include "decas/kernel/errors.hpp"

namespace decas {

const char* mode_name(Mode mode) {
    switch (mode) {
        case Mode::Exact: return "exact";
        case Mode::Paper: return "paper";
        case Mode::Rational: return "rational";
    }
    return "unknown";
}

Mode parse_mode(const char* text) {
    const std::string name(text);
    if (name == "exact") return Mode::Exact;
    if (name == "paper") return Mode::Paper;
    if (name == "rational") return Mode::Rational;
    throw InputError("unknown mode '" + name + "' (expected exact, paper or rational)");
}

}  // namespace decas
