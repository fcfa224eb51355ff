#include "core/archive/archive_registry.h"

#include "core/archive/archive_digest.h"

namespace starbench::archive {

void registerEquipment(Connection &connection, const RegisteredEquipment &item)
{
    connection.exec("INSERT INTO equipment_registry (name, serial, certificate, calibration_due) "
                    "VALUES ($1, $2, $3, $4) ON CONFLICT (name, serial) DO UPDATE "
                    "SET certificate = EXCLUDED.certificate, calibration_due = EXCLUDED.calibration_due",
                    "registering " + item.name + " " + item.serial,
                    {item.name, item.serial, item.certificate, item.calibration_due});
}

std::optional<RegisteredEquipment> findEquipment(Connection &connection, const std::string &name,
                                                 const std::string &serial)
{
    const QueryResult r =
        connection.exec("SELECT certificate, to_char(calibration_due, 'YYYY-MM-DD') FROM equipment_registry "
                        "WHERE name = $1 AND serial = $2",
                        "looking up " + name + " " + serial, {name, serial});
    if (r.rows() != 1)
        return std::nullopt;
    return RegisteredEquipment{name, serial, r.text(0, 0), r.text(0, 1)};
}

void registerUnit(Connection &connection, const std::string &model, const std::string &serial,
                  const std::string &firmware, const std::string &installed_on)
{
    ArchiveTransaction transaction(connection);
    connection.exec(
        "INSERT INTO units (model, serial) VALUES ($1, $2) ON CONFLICT (model, serial) DO NOTHING",
        "registering unit " + model + " " + serial, {model, serial});
    if (!firmware.empty())
        connection.exec("INSERT INTO unit_firmware (unit_id, firmware, installed_on) "
                        "SELECT id, $3, $4::date FROM units WHERE model = $1 AND serial = $2 "
                        "ON CONFLICT (unit_id, firmware) DO NOTHING",
                        "recording firmware " + firmware,
                        {model, serial, firmware,
                         installed_on.empty() ? std::nullopt : std::optional<std::string>(installed_on)});
    transaction.commit();
}

std::string signOff(Connection &connection, const std::string &session_uuid, const std::string &verdict,
                    const std::string &note)
{
    const ArchiveVerification v = verifyArchived(connection, session_uuid);
    if (!v.verified)
        throw ArchiveError("archive: session " + session_uuid +
                           " does not verify, so it is not signed off: " + v.problem);
    connection.exec("INSERT INTO sign_offs (session_id, reviewed_sha256, verdict, note) "
                    "SELECT id, $2, $3, $4 FROM sessions WHERE session_uuid = $1",
                    "signing off " + session_uuid, {session_uuid, v.computed_sha256, verdict, note});
    return v.computed_sha256;
}

} // namespace starbench::archive
