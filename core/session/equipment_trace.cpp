#include "core/session/equipment_trace.h"

#include <string_view>

namespace starbench {
namespace {

constexpr std::string_view kRegistryPrefix = "equipment from the archive's registry: ";
constexpr std::string_view kExpiredPrefix = "expired equipment allowed (--allow-expired-equipment): ";

bool startsWith(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// The certificate an event of the registry records for `item`, if it is that item's.
bool certificateOf(std::string_view text, const CalibratedEquipment &item, std::string &certificate)
{
    if (!startsWith(text, kRegistryPrefix))
        return false;
    text.remove_prefix(kRegistryPrefix.size());
    const std::string head = item.name + " " + item.serial + " (certificate ";
    const std::string tail = ", calibration due " + item.calibration_due + ")";
    if (!startsWith(text, head) || text.size() < head.size() + tail.size() ||
        text.substr(text.size() - tail.size()) != tail)
        return false;
    certificate = std::string(text.substr(head.size(), text.size() - head.size() - tail.size()));
    return true;
}

// Whether an event of an allowed expiry names `item` among its items.
bool namesExpired(std::string_view text, const CalibratedEquipment &item)
{
    if (!startsWith(text, kExpiredPrefix))
        return false;
    text.remove_prefix(kExpiredPrefix.size());
    const std::string token = expiredEquipmentItem(item);
    for (std::size_t at = text.find(token); at != std::string_view::npos; at = text.find(token, at + 1)) {
        const bool starts = at == 0 || text.substr(0, at).ends_with(", ");
        const std::size_t end = at + token.size();
        const bool ends = end == text.size() || text.substr(end, 2) == ", ";
        if (starts && ends)
            return true;
    }
    return false;
}

} // namespace

std::string registryEquipmentEvent(const CalibratedEquipment &item, const std::string &certificate)
{
    return std::string(kRegistryPrefix) + item.name + " " + item.serial + " (certificate " + certificate +
           ", calibration due " + item.calibration_due + ")";
}

std::string expiredEquipmentItem(const CalibratedEquipment &item)
{
    return item.name + " " + item.serial + " (due " + item.calibration_due + ")";
}

std::string expiredAllowedEvent(const std::vector<CalibratedEquipment> &items)
{
    std::string text(kExpiredPrefix);
    for (std::size_t i = 0; i < items.size(); ++i)
        text += (i == 0 ? "" : ", ") + expiredEquipmentItem(items[i]);
    return text;
}

std::vector<EquipmentTrace> traceEquipment(const std::vector<CalibratedEquipment> &equipment,
                                           const std::vector<EventRecord> &events)
{
    std::vector<EquipmentTrace> out;
    out.reserve(equipment.size());
    for (const CalibratedEquipment &item : equipment) {
        EquipmentTrace trace{item, {}, false};
        for (const EventRecord &e : events) {
            std::string certificate;
            if (trace.certificate.empty() && certificateOf(e.text, item, certificate))
                trace.certificate = certificate;
            trace.expired_allowed = trace.expired_allowed || namesExpired(e.text, item);
        }
        out.push_back(std::move(trace));
    }
    return out;
}

} // namespace starbench
