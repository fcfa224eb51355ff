#pragma once

// A starbench-simd for the remote star sensor's tests: started on free ports (Modbus,
// star sensor, control), with the remote sensor and the Modbus instruments on it.
#include "hal/api/bench.h"
#include "hal/remote/remote_star_sensor.h"
#include "modbus_simd_process.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace starbench::testing_support {

// The star-sensor port a simd printed ("serving star-sensor on 127.0.0.1:PORT"); 0 if none.
int sensorPortIn(const std::string &simd_output);

// The remote sensor's link to `port` with the tests' timings (`response_ms` reply timeout).
hal::remote::RemoteSensorConfig remoteLink(int port, int response_ms = 2000);

class RemoteSimd {
public:
    // Starts simd with `args` (plus --sensor-port 0 unless given).
    explicit RemoteSimd(std::vector<std::string> args = {});
    SimdProcess &process() { return *process_; }
    int sensorPort() const { return sensor_port_; }
    std::unique_ptr<hal::remote::RemoteStarSensor> sensor(int response_ms = 2000) const;
    // The whole bench on this simd: Modbus turntable, star simulator and environment
    // monitor, the remote star sensor, on one real-time clock.
    hal::Bench bench() const;
    // SIGKILL, then a new simd on the same Modbus and sensor ports.
    void restartOnSamePorts();

private:
    std::vector<std::string> args_;
    std::unique_ptr<SimdProcess> process_;
    int sensor_port_ = 0;
};

} // namespace starbench::testing_support
