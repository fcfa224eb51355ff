#include "hal/modbus/modbus_turntable.h"

#include "hal/api/device_fault.h"
#include "hal/modbus/device_io.h"

#include "core/json/json_error.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace starbench::hal::modbus {
namespace {

using SteadyClock = std::chrono::steady_clock;

std::string degrees(double v)
{
    std::ostringstream s;
    s << v << " deg";
    return s.str();
}

double secondsSince(SteadyClock::time_point t)
{
    return std::chrono::duration<double>(SteadyClock::now() - t).count();
}

TurntableStatus decodeStatus(const RegisterMap &m, const RegisterView &image)
{
    TurntableStatus s;
    s.position = {image.quantity(m.quantity("rotation_position")), image.quantity(m.quantity("tilt_position"))};
    s.moving = image.statusBit(m.statusBit("moving"));
    s.in_position = image.statusBit(m.statusBit("in_position"));
    s.faulted = image.statusBit(m.statusBit("faulted"));
    const BitRef *settled = m.findStatusBit("settled");
    s.settled = settled ? image.statusBit(*settled) : s.in_position;
    const BitRef *homed = m.findStatusBit("homed");
    s.homed = homed && image.statusBit(*homed);
    if (s.faulted) {
        const Quantity *code = m.findQuantity("fault_code");
        const int value = code ? static_cast<int>(std::lround(image.quantity(*code))) : 0;
        s.fault_text = code ? m.faultText(value) : "faulted";
        s.fault_class = code ? m.faultClass(value) : FaultClass::Operator;
    }
    // An emergency-stop bit is an Operator fault whatever the fault code says.
    if (const BitRef *estop = m.findStatusBit("emergency_stop"); estop && image.statusBit(*estop)) {
        if (!s.faulted || s.fault_text.find("emergency stop") == std::string::npos)
            s.fault_text = s.faulted ? "emergency stop; " + s.fault_text : "emergency stop";
        s.faulted = true;
        s.in_position = false;
        s.fault_class = FaultClass::Operator;
    }
    return s;
}

// The bench's limits, each within the device's: a bench may narrow the travel (its cabling,
// its fixtures), never widen it. A bench limit that differs from the device's by rounding
// alone (limit registers in micro-degrees) takes the device's value.
TurntableLimits narrowedLimits(const ModbusTurntable::BenchLimits &bench, const TurntableLimits &device,
                               const std::string &origin)
{
    constexpr double kRoundingDeg = 1e-9;
    const StaticLimits &b = bench.limits;
    auto within = [&](const char *key, double bench_deg, double device_deg, bool is_minimum) {
        const bool beyond = is_minimum ? bench_deg < device_deg - kRoundingDeg : bench_deg > device_deg + kRoundingDeg;
        if (beyond)
            throw json::JsonFieldError(bench.source, json::keyPath(bench.path, key),
                                       std::string(is_minimum ? "a number at least " : "a number at most ")
                                           + json::formatNumber(device_deg) + " deg, the device's soft limit ("
                                           + origin + "): the bench's limits may only narrow the device's",
                                       json::formatNumber(bench_deg) + " deg");
        return is_minimum ? std::max(bench_deg, device_deg) : std::min(bench_deg, device_deg);
    };
    return {within("rotation_min_deg", b.rotation_min_deg, device.rotation_min_deg, true),
            within("rotation_max_deg", b.rotation_max_deg, device.rotation_max_deg, false),
            within("tilt_min_deg", b.tilt_min_deg, device.tilt_min_deg, true),
            within("tilt_max_deg", b.tilt_max_deg, device.tilt_max_deg, false)};
}

} // namespace

