// spidev_transport.hpp -- the host link on Linux's spidev (/dev/spidevB.C): SPI mode 0, 8 bits
// per word, MSB first, one SPI_IOC_MESSAGE(1) per transaction so that CS stays low for the whole
// frame (docs/card.md, "Host link": a frame is one transaction). The card needs its clock at
// least 4x the SPI clock.
//
// Errors: the constructor throws std::invalid_argument for a speed of 0, and std::system_error
// naming the device and the call for a device that cannot be opened or configured; transfer
// throws std::system_error naming the device when the ioctl fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "decas/host/transport.hpp"

namespace decas::host {

class SpidevTransport final : public Transport {
public:
    SpidevTransport(const std::string& device, std::uint32_t speed_hz);
    ~SpidevTransport() override;
    SpidevTransport(const SpidevTransport&) = delete;
    SpidevTransport& operator=(const SpidevTransport&) = delete;

    std::vector<std::uint8_t> transfer(std::span<const std::uint8_t> mosi) override;
    // spidev's per-transfer buffer (/sys/module/spidev/parameters/bufsiz, else 4096 bytes).
    std::size_t max_transaction_bytes() const override;

    const std::string& device() const { return device_; }
    std::uint32_t speed_hz() const { return speed_hz_; }

private:
    std::string device_;
    std::uint32_t speed_hz_;
    int fd_ = -1;
    std::size_t bufsiz_ = 4096;
};

}  // namespace decas::host
