// The genicam backend's pure parts: pixel unpacking, the device-clock map and the
// configuration's checks. No camera needed.
#include "hal/camera/genicam_config.h"
#include "hal/camera/genicam_pixels.h"
#include "hal/camera/genicam_trigger_names.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace starbench::hal {
namespace {

TEST(GenicamPixels, mono8AndMono16KeepTheCamerasAdu)
{
    const std::vector<std::uint8_t> mono8{0, 17, 255, 128};
    EXPECT_EQ(unpackGenicamPixels("Mono8", mono8.data(), mono8.size(), 2, 2), (std::vector<std::uint16_t>{0, 17, 255, 128}));
    const std::vector<std::uint8_t> mono16{0x34, 0x12, 0xFF, 0xFF};  // little endian
    EXPECT_EQ(unpackGenicamPixels("Mono16", mono16.data(), mono16.size(), 2, 1), (std::vector<std::uint16_t>{0x1234, 0xFFFF}));
}

TEST(GenicamPixels, mono12MasksItsContainer)
{
    const std::vector<std::uint8_t> mono12{0xFF, 0x0F, 0xFF, 0xFF};
    EXPECT_EQ(unpackGenicamPixels("Mono12", mono12.data(), mono12.size(), 2, 1), (std::vector<std::uint16_t>{0x0FFF, 0x0FFF}));
}

TEST(GenicamPixels, packedTwelveBitFormatsUnpackBothLayouts)
{
    // Pixels 0xABC and 0x123. PFNC Mono12p: low bits first, 0xBC | (0x3 << 4 | 0xA), 0x12.
    const std::vector<std::uint8_t> pfnc{0xBC, 0x3A, 0x12};
    EXPECT_EQ(unpackGenicamPixels("Mono12p", pfnc.data(), pfnc.size(), 2, 1), (std::vector<std::uint16_t>{0xABC, 0x123}));
    // GigE Vision Mono12Packed: high bytes first, the low nibbles between: 0xAB, 0x3C, 0x12.
    const std::vector<std::uint8_t> gev{0xAB, 0x3C, 0x12};
    EXPECT_EQ(unpackGenicamPixels("Mono12Packed", gev.data(), gev.size(), 2, 1), (std::vector<std::uint16_t>{0xABC, 0x123}));
    // An odd pixel count ends on half a group.
    const std::vector<std::uint8_t> odd{0xBC, 0x3A, 0x12, 0x45, 0x06};
    EXPECT_EQ(unpackGenicamPixels("Mono12p", odd.data(), odd.size(), 3, 1), (std::vector<std::uint16_t>{0xABC, 0x123, 0x645}));
    EXPECT_EQ(genicamImageBytes("Mono12p", 3, 1), 5u);
}

TEST(GenicamPixels, aShortBufferOrUnknownFormatIsRefusedByName)
{
    const std::vector<std::uint8_t> bytes(7);
    try {
        unpackGenicamPixels("Mono16", bytes.data(), bytes.size(), 2, 2);
        FAIL() << "a short buffer was read";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("needs 8 bytes"), std::string::npos) << e.what();
    }
    EXPECT_THROW(unpackGenicamPixels("RGB8", bytes.data(), bytes.size(), 1, 1), std::invalid_argument);
    EXPECT_THROW(unpackGenicamPixels("Mono8", bytes.data(), bytes.size(), 0, 1), std::invalid_argument);
}

TEST(DeviceClockMap, mapsStampsOntoTheBenchClockWithTheLeastLatency)
{
    // Device clock = bench + 1000 s; latencies after the exposure's end vary 2 .. 9 ms.
    DeviceClockMap map(16);
    const double exposure_s = 0.010;
    const double latencies_s[] = {0.009, 0.004, 0.002, 0.007, 0.003};
    for (int i = 0; i < 5; ++i) {
        const double start_bench_s = 10.0 + 0.1 * i;
        const auto device_ns = static_cast<std::uint64_t>((start_bench_s + 1000.0) * 1e9);
        const double arrival_s = start_bench_s + exposure_s + latencies_s[i];
        const double mapped_s = map.exposureStartS(device_ns, arrival_s, exposure_s);
        EXPECT_LE(mapped_s + exposure_s, arrival_s + 1e-9);  // never after the frame could have ended
        if (i >= 2) {  // the 2 ms frame has been seen: that is the offset's latency
            EXPECT_NEAR(mapped_s, start_bench_s + 0.002, 1e-6);
        }
    }
    EXPECT_NEAR(map.offsetS(), -1000.0 + 0.002, 1e-6);
    EXPECT_NEAR(map.lastLatencyS(), 0.001, 1e-6);  // 3 ms latency, 2 ms of it in the offset
}

TEST(DeviceClockMap, followsADriftingDeviceClockOverItsWindow)
{
    DeviceClockMap map(8);
    double mapped_s = 0.0;
    // The device clock runs 100 ppm slow: over 1000 frames the offset moves 10 ms, and a
    // minimum over the whole life would hold the first frame's. Over 8 frames it lags 70 us.
    for (int i = 0; i < 1000; ++i) {
        const double start_s = 0.1 * i;
        const auto device_ns = static_cast<std::uint64_t>((start_s * 0.9999 + 5.0) * 1e9);
        mapped_s = map.exposureStartS(device_ns, start_s + 0.001, 0.0);
    }
    EXPECT_NEAR(mapped_s, 99.9 + 0.001, 1e-4);
}

