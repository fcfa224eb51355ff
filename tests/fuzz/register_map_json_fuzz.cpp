// Modbus register maps (hal/modbus parseRegisterMap): a map or an invalid_argument. An
// accepted map sizes a server's tables (RegisterBank) and plans its reads.
#include "fuzz_support.h"

#include "hal/modbus/register_map.h"
#include "hal/modbus/register_values.h"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace starbench::hal::modbus;
    RegisterMap map;
    try {
        map = parseRegisterMap(std::string(reinterpret_cast<const char *>(data), size), "fuzz.json");
    } catch (const std::invalid_argument &) {
        return 0;
    }
    const RegisterBank bank(map);
    ReadPlan plan;
    for (const auto &[name, q] : map.quantities) {
        plan.add(q);
        (void)bank.quantity(q);  // every mapped register is served
    }
    for (const auto &[name, b] : map.status) {
        plan.add(b);
        (void)bank.statusBit(b);
    }
    (void)plan.blocks();
    for (const auto &[code, text] : map.fault_codes)
        (void)map.faultText(code);
    return 0;
}
