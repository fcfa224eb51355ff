// ModbusTurntable when the device or the link fails: starbench-simd killed mid-move and
// restarted, replies delayed past the timeout, exception replies, corrupt replies,
// dropped connections, a frozen controller, and a device that is not there at all.
#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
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

std::unique_ptr<ModbusTurntable> openTable(const SimdProcess &simd, RegisterMap map = loadRegisterMap("turntable-sim"))
{
    return makeModbusTurntable(simd.link(1), map);
}

int unusedPort()
{
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bind(fd, reinterpret_cast<sockaddr *>(&addr), sizeof addr);
    socklen_t size = sizeof addr;
    getsockname(fd, reinterpret_cast<sockaddr *>(&addr), &size);
    close(fd);
    return ntohs(addr.sin_port);
}

TEST(ModbusFaults, aDeviceThatIsNotThereIsAClearErrorAtOnce)
{
    const int port = unusedPort();
    const auto start = SteadyClock::now();
    const std::string fault =
        faultOf([&] { makeModbusTurntable(testing_support::testLink(port, 1), loadRegisterMap("turntable-sim")); });
    EXPECT_CONTAINS(fault, "turntable turntable-sim (modbus-tcp 127.0.0.1:" + std::to_string(port) + " unit 1)");
    EXPECT_CONTAINS(fault, "cannot open: cannot connect");
    EXPECT_CONTAINS(fault, "Connection refused");
    EXPECT_LT(secondsSince(start), 2.0);

    LinkConfig serial;
    serial.kind = LinkKind::Rtu;
    serial.serial_device = "/dev/starbench-no-such-port";
    EXPECT_CONTAINS(faultOf([&] { makeModbusTurntable(serial, loadRegisterMap("turntable-sim")); }),
                    "cannot connect to modbus-rtu /dev/starbench-no-such-port 19200 8E1 unit 1: No such file or directory");
}

// A server that has stopped taking connections (a frozen process: its listening queue is
// full and the kernel drops further connection requests) is a timeout, said as one.
TEST(ModbusFaults, aConnectionThatIsNeverTakenIsATimeoutNamedAsOne)
{
    const int listener = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(bind(listener, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    ASSERT_EQ(listen(listener, 0), 0);  // never accepted: one connection fills the queue
    socklen_t size = sizeof addr;
    getsockname(listener, reinterpret_cast<sockaddr *>(&addr), &size);
    const int queued = socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_EQ(connect(queued, reinterpret_cast<sockaddr *>(&addr), sizeof addr), 0);
    const LinkConfig link = testing_support::testLink(ntohs(addr.sin_port), 1);
    const std::string fault = faultOf([&] { makeModbusTurntable(link, loadRegisterMap("turntable-sim")); });
    EXPECT_CONTAINS(fault, "cannot connect to " + link.describe() + ": no answer within "
                               + std::to_string(link.response_timeout.count()) + " ms (connect timed out)");
    EXPECT_EQ(fault.find("in progress"), std::string::npos) << fault;
    close(queued);
    close(listener);
}

TEST(ModbusFaults, simdKilledMidMoveLosesTheLinkAndANewSimdOnThePortReconnects)
{
    auto simd = std::make_unique<SimdProcess>();
    const int port = simd->port();
    auto table = openTable(*simd);
    EXPECT_EQ(table->linkState(), LinkState::Connected);
    table->setMotionProfile(1.0, 2.0);
    table->moveTo({1.0, 0.0});
    std::this_thread::sleep_for(200ms);
    ASSERT_TRUE(table->status().moving);
    simd->kill();

    const auto killed = SteadyClock::now();
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Lost; }, 3s));
    EXPECT_LT(secondsSince(killed), 2.0);
    const std::string status_fault = faultOf([&] { table->status(); });
    EXPECT_CONTAINS(status_fault, "link lost");
    EXPECT_CONTAINS(status_fault, "the table was moving when it was lost");
    const auto waited = SteadyClock::now();
    EXPECT_CONTAINS(faultOf([&] { table->waitUntilStopped(10s); }), "link lost");
    EXPECT_LT(secondsSince(waited), 0.5);
    EXPECT_CONTAINS(faultOf([&] { table->moveTo({0.0, 0.0}); }), "faulted (link lost during a move");
    EXPECT_CONTAINS(faultOf([&] { table->stop(); }), "stop: link lost");

    simd = std::make_unique<SimdProcess>(std::vector<std::string>{"--port", std::to_string(port)});
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Connected; }, 3s));
    EXPECT_GE(table->linkHealth().reconnects, 1u);
    const TurntableStatus after = table->status();
    EXPECT_TRUE(after.faulted);
    EXPECT_CONTAINS(after.fault_text, "link lost during a move");
    table->clearFault();
    EXPECT_FALSE(table->status().faulted);
    table->moveTo({0.1, 0.0});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.1, 0.001);
}

