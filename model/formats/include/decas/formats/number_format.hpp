// number_format.hpp -- decimal text of a double for the files decas writes (SVG plot
// coordinates, SVG path data built by the importer). Throws nothing.
#pragma once

#include <string>

namespace decas {

// `value` with at most `significant_digits` significant digits, as printf's %g writes it
// (17 digits round-trip any double).
std::string format_number(double value, int significant_digits);

}  // namespace decas
