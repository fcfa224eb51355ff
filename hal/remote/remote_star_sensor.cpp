#include "hal/remote/remote_star_sensor.h"

#include "hal/api/device_fault.h"
#include "hal/remote/sensor_payloads.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace starbench::hal::remote {

RemoteStarSensor::RemoteStarSensor(RemoteSensorConfig config)
    : config_(std::move(config)), where_("star sensor at " + config_.host + ":" + std::to_string(config_.port))
{
    if (config_.port < 1 || config_.port > 65535)
        throw std::invalid_argument("star sensor port " + std::to_string(config_.port) + " is outside 1 .. 65535");
    if (config_.connect_timeout.count() <= 0 || config_.response_timeout.count() <= 0)
        throw std::invalid_argument("star sensor timeouts must be positive");
    exposure_ms_ = number(MessageType::GetExposure);
    attitude_rate_hz_ = number(MessageType::GetAttitudeRate);
}

std::unique_ptr<RemoteStarSensor> makeRemoteStarSensor(const RemoteSensorConfig &config)
{
    return std::make_unique<RemoteStarSensor>(config);
}

bool RemoteStarSensor::connected() const
{
    std::lock_guard lock(mutex_);
    return socket_.isOpen();
}

int RemoteStarSensor::reconnects() const
{
    std::lock_guard lock(mutex_);
    return std::max(connections_ - 1, 0);
}

void RemoteStarSensor::connectLocked() const
{
    try {
        socket_ = connectTcp(config_.host, config_.port, config_.connect_timeout);
    } catch (const std::runtime_error &e) {
        throw DeviceFault(where_ + ": " + e.what(), DeviceFaultKind::Unreachable);
    }
    ++connections_;
}

void RemoteStarSensor::linkLost(const std::string &why) const
{
    socket_.close();  // a late reply must not be taken for the next request's
    throw DeviceFault(where_ + ": " + why, DeviceFaultKind::Unreachable);
}

double RemoteStarSensor::onBenchClock(double sensor_s, double sensor_clock_s, const Reply &reply) const
{
    if (!config_.clock || !std::isfinite(sensor_clock_s))
        return sensor_s;
    return sensor_s + (reply.received_s - sensor_clock_s);
}

std::chrono::milliseconds RemoteStarSensor::exposureAllowance() const
{
    std::lock_guard lock(mutex_);
    return std::chrono::milliseconds(static_cast<long long>(std::ceil(std::max(exposure_ms_, 0.0))));
}

RemoteStarSensor::Reply RemoteStarSensor::call(MessageType request, const std::vector<std::uint8_t> &payload,
                                               MessageType expected, std::chrono::milliseconds extra) const
{
    std::lock_guard lock(mutex_);
    // A server closes a connection left idle past its deadline (or to make room for
    // another client): nothing was asked on it, so a new one takes its place.
    if (socket_.isOpen() && readableNow(socket_.fd()))
        socket_.close();
    if (!socket_.isOpen())
        connectLocked();
    const std::uint32_t id = next_request_id_++;
    const std::vector<std::uint8_t> message = encodeMessage(request, id, payload);
    const std::string name = messageTypeName(static_cast<std::uint16_t>(request));
    const auto timeout = config_.response_timeout + extra;
    const auto deadline = SteadyClock::now() + timeout;
    if (const IoResult sent = sendAll(socket_.fd(), message.data(), message.size(), deadline); !sent.ok())
        linkLost(name + ": cannot send: " + describeIo(sent, timeout));

    std::uint8_t head[kHeaderBytes];
    if (const IoResult got = recvExact(socket_.fd(), head, sizeof head, deadline); !got.ok())
        linkLost(name + ": " + describeIo(got, timeout));
    const double received_s = config_.clock ? config_.clock->nowS() : 0.0;
    const MessageHeader header = readHeader(head);
    try {
        checkHeader(header, kMaxReplyPayload);
    } catch (const ProtocolError &e) {
        linkLost(name + ": bad reply: " + e.what());
    }
    Reply reply{static_cast<MessageType>(header.type), std::vector<std::uint8_t>(header.payload_length), received_s};
    if (const IoResult got = recvExact(socket_.fd(), reply.payload.data(), reply.payload.size(), deadline); !got.ok())
        linkLost(name + ": " + describeIo(got, timeout) + " (reply cut short)");
    if (header.request_id != id)
        linkLost(name + ": bad reply: request id " + std::to_string(header.request_id) + ", expected "
                 + std::to_string(id));
    if (reply.type == MessageType::Error) {
        ErrorReply error;
        try {
            error = decodeError(reply.payload);
        } catch (const ProtocolError &e) {
            linkLost(name + ": bad reply: " + e.what());
        }
        if (error.code == ErrorCode::DeviceFault)
            throw DeviceFault(where_ + ": " + error.text);
        throw DeviceFault(where_ + ": " + name + " refused (" + errorCodeName(error.code) + "): " + error.text);
    }
    if (reply.type != expected)
        linkLost(name + ": bad reply: " + messageTypeName(header.type) + ", expected "
                 + messageTypeName(static_cast<std::uint16_t>(expected)));
    return reply;
}

