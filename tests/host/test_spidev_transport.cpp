// The spidev transport without a device: errors name the device and the call; the ioctl
// structure's layout is checked against the kernel's header when the library compiles.
#include <string>
#include <system_error>

#include <gtest/gtest.h>

#include "decas/host/spidev_transport.hpp"

namespace decas::host {
namespace {

TEST(SpidevTransport, AMissingDeviceIsASystemErrorNamingIt) {
    try {
        SpidevTransport transport("/dev/spidev-decas-no-such-device", 1000000);
        FAIL() << "opened a device that does not exist";
    } catch (const std::system_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/dev/spidev-decas-no-such-device"), std::string::npos) << what;
        EXPECT_NE(what.find("cannot open"), std::string::npos) << what;
        EXPECT_EQ(e.code().value(), ENOENT);
    }
}

TEST(SpidevTransport, AFileThatIsNotSpidevFailsItsConfiguration) {
    // /dev/null opens, but the spidev ioctls fail on it: the error names the first one.
    try {
        SpidevTransport transport("/dev/null", 1000000);
        FAIL() << "configured /dev/null as an SPI device";
    } catch (const std::system_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("/dev/null: SPI_IOC_WR_MODE"), std::string::npos) << what;
    }
}

TEST(SpidevTransport, ASpeedOfZeroIsRefused) {
    EXPECT_THROW(SpidevTransport("/dev/null", 0), std::invalid_argument);
}

}  // namespace
}  // namespace decas::host