TEST(ModbusFaults, repliesDelayedPastTheTimeoutAreATimeoutFaultAndTheLinkRecovers)
{
    SimdProcess simd;
    auto table = openTable(simd);
    EXPECT_EQ(simd.control("fault delay-ms=50"), "ok delay-ms=50 exception=0 drop-after=0 corrupt=0 freeze-turntable=0");
    const auto slow = SteadyClock::now();
    table->stop();  // a delay inside the 200 ms timeout only slows the command down
    EXPECT_GE(secondsSince(slow), 0.1);  // the command and the poll after it: 50 ms each

    EXPECT_CONTAINS(simd.control("fault delay-ms=400"), "ok delay-ms=400");
    const auto start = SteadyClock::now();
    const std::string fault = faultOf([&] { table->stop(); });
    EXPECT_CONTAINS(fault, "stop: ");
    EXPECT_CONTAINS(fault, "no reply within 200 ms (timeout)");
    EXPECT_LT(secondsSince(start), 2.0);
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Lost; }, 3s));
    EXPECT_CONTAINS(faultOf([&] { table->status(); }), "timeout");

    simd.control("fault delay-ms=0");
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Connected; }, 5s));
    EXPECT_FALSE(table->status().faulted);
}

TEST(ModbusFaults, exceptionRepliesBecomeFaultsNamingTheException)
{
    SimdProcess simd;
    auto table = openTable(simd);
    EXPECT_CONTAINS(simd.control("fault exception=4"), "exception=4");
    EXPECT_TRUE(eventually([&] { return faultOf([&] { table->status(); }) != "(no fault)"; }, 1s));
    EXPECT_CONTAINS(faultOf([&] { table->status(); }), "status read refused: read of 7 input registers at 0: Modbus exception 4 (Slave device or "
                          "server failure)");
    EXPECT_CONTAINS(faultOf([&] { table->home(); }), "home refused: Modbus exception 4 (Slave device or server failure)");
    EXPECT_EQ(table->linkState(), LinkState::Connected);  // the device answers; it refuses
    simd.control("fault exception=0");
    EXPECT_TRUE(eventually([&] { return faultOf([&] { table->status(); }) == "(no fault)"; }, 1s));
}

TEST(ModbusFaults, aWriteToAnAddressTheDeviceDoesNotHaveNamesTheException)
{
    SimdProcess simd;
    RegisterMap map = loadRegisterMap("turntable-sim");
    map.commands.at("home").address = 40;  // simd serves coils 0..6
    auto table = openTable(simd, map);
    EXPECT_CONTAINS(faultOf([&] { table->home(); }), "home refused: Modbus exception 2 (Illegal data address)");
    EXPECT_FALSE(table->status().faulted);  // the device itself is fine
}

TEST(ModbusFaults, aRefusedCommandCarriesTheDevicesFaultText)
{
    SimdProcess simd;
    auto table = openTable(simd);
    table->emergencyStop();
    EXPECT_EQ(table->status().fault_text, "emergency stop");
    const std::string fault = faultOf([&] { table->moveTo({0.2, 0.0}); });
    EXPECT_CONTAINS(fault, "move to (0.2 deg, 0 deg) refused: Modbus exception 4");
    EXPECT_CONTAINS(fault, "device fault 1: emergency stop");
    EXPECT_CONTAINS(faultOf([&] { table->jog(TurntableAxis::Tilt, 40.0); }), "jog tilt by 40 deg refused");

    EXPECT_EQ(simd.control("sim faults.turntable_stall=true"), "ok");
    table->clearFault();
    table->moveTo({0.4, 0.0});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_TRUE(eventually([&] { return table->status().faulted; }, 1s));
    EXPECT_EQ(table->status().fault_text, "stall: the axis stopped moving");
    EXPECT_NEAR(table->status().position.rotation_deg, 0.2, 0.001);  // half way: the default fault fraction
}

TEST(ModbusFaults, corruptRepliesAreRefusedAsInvalid)
{
    SimdProcess simd;
    auto table = openTable(simd);
    simd.control("fault corrupt");
    EXPECT_CONTAINS(faultOf([&] { table->stop(); }), "invalid reply (Invalid data)");
    simd.control("fault corrupt=0");
    EXPECT_TRUE(eventually([&] { return table->linkState() == LinkState::Connected; }, 5s));
    table->stop();
}

TEST(ModbusFaults, droppedConnectionsAreReconnectedWithoutTheCallerNoticing)
{
    SimdProcess simd({"--fault", "drop-after=3"});
    auto table = openTable(simd);
    table->moveTo({0.3, -0.2});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    // A jog is never retried (a repeated one would move twice), so it is left out here.
    table->moveTo({0.4, -0.2});
    ASSERT_TRUE(table->waitUntilStopped(5s));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.4, 0.001);
    EXPECT_NEAR(table->status().position.tilt_deg, -0.2, 0.001);
    EXPECT_GE(table->linkHealth().reconnects, 3u);
}

TEST(ModbusFaults, aFrozenControllerReadsAsFaultedByItsHeartbeat)
{
    SimdProcess simd;
    LinkConfig link = simd.link(1);
    link.heartbeat_timeout_s = 0.3;
    auto table = makeModbusTurntable(link, loadRegisterMap("turntable-sim"));
    EXPECT_FALSE(table->status().faulted);
    simd.control("fault freeze-turntable");
    EXPECT_TRUE(eventually([&] { return table->status().faulted; }, 2s));
    EXPECT_CONTAINS(table->status().fault_text, "controller not updating: heartbeat unchanged for");
    simd.control("fault freeze-turntable=0");
    EXPECT_TRUE(eventually([&] { return !table->status().faulted; }, 1s));
}

} // namespace
} // namespace starbench::hal::modbus
