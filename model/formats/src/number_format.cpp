// number_format.cpp -- format_number (number_format.hpp).
#include "decas/formats/number_format.hpp"

#include <cstdio>

namespace decas {

std::string format_number(double value, int significant_digits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, value);
    return buffer;
}

}  // namespace decas
