#include "app/simd/telemetry_emitter.h"

#include "hal/modbus/pseudo_terminal.h"
#include "hal/telemetry/frame_encoder.h"

#include <arpa/inet.h>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

namespace starbench::simd {
namespace {

using hal::telemetry::FrameDescription;

sockaddr_in udpAddress(const std::string &target)
{
    const auto colon = target.rfind(':');
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(std::stoi(target.substr(colon + 1))));
    if (inet_pton(AF_INET, target.substr(0, colon).c_str(), &a.sin_addr) != 1)
        throw std::invalid_argument("--telemetry-udp: \"" + target + "\" is not an IPv4 address and port");
    return a;
}

// The raw value of `field` whose (enumeration) text is `text`, or the number it spells.
double valueNamed(const hal::telemetry::Field &field, const std::string &text)
{
    for (const auto &[raw, name] : field.enumeration)
        if (name == text)
            return static_cast<double>(raw) * field.scalar.scale + field.scalar.offset;
    char *end = nullptr;
    const double raw = std::strtod(text.c_str(), &end);  // the description's reader has checked it is a number
    return (end && *end == '\0' ? raw : 0.0) * field.scalar.scale + field.scalar.offset;
}

// A value of `field` that is not one of `valid`.
double invalidValue(const hal::telemetry::Field &field, const std::vector<std::string> &valid)
{
    for (std::int64_t raw = 0; raw < 256; ++raw) {
        bool listed = false;
        const auto it = field.enumeration.find(raw);
        for (const std::string &v : valid)
            listed = listed || v == std::to_string(raw) || (it != field.enumeration.end() && it->second == v);
        if (!listed)
            return static_cast<double>(raw) * field.scalar.scale + field.scalar.offset;
    }
    return 0.0;
}

} // namespace

TelemetryEmitter::TelemetryEmitter(FrameDescription description, WorldSource world, bool pty, const std::string &udp_target)
    : d_(std::move(description)), world_(std::move(world)), udp_target_(udp_target)
{
    if (pty) {
        hal::modbus::PseudoTerminal t = hal::modbus::openPseudoTerminal();
        pty_master_ = t.master_fd;
        pty_slave_ = t.slave_fd;  // kept open: a reader closing its port is no hang-up here
        pty_device_ = t.device;
        ::fcntl(pty_master_, F_SETFL, ::fcntl(pty_master_, F_GETFL) | O_NONBLOCK);
    }
    if (!udp_target_.empty()) {
        udpAddress(udp_target_);  // checked before the thread starts
        udp_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
        if (udp_ < 0)
            throw std::runtime_error("--telemetry-udp: no socket");
    }
    thread_ = std::thread([this] { run(); });
    commands_ = std::thread([this] { readCommands(); });
}

TelemetryEmitter::~TelemetryEmitter()
{
    stop_ = true;
    thread_.join();
    commands_.join();
    for (int fd : {pty_master_, pty_slave_, udp_})
        if (fd >= 0)
            ::close(fd);
}

