// sc_core_outputs.hpp -- the SystemC checkers' view of decas_core's outputs: reads the sc_in
// ports a checker module declares with the core's port names into a DutOutputs.
#pragma once

#include "lockstep.hpp"

namespace decas::tb {

template <class Checker>
DutOutputs read_core_outputs(const Checker& c) {
    DutOutputs out;
    out.ld_ready = c.o_ld_ready.read();
    out.tick = c.o_tick.read();
    out.step = c.o_step.read();
    out.dir = c.o_dir.read();
    out.tag = c.o_tag.read();
    out.seg_last = c.o_seg_last.read();
    out.busy = c.o_busy.read();
    out.pending = c.o_pending.read();
    out.fault = c.o_fault.read();
    out.fault_code = static_cast<int>(c.o_fault_code.read());
    out.ld_errors = static_cast<int>(c.o_ld_errors.read());
    return out;
}

}  // namespace decas::tb
