// notes.hpp -- facts about segments that a converter knows (G-code arcs, rational NURBS,
// pen-up moves) and the report carries: the importers produce them, the analysis copies them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace decas {

struct SegmentNote {
    std::optional<double> approximation_error;  // BLU, when the segment approximates the source
    std::string source;                          // e.g. "line 12" of the input file
    // Machine commands that came before this segment and are no motion (spindle, coolant,
    // dwell, tool change, messages, ...; the LinuxCNC G-code reader), each "line N: what";
    // the last segment also carries the ones after it.
    std::vector<std::string> machine;
    // Set when the planner cut the path's segment into pieces (decas::fit_to_m_max): the index of
    // the segment this piece belongs to, in the path as read.
    std::optional<int> piece_of;
};

}  // namespace decas