TEST(DeviceClockMap, anUnstampedFrameIsTimedByItsArrival)
{
    DeviceClockMap map;
    EXPECT_DOUBLE_EQ(map.exposureStartS(0, 5.0, 0.2), 4.8);
}

TEST(GenicamConversionGain, aDecibelGainDividesTheConversionGainByItsAmplitudeFactor)
{
    const GenicamConversionGain k{0.8, 6.0, GenicamGainScale::Db};
    EXPECT_DOUBLE_EQ(k.ePerAduAt(6.0), 0.8);
    EXPECT_NEAR(k.ePerAduAt(26.0), 0.08, 1e-12);   // +20 dB: ten times the signal per electron
    EXPECT_NEAR(k.ePerAduAt(0.0), 0.8 * std::pow(10.0, 0.3), 1e-12);
    EXPECT_NEAR(k.ePerAduAt(12.0206), 0.4, 1e-4);  // +6.02 dB halves it
    EXPECT_NEAR(k.deviceGainFor(0.08), 26.0, 1e-12);
    EXPECT_NEAR(k.deviceGainFor(0.4), 6.0 + 20.0 * std::log10(2.0), 1e-12);
    for (double g : {-3.0, 0.0, 6.0, 17.5, 40.0})
        EXPECT_NEAR(k.deviceGainFor(k.ePerAduAt(g)), g, 1e-9);
    EXPECT_TRUE(std::isnan(k.deviceGainFor(0.0)));
    EXPECT_TRUE(std::isnan(k.deviceGainFor(-1.0)));
}

TEST(GenicamConversionGain, aLinearGainDividesTheConversionGainByItsRatio)
{
    const GenicamConversionGain k{4.0, 1.0, GenicamGainScale::Linear};
    EXPECT_DOUBLE_EQ(k.ePerAduAt(1.0), 4.0);
    EXPECT_DOUBLE_EQ(k.ePerAduAt(2.0), 2.0);
    EXPECT_DOUBLE_EQ(k.ePerAduAt(8.0), 0.5);
    EXPECT_DOUBLE_EQ(k.deviceGainFor(2.0), 2.0);
    EXPECT_DOUBLE_EQ(k.deviceGainFor(0.4), 10.0);
    EXPECT_TRUE(std::isnan(k.ePerAduAt(0.0)));   // no conversion gain at a gain of 0
    EXPECT_TRUE(std::isnan(k.ePerAduAt(-2.0)));
    EXPECT_TRUE(std::isnan(k.deviceGainFor(0.0)));
}

TEST(GenicamConfig, eachBadFieldIsNamed)
{
    const auto field_of = [](GenicamConfig c) {
        try {
            c.validate();
        } catch (const std::invalid_argument &e) {
            return std::string(e.what());
        }
        return std::string("valid");
    };
    GenicamConfig good;
    good.device = "Aravis-Fake-GV01";
    good.field_of_view_deg = 20.0;
    good.conversion_gain = GenicamConversionGain{2.0, 0.0, GenicamGainScale::Db};
    EXPECT_EQ(field_of(good), "valid");
    GenicamConfig c = good;
    c.conversion_gain.reset();
    EXPECT_NE(field_of(c).find("genicam Aravis-Fake-GV01: conversion_gain: expected the camera's e-/ADU at one gain"),
              std::string::npos)
        << field_of(c);
    c = good;
    c.conversion_gain->e_per_adu = -1.0;
    EXPECT_NE(field_of(c).find("conversion_gain.e_per_adu: expected a number above 0 e-/ADU, got -1"), std::string::npos) << field_of(c);
    c = good;
    c.conversion_gain->scale = GenicamGainScale::Linear;  // at_gain 0
    EXPECT_NE(field_of(c).find("conversion_gain.at_gain: expected a gain above 0"), std::string::npos) << field_of(c);
    c = good;
    c.device.clear();
    EXPECT_NE(field_of(c).find("genicam (no device): device: expected the camera's Aravis id, serial number or IP "
                               "address"),
              std::string::npos);
    c = good;
    c.field_of_view_deg = 0.0;
    EXPECT_NE(field_of(c).find("genicam Aravis-Fake-GV01: field_of_view_deg:"), std::string::npos);
    c = good;
    c.pixel_format = "BayerRG8";
    EXPECT_NE(field_of(c).find("pixel_format: expected a pixel format that is read, one of Mono16, Mono12, Mono12p, "
                               "Mono12Packed, Mono8, got \"BayerRG8\""),
              std::string::npos)
        << field_of(c);
    c = good;
    c.region = GenicamRegion{0, 0, 0, 10};
    EXPECT_NE(field_of(c).find("region:"), std::string::npos);
    c = good;
    c.binning_vertical = 0;
    EXPECT_NE(field_of(c).find("binning_vertical:"), std::string::npos);
    c = good;
    c.buffer_count = 1;
    EXPECT_NE(field_of(c).find("buffer_count:"), std::string::npos);
    c = good;
    c.trigger = GenicamTrigger::Software;
    c.frame_rate_hz = 10.0;
    EXPECT_NE(field_of(c).find("frame_rate_hz: expected no frame rate (it applies to a free-running camera only), got a frame rate "
                                     "with trigger software"), std::string::npos);
    EXPECT_EQ(genicamTriggerFromName("hardware"), GenicamTrigger::Hardware);
    EXPECT_FALSE(genicamTriggerFromName("external").has_value());
    for (GenicamTrigger t : kGenicamTriggerNames.values())
        EXPECT_EQ(genicamTriggerFromName(genicamTriggerName(t)), t);
}

} // namespace
} // namespace starbench::hal
