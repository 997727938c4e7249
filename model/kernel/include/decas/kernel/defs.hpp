// defs.hpp -- shared constants (generated from rtl/decas_defs.vh) and the derived limits.
#pragma once

#include <cstdint>

#include <string>

#include "decas/kernel/defs_generated.hpp"

namespace decas {

constexpr int kMaxAxes = DECAS_MAX_AXES;
constexpr int kMaxDegree = DECAS_MAX_DEGREE;
constexpr int kMinM = DECAS_MIN_M;
constexpr int kModelMaxM = DECAS_MODEL_MAX_M;
constexpr int kCoreMaxM = DECAS_CORE_MAX_M;
constexpr std::int64_t kCoordLimit = std::int64_t{1} << DECAS_COORD_LIMIT_LOG2;  // BLU
constexpr int kMaxFractionBits = DECAS_MAX_FRACTION_BITS;
constexpr int kImportFractionBits = DECAS_IMPORT_FRACTION_BITS;
constexpr int kLoadWordBits = DECAS_LOAD_WORD_BITS;
// The segment tag the core reports on o_tag: the header's tag field, DECAS_HDR_TAG_BITS wide.
constexpr int kTagBits = DECAS_HDR_TAG_BITS;
constexpr std::uint32_t kTagMask = (std::uint32_t{1} << kTagBits) - 1;
// Reasons on the core's o_fault_code (0: no fault).
enum class FaultCode : int {
    None = DECAS_FAULT_NONE,
    PaperOverflow = DECAS_FAULT_PAPER_OVERFLOW,
    BadM = DECAS_FAULT_BAD_M,
    BadDegree = DECAS_FAULT_BAD_DEGREE,
    Velocity = DECAS_FAULT_VELOCITY,
};
// "paper-mode integrand overflow", "m outside 1 .. M_MAX", ...; "unknown fault code N" otherwise.
inline std::string fault_code_name(int code) {
    switch (code) {
        case DECAS_FAULT_NONE: return "no fault";
        case DECAS_FAULT_PAPER_OVERFLOW: return "paper-mode integrand overflow";
        case DECAS_FAULT_BAD_M: return "image header m outside 1 .. M_MAX";
        case DECAS_FAULT_VELOCITY: return "exact-mode D_1 beyond the velocity rule";
        case DECAS_FAULT_BAD_DEGREE: return "image header degree outside 1 .. DEGREE";
        default: return "unknown fault code " + std::to_string(code);
    }
}

enum class Mode { Exact = DECAS_MODE_EXACT, Paper = DECAS_MODE_PAPER };

const char* mode_name(Mode mode);
Mode parse_mode(const char* text);  // throws InputError

}  // namespace decas
