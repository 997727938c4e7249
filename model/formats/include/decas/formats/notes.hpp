// notes.hpp -- facts about segments that a converter knows (G-code arcs, rational NURBS,
// pen-up moves) and the report carries: the importers produce them, the analysis copies them.
#pragma once

#include <optional>
#include <string>

namespace decas {

struct SegmentNote {
    std::optional<double> approximation_error;  // BLU, when the segment approximates the source
    std::string source;                          // e.g. "line 12" of the input file
};

}  // namespace decas