void TelemetryEmitter::run()
{
    const hal::telemetry::AttitudeMapping &a = d_.attitude;
    const hal::telemetry::Field *valid_field = a.valid_field.empty() ? nullptr : d_.field(a.valid_field);
    while (!stop_) {
        const std::shared_ptr<hal::sim::SimWorld> world = world_();
        Eigen::Quaterniond truth;
        std::vector<std::array<double, 2>> centroids;
        hal::AttitudeSample s;
        try {
            s = world->nextAttitude(&truth, &centroids);  // waits for the stream's next output
        } catch (const std::exception &) {
            continue;  // a world in a fault state sends nothing this period
        }
        hal::telemetry::FrameContent c;
        const bool valid = s.valid && !standby_;
        if (s.valid)
            c.q_wxyz = {s.q_w, s.q_x, s.q_y, s.q_z};
        if (!a.star_count.empty())
            c.values[a.star_count] = s.star_count;
        if (valid_field)
            c.values[a.valid_field] = valid ? valueNamed(*valid_field, a.valid_values.front())
                                            : invalidValue(*valid_field, a.valid_values);
        if (!a.counter.empty()) {
            const hal::telemetry::Field &f = *d_.field(a.counter);
            const int bits = f.scalar.bit_count > 0 ? f.scalar.bit_count : static_cast<int>(scalarSize(f.scalar.type) * 8);
            const double ticks = std::nearbyint(s.timestamp_s * a.counter_rate_hz);
            c.values[a.counter] = bits >= 53 ? ticks : std::fmod(ticks, std::ldexp(1.0, bits));
        } else if (!a.seconds.empty()) {
            const double whole = std::floor(s.timestamp_s);
            c.values[a.seconds] = whole;
            if (!a.subseconds.empty())
                c.values[a.subseconds] =
                    std::min(std::floor((s.timestamp_s - whole) * a.subseconds_per_second), a.subseconds_per_second - 1);
        }
        if (d_.field("temperature_c"))
            c.values["temperature_c"] = world->sensorTemperatureC();
        if (d_.field("exposure_ms"))
            c.values["exposure_ms"] = world->exposureMs();
        if (d_.stars)
            for (std::size_t i = 0; i < centroids.size() && i < d_.stars->max_stars; ++i)
                c.stars.push_back({{"x_px", centroids[i][0]}, {"y_px", centroids[i][1]}});
        try {
            send(hal::telemetry::encodeFrame(d_, c));
        } catch (const std::invalid_argument &) {
            // a value outside its field (a centroid off a small format's range): not sent
        }
    }
}

void TelemetryEmitter::send(const std::vector<std::uint8_t> &frame)
{
    if (pty_master_ >= 0) {
        // Non-blocking: with no reader the line's buffer fills and frames are dropped, as on a wire.
        [[maybe_unused]] const ssize_t n = ::write(pty_master_, frame.data(), frame.size());
    }
    if (udp_ >= 0) {
        const sockaddr_in to = udpAddress(udp_target_);
        ::sendto(udp_, frame.data(), frame.size(), 0, reinterpret_cast<const sockaddr *>(&to), sizeof to);
    }
}

void TelemetryEmitter::readCommands()
{
    std::uint8_t buffer[512];
    while (!stop_) {
        pollfd p[2] = {{pty_master_, POLLIN, 0}, {udp_, POLLIN, 0}};
        if (::poll(p, 2, 50) <= 0)
            continue;
        for (int fd : {pty_master_, udp_}) {
            if (fd < 0)
                continue;
            for (;;) {
                const ssize_t n = ::read(fd, buffer, sizeof buffer);
                if (n <= 0)
                    break;
                command_bytes_.insert(command_bytes_.end(), buffer, buffer + n);
            }
        }
        while (!command_bytes_.empty()) {
            std::size_t consumed = 0;
            const auto command = hal::telemetry::matchCommand(d_, command_bytes_.data(), command_bytes_.size(), &consumed);
            if (command)
                apply(command->name, command->value, command->named);
            if (consumed == 0)
                break;  // the rest of a command still to come
            command_bytes_.erase(command_bytes_.begin(), command_bytes_.begin() + static_cast<std::ptrdiff_t>(consumed));
        }
        if (command_bytes_.size() > 4096)
            command_bytes_.clear();
    }
}

void TelemetryEmitter::apply(const std::string &name, double value, const std::string &named)
{
    const std::shared_ptr<hal::sim::SimWorld> world = world_();
    try {
        if (name == "exposure")
            world->setExposureMs(value);
        else if (name == "rate")
            world->setAttitudeRateHz(value);
        else if (name == "gain")
            world->setGainEPerAdu(value);
        else if (name == "mode")
            standby_ = named == "standby";
        else if (name == "reset")
            standby_ = false;
    } catch (const std::exception &) {
        // refused by the simulated sensor, as a real one ignores a command it cannot follow
    }
}

} // namespace starbench::simd
