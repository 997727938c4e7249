// errors.hpp -- the error model of every decas library (docs/errors.md).
//
//   InputError     the user's input is wrong: the message names the file, line, segment or
//                  option. The command exits with status 2.
//   OutputError    an output cannot be written: the message names the path and the reason.
//                  Nothing is left half written. The command exits with status 1.
//   InternalError  decas itself failed (a backend disagreed with the model, a library could not
//                  start). The command exits with status 1.
//   DeviceError    a motion card cannot be used (its device, its link, its answers). Exit 1.
//   std::logic_error and its subclasses (std::invalid_argument, std::out_of_range): a caller
//                  broke a documented precondition, i.e. a bug. Exit status 1.
// Each header says which of these its functions throw. No decas function uses an exception to
// report an expected outcome: where a caller needs to ask, a query function answers.
#pragma once

#include <stdexcept>
#include <string>

namespace decas {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

class OutputError : public std::runtime_error {
public:
    explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

class InternalError : public std::runtime_error {
public:
    explicit InternalError(const std::string& message) : std::runtime_error(message) {}
};

// A motion card cannot be used (decas stream): its device does not open or take the SPI
// settings, the link fails, the card answers a command with an error or is built otherwise
// than the program needs.
class DeviceError : public std::runtime_error {
public:
    explicit DeviceError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace decas
