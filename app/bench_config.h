#pragma once

#include "hal/api/star_simulator.h"
#include "hal/camera/camera_config.h"
#include "hal/camera/genicam_config.h"
#include "hal/telemetry/transport.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace starbench::app {

// A bench configuration file (docs/SIMULATOR.md): which backend each of the four
// devices uses and with what settings.
//
//   {"schema": "starbench.bench", "version": 1, "description": "...",
//    "sim": {"profile": "default", "seed": 1, "set": ["detector.read_noise_e=4"]},
//    "devices": {"turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
//                "star_sensor": {"backend": "sim"}, "environment": {"backend": "sim"}}}
//
// Every device on "sim" shares one simulated world, set up by the top-level "sim"
// section. makeBench (app/composition_root.h) opens "modbus-tcp" and "modbus-rtu"
// devices through hal/modbus, a "simd" star sensor through hal/remote, a "replay"
// one through hal/replay, a "camera" or "genicam" one through hal/camera (docs/CAMERA.md)
// and a "telemetry" one through hal/telemetry (docs/TELEMETRY.md).

enum class BenchDevice { Turntable, StarSimulator, StarSensor, Environment };
inline constexpr BenchDevice kBenchDevices[] = {BenchDevice::Turntable, BenchDevice::StarSimulator,
                                                BenchDevice::StarSensor, BenchDevice::Environment};
// "turntable", "star_simulator", "star_sensor", "environment": the key under "devices".
std::string_view benchDeviceKey(BenchDevice device);

// The backends a device can name, each with its settings.
struct SimBackend {};  // the shared simulated world
// Modbus (hal/modbus, docs/MODBUS.md): the fields every entry has, checked here, and
// the entry as written, for the backend's own parser (hal::modbus::parseDeviceEntry),
// which also reads the link's tuning keys (response_timeout_ms, retries, poll_rate_hz...)
// and a turntable's "limits", the bench's own soft limits (docs/MODBUS.md).
struct ModbusTcpBackend {
    std::string address;       // host name or IP address
    int port = 502;            // TCP port
    int unit_id = 1;           // Modbus unit identifier, 0 .. 255
    std::string register_map;  // a register map: shipped name or file
    QJsonObject entry;
};
struct ModbusRtuBackend {
    std::string device;        // serial device, e.g. /dev/ttyUSB0
    int baud = 19200;
    int unit_id = 1;           // slave address, 1 .. 247
    std::string register_map;
    QJsonObject entry;
};
// Star sensor only: served over the star-sensor protocol (docs/SENSOR_PROTOCOL.md) by
// starbench-simd, the same process whose Modbus instruments it then sees.
struct SimdBackend {
    std::string address;            // "address" (or "host"): host name or IP address
    int port = 1503;                // TCP port, required
    int timeout_ms = 2000;          // reply timeout beyond the operation itself
    int connect_timeout_ms = 2000;
};
struct ReplayBackend {         // star sensor only: frames recorded earlier
    std::string path;
};
struct CameraBackend {         // star sensor only: a camera through OpenCV VideoCapture (docs/CAMERA.md)
    hal::CameraConfig camera;   // a relative file or sequence path starts at the bench file's folder
};
// Star sensor only: the sensor's own telemetry frames, read by a frame description
// (docs/TELEMETRY.md) from a serial port, UDP or TCP.
struct TelemetryBackend {
    std::string description;  // a shipped description name or a JSON file (relative: from the bench file's folder)
    hal::telemetry::TransportConfig transport;
    int timeout_ms = 2000;    // no good frame for this long: the sensor is unreachable
    int realtime_priority = 0;  // the reader thread's SCHED_FIFO priority (1 .. 99); 0: normal
};
// Star sensor only: a GenICam camera (GigE Vision, USB3 Vision) through Aravis (docs/CAMERA.md).
struct GenicamBackend {
    hal::GenicamConfig camera;
};
using DeviceBackend = std::variant<SimBackend, ModbusTcpBackend, ModbusRtuBackend, SimdBackend, ReplayBackend,
                                   CameraBackend, TelemetryBackend, GenicamBackend>;
// "sim", "modbus-tcp", "modbus-rtu", "simd", "replay", "camera", "telemetry", "genicam".
std::string_view backendName(const DeviceBackend &backend);

// The shared simulated world of the devices on "sim".
struct SimSection {
    std::string profile = "default";     // shipped profile name or JSON file
    std::optional<std::uint64_t> seed;   // replaces the profile's seed when given
    std::vector<std::string> overrides;  // "dotted.key=value", applied after the profile
};

struct BenchConfig {
    std::string source;       // where it was read from, for messages
    std::string directory;    // folder of the file (empty for a shipped one): relative paths start there
    std::string description;
    SimSection sim;
    DeviceBackend turntable;
    DeviceBackend star_simulator;
    DeviceBackend star_sensor;
    DeviceBackend environment;
    // "device_test": true — a bench for trying the devices, whose runs are not measurements
    // of the sensor (a locally simulated sensor beside a remote table is allowed to run).
    bool device_test = false;
    // "star_magnitude_range": {"brightest": 0, "faintest": 10}: the star simulator's range as
    // this bench states it, over the one the star simulator states (or for one that cannot).
    std::optional<hal::MagnitudeRange> star_magnitude_range;

    const DeviceBackend &device(BenchDevice which) const;
    bool anyOnSim() const;
};

// Parses a bench configuration with core/json's reader. Throws json::JsonFieldError of
// the one shape "SOURCE: key.path: expected …, got …" ("bench.json: devices.turntable.backend:
// expected one of sim, modbus-tcp, …, got \"foo\"") for malformed JSON, a key given twice,
// a wrong schema or version, a missing or unknown field, a wrong type, an unknown backend,
// a backend on a device it cannot serve, or settings given to one sim device (they all
// share the top-level "sim" section).
BenchConfig parseBenchConfig(const QByteArray &json, const std::string &source);

// The bench configurations that come with StarBench (compiled in from resources/benches).
QStringList shippedBenchNames();

// A bench configuration by shipped name or by the path of a JSON file (a name with a
// '/' or ending in .json). Throws std::invalid_argument "cannot read bench file PATH: why"
// for a file not read, else as parseBenchConfig does.
BenchConfig loadBenchConfig(const QString &name_or_path);

} // namespace starbench::app
