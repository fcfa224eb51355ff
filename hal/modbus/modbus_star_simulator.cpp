#include "hal/modbus/modbus_star_simulator.h"

#include "hal/api/device_fault.h"
#include "hal/modbus/device_io.h"

#include <cmath>
#include <stdexcept>

namespace starbench::hal::modbus {

ModbusStarSimulator::ModbusStarSimulator(const LinkConfig &link, RegisterMap map) : map_(std::move(map))
{
    if (map_.device != "star_simulator")
        throw std::invalid_argument(map_.source + ": a star simulator needs a star_simulator register map, got device \""
                                    + map_.device + "\"");
    ReadPlan plan;
    plan.add(map_.quantity("mode"));
    plan.add(map_.quantity("magnitude"));
    for (const auto &[name, bit] : map_.status)
        plan.add(bit);
    poll_blocks_ = plan.blocks();
    link_ = std::make_unique<ModbusLink>(link, "star simulator " + map_.model);
    link_->open([this](ModbusTransport &t) { poll(t); });
    if (map_.catalogue)
        link_->execute("read the catalogue", [this](ModbusTransport &t) { readCatalogue(t); });
}

ModbusStarSimulator::~ModbusStarSimulator() { link_->close(); }

void ModbusStarSimulator::poll(ModbusTransport &transport)
{
    const RegisterImage image = readBlocks(transport, poll_blocks_);
    const Quantity &mode = map_.quantity("mode");
    const auto raw_mode = static_cast<int>(std::lround(image.quantity(mode)));
    State s;
    if (raw_mode == mode.values.at("static_pattern"))
        s.mode = StarSimulatorMode::StaticPattern;
    else if (raw_mode == mode.values.at("single_star"))
        s.mode = StarSimulatorMode::SingleStar;
    else
        throw std::out_of_range("mode register reads " + std::to_string(raw_mode) + ", a value the map does not name");
    s.magnitude = image.quantity(map_.quantity("magnitude"));
    s.star_on = image.statusBit(map_.statusBit("star_on"));
    const BitRef *lamp = map_.findStatusBit("lamp_failure");
    s.lamp_failure = lamp && image.statusBit(*lamp);
    std::lock_guard lock(mutex_);
    cache_ = s;
    read_at_ = std::chrono::steady_clock::now();
}

void ModbusStarSimulator::readCatalogue(ModbusTransport &transport)
{
    const Quantity &count_q = map_.quantity("catalogue_count");
    const int count = static_cast<int>(
        std::lround(decodeQuantity(count_q, transport.readRegisters(count_q.table, count_q.address, count_q.registers()))));
    const RecordArray &records = *map_.catalogue;
    if (count < 0 || count > records.max_count)
        throw DeviceFault(link_->describe() + ": the catalogue claims " + std::to_string(count) + " stars (at most "
                          + std::to_string(records.max_count) + ")");
    std::vector<CatalogueStar> stars;
    if (count > 0) {
        ReadPlan plan;
        plan.add(records.table, records.address, count * records.stride);
        const RegisterImage image = readBlocks(transport, plan.blocks());
        for (int i = 0; i < count; ++i) {
            auto field = [&](const char *name, double fallback) {
                const auto it = records.fields.find(name);
                if (it == records.fields.end())
                    return fallback;
                Quantity q = it->second;
                q.address += records.address + i * records.stride;
                return image.quantity(q);
            };
            stars.push_back({static_cast<int>(std::lround(field("id", i + 1))), field("x", 0.0), field("y", 0.0),
                             field("z", 1.0), field("magnitude", 0.0)});
        }
    }
    std::lock_guard lock(mutex_);
    catalogue_ = std::move(stars);
}

ModbusStarSimulator::State ModbusStarSimulator::usableState() const
{
    std::lock_guard lock(mutex_);
    checkReadingUsable(*link_, read_at_);
    return cache_;
}

void ModbusStarSimulator::write(const std::string &what, std::function<void(ModbusTransport &)> request)
{
    link_->execute(what, [this, what, request](ModbusTransport &t) {
        refusable(t, link_->describe(), what, map_, [&] { request(t); });
    });
}

void ModbusStarSimulator::setMode(StarSimulatorMode mode)
{
    const Quantity &q = map_.quantity("mode");
    const bool pattern = mode == StarSimulatorMode::StaticPattern;
    const EncodedWrite w = encodeForDevice(link_->describe(), q, q.values.at(pattern ? "static_pattern" : "single_star"));
    write(pattern ? "switch to the static pattern" : "switch to the single star",
          [w](ModbusTransport &t) { writeHolding(t, {w}); });
}

StarSimulatorMode ModbusStarSimulator::mode() const { return usableState().mode; }

std::vector<CatalogueStar> ModbusStarSimulator::catalogue() const
{
    std::lock_guard lock(mutex_);
    return catalogue_;
}

void ModbusStarSimulator::setStarOn(bool on)
{
    const int coil = map_.statusBit("star_on").address;
    write(on ? "star on" : "star off", [coil, on](ModbusTransport &t) { t.writeCoil(coil, on); });
}

bool ModbusStarSimulator::isStarOn() const
{
    const State s = usableState();
    return s.star_on && !s.lamp_failure;
}

void ModbusStarSimulator::setMagnitude(double magnitude)
{
    const EncodedWrite w = encodeForDevice(link_->describe(), map_.quantity("magnitude"), magnitude);
    write("set the magnitude to " + std::to_string(magnitude), [w](ModbusTransport &t) { writeHolding(t, {w}); });
}

double ModbusStarSimulator::magnitude() const { return usableState().magnitude; }

std::optional<MagnitudeRange> ModbusStarSimulator::magnitudeRange() const
{
    const Quantity &q = map_.quantity("magnitude");
    if (!q.min_value || !q.max_value)
        return std::nullopt;
    return MagnitudeRange{*q.min_value, *q.max_value};
}

} // namespace starbench::hal::modbus
