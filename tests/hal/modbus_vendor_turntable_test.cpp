// A turntable controller that StarBench's maps were not made from: a pymodbus server with
// its own layout (tests/hal/vendor_turntable/vendor_turntable.py, "its manual" in the
// docstring), driven through a map written only from that manual. The map needs what a
// real vendor table has: no limit registers (the limits are the manual's), no acceleration,
// one speed register per axis, a moving status that is the OR of two axis bits, an
// inverted "not ready" bit, an emergency-stop bit, and a command word with a handshake.
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <gtest/gtest.h>

#include <cmath>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::eventually;
using testing_support::testLink;

const std::string kDir = STARBENCH_VENDOR_TURNTABLE_DIR;

// The vendor controller, on a free port of 127.0.0.1, for one test.
class VendorTurntable {
public:
    VendorTurntable()
    {
        process_.setProcessChannelMode(QProcess::MergedChannels);
        process_.start(QStringLiteral("/usr/bin/python3"), {QString::fromStdString(kDir + "/vendor_turntable.py")});
        const QRegularExpression serving(QStringLiteral("serving vendor-turntable on 127.0.0.1:([0-9]+)"));
        QDeadlineTimer deadline(15000);
        while (!deadline.hasExpired() && port_ == 0 && process_.state() != QProcess::NotRunning) {
            process_.waitForReadyRead(100);
            output_ += QString::fromUtf8(process_.readAll());
            if (const auto m = serving.match(output_); m.hasMatch())
                port_ = m.captured(1).toInt();
        }
    }
    ~VendorTurntable()
    {
        process_.terminate();
        if (!process_.waitForFinished(5000))
            process_.kill();
        process_.waitForFinished(5000);
    }
    int port() const { return port_; }
    std::string output() const { return output_.toStdString(); }

private:
    QProcess process_;
    QString output_;
    int port_ = 0;
};

RegisterMap vendorMap(bool handshake = true)
{
    QFile file(QString::fromStdString(kDir + "/turntable-vendor.json"));
    EXPECT_TRUE(file.open(QIODevice::ReadOnly));
    QByteArray json = file.readAll();
    if (!handshake)  // the same map as a reader who skipped the manual's handshake would write it
        json.replace(", \"done_value\": 0", "");
    return parseRegisterMap(json.toStdString(), "turntable-vendor.json");
}

bool pythonHasPymodbus()
{
    QProcess probe;
    probe.start(QStringLiteral("/usr/bin/python3"), {QStringLiteral("-c"), QStringLiteral("import pymodbus")});
    return probe.waitForFinished(30000) && probe.exitCode() == 0;
}

bool reaches(ModbusTurntable &table, const TurntablePosition &target, std::chrono::milliseconds within = 5000ms)
{
    return eventually(
        [&] {
            const TurntableStatus s = table.status();
            return !s.moving && std::fabs(s.position.rotation_deg - target.rotation_deg) < 1e-3
                   && std::fabs(s.position.tilt_deg - target.tilt_deg) < 1e-3;
        },
        within);
}

class ModbusVendorTurntable : public testing::Test {
protected:
    void SetUp() override
    {
        if (!pythonHasPymodbus())
            GTEST_SKIP() << "Debian's python3-pymodbus is not installed (installer/setup-deps.sh installs it)";
        ASSERT_GT(vendor_.port(), 0) << vendor_.output();
    }
    VendorTurntable vendor_;
};

