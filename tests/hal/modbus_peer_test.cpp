// A peer check: a Modbus client that is not ours (pymodbus, python3-pymodbus) reads and
// writes starbench-simd's registers at the addresses, types and scales docs/MODBUS.md
// gives, and our backends see the same values.
#include "hal/modbus/modbus_backends.h"
#include "modbus_simd_process.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <gtest/gtest.h>

namespace starbench::hal::modbus {
namespace {

using namespace std::chrono_literals;
using testing_support::SimdProcess;

// The documented layout, written out independently of the JSON maps.
constexpr const char *kPeerScript = R"PY(
import json, struct, sys, time
from pymodbus.client import ModbusTcpClient

c = ModbusTcpClient("127.0.0.1", port=int(sys.argv[1]))
assert c.connect(), "cannot connect"

def s32(regs, i):  # ABCD: high word first
    return struct.unpack(">i", struct.pack(">HH", regs[i], regs[i + 1]))[0]

def f32(regs, i):
    return struct.unpack(">f", struct.pack(">HH", regs[i], regs[i + 1]))[0]

def words(value):  # s32 ABCD
    return list(struct.unpack(">HH", struct.pack(">i", value)))

out = {}
limits = c.read_input_registers(10, 8, slave=1).registers
out["rotation_max_deg"] = s32(limits, 2) * 1e-6
out["tilt_min_deg"] = s32(limits, 4) * 1e-6
out["max_speed_deg_s"] = f32(c.read_holding_registers(6, 2, slave=1).registers, 0)
c.write_registers(0, words(250000) + words(-125000), slave=1)   # targets, micro-degrees
c.write_coil(0, True, slave=1)                                   # move
deadline = time.time() + 5
while True:
    status = c.read_input_registers(4, 1, slave=1).registers[0]
    if status & 0b10 or time.time() > deadline:                 # bit 1: in position
        break
    time.sleep(0.02)
pos = c.read_input_registers(0, 4, slave=1).registers
out["rotation_deg"] = s32(pos, 0) * 1e-6
out["tilt_deg"] = s32(pos, 2) * 1e-6
out["status_word"] = status
out["move_coil_reads"] = c.read_coils(0, 1, slave=1).bits[0]
c.write_register(1, 725, slave=2)                                # magnitude 7.25, s16 x 0.01
out["catalogue_count"] = c.read_input_registers(1, 1, slave=2).registers[0]
out["temperature_c"] = struct.unpack(">h", struct.pack(">H", c.read_input_registers(0, 1, slave=3).registers[0]))[0] * 0.01
out["pressure_hpa"] = f32(c.read_input_registers(2, 2, slave=3).registers, 0)
refused = c.write_register(0, 7, slave=2)                        # no mode 7
out["bad_mode_exception"] = refused.exception_code if refused.isError() else 0
print(json.dumps(out))
c.close()
)PY";

TEST(ModbusPeer, pymodbusReadsAndWritesTheDocumentedRegisters)
{
    SimdProcess simd;
    const auto run = testing_support::runProgram({"/usr/bin/python3", "-", std::to_string(simd.port())}, kPeerScript, 20s);
    ASSERT_EQ(run.exit_code, 0) << "the pymodbus client failed (python3-pymodbus is installed by "
                                   "installer/setup-deps.sh):\n" << run.output;
    const std::string last_line = run.output.substr(run.output.rfind('{'));
    const QJsonObject peer = QJsonDocument::fromJson(QByteArray::fromStdString(last_line)).object();
    ASSERT_FALSE(peer.isEmpty()) << run.output;

    EXPECT_DOUBLE_EQ(peer["rotation_max_deg"].toDouble(), 30.0);
    EXPECT_DOUBLE_EQ(peer["tilt_min_deg"].toDouble(), -30.0);
    EXPECT_DOUBLE_EQ(peer["max_speed_deg_s"].toDouble(), 10.0);
    EXPECT_NEAR(peer["rotation_deg"].toDouble(), 0.25, 0.001);
    EXPECT_NEAR(peer["tilt_deg"].toDouble(), -0.125, 0.001);
    EXPECT_EQ(peer["status_word"].toInt() & 0b10011, 0b00010);  // in position; not moving, not faulted
    EXPECT_FALSE(peer["move_coil_reads"].toBool());             // command coils read back 0
    EXPECT_EQ(peer["catalogue_count"].toInt(), 13);
    EXPECT_NEAR(peer["temperature_c"].toDouble(), 20.0, 0.25);
    EXPECT_NEAR(peer["pressure_hpa"].toDouble(), 1013.0, 0.51);  // within its slow drift
    EXPECT_EQ(peer["bad_mode_exception"].toInt(), 3);  // illegal data value

    // Our backends see what the peer did, through the JSON maps.
    auto table = makeModbusTurntable(simd.link(1), loadRegisterMap("turntable-sim"));
    EXPECT_NEAR(table->status().position.rotation_deg, 0.25, 0.001);  // the peer read it while still ringing
    EXPECT_NEAR(table->status().position.tilt_deg, -0.125, 0.001);
    auto star = makeModbusStarSimulator(simd.link(2), loadRegisterMap("star-simulator-sim"));
    EXPECT_DOUBLE_EQ(star->magnitude(), 7.25);
    EXPECT_EQ(star->mode(), StarSimulatorMode::SingleStar);  // the refused mode did not stick
}

} // namespace
} // namespace starbench::hal::modbus
