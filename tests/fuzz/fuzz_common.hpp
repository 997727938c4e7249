// fuzz_common.hpp -- what every libFuzzer target of tests/fuzz shares: the exception policy and
// property checks. A target's body runs inside run_guarded:
//   decas::InputError  expected on bad input: the input is rejected, nothing to report;
//   anything else      (another std::exception, InternalError, std::logic_error, an unknown
//                      exception) escaped a parser that documents only InputError: printed,
//                      then __builtin_trap(), so that libFuzzer saves the input as a crash.
// FUZZ_CHECK(condition, message) traps the same way when a property of an accepted input fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cxxabi.h>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "decas/kernel/errors.hpp"

namespace decas::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
    std::fprintf(stderr, "decas fuzz finding: %s\n", what.c_str());
    std::fflush(stderr);
    __builtin_trap();
}

inline std::string type_name(const std::type_info& type) {
    int status = 0;
    char* readable = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
    std::string name = status == 0 && readable ? readable : type.name();
    std::free(readable);
    return name;
}

template <class Body>
void run_guarded(Body&& body) {
    try {
        body();
    } catch (const decas::InputError&) {
        // Bad input, reported the documented way.
    } catch (const std::exception& error) {
        finding("escaped " + type_name(typeid(error)) + ": " + error.what());
    } catch (...) {
        finding("escaped an exception that is not a std::exception");
    }
}

inline std::string as_text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace decas::fuzz

#define FUZZ_CHECK(condition, message)                                                              \
    do {                                                                                            \
        if (!(condition)) ::decas::fuzz::finding(std::string("check failed: " #condition ": ") + (message)); \
    } while (0)
