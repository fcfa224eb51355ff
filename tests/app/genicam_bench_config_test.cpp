// The "genicam" star sensor in a bench file: every key read, each bad one named.
#include "app/bench_config.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <variant>

namespace starbench::app {
namespace {

QByteArray benchWith(const std::string &sensor)
{
    return QByteArray::fromStdString(R"({"schema": "starbench.bench", "version": 1, "device_test": true, "devices": {
        "turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"}, "environment": {"backend": "sim"},
        "star_sensor": )" + sensor + "}}");
}

std::string errorOf(const std::string &sensor)
{
    try {
        parseBenchConfig(benchWith(sensor), "lab.json");
    } catch (const std::invalid_argument &e) {
        return e.what();
    }
    return "parsed";
}

TEST(GenicamBenchConfig, readsEveryKey)
{
    const BenchConfig config = parseBenchConfig(
        benchWith(R"({"backend": "genicam", "device": "192.168.10.12", "field_of_view_deg": 12.5, "exposure_ms": 20,
                      "gain": 3, "pixel_format": "Mono12p", "region": {"x": 8, "y": 16, "width": 1024, "height": 768},
                      "binning_horizontal": 2, "binning_vertical": 2, "trigger": "hardware", "trigger_source": "Line1",
                      "buffer_count": 12, "frame_timeout_ms": 5000, "packet_size": 8192, "adc_bits": 10,
                      "temperature_c": 25, "conversion_gain": {"e_per_adu": 0.5, "at_gain": 6, "gain_scale": "db"}})"),
        "lab.json");
    const auto *g = std::get_if<GenicamBackend>(&config.star_sensor);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(backendName(config.star_sensor), "genicam");
    const hal::GenicamConfig &c = g->camera;
    EXPECT_EQ(c.device, "192.168.10.12");
    EXPECT_DOUBLE_EQ(c.field_of_view_deg, 12.5);
    EXPECT_DOUBLE_EQ(c.exposure_ms.value(), 20.0);
    EXPECT_DOUBLE_EQ(c.gain.value(), 3.0);
    EXPECT_EQ(c.pixel_format.value(), "Mono12p");
    ASSERT_TRUE(c.region.has_value());
    EXPECT_EQ(c.region->x, 8);
    EXPECT_EQ(c.region->height, 768);
    EXPECT_EQ(c.binning_vertical.value(), 2);
    EXPECT_EQ(c.trigger, hal::GenicamTrigger::Hardware);
    EXPECT_EQ(c.trigger_source, "Line1");
    EXPECT_EQ(c.buffer_count, 12);
    EXPECT_EQ(c.frame_timeout_ms, 5000);
    EXPECT_EQ(c.packet_size.value(), 8192);
    EXPECT_EQ(c.adc_bits.value(), 10);
    EXPECT_DOUBLE_EQ(c.temperature_c, 25.0);
    ASSERT_TRUE(c.conversion_gain.has_value());
    EXPECT_DOUBLE_EQ(c.conversion_gain->e_per_adu, 0.5);
    EXPECT_DOUBLE_EQ(c.conversion_gain->at_gain, 6.0);
    EXPECT_EQ(c.conversion_gain->scale, hal::GenicamGainScale::Db);
}