ModbusTurntable::ModbusTurntable(const LinkConfig &link, RegisterMap map, std::optional<BenchLimits> bench_limits)
    : map_(std::move(map))
{
    if (map_.device != "turntable")
        throw std::invalid_argument(map_.source + ": a turntable needs a turntable register map, got device \""
                                    + map_.device + "\"");
    // A device without limit registers: the limits its manual gives, from the map, or the
    // bench's travel from the bench file.
    if (!map_.findQuantity("rotation_min") && !map_.limits && !bench_limits)
        throw std::invalid_argument(map_.source
                                    + ": the turntable has no limit registers, and neither the map nor the bench file "
                                      "gives \"limits\": a table without soft limits is not driven");
    ReadPlan plan;
    for (const char *q : {"rotation_position", "tilt_position", "fault_code", "heartbeat"})
        if (const Quantity *quantity = map_.findQuantity(q))
            plan.add(*quantity);
    for (const auto &[name, bit] : map_.status)
        plan.add(bit);
    poll_blocks_ = plan.blocks();

    link_ = std::make_unique<ModbusLink>(link, "turntable " + map_.model);
    link_->setListener([this] { onLinkChange(); });
    link_->open([this](ModbusTransport &t) { poll(t); });

    const std::optional<TurntableLimits> device = readDeviceLimits();
    if (!bench_limits) {
        limits_ = *device;
        return;
    }
    const StaticLimits &b = bench_limits->limits;
    TurntableLimits in_force{b.rotation_min_deg, b.rotation_max_deg, b.tilt_min_deg, b.tilt_max_deg};
    if (device) {
        const std::string origin = map_.findQuantity("rotation_min") ? "read from its limit registers"
                                                                     : "from its register map " + map_.source;
        in_force = narrowedLimits(*bench_limits, *device, origin);
    }
    std::lock_guard lock(mutex_);
    limits_ = in_force;
    bench_limits_in_force_ = true;
}

std::optional<TurntableLimits> ModbusTurntable::readDeviceLimits()
{
    if (!map_.findQuantity("rotation_min")) {
        if (!map_.limits)
            return std::nullopt;
        return TurntableLimits{map_.limits->rotation_min_deg, map_.limits->rotation_max_deg,
                               map_.limits->tilt_min_deg, map_.limits->tilt_max_deg};
    }
    ReadPlan limit_plan;
    for (const char *q : {"rotation_min", "rotation_max", "tilt_min", "tilt_max"})
        limit_plan.add(map_.quantity(q));
    // Shared with the action: a read whose wait timed out may still run after we return.
    auto device = std::make_shared<TurntableLimits>();
    link_->execute("read the soft limits", [this, device, blocks = limit_plan.blocks()](ModbusTransport &t) {
        const RegisterImage image = readBlocks(t, blocks);
        const TurntableLimits read{
            image.quantity(map_.quantity("rotation_min")), image.quantity(map_.quantity("rotation_max")),
            image.quantity(map_.quantity("tilt_min")), image.quantity(map_.quantity("tilt_max"))};
        std::lock_guard lock(mutex_);
        *device = read;
    });
    std::lock_guard lock(mutex_);
    return *device;
}

ModbusTurntable::~ModbusTurntable()
{
    link_->close();  // stops the I/O thread before the cache it writes goes
}

void ModbusTurntable::poll(ModbusTransport &transport)
{
    const RegisterImage image = readBlocks(transport, poll_blocks_);
    const TurntableStatus status = decodeStatus(map_, image);
    const Quantity *heartbeat = map_.findQuantity("heartbeat");
    {
        std::lock_guard lock(mutex_);
        cache_ = status;
        read_at_ = SteadyClock::now();
        ++sequence_;
        if (heartbeat) {
            const double beat_s = image.quantity(*heartbeat);
            if (!heartbeat_s_ || *heartbeat_s_ != beat_s)
                heartbeat_changed_at_ = read_at_;
            heartbeat_s_ = beat_s;
        }
    }
    changed_.notify_all();
}

void ModbusTurntable::onLinkChange()
{
    const LinkHealth health = link_->health();
    {
        std::lock_guard lock(mutex_);
        if (health.state == LinkState::Lost && !loss_noted_) {
            loss_noted_ = true;
            if (cache_.moving)
                latched_fault_ = "link lost during a move (" + health.last_error
                                 + "); the table's motion was not followed, clear the fault";
        }
        if (health.state != LinkState::Lost)
            loss_noted_ = false;
    }
    changed_.notify_all();
}

void ModbusTurntable::checkAnswerableLocked() const
{
    checkReadingUsable(*link_, read_at_, latched_fault_.empty() ? "" : "; the table was moving when it was lost");
}

