// What a session's events record of its equipment, read back as the run wrote it: the
// registry's certificate of an item named by its entry, and an expiry that was allowed.
#include "core/session/equipment_trace.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

EventRecord info(const std::string &text) { return {0.0, "2026-01-02T03:04:05Z", EventLevel::Info, text}; }

TEST(EquipmentTrace, readsBackTheRegistryCertificateAndTheAllowedExpiryOfEachItem)
{
    const CalibratedEquipment table{"turntable", "TT 7", "2027-01-31"};
    const CalibratedEquipment collimator{"13-star simulator", "CL-3", "2024-12-31"};
    const CalibratedEquipment other{"simulator", "CL-3", "2024-12-31"};
    EXPECT_EQ(registryEquipmentEvent(collimator, "CERT 8, DKD (2024)"),
              "equipment from the archive's registry: 13-star simulator CL-3 (certificate CERT 8, DKD (2024), "
              "calibration due 2024-12-31)");
    EXPECT_EQ(expiredAllowedEvent({collimator, other}),
              "expired equipment allowed (--allow-expired-equipment): 13-star simulator CL-3 (due 2024-12-31), "
              "simulator CL-3 (due 2024-12-31)");

    const std::vector<EventRecord> events{info("run started"),
                                          info(registryEquipmentEvent(table, "T-11")),
                                          info(registryEquipmentEvent(collimator, "CERT 8, DKD (2024)")),
                                          info(expiredAllowedEvent({collimator}))};
    const std::vector<EquipmentTrace> trace = traceEquipment({table, collimator, other}, events);
    ASSERT_EQ(trace.size(), 3u);
    EXPECT_EQ(trace[0].item.serial, "TT 7");
    EXPECT_EQ(trace[0].certificate, "T-11");
    EXPECT_FALSE(trace[0].expired_allowed);
    EXPECT_EQ(trace[1].certificate, "CERT 8, DKD (2024)");
    EXPECT_TRUE(trace[1].expired_allowed);
    // An item whose name and serial end like another's is not taken for it.
    EXPECT_EQ(trace[2].certificate, "");
    EXPECT_FALSE(trace[2].expired_allowed);
}

TEST(EquipmentTrace, anEventOfAnotherDueDateOrNoEventsLeaveAnItemWithoutCertificate)
{
    const CalibratedEquipment item{"collimator", "CL-3", "2026-05-01"};
    const CalibratedEquipment recalibrated{"collimator", "CL-3", "2027-05-01"};
    const auto trace = traceEquipment({item}, {info(registryEquipmentEvent(recalibrated, "NEW")),
                                               info(expiredAllowedEvent({recalibrated}))});
    ASSERT_EQ(trace.size(), 1u);
    EXPECT_EQ(trace[0].certificate, "");
    EXPECT_FALSE(trace[0].expired_allowed);
    EXPECT_TRUE(traceEquipment({}, {info("x")}).empty());
    EXPECT_EQ(traceEquipment({item}, {}).front().certificate, "");
}

} // namespace
} // namespace starbench
