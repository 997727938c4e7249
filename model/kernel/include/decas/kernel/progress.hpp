// progress.hpp -- how long work reports how far it is: called now and then with (done, total)
// in the work's own units (iterations, step records, input bytes); the command prints it on a
// terminal. Empty: no reports. Used by every layer that runs long.
#pragma once

#include <cstddef>
#include <functional>

namespace decas {

using Progress = std::function<void(std::size_t done, std::size_t total)>;

}  // namespace decas
