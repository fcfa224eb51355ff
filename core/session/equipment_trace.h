#pragma once

#include "core/session/session_records.h"

#include <string>
#include <vector>

// What a session records of its equipment beyond the equipment table, as events of the
// run: the archive registry's certificate of an item named by its registry entry, and that
// an item past its calibration due date was allowed. Written and read here only, so the
// report reads back exactly what the run wrote.
namespace starbench {

// "equipment from the archive's registry: NAME SERIAL (certificate C, calibration due D)",
// one event per item.
std::string registryEquipmentEvent(const CalibratedEquipment &item, const std::string &certificate);
// "NAME SERIAL (due D)": how the bench check names an item past its due date.
std::string expiredEquipmentItem(const CalibratedEquipment &item);
// "expired equipment allowed (--allow-expired-equipment): ITEM, ITEM, ..."
std::string expiredAllowedEvent(const std::vector<CalibratedEquipment> &items);

struct EquipmentTrace {
    CalibratedEquipment item;
    std::string certificate;      // the registry's, as the run read it; empty: not named by its entry
    bool expired_allowed = false; // past its due date at the run, which --allow-expired-equipment allowed
};

// Each item of `equipment`, in order, with what `events` record of it.
std::vector<EquipmentTrace> traceEquipment(const std::vector<CalibratedEquipment> &equipment,
                                           const std::vector<EventRecord> &events);

} // namespace starbench
