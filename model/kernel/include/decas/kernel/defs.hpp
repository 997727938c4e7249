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
constexpr int kMaxWeightBits = DECAS_MAX_WEIGHT_BITS;
constexpr std::int64_t kMaxWeight = (std::int64_t{1} << kMaxWeightBits) - 1;
constexpr int kDefaultWeightBits = DECAS_DEFAULT_WEIGHT_BITS;
constexpr int kImportWeightOneLog2 = DECAS_IMPORT_WEIGHT_ONE_LOG2;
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
    Rational = DECAS_FAULT_RATIONAL,
};
// "paper-mode integrand overflow", "m outside 1 .. M_MAX", ...; "unknown fault code N" otherwise.
inline std::string fault_code_name(int code) {
    switch (code) {
        case DECAS_FAULT_NONE: return "no fault";
        case DECAS_FAULT_PAPER_OVERFLOW: return "paper-mode integrand overflow";
        case DECAS_FAULT_BAD_M: return "image header m outside 1 .. M_MAX";
        case DECAS_FAULT_VELOCITY: return "exact-mode D_1 beyond the velocity rule";
        case DECAS_FAULT_BAD_DEGREE: return "image header degree outside 1 .. DEGREE";
        case DECAS_FAULT_RATIONAL: return "rational-mode remainder outside [-V, 2V) (two steps needed, or a corrupt image)";
        default: return "unknown fault code " + std::to_string(code);
    }
}

// Exact: exact landing (section 4; rational segments by section 7). Paper: the published method.
// Rational: every segment through the rational arithmetic of section 7 (what a rational core
// runs; the same steps as Exact). Everything but the cascade treats Rational as Exact.
enum class Mode { Exact = DECAS_MODE_EXACT, Paper = DECAS_MODE_PAPER, Rational = DECAS_MODE_RATIONAL };
inline bool lands_exactly(Mode mode) { return mode != Mode::Paper; }

const char* mode_name(Mode mode);
Mode parse_mode(const char* text);  // throws InputError

}  // namespace decas
