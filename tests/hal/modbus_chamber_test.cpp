// The thermal chamber behind Modbus: starbench-simd serves its simulated chamber with the
// chamber-sim map (unit 3); the environment monitor takes a setpoint through that map,
// reads it back and sees the air head for it, refuses one outside the map's range, and
// with the lab sensor's map (the same unit's first registers) refuses any setpoint by the
// map's name; each reading carries the chamber's probe on the sensor. A pymodbus client
// reads the same registers.
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <thread>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::SimdProcess;

// Waits, bounded, for `condition`; polls at the monitor's own pace.
template <class F> bool within(std::chrono::milliseconds limit, F condition)
{
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < deadline) {
        if (condition())
            return true;
        std::this_thread::sleep_for(20ms);
    }
    return condition();
}

TEST(ModbusChamber, takesASetpointReadsItBackAndTheAirHeadsForIt)
{
    SimdProcess simd;
    auto chamber = makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("chamber-sim"), makeRealTimeClock());
    ASSERT_TRUE(chamber->hasSetpoint());
    const std::optional<ChamberRange> range = chamber->chamberRange();
    ASSERT_TRUE(range);
    EXPECT_EQ(range->setpoint_min_c, -40.0);
    EXPECT_EQ(range->setpoint_max_c, 80.0);
    ASSERT_TRUE(within(5s, [&] { return chamber->read().temperature_c > 0.0; }));
    const double start_c = chamber->read().temperature_c;

    chamber->setSetpointC(75.0);
    EXPECT_EQ(chamber->setpointC(), 75.0);
    // The next poll reads the register back from the device.
    ASSERT_TRUE(within(5s, [&] { return chamber->read().timestamp_s > 0.0 && chamber->setpointC() == 75.0; }));
    // 300 s time constant and 50 C to go: 0.17 C/s at first, so 0.05 C within a second.
    EXPECT_TRUE(within(5s, [&] { return chamber->read().temperature_c > start_c + 0.05; }))
        << "air stayed at " << chamber->read().temperature_c << " C from " << start_c << " C";

    try {
        chamber->setSetpointC(120.0);
        ADD_FAILURE() << "a setpoint above the chamber's range was taken";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("outside the chamber's range"), std::string::npos) << e.what();
    }
    EXPECT_EQ(chamber->setpointC(), 75.0);
}

// The chamber's probe on the sensor's mount (the map's sensor_temperature register) comes
// with each reading; the lab sensor's map has none, so its readings carry NaN.
TEST(ModbusChamber, eachReadingCarriesTheProbesTemperatureOfTheSensorWhereTheMapHasIt)
{
    SimdProcess simd;
    auto chamber = makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("chamber-sim"), makeRealTimeClock());
    ASSERT_TRUE(within(5s, [&] { return chamber->read().temperature_c > 0.0; }));
    const EnvironmentReading r = chamber->read();
    ASSERT_TRUE(std::isfinite(r.sensor_temperature_c));
    // In equilibrium with the air, the sensor's electronics 2 C above it (the simulator's
    // default), both to the registers' 0.01 C and the lab's slow drift between two reads.
    EXPECT_NEAR(r.sensor_temperature_c, r.temperature_c + 2.0, 0.1);
    chamber->setSetpointC(60.0);
    // The air heads for 60 C at once; the sensor, behind it, more slowly.
    ASSERT_TRUE(within(5s, [&] { return chamber->read().temperature_c > r.temperature_c + 0.1; }));
    const EnvironmentReading later = chamber->read();
    EXPECT_LT(later.sensor_temperature_c - later.temperature_c, 2.0);

    auto lab = makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("environment-sim"), makeRealTimeClock());
    ASSERT_TRUE(within(5s, [&] { return lab->read().temperature_c > 0.0; }));
    EXPECT_TRUE(std::isnan(lab->read().sensor_temperature_c));
}

TEST(ModbusChamber, theLabSensorsMapRefusesASetpointByName)
{
    SimdProcess simd;
    auto lab = makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("environment-sim"), makeRealTimeClock());
    EXPECT_FALSE(lab->hasSetpoint());
    EXPECT_FALSE(lab->setpointC());
    EXPECT_FALSE(lab->chamberRange());
    try {
        lab->setSetpointC(30.0);
        ADD_FAILURE() << "a lab sensor took a setpoint";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("its register map has no setpoint register"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("environment-sim"), std::string::npos) << e.what();
    }
}

// Debian's pymodbus, seen only by /usr/bin/python3: the setpoint holding register and the
// sensor's temperature input register as a third-party client reads them.
TEST(ModbusChamber, aPymodbusClientReadsTheSetpointAndTheSensorsTemperature)
{
    if (std::system("/usr/bin/python3 -c 'import pymodbus' 2>/dev/null") != 0)
        GTEST_SKIP() << "pymodbus is not installed for /usr/bin/python3";
    SimdProcess simd;
    auto chamber = makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("chamber-sim"), makeRealTimeClock());
    chamber->setSetpointC(35.5);
    const std::string script =
        "from pymodbus.client import ModbusTcpClient\n"
        "c = ModbusTcpClient('127.0.0.1', port=" + std::to_string(simd.port()) + ")\n"
        "assert c.connect()\n"
        "h = c.read_holding_registers(0, 1, slave=3)\n"
        "i = c.read_input_registers(4, 1, slave=3)\n"
        "s = i.registers[0] - 65536 if i.registers[0] >= 32768 else i.registers[0]\n"
        "print('%.2f %.2f' % (h.registers[0] * 0.01, s * 0.01))\n"
        "c.close()\n";
    FILE *pipe = popen(("/usr/bin/python3 -c \"" + script + "\" 2>&1").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buffer[256] = {};
    std::string output;
    while (std::fgets(buffer, sizeof buffer, pipe))
        output += buffer;
    ASSERT_EQ(pclose(pipe), 0) << output;
    double setpoint_c = 0.0, sensor_c = 0.0;
    ASSERT_EQ(std::sscanf(output.c_str(), "%lf %lf", &setpoint_c, &sensor_c), 2) << output;
    EXPECT_DOUBLE_EQ(setpoint_c, 35.5);
    // The sensor starts in equilibrium with the lab, 2 C above it (the simulator's default).
    EXPECT_GT(sensor_c, 15.0);
    EXPECT_LT(sensor_c, 30.0);
}

} // namespace
} // namespace starbench::hal::modbus