double RemoteStarSensor::number(MessageType request) const
{
    const Reply r = call(request, {}, MessageType::Number);
    try {
        return decodeNumber(r.payload, "Number");
    } catch (const ProtocolError &e) {
        std::lock_guard lock(mutex_);
        linkLost(std::string("bad reply: ") + e.what());
    }
}

SensorInfo RemoteStarSensor::info() const
{
    const Reply r = call(MessageType::GetInfo, {}, MessageType::Info);
    try {
        return decodeInfo(r.payload);
    } catch (const ProtocolError &e) {
        std::lock_guard lock(mutex_);
        linkLost(std::string("bad reply: ") + e.what());
    }
}

void RemoteStarSensor::setExposure(double exposure_ms)
{
    call(MessageType::SetExposure, encodeNumber(exposure_ms), MessageType::Ok);
    std::lock_guard lock(mutex_);
    exposure_ms_ = exposure_ms;
}

double RemoteStarSensor::exposureMs() const
{
    const double v = number(MessageType::GetExposure);
    std::lock_guard lock(mutex_);
    exposure_ms_ = v;
    return v;
}

void RemoteStarSensor::setGain(double gain_e_per_adu)
{
    call(MessageType::SetGain, encodeNumber(gain_e_per_adu), MessageType::Ok);
}

double RemoteStarSensor::gainEPerAdu() const { return number(MessageType::GetGain); }

Frame RemoteStarSensor::captured(MessageType type, const std::vector<std::uint8_t> &payload)
{
    const Reply r = call(type, payload, MessageType::Frame, exposureAllowance());
    try {
        double clock_s = 0.0;
        Frame frame = decodeFrame(r.payload, clock_s);
        frame.timestamp_s = onBenchClock(frame.timestamp_s, clock_s, r);
        return frame;
    } catch (const ProtocolError &e) {
        std::lock_guard lock(mutex_);
        linkLost(std::string("bad reply: ") + e.what());
    }
}

Frame RemoteStarSensor::captureFull() { return captured(MessageType::CaptureFull, {}); }

Frame RemoteStarSensor::captureWindow(const PixelWindow &window)
{
    return captured(MessageType::CaptureWindow, encodeWindow(window));
}

double RemoteStarSensor::temperatureC() const { return number(MessageType::GetTemperature); }

void RemoteStarSensor::setAttitudeRate(double rate_hz)
{
    call(MessageType::SetAttitudeRate, encodeNumber(rate_hz), MessageType::Ok);
    std::lock_guard lock(mutex_);
    attitude_rate_hz_ = rate_hz;
}

double RemoteStarSensor::attitudeRateHz() const
{
    const double v = number(MessageType::GetAttitudeRate);
    std::lock_guard lock(mutex_);
    attitude_rate_hz_ = v;
    return v;
}

AttitudeSample RemoteStarSensor::nextAttitude()
{
    std::chrono::milliseconds period{0};
    {
        std::lock_guard lock(mutex_);
        if (attitude_rate_hz_ > 0.0 && std::isfinite(attitude_rate_hz_))
            period = std::chrono::milliseconds(static_cast<long long>(std::ceil(1000.0 / attitude_rate_hz_)));
    }
    const Reply r = call(MessageType::NextAttitude, {}, MessageType::Attitude, period + exposureAllowance());
    try {
        double clock_s = 0.0;
        AttitudeSample sample = decodeAttitude(r.payload, clock_s);
        sample.timestamp_s = onBenchClock(sample.timestamp_s, clock_s, r);
        return sample;
    } catch (const ProtocolError &e) {
        std::lock_guard lock(mutex_);
        linkLost(std::string("bad reply: ") + e.what());
    }
}

} // namespace starbench::hal::remote
