// spidev_transport.cpp -- SpidevTransport on the kernel's spidev ABI (<linux/spi/spidev.h>).
#include "decas/host/spidev_transport.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace decas::host {

// The kernel's ABI: struct spi_ioc_transfer is 32 bytes, its buffers are 64-bit addresses.
static_assert(sizeof(spi_ioc_transfer) == 32, "struct spi_ioc_transfer is not the kernel's 32-byte layout");
static_assert(sizeof(spi_ioc_transfer::tx_buf) == 8 && sizeof(spi_ioc_transfer::rx_buf) == 8);

namespace {

[[noreturn]] void fail(const std::string& device, const char* what) {
    const int error = errno;
    throw std::system_error(error, std::generic_category(), device + ": " + what);
}

}  // namespace

SpidevTransport::SpidevTransport(const std::string& device, std::uint32_t speed_hz) : device_(device), speed_hz_(speed_hz) {
    if (speed_hz == 0) throw std::invalid_argument(device + ": the SPI speed must be above 0 Hz");
    fd_ = ::open(device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd_ < 0) fail(device, "cannot open the spidev device");
    // spidev refuses a transfer above its buffer (module parameter bufsiz, 4096 by default).
    if (std::FILE* f = std::fopen("/sys/module/spidev/parameters/bufsiz", "r")) {
        unsigned long value = 0;
        if (std::fscanf(f, "%lu", &value) == 1 && value > 0) bufsiz_ = value;
        std::fclose(f);
    }
    std::uint8_t mode = SPI_MODE_0;
    std::uint8_t bits = 8;
    std::uint8_t lsb_first = 0;
    const char* failed = nullptr;
    if (::ioctl(fd_, SPI_IOC_WR_MODE, &mode) < 0) failed = "SPI_IOC_WR_MODE (mode 0)";
    else if (::ioctl(fd_, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0) failed = "SPI_IOC_WR_BITS_PER_WORD (8)";
    else if (::ioctl(fd_, SPI_IOC_WR_LSB_FIRST, &lsb_first) < 0) failed = "SPI_IOC_WR_LSB_FIRST (MSB first)";
    else if (::ioctl(fd_, SPI_IOC_WR_MAX_SPEED_HZ, &speed_hz_) < 0) failed = "SPI_IOC_WR_MAX_SPEED_HZ";
    if (failed) {
        const int error = errno;
        ::close(fd_);
        fd_ = -1;
        errno = error;
        fail(device, failed);
    }
}

std::size_t SpidevTransport::max_transaction_bytes() const { return bufsiz_; }

SpidevTransport::~SpidevTransport() {
    if (fd_ >= 0) ::close(fd_);
}

std::vector<std::uint8_t> SpidevTransport::transfer(std::span<const std::uint8_t> mosi) {
    std::vector<std::uint8_t> miso(mosi.size(), 0);
    if (mosi.empty()) return miso;
    if (mosi.size() > max_transaction_bytes()) {
        throw std::invalid_argument(device_ + ": a transaction of " + std::to_string(mosi.size()) +
                                    " bytes is above spidev's buffer of " + std::to_string(max_transaction_bytes()) +
                                    " bytes (module parameter spidev.bufsiz)");
    }
    spi_ioc_transfer xfer;
    std::memset(&xfer, 0, sizeof xfer);
    xfer.tx_buf = reinterpret_cast<std::uintptr_t>(mosi.data());
    xfer.rx_buf = reinterpret_cast<std::uintptr_t>(miso.data());
    xfer.len = static_cast<std::uint32_t>(mosi.size());
    xfer.speed_hz = speed_hz_;
    xfer.bits_per_word = 8;
    xfer.cs_change = 0;  // CS rises after the transfer: one frame, one transaction
    if (::ioctl(fd_, SPI_IOC_MESSAGE(1), &xfer) < 0) fail(device_, "SPI_IOC_MESSAGE");
    return miso;
}

}  // namespace decas::host
