// A bench's own soft limits on a Modbus turntable (the "limits" of its bench-file entry):
// they narrow what the device allows and then are the limits in force, for a move and
// for a jog the device would have taken; one beyond the device's is refused at open,
// naming the field and both values. Against a starbench-simd with limit registers (±30 deg).
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"

#include "support/expect_field_error.h"
#include "modbus_simd_process.h"
#include "support/expect_invalid.h"

#include <QJsonObject>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::expectInvalid;
using testing_support::SimdProcess;

ModbusTurntable::BenchLimits benchLimits(double rotation_deg, double tilt_deg)
{
    return {{-rotation_deg, rotation_deg, -tilt_deg, tilt_deg}, "bench.json", "devices.turntable.limits"};
}

std::string faultOf(const std::function<void()> &call)
{
    try {
        call();
    } catch (const DeviceFault &e) {
        return e.what();
    }
    return "(no fault)";
}

TEST(BenchLimits, theBenchsLimitsNarrowTheDevicesAndRefuseMovesAndJogsBeyondThem)
{
    SimdProcess simd;
    auto table = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"), benchLimits(10.0, 5.0));
    const TurntableLimits limits = table->limits();
    EXPECT_EQ(limits.rotation_min_deg, -10.0);
    EXPECT_EQ(limits.rotation_max_deg, 10.0);
    EXPECT_EQ(limits.tilt_max_deg, 5.0);
    // Within the device's ±30 deg, beyond the bench's: refused before it is sent.
    EXPECT_CONTAINS(faultOf([&] { table->moveTo({12.0, 0.0}); }),
                    "is outside the soft limits (rotation -10..10 deg, tilt -5..5 deg)");
    table->moveTo({9.0, 4.0});
    ASSERT_TRUE(table->waitUntilStopped(10s));
    EXPECT_NEAR(table->status().position.rotation_deg, 9.0, 1e-3);
    // The device's own jog command would take 9 + 2 deg: the bench's limit refuses it.
    EXPECT_CONTAINS(faultOf([&] { table->jog(TurntableAxis::Rotation, 2.0); }), "(rotation 11 deg, tilt 4 deg)");
    EXPECT_CONTAINS(faultOf([&] { table->jog(TurntableAxis::Tilt, 1.5); }), "is outside the soft limits");
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 9.0, 1e-3);
    EXPECT_NEAR(table->status().position.tilt_deg, 4.0, 1e-3);
    table->jog(TurntableAxis::Rotation, -1.0);  // inward: sent, and the device takes it
    EXPECT_TRUE(testing_support::eventually(
        [&] {
            const TurntableStatus s = table->status();
            return !s.moving && std::fabs(s.position.rotation_deg - 8.0) < 1e-3;
        },
        10s));
}

TEST(BenchLimits, aBenchLimitBeyondTheDevicesLimitRegistersIsRefusedAtOpen)
{
    SimdProcess simd;
    ModbusTurntable::BenchLimits wide = benchLimits(10.0, 5.0);
    wide.limits.rotation_min_deg = -40.0;
    expectInvalid([&] { makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"), wide); },
                  "bench.json: devices.turntable.limits.rotation_min_deg: expected a number at least -30 deg, the "
                  "device's soft limit (read from its limit registers): the bench's limits may only narrow the "
                  "device's, got -40 deg");
    wide = benchLimits(10.0, 5.0);
    wide.limits.tilt_max_deg = 30.5;
    expectInvalid([&] { makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"), wide); },
                  "limits.tilt_max_deg: expected a number at most 30 deg, the device's soft limit");
    testing_support::expectFieldError(
        [&] { makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"), wide); },
        {"bench.json", "devices.turntable.limits.tilt_max_deg",
         "a number at most 30 deg, the device's soft limit (read from its limit registers): the bench's limits may "
         "only narrow the device's",
         "30.5 deg"});
    // The device's own limits exactly: accepted.
    auto table = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"), benchLimits(30.0, 30.0));
    EXPECT_EQ(table->limits().rotation_max_deg, 30.0);
}

TEST(BenchLimits, aBenchEntryCarriesTheLimitsOfItsTurntableOnly)
{
    const QJsonObject limits{{"rotation_min_deg", -90}, {"rotation_max_deg", 90}, {"tilt_min_deg", -12.5},
                             {"tilt_max_deg", 12.5}};
    const QJsonObject entry{{"backend", "modbus-tcp"}, {"address", "127.0.0.1"}, {"port", 1502},
                            {"register_map", "turntable-sim"}, {"limits", limits}};
    const DeviceEntry d = parseDeviceEntry(entry, "bench.json", "devices.turntable");
    ASSERT_TRUE(d.limits.has_value());
    EXPECT_EQ(d.limits->rotation_max_deg, 90.0);
    EXPECT_EQ(d.limits->tilt_min_deg, -12.5);
    EXPECT_FALSE(parseDeviceEntry(QJsonObject{{"backend", "modbus-tcp"}, {"address", "h"}, {"register_map", "m"}},
                                  "bench.json", "devices.turntable")
                     .limits.has_value());

    QJsonObject inside_out = entry;
    inside_out["limits"] = QJsonObject{{"rotation_min_deg", 5}, {"rotation_max_deg", 5}, {"tilt_min_deg", -1},
                                       {"tilt_max_deg", 1}};
    expectInvalid([&] { parseDeviceEntry(inside_out, "bench.json", "devices.turntable"); },
                  "bench.json: devices.turntable.limits.rotation_max_deg: expected a number above rotation_min_deg (5 deg), got 5");
    QJsonObject unknown = entry;
    unknown["limits"] = QJsonObject{{"rotation_min_deg", -5}, {"rotation_max_deg", 5}, {"tilt_min_deg", -1},
                                    {"tilt_max_deg", 1}, {"roll_max_deg", 3}};
    expectInvalid([&] { parseDeviceEntry(unknown, "bench.json", "devices.turntable"); },
                  "bench.json: devices.turntable.limits.roll_max_deg: expected one of rotation_min_deg, rotation_max_deg, tilt_min_deg, tilt_max_deg, description, got an unknown key");
    // Refused before anything is opened: the star simulator has no soft limits.
    expectInvalid([&] { makeModbusStarSimulator(entry, "bench.json: star_simulator"); },
                  "bench.json: star_simulator: limits: expected no limits (only a turntable has soft limits), got limits");
}

} // namespace
} // namespace starbench::hal::modbus