TEST_F(ModbusVendorTurntable, theManualsLimitsSpeedsAndOredMovingBitsDriveIt)
{
    auto table = makeModbusTurntable(testLink(vendor_.port(), 1), vendorMap());
    const TurntableLimits limits = table->limits();
    EXPECT_EQ(limits.rotation_min_deg, -25.0);
    EXPECT_EQ(limits.tilt_max_deg, 20.0);
    EXPECT_THROW(table->moveTo({26.0, 0.0}), DeviceFault);  // refused before it is sent

    table->setMotionProfile(4.0, 10.0);  // both speed registers; no acceleration to write
    table->moveTo({0.0, 1.5});           // only the elevation axis moves: bit 1 alone
    EXPECT_TRUE(eventually([&] { return table->status().moving; }, 2000ms));
    EXPECT_FALSE(table->status().in_position);  // "not ready" is set: inverted
    ASSERT_TRUE(reaches(*table, {0.0, 1.5}));
    EXPECT_TRUE(table->status().in_position);
    table->moveTo({2.0, 1.5});  // only azimuth: bit 0 alone
    EXPECT_TRUE(eventually([&] { return table->status().moving; }, 2000ms));
    ASSERT_TRUE(reaches(*table, {2.0, 1.5}));
    // 2 deg at 4 deg/s: the azimuth speed register holds what setMotionProfile wrote.
    EXPECT_FALSE(table->status().faulted);
}

TEST_F(ModbusVendorTurntable, anEmergencyStopIsAnOperatorFaultAndAClearThenAMoveBothLand)
{
    auto table = makeModbusTurntable(testLink(vendor_.port(), 1), vendorMap());
    for (int i = 0; i < 5; ++i) {
        table->emergencyStop();
        ASSERT_TRUE(eventually([&] { return table->status().faulted; }, 2000ms));
        const TurntableStatus stopped = table->status();
        EXPECT_EQ(stopped.fault_text, "emergency stop");
        EXPECT_EQ(stopped.fault_class, FaultClass::Operator);
        EXPECT_FALSE(stopped.softwareMayClear());
        EXPECT_TRUE(stopped.needsAPerson());
        // A person's clear, then at once a move: with the handshake the move waits until the
        // controller has taken the clear, so neither is written over the other.
        table->clearFault();
        const TurntablePosition target{1.0 + 0.5 * i, -1.0};
        table->moveTo(target);
        EXPECT_TRUE(reaches(*table, target)) << "try " << i;
        EXPECT_FALSE(table->status().faulted);
    }
}

TEST_F(ModbusVendorTurntable, withoutTheHandshakeAClearFollowedAtOnceByAMoveIsLost)
{
    // Why the map says done_value: the same sequence with a map without it loses commands.
    auto table = makeModbusTurntable(testLink(vendor_.port(), 1), vendorMap(false));
    int lost = 0;
    for (int i = 0; i < 10 && lost == 0; ++i) {
        table->emergencyStop();
        if (!eventually([&] { return table->status().faulted; }, 2000ms))
            continue;  // the e-stop itself was lost
        std::this_thread::sleep_for(50ms);
        table->clearFault();
        const TurntablePosition target{1.0 + 0.25 * i, 0.5};
        table->moveTo(target);
        if (!reaches(*table, target, 1500ms))  // the move takes 0.1 s at most
            ++lost;
    }
    EXPECT_GE(lost, 1) << "the peer takes one command per 30 ms: back-to-back writes overwrite each other";
}

