// governed.hpp -- the pins of decas_governed_core (decas_core in exact mode and the feed
// governor, docs/governor.md) as the simulation layer sees them, the abstract governed device,
// and the registry of the governed cores verilated into this tree (DECAS_GOVERNED_SETS,
// sim/CMakeLists.txt). GovernedHarness<V> (governed_harness.hpp) implements GovernedDut.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "decas/sim/dut.hpp"

namespace decas::sim {

// Inputs applied before a rising edge: the core's load port and the governor's profile port.
// The core's i_ce is the governor's (inside the RTL).
struct GovernedInputs {
    bool reset = false;
    bool ld_valid = false;
    std::uint32_t ld_data = 0;
    bool ld_last = false;
    bool gv_valid = false;   // i_gv_valid: a word of a governor profile (docs/governor.md 4)
    std::uint32_t gv_data = 0;
    bool gv_last = false;
    bool enable = true;      // i_enable: low holds the governor (nothing fires, nothing moves)
    bool feed_hold = false;  // i_feed_hold: the governor ramps its feed down to 0
};

// Outputs. `core` as DutOutputs (its ld_ready, busy, pending: before the next edge); the
// governor's decision and registers before the next edge; its fault registered.
struct GovernedOutputs {
    DutOutputs core;
    bool gv_ready = false;   // o_gv_ready
    bool ce = false;         // o_ce: the governor raises the core's i_ce at this clock
    std::uint64_t feed = 0;  // o_feed: V
    std::uint64_t budget = 0;  // o_budget: B, BW bits two's complement (not sign-extended)
    std::uint64_t norm = 0;  // o_norm: c
    bool gv_fault = false;
    int gv_fault_code = 0;   // DECAS_GOV_FAULT_*
    int gv_ld_errors = 0;    // rejected profile frames (saturating)
};

class GovernedDut {
public:
    virtual ~GovernedDut() = default;
    virtual const CoreParams& params() const = 0;  // mode is always Exact
    virtual const std::string& name() const = 0;
    virtual void set_inputs(const GovernedInputs& inputs) = 0;
    virtual void eval() = 0;   // settle combinational outputs (clock low)
    virtual void tick() = 0;   // rising edge, then falling edge
    virtual GovernedOutputs outputs() const = 0;
    virtual void reset(int cycles = 2) = 0;
    virtual std::uint64_t cycles() const = 0;
    virtual bool open_trace(const std::string& filename) = 0;
    virtual void flush_trace() = 0;
    virtual void close_trace() = 0;
};

struct GovernedCoreInfo {
    std::string name;  // e.g. "governed_d3_a3"
    CoreParams params;
    std::unique_ptr<GovernedDut> (*make)();
    CoreConfig config() const { return to_config(params); }
};

const std::vector<GovernedCoreInfo>& governed_cores();

}  // namespace decas::sim
