// exit_status.hpp -- the one mapping from the error model (decas/kernel/errors.hpp,
// docs/errors.md) to the command's exit status and message.
#pragma once

#include <cstdio>
#include <exception>
#include <new>

#include "decas/kernel/errors.hpp"

namespace decas::app {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // an output could not be written, or decas itself failed
constexpr int kExitInput = 2;    // bad input or usage

// Runs `body` (which returns an exit status) and turns what it throws into a message on
// stderr and the exit status of docs/errors.md.
template <typename Body>
int run_guarded(Body&& body) {
    try {
        return body();
    } catch (const InputError& error) {
        std::fprintf(stderr, "decas: error: %s\n", error.what());
        return kExitInput;
    } catch (const OutputError& error) {
        std::fprintf(stderr, "decas: cannot write: %s\n", error.what());
        return kExitFailure;
    } catch (const DeviceError& error) {
        std::fprintf(stderr, "decas: card: %s\n", error.what());
        return kExitFailure;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "decas: out of memory\n");
        return kExitFailure;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "decas: internal error: %s\n", error.what());
        return kExitFailure;
    }
}

}  // namespace decas::app
