// number_text.hpp -- a double as message text (private to the planner): ten significant
// digits, so that 1e-30 does not read "0.000000" and NaN and infinities read "nan" and "inf".
#pragma once

#include <cstdio>
#include <string>

namespace decas::planner {

inline std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

}  // namespace decas::planner
