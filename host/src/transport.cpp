// transport.cpp -- the default of Transport::idle: the host sleeps, the card moves on its own.
#include "decas/host/transport.hpp"

#include <chrono>
#include <thread>

namespace decas::host {

void Transport::idle(double seconds) {
    if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
}

}  // namespace decas::host
