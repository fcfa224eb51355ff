// ModbusStarSimulator and ModbusEnvironmentMonitor against starbench-simd, beyond their
// conformance suites (modbus_conformance_test.cpp): what simd's default world serves,
// the simulated faults of the two instruments, and a lost link.
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <gtest/gtest.h>
#include <thread>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::SimdProcess;

class ModbusInstruments : public testing::Test {
protected:
    SimdProcess simd;
    std::unique_ptr<ModbusStarSimulator> star =
        makeModbusStarSimulator(simd.link(2), loadRegisterMap("star-simulator-sim"));
    std::shared_ptr<Clock> clock = makeRealTimeClock();
    std::unique_ptr<ModbusEnvironmentMonitor> lab =
        makeModbusEnvironmentMonitor(simd.link(3), loadRegisterMap("environment-sim"), clock);
};

TEST_F(ModbusInstruments, simdStartsOnTheSingleStarWithItsPatternNumberedInOrder)
{
    EXPECT_EQ(star->mode(), StarSimulatorMode::SingleStar);
    const std::vector<CatalogueStar> stars = star->catalogue();
    ASSERT_EQ(stars.size(), 13u);
    for (std::size_t i = 0; i < stars.size(); ++i) {
        EXPECT_EQ(stars[i].id, static_cast<int>(i) + 1);
        EXPECT_DOUBLE_EQ(stars[i].magnitude, 6.0);  // the default pattern's magnitude
    }
}

// The shipped map states the magnitude's range (-2 .. 12); a map without it states none.
TEST_F(ModbusInstruments, theMagnitudeRangeIsTheMapsWhenItStatesOne)
{
    const std::optional<MagnitudeRange> range = star->magnitudeRange();
    ASSERT_TRUE(range);
    EXPECT_EQ(range->brightest, -2.0);
    EXPECT_EQ(range->faintest, 12.0);
    RegisterMap map = loadRegisterMap("star-simulator-sim");
    map.quantities.at("magnitude").max_value.reset();
    const std::unique_ptr<ModbusStarSimulator> unstated = makeModbusStarSimulator(simd.link(2), map);
    EXPECT_FALSE(unstated->magnitudeRange());
}

TEST_F(ModbusInstruments, aFailedLampCannotBeLit)
{
    EXPECT_EQ(simd.control("sim faults.lamp_failure=true"), "ok");
    // The lamp goes out with the fault, as the next poll of the status reads.
    EXPECT_TRUE(testing_support::eventually([&] { return !star->isStarOn(); }, 3s));
    try {
        star->setStarOn(true);
        FAIL() << "a failed lamp was lit";
    } catch (const DeviceFault &e) {
        EXPECT_CONTAINS(std::string(e.what()), "star on refused: Modbus exception 4 (Slave device or server failure); "
                                               "device fault 1: lamp failure");
    }
}

TEST_F(ModbusInstruments, environmentServesTheDefaultLabAndItsOutOfRangeFault)
{
    const EnvironmentReading a = lab->read();
    // The default lab, within its slow drifts: 20 degC, 50 %RH, 1013 hPa.
    EXPECT_NEAR(a.temperature_c, 20.0, 0.25);
    EXPECT_NEAR(a.relative_humidity_pct, 50.0, 1.01);
    EXPECT_NEAR(a.pressure_hpa, 1013.0, 0.51);
    EXPECT_EQ(simd.control("sim faults.environment_out_of_range=true"), "ok");
    EXPECT_TRUE(testing_support::eventually([&] { return lab->read().temperature_c == 26.5; }, 3s))
        << lab->read().temperature_c;
    EXPECT_DOUBLE_EQ(lab->read().temperature_c, 26.5);
    EXPECT_DOUBLE_EQ(lab->read().relative_humidity_pct, 85.0);
}

TEST_F(ModbusInstruments, aLostLinkIsAFaultNotAStaleReading)
{
    simd.kill();
    const auto start = std::chrono::steady_clock::now();
    while ((lab->linkState() != LinkState::Lost || star->linkState() != LinkState::Lost)
           && std::chrono::steady_clock::now() - start < 3s)
        std::this_thread::sleep_for(10ms);
    EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
    EXPECT_THROW(lab->read(), DeviceFault);
    EXPECT_THROW(star->magnitude(), DeviceFault);
    EXPECT_THROW(star->setMode(StarSimulatorMode::StaticPattern), DeviceFault);
}

} // namespace
} // namespace starbench::hal::modbus
