#pragma once

#include "core/archive/archive_connection.h"

#include <optional>
#include <string>

// The registries (units, their firmware, the bench equipment) and the reviewers' sign-offs.
// What a role may do here the database decides (docs/ARCHIVE.md, "Roles").
namespace starbench::archive {

struct RegisteredEquipment {
    std::string name, serial, certificate;
    std::string calibration_due; // YYYY-MM-DD
};

// Adds an equipment item, or updates its certificate and due date (the admin role).
void registerEquipment(Connection &connection, const RegisteredEquipment &item);
// The registry's entry of NAME SERIAL, if there is one.
std::optional<RegisteredEquipment> findEquipment(Connection &connection, const std::string &name,
                                                 const std::string &serial);

// Adds a unit (model, serial) if it is not registered, and a firmware it carries (the admin role).
void registerUnit(Connection &connection, const std::string &model, const std::string &serial,
                  const std::string &firmware = {}, const std::string &installed_on = {});

// Verifies the archived session from its rows and records the connected role's sign-off of
// exactly what was verified (its digest). Refuses a session that does not verify. Returns
// the digest signed.
std::string signOff(Connection &connection, const std::string &session_uuid, const std::string &verdict,
                    const std::string &note);

} // namespace starbench::archive
