// The Modbus backends on starbench-simd's serial lines when the line or the device
// fails: replies delayed past the timeout, exception replies, replies with a broken CRC,
// lost frames, a unit identifier nobody answers to, and simd killed and started again on
// the same linked serial line. And a peer check: pymodbus's RTU client reads the
// documented registers on the same lines.
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <filesystem>
#include <gtest/gtest.h>
#include <thread>
#include <unistd.h>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::SimdProcess;
using SteadyClock = std::chrono::steady_clock;

using testing_support::eventually;
using testing_support::faultOf;
using testing_support::secondsSince;

std::unique_ptr<ModbusTurntable> openTable(const SimdProcess &simd)
{
    return makeModbusTurntable(simd.serialLink(1), loadRegisterMap("turntable-sim"));
}

TEST(ModbusRtu, simdPrintsOneSerialLinePerInstrument)
{
    SimdProcess simd({"--rtu"});
    ASSERT_EQ(simd.serialDevices().size(), 3u) << simd.output();
    for (const auto &[unit, device] : simd.serialDevices()) {
        EXPECT_EQ(device.rfind("/dev/pts/", 0), 0u) << device;
        EXPECT_EQ(access(device.c_str(), R_OK | W_OK), 0) << device;
    }
    EXPECT_CONTAINS(simd.output(), "serving modbus-rtu turntable unit 1 on /dev/pts/");
    EXPECT_CONTAINS(simd.output(), "serving modbus-rtu environment unit 3 on /dev/pts/");
}

TEST(ModbusRtu, aLinkFolderThatCannotTakeTheLinksIsRefusedNamingIt)
{
    const auto run = testing_support::runSimd({"--port", "0", "--rtu-links", "/nonexistent/starbench-lines"}, 10s);
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_CONTAINS(run.output, "--rtu-links: cannot link /nonexistent/starbench-lines/turntable to /dev/pts/");
    const auto empty = testing_support::runSimd({"--port", "0", "--rtu-links", ""}, 10s);
    EXPECT_EQ(empty.exit_code, 2) << empty.output;
    EXPECT_CONTAINS(empty.output, "--rtu-links needs a directory");
}

TEST(ModbusRtu, aMoveOverTheSerialLineEndsWhereItWasSent)
{
    SimdProcess simd({"--rtu"});
    auto table = openTable(simd);
    EXPECT_EQ(table->linkState(), LinkState::Connected);
    table->moveTo({0.35, -0.15});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.35, 0.001);
    EXPECT_NEAR(table->status().position.tilt_deg, -0.15, 0.001);
    // The same world behind both transports: the TCP link reads the same position.
    auto over_tcp = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"));
    EXPECT_NEAR(over_tcp->status().position.rotation_deg, 0.35, 0.001);
}

TEST(ModbusRtu, repliesDelayedPastTheTimeoutAreATimeoutFaultAndTheLineRecovers)
{
    SimdProcess simd({"--rtu"});
    auto table = openTable(simd);
    // Past both attempts: a reply only late for the first would be taken for the retry's
    // (RTU has no transaction identifier; the retry is the same request, so that is fine).
    EXPECT_CONTAINS(simd.control("fault delay-ms=1000"), "ok delay-ms=1000");
    const auto start = SteadyClock::now();
    const std::string fault = faultOf([&] { table->stop(); });
    EXPECT_CONTAINS(fault, "stop: ");
    EXPECT_CONTAINS(fault, "no reply within 200 ms (timeout)");
    EXPECT_LT(secondsSince(start), 2.5);
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Lost; }, 3s));
    simd.control("fault delay-ms=0");
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Connected; }, 5s));
    table->stop();
    EXPECT_FALSE(table->status().faulted);
}

TEST(ModbusRtu, exceptionRepliesBecomeFaultsNamingTheException)
{
    SimdProcess simd({"--rtu"});
    auto table = openTable(simd);
    simd.control("fault exception=4");
    EXPECT_CONTAINS(faultOf([&] { table->home(); }), "home refused: Modbus exception 4 (Slave device or server failure)");
    EXPECT_EQ(table->linkState(), LinkState::Connected);  // the line works; the device refuses
    simd.control("fault exception=0");
    EXPECT_TRUE(eventually([&] { return faultOf([&] { table->status(); }) == "(no fault)"; }, 1s));
}

TEST(ModbusRtu, aReplyWithABrokenCrcIsRefusedAsInvalid)
{
    SimdProcess simd({"--rtu"});
    auto table = openTable(simd);
    simd.control("fault corrupt");
    EXPECT_CONTAINS(faultOf([&] { table->stop(); }), "invalid reply (Invalid CRC)");
    simd.control("fault corrupt=0");
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Connected; }, 5s));
    table->stop();
}

