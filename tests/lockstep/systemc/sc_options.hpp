// sc_options.hpp -- the command line of the SystemC lockstep benches: [--seed S] [--segments N].
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace decas::tb {

struct ScOptions {
    std::uint64_t seed = 1;
    std::uint64_t segments = 0;
};

// Reads the options into `options` (its segments is the default). Prints the usage and returns
// false for anything else.
inline bool parse_sc_options(int argc, char* argv[], ScOptions& options) {
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        if (key == "--seed" && i + 1 < argc) {
            options.seed = std::strtoull(argv[++i], nullptr, 0);
        } else if (key == "--segments" && i + 1 < argc) {
            options.segments = std::strtoull(argv[++i], nullptr, 0);
        } else {
            std::fprintf(stderr, "usage: %s [--seed S] [--segments N]\n", argv[0]);
            return false;
        }
    }
    return true;
}

}  // namespace decas::tb
