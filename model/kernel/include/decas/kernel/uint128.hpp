// uint128.hpp -- GCC/Clang's 128-bit unsigned integer, named once (it is an extension).
#pragma once

namespace decas {
__extension__ typedef unsigned __int128 uint128;
}  // namespace decas