TurntableStatus ModbusTurntable::status() const
{
    std::lock_guard lock(mutex_);
    checkAnswerableLocked();
    TurntableStatus s = cache_;
    std::string extra = latched_fault_;
    if (heartbeat_s_) {
        const double still_s = secondsSince(heartbeat_changed_at_);
        if (still_s > link_->config().heartbeat_timeout_s) {
            std::ostringstream text;
            text << "controller not updating: heartbeat unchanged for " << still_s << " s";
            extra += (extra.empty() ? "" : "; ") + text.str();
        }
    }
    if (!latched_fault_.empty())
        s.fault_class = FaultClass::Operator;  // the motion went unobserved: a person looks first
    else if (!extra.empty() && !s.faulted)
        s.fault_class = FaultClass::Unresponsive;
    if (!extra.empty()) {
        s.faulted = true;
        s.in_position = false;
        s.settled = false;
        s.fault_text += (s.fault_text.empty() ? "" : "; ") + extra;
    }
    return s;
}

ModbusTurntable::Reading ModbusTurntable::lastReading() const
{
    std::lock_guard lock(mutex_);
    return {cache_, secondsSince(read_at_), sequence_};
}

TurntableLimits ModbusTurntable::limits() const
{
    std::lock_guard lock(mutex_);
    return limits_;
}

void ModbusTurntable::checkCommandable(const TurntablePosition &target) const
{
    std::lock_guard lock(mutex_);
    if (!latched_fault_.empty())
        throw DeviceFault(link_->describe() + ": turntable is faulted (" + latched_fault_ + "); clear the fault first");
    if (!std::isfinite(target.rotation_deg) || !std::isfinite(target.tilt_deg))
        throw DeviceFault(link_->describe() + ": turntable target is not a finite angle");
    if (!limits_.contains(target)) {
        std::ostringstream msg;
        msg << link_->describe() << ": turntable target (rotation " << target.rotation_deg << " deg, tilt "
            << target.tilt_deg << " deg) is outside the soft limits (rotation " << limits_.rotation_min_deg << ".."
            << limits_.rotation_max_deg << " deg, tilt " << limits_.tilt_min_deg << ".." << limits_.tilt_max_deg
            << " deg)";
        throw DeviceFault(msg.str());
    }
}

void ModbusTurntable::moveTo(const TurntablePosition &target)
{
    checkCommandable(target);
    const std::string &device = link_->describe();
    std::vector<EncodedWrite> writes = {encodeForDevice(device, map_.quantity("rotation_target"), target.rotation_deg),
                                        encodeForDevice(device, map_.quantity("tilt_target"), target.tilt_deg)};
    const std::string what = "move to (" + degrees(target.rotation_deg) + ", " + degrees(target.tilt_deg) + ")";
    // The action captures by value: a command whose wait timed out may still run.
    link_->execute(what, [this, what, writes](ModbusTransport &t) {
        refusable(t, link_->describe(), what, map_, [&] {
            writeHolding(t, writes);
            sendCommand(t, map_.command("move"));
        });
    });
}

void ModbusTurntable::jog(TurntableAxis axis, double delta_deg)
{
    const bool rotation = axis == TurntableAxis::Rotation;
    const std::string &device = link_->describe();
    const std::string what = std::string("jog ") + (rotation ? "rotation" : "tilt") + " by " + degrees(delta_deg);
    if (!std::isfinite(delta_deg))
        throw DeviceFault(device + ": " + what + ": the step is not a finite angle");
    {
        std::lock_guard lock(mutex_);
        if (!latched_fault_.empty())
            throw DeviceFault(device + ": turntable is faulted (" + latched_fault_ + "); clear the fault first");
    }
    if (const CommandRef *jog = map_.findCommand(rotation ? "jog_rotation" : "jog_tilt")) {
        const EncodedWrite delta = encodeForDevice(device, map_.quantity("jog_delta"), delta_deg);
        link_->execute(what, [this, what, delta, jog, rotation, delta_deg](ModbusTransport &t) {
            // The device refuses a jog past its own limits only: one past the bench's is
            // refused here, from the target the device steps from.
            if (bench_limits_in_force_) {
                TurntablePosition target = readTarget(t);
                (rotation ? target.rotation_deg : target.tilt_deg) += delta_deg;
                checkCommandable(target);
            }
            refusable(t, link_->describe(), what, map_, [&] {
                writeHolding(t, {delta});
                sendCommand(t, *jog);
            });
        }, ModbusLink::Retry::Never);
        return;
    }
    // No relative move on the device: step from the target it holds.
    link_->execute(what, [this, what, rotation, delta_deg](ModbusTransport &t) {
        const std::string &name = link_->describe();
        TurntablePosition target = readTarget(t);
        (rotation ? target.rotation_deg : target.tilt_deg) += delta_deg;
        checkCommandable(target);
        const EncodedWrite w = encodeForDevice(name, map_.quantity(rotation ? "rotation_target" : "tilt_target"),
                                               rotation ? target.rotation_deg : target.tilt_deg);
        refusable(t, name, what, map_, [&] {
            writeHolding(t, {w});
            sendCommand(t, map_.command("move"));
        });
    }, ModbusLink::Retry::Never);
}