TEST(ModbusRtu, lostFramesAreRetriedWithoutTheCallerNoticing)
{
    SimdProcess simd({"--rtu", "--fault", "drop-after=3"});
    auto table = openTable(simd);
    table->moveTo({0.3, -0.2});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    table->moveTo({0.4, -0.2});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.4, 0.001);
    EXPECT_GE(table->linkHealth().failures, 2u);  // every fourth frame went unanswered
}

TEST(ModbusRtu, aUnitNobodyAnswersToIsATimeoutNamingTheLineAndUnit)
{
    SimdProcess simd({"--rtu"});
    LinkConfig link = simd.serialLink(1);
    link.unit_id = 7;  // the turntable's line answers unit 1 only
    const std::string fault = faultOf([&] { makeModbusTurntable(link, loadRegisterMap("turntable-sim")); });
    EXPECT_CONTAINS(fault, "modbus-rtu " + link.serial_device + " 19200 8E1 unit 7");
    EXPECT_CONTAINS(fault, "no reply within 200 ms (timeout)");
}

TEST(ModbusRtu, simdKilledLosesTheLineAndASimdOnTheSameLinkedLineReconnects)
{
    const std::filesystem::path dir = std::filesystem::temp_directory_path()
                                      / ("starbench-rtu-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    auto simd = std::make_unique<SimdProcess>(std::vector<std::string>{"--rtu-links", dir.string()});
    LinkConfig link = simd->serialLink(1);
    ASSERT_EQ(link.serial_device, (dir / "turntable").string());
    auto table = makeModbusTurntable(link, loadRegisterMap("turntable-sim"));
    table->setMotionProfile(1.0, 2.0);
    table->moveTo({1.0, 0.0});
    std::this_thread::sleep_for(200ms);
    ASSERT_TRUE(table->status().moving);
    simd->kill();

    const auto killed = SteadyClock::now();
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Lost; }, 3s));
    EXPECT_LT(secondsSince(killed), 2.0);
    EXPECT_CONTAINS(faultOf([&] { table->status(); }), "the table was moving when it was lost");
    const auto waited = SteadyClock::now();
    EXPECT_CONTAINS(faultOf([&] { table->waitUntilStopped(10s); }), "link lost");
    EXPECT_LT(secondsSince(waited), 0.5);

    simd = std::make_unique<SimdProcess>(std::vector<std::string>{"--rtu-links", dir.string()});
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Connected; }, 5s));
    EXPECT_GE(table->linkHealth().reconnects, 1u);
    EXPECT_CONTAINS(table->status().fault_text, "link lost during a move");
    table->clearFault();
    table->moveTo({0.1, 0.0});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.1, 0.001);

    simd.reset();  // a clean stop removes its links
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(dir / "turntable")));
    std::filesystem::remove_all(dir);
}

// pymodbus's RTU client (Debian's python3-pymodbus and python3-serial) on the turntable's
// and environment monitor's lines, with the layout written out independently of the maps.
constexpr const char *kPeerScript = R"PY(
import json, struct, sys
from pymodbus.client import ModbusSerialClient

def line(path):
    c = ModbusSerialClient(port=path, baudrate=19200, parity="N", timeout=1)
    assert c.connect(), "cannot open " + path
    return c

table, environment = line(sys.argv[1]), line(sys.argv[2])
def s32(regs, i):
    return struct.unpack(">i", struct.pack(">HH", regs[i], regs[i + 1]))[0]
out = {}
limits = table.read_input_registers(10, 8, slave=1).registers
out["rotation_max_deg"] = s32(limits, 2) * 1e-6
out["temperature_c"] = struct.unpack(">h", struct.pack(">H", environment.read_input_registers(0, 1, slave=3).registers[0]))[0] * 0.01
out["other_unit_answered"] = not table.read_input_registers(10, 1, slave=3).isError()
print(json.dumps(out))
)PY";

TEST(ModbusRtu, pymodbusReadsTheDocumentedRegistersOnTheSerialLines)
{
    SimdProcess simd({"--rtu"});
    const auto run = testing_support::runProgram(
        {"/usr/bin/python3", "-", simd.serialDevices().at(1), simd.serialDevices().at(3)}, kPeerScript, 20s);
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const QJsonObject peer =
        QJsonDocument::fromJson(QByteArray::fromStdString(run.output.substr(run.output.rfind('{')))).object();
    ASSERT_FALSE(peer.isEmpty()) << run.output;
    EXPECT_DOUBLE_EQ(peer["rotation_max_deg"].toDouble(), 30.0);
    EXPECT_NEAR(peer["temperature_c"].toDouble(), 20.0, 0.25);
    EXPECT_FALSE(peer["other_unit_answered"].toBool());  // a line answers its own unit only
}

} // namespace
} // namespace starbench::hal::modbus
