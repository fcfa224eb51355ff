#include "hal/modbus/device_io.h"

#include "hal/api/device_fault.h"
#include "hal/modbus/modbus_link.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

namespace starbench::hal::modbus {

RegisterImage readBlocks(ModbusTransport &transport, const std::vector<ReadBlock> &blocks)
{
    RegisterImage image;
    for (const ReadBlock &b : blocks) {
        if (isBitTable(b.table))
            image.storeBits(b.table, b.address, transport.readBits(b.table, b.address, b.count));
        else
            image.storeWords(b.table, b.address, transport.readRegisters(b.table, b.address, b.count));
    }
    return image;
}

EncodedWrite encodeForDevice(const std::string &device, const Quantity &q, double value)
{
    try {
        return {&q, encodeQuantity(q, value)};
    } catch (const std::invalid_argument &e) {
        throw DeviceFault(device + ": " + e.what());
    }
}

void writeHolding(ModbusTransport &transport, std::vector<EncodedWrite> writes)
{
    std::sort(writes.begin(), writes.end(),
              [](const EncodedWrite &a, const EncodedWrite &b) { return a.quantity->address < b.quantity->address; });
    std::vector<std::uint16_t> run;
    int run_start = 0;
    for (const EncodedWrite &w : writes) {
        const int address = w.quantity->address;
        if (!run.empty() && (address != run_start + static_cast<int>(run.size()) || run.size() + w.words.size() > 123)) {
            transport.writeRegisters(run_start, run);
            run.clear();
        }
        if (run.empty())
            run_start = address;
        run.insert(run.end(), w.words.begin(), w.words.end());
    }
    if (!run.empty())
        transport.writeRegisters(run_start, run);
}

void sendCommand(ModbusTransport &transport, const CommandRef &command)
{
    if (command.table == Table::Coil) {
        transport.writeCoil(command.address, true);
        return;
    }
    transport.writeRegisters(command.address, std::vector<std::uint16_t>{command.value});
    if (!command.done_value)
        return;
    // The handshake: the device shows it has taken the command by writing done_value back.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(command.handshake_timeout_ms);
    std::uint16_t reads = command.value;
    for (;;) {
        reads = transport.readRegisters(Table::Holding, command.address, 1).at(0);
        if (reads == *command.done_value)
            return;
        if (std::chrono::steady_clock::now() >= deadline)
            break;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    throw DeviceFault("command " + command.name + " not taken: holding register " + std::to_string(command.address)
                          + " still reads " + std::to_string(reads) + ", not " + std::to_string(*command.done_value)
                          + ", after " + std::to_string(command.handshake_timeout_ms) + " ms");
}

void refusable(ModbusTransport &transport, const std::string &device, const std::string &what, const RegisterMap &map,
               const std::function<void()> &request)
{
    try {
        request();
    } catch (const ModbusError &e) {
        if (e.kind() != ModbusError::Kind::Exception)
            throw;
        std::string text = device + ": " + what + " refused: Modbus exception " + std::to_string(e.exceptionCode()) + " ("
                           + exceptionText(e.exceptionCode()) + ")";
        if (const Quantity *code = map.findQuantity("fault_code")) {
            try {
                const std::vector<std::uint16_t> words = transport.readRegisters(code->table, code->address, code->registers());
                const auto value = static_cast<int>(std::lround(decodeQuantity(*code, words)));
                if (value != 0)
                    text += "; device fault " + std::to_string(value) + ": " + map.faultText(value);
            } catch (const ModbusError &) {
                // The refusal is the news; a fault code that cannot be read adds nothing.
            }
        }
        throw DeviceFault(text);
    }
}

void checkReadingUsable(const ModbusLink &link, std::chrono::steady_clock::time_point read_at,
                        const std::string &lost_note)
{
    const LinkHealth health = link.health();
    if (health.state == LinkState::Lost)
        throw DeviceFault(link.describe() + ": link lost (" + health.last_error + ")" + lost_note,
                          DeviceFaultKind::Unreachable);
    if (!health.poll_refusal.empty())
        throw DeviceFault(health.poll_refusal);
    const double age_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - read_at).count();
    if (age_s > link.config().effectiveStaleAfterS()) {
        std::ostringstream text;
        text << link.describe() << ": no reading for " << age_s << " s (link " << linkStateName(health.state) << ": "
             << health.last_error << ")";
        throw DeviceFault(text.str(), DeviceFaultKind::Unreachable);
    }
}

} // namespace starbench::hal::modbus
