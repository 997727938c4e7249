// cores.cpp -- lookup in the registry of verilated cores (the list itself is generated).
#include "decas/sim/cores.hpp"

namespace decas::sim {

const CoreInfo* find_core(const std::string& name) {
    for (const CoreInfo& core : verilated_cores()) {
        if (core.name == name) return &core;
    }
    return nullptr;
}

}  // namespace decas::sim
