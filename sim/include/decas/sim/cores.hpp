// cores.hpp -- the Verilated parameter sets built into this tree (generated registry:
// sim/CMakeLists.txt, DECAS_VCORE_SETS), sorted by degree, then axes, then mode.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "decas/kernel/core_config.hpp"
#include "decas/sim/dut.hpp"

namespace decas::sim {

struct CoreInfo {
    std::string name;  // e.g. "d3_a3_exact"; the library target is decas_vcore_<name>
    CoreParams params;
    std::unique_ptr<Dut> (*make)();

    CoreConfig config() const { return to_config(params); }
};

const std::vector<CoreInfo>& verilated_cores();
// nullptr when no core of that name exists.
const CoreInfo* find_core(const std::string& name);

}  // namespace decas::sim