TurntablePosition ModbusTurntable::readTarget(ModbusTransport &transport) const
{
    const Quantity &rt = map_.quantity("rotation_target");
    const Quantity &tt = map_.quantity("tilt_target");
    return {decodeQuantity(rt, transport.readRegisters(Table::Holding, rt.address, rt.registers())),
            decodeQuantity(tt, transport.readRegisters(Table::Holding, tt.address, tt.registers()))};
}

void ModbusTurntable::command(const std::string &what, const char *name)
{
    const CommandRef *c = &map_.command(name);
    link_->execute(what, [this, what, c](ModbusTransport &t) {
        refusable(t, link_->describe(), what, map_, [&] { sendCommand(t, *c); });
    });
}

void ModbusTurntable::stop() { command("stop", "stop"); }

void ModbusTurntable::emergencyStop() { command("emergency stop", "emergency_stop"); }

void ModbusTurntable::home()
{
    {
        std::lock_guard lock(mutex_);
        if (!latched_fault_.empty())
            throw DeviceFault(link_->describe() + ": turntable is faulted (" + latched_fault_ + "); clear the fault first");
    }
    command("home", "home");
}

void ModbusTurntable::clearFault()
{
    command("clear fault", "clear_fault");
    std::lock_guard lock(mutex_);
    latched_fault_.clear();
}

void ModbusTurntable::setMotionProfile(double max_speed_deg_s, double acceleration_deg_s2)
{
    const std::string &device = link_->describe();
    if (!(std::isfinite(max_speed_deg_s) && max_speed_deg_s > 0.0) || !(std::isfinite(acceleration_deg_s2) && acceleration_deg_s2 > 0.0)) {
        std::ostringstream msg;
        msg << device << ": turntable speed and acceleration must be positive, got " << max_speed_deg_s << " deg/s and "
            << acceleration_deg_s2 << " deg/s^2";
        throw DeviceFault(msg.str());
    }
    // One speed for both axes, or the same speed in each axis's register; the acceleration
    // only where the device has one (else it keeps its own ramp).
    std::vector<EncodedWrite> writes;
    if (const Quantity *speed = map_.findQuantity("max_speed")) {
        writes.push_back(encodeForDevice(device, *speed, max_speed_deg_s));
    } else {
        writes.push_back(encodeForDevice(device, map_.quantity("rotation_max_speed"), max_speed_deg_s));
        writes.push_back(encodeForDevice(device, map_.quantity("tilt_max_speed"), max_speed_deg_s));
    }
    if (const Quantity *acceleration = map_.findQuantity("acceleration"))
        writes.push_back(encodeForDevice(device, *acceleration, acceleration_deg_s2));
    const std::string what = "set the motion profile";
    link_->execute(what, [this, what, writes](ModbusTransport &t) {
        refusable(t, link_->describe(), what, map_, [&] { writeHolding(t, writes); });
    });
}

bool ModbusTurntable::waitUntilStopped(std::chrono::milliseconds timeout)
{
    const auto deadline = SteadyClock::now() + timeout;
    std::unique_lock lock(mutex_);
    const std::uint64_t first = sequence_;
    while (true) {
        checkAnswerableLocked();
        if (sequence_ > first && !cache_.moving)
            return true;
        if (changed_.wait_until(lock, deadline) == std::cv_status::timeout) {
            checkAnswerableLocked();
            return sequence_ > first && !cache_.moving;
        }
    }
}

} // namespace starbench::hal::modbus
