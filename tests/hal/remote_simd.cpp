#include "remote_simd.h"

#include "hal/modbus/modbus_backends.h"

#include <regex>
#include <stdexcept>

namespace starbench::testing_support {

int sensorPortIn(const std::string &simd_output)
{
    const std::regex serving("serving star-sensor on [0-9.]+:([0-9]+)\n");
    std::smatch m;
    return std::regex_search(simd_output, m, serving) ? std::stoi(m[1]) : 0;
}

hal::remote::RemoteSensorConfig remoteLink(int port, int response_ms)
{
    hal::remote::RemoteSensorConfig c;
    c.host = "127.0.0.1";
    c.port = port;
    c.connect_timeout = std::chrono::milliseconds(1000);
    c.response_timeout = std::chrono::milliseconds(response_ms);
    return c;
}

RemoteSimd::RemoteSimd(std::vector<std::string> args) : args_(std::move(args))
{
    bool has_sensor_port = false;
    for (const std::string &a : args_)
        has_sensor_port = has_sensor_port || a == "--sensor-port";
    if (!has_sensor_port)
        args_.insert(args_.end(), {"--sensor-port", "0"});
    process_ = std::make_unique<SimdProcess>(args_);
    sensor_port_ = sensorPortIn(process_->output());
    if (sensor_port_ == 0)
        throw std::runtime_error("starbench-simd did not serve the star sensor:\n" + process_->output());
}

std::unique_ptr<hal::remote::RemoteStarSensor> RemoteSimd::sensor(int response_ms) const
{
    return hal::remote::makeRemoteStarSensor(remoteLink(sensor_port_, response_ms));
}

hal::Bench RemoteSimd::bench() const
{
    namespace mb = hal::modbus;
    hal::Bench bench;
    bench.description = "the whole bench on starbench-simd";
    bench.clock = mb::makeRealTimeClock();
    bench.deterministic = false;
    bench.turntable = mb::makeModbusTurntable(process_->link(1), mb::loadRegisterMap("turntable-sim"));
    bench.star_simulator = mb::makeModbusStarSimulator(process_->link(2), mb::loadRegisterMap("star-simulator-sim"));
    bench.environment = mb::makeModbusEnvironmentMonitor(process_->link(3), mb::loadRegisterMap("environment-sim"),
                                                         bench.clock);
    hal::remote::RemoteSensorConfig link = remoteLink(sensor_port_);
    link.clock = bench.clock;
    bench.star_sensor = hal::remote::makeRemoteStarSensor(link);
    return bench;
}

void RemoteSimd::restartOnSamePorts()
{
    const int port = process_->port();
    process_->kill();
    std::vector<std::string> args = {"--port", std::to_string(port), "--sensor-port", std::to_string(sensor_port_)};
    for (std::size_t i = 0; i < args_.size(); ++i) {
        if (args_[i] == "--port" || args_[i] == "--sensor-port")
            ++i;  // replaced by the ports of the first process
        else
            args.push_back(args_[i]);
    }
    process_ = std::make_unique<SimdProcess>(args);
}

} // namespace starbench::testing_support