TEST(GenicamBenchConfig, eachBadKeyIsNamed)
{
    const auto expect = [](const std::string &sensor, const std::string &named) {
        const std::string error = errorOf(sensor);
        EXPECT_NE(error.find(named), std::string::npos) << error;
    };
    expect(R"({"backend": "genicam", "field_of_view_deg": 10})", "lab.json: devices.star_sensor.device: expected a non-empty string, got nothing");
    expect(R"({"backend": "genicam", "device": "GV01"})", "lab.json: devices.star_sensor.field_of_view_deg: expected a number, got nothing");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 200})",
           "lab.json: devices.star_sensor.field_of_view_deg: expected a number in 0 .. 180 deg (0 and 180 excluded) (genicam GV01), got 200");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "pixel_format": "RGB8"})",
           "lab.json: devices.star_sensor.pixel_format: expected a pixel format that is read, one of");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "region": {"width": 64}})",
           "lab.json: devices.star_sensor.region.height: expected a whole number in 1 .. 65535 px, got nothing");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "region": {"width": 64, "height": 0.5}})",
           "lab.json: devices.star_sensor.region.height: expected a whole number in 1 .. 65535 px, got 0.5");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "region": {"width": 64, "height": 64, "w": 1}})",
           "lab.json: devices.star_sensor.region.w: expected one of x, y, width, height, got an unknown key");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "trigger": "external"})",
           "lab.json: devices.star_sensor.trigger: expected one of free-run, software, hardware, got \"external\"");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "buffer_count": 1})",
           "lab.json: devices.star_sensor.buffer_count: expected a whole number in 2 .. 256, got 1");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "trigger": "software", "frame_rate_hz": 5})",
           "lab.json: devices.star_sensor.frame_rate_hz: expected no frame rate (it applies to a free-running camera only) "
           "(genicam GV01), got a frame rate with trigger software");
    expect(R"({"backend": "genicam", "device": "GV01", "field_of_view_deg": 10, "exposure": 5})",
           "lab.json: devices.star_sensor.exposure: expected one of device, field_of_view_deg,");
    const std::string valid = R"("backend": "genicam", "device": "GV01", "field_of_view_deg": 10)";
    expect("{" + valid + "}", "lab.json: devices.star_sensor.conversion_gain: expected the camera's e-/ADU at one gain, "
                              "{\"e_per_adu\": K0, \"at_gain\": G0, \"gain_scale\": \"db\" or \"linear\"}");
    expect("{" + valid + R"(, "conversion_gain": 2})", "lab.json: devices.star_sensor.conversion_gain: expected an object");
    expect("{" + valid + R"(, "conversion_gain": {"e_per_adu": 0, "at_gain": 0, "gain_scale": "db"}})",
           "lab.json: devices.star_sensor.conversion_gain.e_per_adu: expected a number above 0 e-/ADU, got 0");
    expect("{" + valid + R"(, "conversion_gain": {"e_per_adu": 2, "gain_scale": "db"}})",
           "lab.json: devices.star_sensor.conversion_gain.at_gain: expected a number, got nothing");
    expect("{" + valid + R"(, "conversion_gain": {"e_per_adu": 2, "at_gain": 1, "gain_scale": "log"}})",
           "lab.json: devices.star_sensor.conversion_gain.gain_scale: expected one of db, linear, got \"log\"");
    expect("{" + valid + R"(, "conversion_gain": {"e_per_adu": 2, "at_gain": 1, "gain_scale": "db", "k": 1}})",
           "lab.json: devices.star_sensor.conversion_gain.k: expected one of e_per_adu, at_gain, gain_scale, got an unknown key");
    expect("{" + valid + R"(, "conversion_gain": {"e_per_adu": 2, "at_gain": 0, "gain_scale": "linear"}})",
           "lab.json: devices.star_sensor.conversion_gain.at_gain: expected a gain above 0 (a linear gain scale divides by it)");
    expect(R"({"backend": "genicam", "device": 7, "field_of_view_deg": 10})", "lab.json: devices.star_sensor.device: expected a non-empty string, got a number 7");
    EXPECT_NE(errorOf(R"({"backend": "camera2", "device": "x"})").find("genicam"), std::string::npos)
        << "the known backends name genicam";
}

TEST(GenicamBenchConfig, servesOnlyTheStarSensor)
{
    const QByteArray json = R"({"schema": "starbench.bench", "version": 1, "devices": {
        "turntable": {"backend": "genicam", "device": "GV01", "field_of_view_deg": 10},
        "star_simulator": {"backend": "sim"}, "star_sensor": {"backend": "sim"}, "environment": {"backend": "sim"}}})";
    try {
        parseBenchConfig(json, "lab.json");
        FAIL() << "a genicam turntable was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("lab.json: devices.turntable.backend: expected a backend of the turntable (\"genicam\" serves only "
                                             "the star sensor), got \"genicam\""),
                  std::string::npos)
            << e.what();
    }
}

} // namespace
} // namespace starbench::app
