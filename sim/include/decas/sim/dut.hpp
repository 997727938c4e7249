// dut.hpp -- the pins of decas_core as seen by the testbenches, and the abstract device under
// test. Harness<V> (harness.hpp) implements Dut for one Verilated class; the lockstep engine,
// the soak, and the verilator backend work on Dut& so that they are compiled once, not once
// per parameter set.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "decas/kernel/core_config.hpp"
#include "decas/kernel/defs.hpp"

namespace decas::sim {

// The parameters a Verilated core was built with (the -G values of its verilate() call).
struct CoreParams {
    int degree = 3;
    int axes = 3;
    int m_max = 20;
    Mode mode = Mode::Exact;
    int frac_bits = 0;  // FRAC_BITS: fraction bits of the control points (exact and rational mode)
    int weight_bits = kDefaultWeightBits;  // WEIGHT_BITS (rational mode; the RTL's default)
};

// The model's view of the same core (widths, words per segment, load image).
inline CoreConfig to_config(const CoreParams& params) {
    CoreConfig c;
    c.degree = params.degree;
    c.axes = params.axes;
    c.m_max = params.m_max;
    c.mode = params.mode;
    c.frac_bits = params.frac_bits;
    c.weight_bits = params.weight_bits;
    return c;
}

// Inputs of decas_core, applied before a rising edge (i_clk is the harness's business).
struct DutInputs {
    bool reset = false;
    bool ld_valid = false;
    std::uint32_t ld_data = 0;
    bool ld_last = false;  // i_ld_last: ld_data is the last word of its image
    bool ce = false;
};

// Outputs of decas_core. The registered ones (tick .. fault) describe the last edge;
// ld_ready, busy and pending are the values before the next edge.
struct DutOutputs {
    bool ld_ready = false;
    bool tick = false;
    std::uint32_t step = 0;  // bit a: axis a stepped
    std::uint32_t dir = 0;   // bit a: axis a stepped in the negative direction
    std::uint32_t tag = 0;
    bool seg_last = false;
    bool busy = false;
    bool pending = false;
    bool fault = false;
    int fault_code = 0;  // DECAS_FAULT_* (decas::FaultCode)
    int ld_errors = 0;   // o_ld_errors: rejected load frames (saturating)
};

class Dut {
public:
    virtual ~Dut() = default;
    virtual const CoreParams& params() const = 0;
    virtual const std::string& name() const = 0;
    // Words of one segment image as the RTL counts them (its public localparam
    // WORDS_PER_SEGMENT), or -1 when the RTL does not expose it.
    virtual int rtl_words_per_segment() const = 0;
    // The exact-mode register widths as the RTL has them (public localparams X_WIDTH = S+1 and
    // DIFF_WIDTH = S+2, S = DEGREE*M_MAX + FRAC_BITS), or -1 when the RTL does not expose them.
    virtual int rtl_x_width() const = 0;
    virtual int rtl_diff_width() const = 0;
    // Rational mode (docs/algorithm.md 7.4): the register width WR as the RTL has it (public
    // localparam RATIONAL_WIDTH = S + WEIGHT_BITS + 3), or -1 when not exposed.
    virtual int rtl_rational_width() const = 0;
    // Rational mode: the registers as held, V_0 .. V_N then T_0 .. T_N of every axis, WR bits
    // each, packed (register k at bits [k*WR, (k+1)*WR)), in 32-bit words, least significant
    // first (decas_core's rational_state, /*verilator public_flat_rd*/). Empty when not exposed.
    virtual std::vector<std::uint32_t> rational_state() const = 0;

    virtual void set_inputs(const DutInputs& inputs) = 0;
    virtual void eval() = 0;               // settle combinational outputs (clock low)
    virtual void tick() = 0;               // one full clock: rising edge, then falling edge
    virtual DutOutputs outputs() const = 0;
    // Holds i_reset high (all other inputs low) for `cycles` clocks, then releases it.
    virtual void reset(int cycles = 2) = 0;
    virtual std::uint64_t cycles() const = 0;  // rising edges so far

    // Waveform tracing (VCD or FST, as the cores were verilated; see trace_extension()).
    // open_trace returns false when the cores were built without tracing.
    virtual bool open_trace(const std::string& filename) = 0;
    virtual void flush_trace() = 0;
    virtual void close_trace() = 0;
    virtual bool tracing() const = 0;
};

// ".vcd", ".fst", or "" when the cores were verilated without tracing.
const char* trace_extension();

// The trace file named by the environment variable DECAS_TRACE, with "{name}" replaced by
// `name` (so that concurrent tests do not write the same file), or "" when it is not set.
std::string trace_file_from_env(const std::string& name);

}  // namespace decas::sim
