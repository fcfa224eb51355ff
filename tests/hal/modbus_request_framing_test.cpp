// Where a buffered Modbus request ends: over TCP by the MBAP length, over RTU by the
// function code, as the server needs it to buffer requests that arrive a byte at a time.
#include "hal/modbus/request_framing.h"

#include <gtest/gtest.h>
#include <vector>

namespace starbench::hal::modbus {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Status = FrameScan::Status;

FrameScan tcp(const Bytes &b) { return scanTcpRequest(b.data(), b.size()); }
FrameScan rtu(const Bytes &b) { return scanRtuRequest(b.data(), b.size()); }

TEST(ModbusRequestFraming, aTcpRequestIsWholeOnlyOnceItsLastByteHasArrived)
{
    const Bytes read = {0, 1, 0, 0, 0, 6, 1, 4, 0, 0, 0, 2};  // read input registers 0..1
    for (std::size_t n = 0; n < read.size(); ++n)
        EXPECT_EQ(tcp(Bytes(read.begin(), read.begin() + static_cast<long>(n))).status, Status::NeedMore) << n;
    Bytes two = read;
    two.insert(two.end(), read.begin(), read.end());  // a second request right behind it
    const FrameScan whole = tcp(two);
    EXPECT_EQ(whole.status, Status::Complete);
    EXPECT_EQ(whole.length, 12u);
    EXPECT_TRUE(whole.why.empty());
    // Write multiple registers: 2 registers, 4 data bytes.
    const FrameScan write = tcp({0, 2, 0, 0, 0, 11, 1, 16, 0, 0, 0, 2, 4, 0, 1, 0, 2});
    EXPECT_EQ(write.status, Status::Complete);
    EXPECT_EQ(write.length, 17u);
}

TEST(ModbusRequestFraming, aTcpHeaderThatLosesTheFramingIsBadAndAWrongLengthIsMalformed)
{
    const FrameScan protocol = tcp({0, 1, 0, 7, 0, 6, 1, 4, 0, 0, 0, 2});
    EXPECT_EQ(protocol.status, Status::Bad);
    EXPECT_EQ(protocol.why, "protocol identifier 7, expected 0");
    EXPECT_EQ(tcp({0, 1, 0, 0, 1, 0, 1}).status, Status::Bad);  // length 256
    EXPECT_EQ(tcp({0, 1, 0, 0, 0, 1, 1}).status, Status::Bad);  // length 1: no function code
    // Framed by the MBAP length, but a read request of 3 bytes: answered as malformed.
    const FrameScan short_read = tcp({0, 1, 0, 0, 0, 4, 1, 4, 0, 0});
    EXPECT_EQ(short_read.status, Status::Complete);
    EXPECT_EQ(short_read.length, 10u);
    EXPECT_EQ(short_read.why, "function 4 in a 3-byte PDU, 5 expected");
    // A function whose layout is not known here is framed by the MBAP length alone.
    const FrameScan unknown = tcp({0, 1, 0, 0, 0, 5, 1, 0x2B, 0x0E, 1, 0});
    EXPECT_EQ(unknown.status, Status::Complete);
    EXPECT_EQ(unknown.length, 11u);
    EXPECT_TRUE(unknown.why.empty());
}

TEST(ModbusRequestFraming, anRtuRequestEndsWhereItsFunctionSaysAndCarriesItsCrc)
{
    const Bytes read = {1, 3, 0, 0, 0, 0x0A, 0xC5, 0xCD};  // the textbook frame
    EXPECT_EQ(modbusCrc16(read.data(), 6), 0xCDC5);
    EXPECT_TRUE(rtuCrcMatches(read.data(), read.size()));
    Bytes noisy = read;
    noisy[3] ^= 1;
    EXPECT_FALSE(rtuCrcMatches(noisy.data(), noisy.size()));
    EXPECT_EQ(rtu(Bytes(read.begin(), read.begin() + 7)).status, Status::NeedMore);
    EXPECT_EQ(rtu(read).length, 8u);
    // Write multiple coils: the byte count (1) comes before the data; length unknown until then.
    EXPECT_EQ(rtu({1, 15, 0, 0, 0, 3}).status, Status::NeedMore);
    const FrameScan coils = rtu({1, 15, 0, 0, 0, 3, 1, 5, 0xAA, 0xBB});
    EXPECT_EQ(coils.status, Status::Complete);
    EXPECT_EQ(coils.length, 10u);
    // Write and read registers announcing 255 data bytes: longer than an RTU frame.
    EXPECT_EQ(rtu({1, 23, 0, 0, 0, 1, 0, 0, 0, 1, 255}).status, Status::Bad);
}

} // namespace
} // namespace starbench::hal::modbus
