// trace.cpp -- where waveform traces go (dut.hpp): the file format the cores were verilated
// with, and the DECAS_TRACE environment variable.
#include <cstdlib>
#include <string>

#include "decas/sim/dut.hpp"

namespace decas::sim {

const char* trace_extension() {
#if defined(DECAS_SIM_TRACE_FST)
    return ".fst";
#elif defined(DECAS_SIM_TRACE_VCD)
    return ".vcd";
#else
    return "";
#endif
}

std::string trace_file_from_env(const std::string& name) {
    const char* value = std::getenv("DECAS_TRACE");
    if (value == nullptr || *value == '\0') return "";
    std::string file = value;
    const std::string key = "{name}";
    for (std::size_t at = file.find(key); at != std::string::npos; at = file.find(key, at + name.size())) {
        file.replace(at, key.size(), name);
    }
    return file;
}

}  // namespace decas::sim