// The bench's travel (its cabling, its fixtures) from the bench file, inside the manual's
// ±25 deg: in force for every move; beyond the manual's, refused at open.
TEST_F(ModbusVendorTurntable, theBenchsLimitsNarrowTheManualsAndOneBeyondThemIsRefused)
{
    const std::string source = "bench.json";
    const std::string path = "devices.turntable.limits";
    auto table = makeModbusTurntable(testLink(vendor_.port(), 1), vendorMap(),
                                     ModbusTurntable::BenchLimits{{-10.0, 10.0, -5.0, 5.0}, source, path});
    EXPECT_EQ(table->limits().rotation_max_deg, 10.0);
    EXPECT_EQ(table->limits().tilt_min_deg, -5.0);
    try {
        table->moveTo({12.0, 0.0});  // the manual allows it, the bench does not
        ADD_FAILURE() << "a move beyond the bench's limits was sent";
    } catch (const DeviceFault &e) {
        EXPECT_NE(std::string(e.what()).find("outside the soft limits (rotation -10..10 deg, tilt -5..5 deg)"),
                  std::string::npos)
            << e.what();
    }
    table->moveTo({9.5, 0.0});
    ASSERT_TRUE(reaches(*table, {9.5, 0.0}));
    EXPECT_THROW(table->jog(TurntableAxis::Rotation, 1.0), DeviceFault);  // 10.5 deg
    EXPECT_TRUE(reaches(*table, {9.5, 0.0}, 300ms));

    try {
        makeModbusTurntable(testLink(vendor_.port(), 1), vendorMap(),
                            ModbusTurntable::BenchLimits{{-10.0, 26.0, -5.0, 5.0}, source, path});
        ADD_FAILURE() << "a bench limit beyond the manual's was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("bench.json: devices.turntable.limits.rotation_max_deg: expected a number "
                                             "at most 25 deg, the device's soft limit (from its register map "
                                             "turntable-vendor.json): the bench's limits may only narrow the "
                                             "device's, got 26 deg"),
                  std::string::npos)
            << e.what();
    }
}

// A controller without limit registers, and a map written without the manual's limits:
// the bench's alone are enough.
TEST_F(ModbusVendorTurntable, withoutLimitRegistersOrMapLimitsTheBenchsAloneAreEnough)
{
    RegisterMap map = vendorMap();
    map.limits.reset();
    auto table = makeModbusTurntable(testLink(vendor_.port(), 1), map,
                                     ModbusTurntable::BenchLimits{{-8.0, 8.0, -4.0, 4.0}, "bench.json", "turntable.limits"});
    EXPECT_EQ(table->limits().rotation_min_deg, -8.0);
    EXPECT_EQ(table->limits().tilt_max_deg, 4.0);
    EXPECT_THROW(table->moveTo({0.0, 4.5}), DeviceFault);
    table->moveTo({-7.5, 3.5});
    EXPECT_TRUE(reaches(*table, {-7.5, 3.5}));
}

TEST(ModbusVendorMap, aMapWithoutLimitsOrSpeedsIsRefusedNamingWhatIsMissing)
{
    QFile file(QString::fromStdString(kDir + "/turntable-vendor.json"));
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QJsonObject map = QJsonDocument::fromJson(file.readAll()).object();
    auto without = [&](const QString &section, const QString &key) {
        QJsonObject m = map;
        if (key.isEmpty()) {
            m.remove(section);
        } else {
            QJsonObject s = m.value(section).toObject();
            s.remove(key);
            m.insert(section, s);
        }
        return QJsonDocument(m).toJson().toStdString();
    };
    const RegisterMap no_limits = parseRegisterMap(without(QStringLiteral("limits"), {}), "v.json");
    try {
        makeModbusTurntable(testLink(1, 1), no_limits);
        ADD_FAILURE() << "a table without any soft limits was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("no limit registers"), std::string::npos) << e.what();
    }
    try {
        parseRegisterMap(without(QStringLiteral("quantities"), QStringLiteral("tilt_max_speed")), "v.json");
        ADD_FAILURE() << "one per-axis speed was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("v.json: quantities.tilt_max_speed"), std::string::npos) << e.what();
    }
    QJsonObject bad = map;
    QJsonObject commands = bad.value(QStringLiteral("commands")).toObject();
    commands.insert(QStringLiteral("move"), QJsonObject{{QStringLiteral("table"), QStringLiteral("holding")},
                                                        {QStringLiteral("address"), 100},
                                                        {QStringLiteral("value"), 1},
                                                        {QStringLiteral("done_value"), 1}});
    bad.insert(QStringLiteral("commands"), commands);
    try {
        parseRegisterMap(QJsonDocument(bad).toJson().toStdString(), "v.json");
        ADD_FAILURE() << "a handshake that can never be seen was accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("commands.move.done_value"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench::hal::modbus
