// Modbus replies through the register codec (hal/modbus register_codec, register_values):
// the first byte picks a shipped register map; the rest are the words and bits a device
// sent for the blocks the backends poll (every quantity and status bit of the map, and
// the star simulator's catalogue records), stored in a RegisterImage as readBlocks does.
// Every value is then decoded as the backends decode it. A register value is data, not
// an error: nothing may throw here but the backends' own refusals (a mode value the map
// does not name, a catalogue count out of range).
#include "fuzz_support.h"

#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/register_values.h"

#include <cmath>
#include <vector>

namespace {

using namespace starbench::hal::modbus;

const std::vector<RegisterMap> &shippedMaps()
{
    static const std::vector<RegisterMap> maps = [] {
        std::vector<RegisterMap> loaded;
        for (const std::string &name : shippedRegisterMaps())
            loaded.push_back(loadRegisterMap(name));
        return loaded;
    }();
    return maps;
}

RegisterImage readReply(const std::vector<ReadBlock> &blocks, starbench::fuzz::InputReader &in)
{
    RegisterImage image;
    for (const ReadBlock &b : blocks) {
        if (isBitTable(b.table)) {
            std::vector<bool> bits(static_cast<std::size_t>(b.count));
            for (std::size_t i = 0; i < bits.size(); ++i)
                bits[i] = (in.u8() & 1u) != 0;
            image.storeBits(b.table, b.address, bits);
        } else {
            std::vector<std::uint16_t> words(static_cast<std::size_t>(b.count));
            for (std::uint16_t &w : words)
                w = in.u16();
            image.storeWords(b.table, b.address, words);
        }
    }
    return image;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::vector<RegisterMap> &maps = shippedMaps();
    starbench::fuzz::InputReader in(data, size);
    const RegisterMap &map = maps[in.u8() % maps.size()];

    ReadPlan plan;
    for (const auto &[name, q] : map.quantities)
        plan.add(q);
    for (const auto &[name, b] : map.status)
        plan.add(b);
    const RegisterImage image = readReply(plan.blocks(), in);
    for (const auto &[name, q] : map.quantities) {
        const double value = image.quantity(q);
        if (name == "fault_code")
            (void)map.faultText(static_cast<int>(std::lround(value)));
        for (const auto &[label, raw] : q.values)
            (void)(static_cast<int>(std::lround(value)) == raw);
    }
    for (const auto &[name, b] : map.status)
        (void)image.statusBit(b);

    // The star simulator's catalogue: a count, then that many records (ModbusStarSimulator).
    if (map.catalogue) {
        const Quantity &count_q = map.quantity("catalogue_count");
        const int count = static_cast<int>(std::lround(image.quantity(count_q)));
        const RecordArray &records = *map.catalogue;
        if (count <= 0 || count > records.max_count)
            return 0;  // refused: "the catalogue claims N stars"
        ReadPlan record_plan;
        record_plan.add(records.table, records.address, count * records.stride);
        const RegisterImage record_image = readReply(record_plan.blocks(), in);
        for (int i = 0; i < count; ++i)
            for (const auto &[field, q] : records.fields) {
                Quantity at = q;
                at.address += records.address + i * records.stride;
                (void)record_image.quantity(at);
            }
    }
    return 0;
}
