// transport.hpp -- how the host library reaches a card (docs/card.md, "Host library"): one SPI
// transaction at a time, full duplex, the bytes clocked out on MOSI and those read on MISO.
// Implementations: SpidevTransport (Linux spidev, real hardware), and the simulated cards (the
// card model, the Verilated and the SystemC card) as they are built.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace decas::host {

class Transport {
public:
    virtual ~Transport() = default;
    // One transaction (CS low, mosi.size() bytes, CS high); returns as many MISO bytes.
    // Throws on a transport failure (std::system_error for an ioctl).
    virtual std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) = 0;
    // The longest transaction the transport takes, in bytes.
    virtual std::size_t max_transaction_bytes() const = 0;
    // Lets `seconds` pass between transactions (the host waiting for the card to move): a real
    // card's transport sleeps, a simulated card's clocks the card with CS high.
    virtual void idle(double seconds);
};

}  // namespace decas::host
