#include "core/session/session_schema.h"

#include "core/session/capture_columns.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace starbench::session_schema {
namespace {

using session_db::Database;
using session_db::DatabaseError;
using session_db::FailureKind;

// Schema version 1. REAL columns allow NULL, which stands for NaN (the engine cannot
// store a NaN). Units are in the column names.
constexpr const char *kTablesBeforeCapturesV1 = R"sql(
CREATE TABLE meta (
    key TEXT PRIMARY KEY NOT NULL,
    value TEXT NOT NULL
) WITHOUT ROWID;
CREATE TABLE header (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    operator_name TEXT NOT NULL,
    uut_model TEXT NOT NULL,
    uut_serial TEXT NOT NULL,
    uut_firmware TEXT NOT NULL,
    software_version TEXT NOT NULL,
    created_utc TEXT NOT NULL,
    procedure TEXT NOT NULL,
    bench_json TEXT NOT NULL,
    plan_json TEXT NOT NULL,
    run_options_json TEXT NOT NULL
);
CREATE TABLE equipment (
    position INTEGER PRIMARY KEY,
    name TEXT NOT NULL,
    serial TEXT NOT NULL,
    calibration_due TEXT NOT NULL
);
CREATE TABLE steps (
    step_index INTEGER PRIMARY KEY,
    status TEXT NOT NULL CHECK (status IN ('done', 'skipped', 'failed')),
    attempts INTEGER NOT NULL,
    reason TEXT NOT NULL,
    readback_rotation_deg REAL,
    readback_tilt_deg REAL,
    started_s REAL,
    finished_s REAL
);
)sql";

// The captures table comes from its column table (capture_columns.h); then the rest of
// version 1.
constexpr const char *kTablesAfterCapturesV1 = R"sql(
CREATE TABLE attitudes (
    step_index INTEGER NOT NULL REFERENCES steps (step_index),
    sample_index INTEGER NOT NULL,
    timestamp_s REAL,
    q_w REAL,
    q_x REAL,
    q_y REAL,
    q_z REAL,
    star_count INTEGER NOT NULL,
    valid INTEGER NOT NULL CHECK (valid IN (0, 1)),
    has_true_q INTEGER NOT NULL CHECK (has_true_q IN (0, 1)),
    true_q_w REAL,
    true_q_x REAL,
    true_q_y REAL,
    true_q_z REAL,
    PRIMARY KEY (step_index, sample_index)
);
CREATE TABLE environment (
    id INTEGER PRIMARY KEY,
    step_index INTEGER REFERENCES steps (step_index),
    timestamp_s REAL,
    temperature_c REAL,
    relative_humidity_pct REAL,
    pressure_hpa REAL,
    sensor_temperature_c REAL,
    in_range INTEGER NOT NULL CHECK (in_range IN (0, 1))
);
CREATE TABLE events (
    id INTEGER PRIMARY KEY,
    step_index INTEGER REFERENCES steps (step_index),
    timestamp_s REAL,
    utc TEXT NOT NULL,
    level TEXT NOT NULL CHECK (level IN ('info', 'warning', 'error')),
    text TEXT NOT NULL
);
CREATE TABLE analyses (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    procedure TEXT NOT NULL,
    options_json TEXT NOT NULL,
    result_json TEXT NOT NULL,
    software_version TEXT NOT NULL,
    created_utc TEXT NOT NULL
);
CREATE TABLE closure (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    sha256 TEXT NOT NULL,
    digest_encoding TEXT NOT NULL,
    closed_utc TEXT NOT NULL
);
)sql";

// Schema version 2 adds the commit chain (docs/SESSIONS.md, "The commit chain").
constexpr const char *kChainTableV2 = R"sql(
CREATE TABLE chain (
    seq INTEGER PRIMARY KEY CHECK (seq >= 0),
    kind TEXT NOT NULL CHECK (kind IN ('header', 'step', 'log', 'close')),
    step_index INTEGER UNIQUE REFERENCES steps (step_index),
    environment_last_id INTEGER NOT NULL,
    events_last_id INTEGER NOT NULL,
    sha256 TEXT NOT NULL
);
)sql";

// Schema version 3 adds the table's readback at every capture (captureColumnsAddedSql) and
// attitude sample, after the other columns.
constexpr const char *kAttitudeReadbackV3 = R"sql(
ALTER TABLE attitudes ADD COLUMN readback_rotation_deg REAL;
ALTER TABLE attitudes ADD COLUMN readback_tilt_deg REAL;
)sql";

constexpr const char *kAttitudeColumnsV1 =
    "step_index, sample_index, timestamp_s, q_w, q_x, q_y, q_z, star_count, valid, has_true_q, "
    "true_q_w, true_q_x, true_q_y, true_q_z";
constexpr const char *kAttitudeColumnsV3 =
    "step_index, sample_index, timestamp_s, q_w, q_x, q_y, q_z, star_count, valid, has_true_q, "
    "true_q_w, true_q_x, true_q_y, true_q_z, readback_rotation_deg, readback_tilt_deg";

const std::vector<std::string> kRawTables = {"header",    "equipment",   "steps", "captures",
                                             "attitudes", "environment", "events"};

// The tables the guards keep append-only: the raw data, and from version 2 the chain.
std::vector<std::string> guardedTables(int version)
{
    std::vector<std::string> tables = kRawTables;
    if (version >= 2)
        tables.push_back("chain");
    return tables;
}

// Every table the file must have.
std::vector<std::string> allTables(int version)
{
    std::vector<std::string> tables = {"meta",      "header",      "equipment", "steps",    "captures",
                                       "attitudes", "environment", "events",    "analyses", "closure"};
    if (version >= 2)
        tables.push_back("chain");
    return tables;
}

std::vector<std::string> guardNames(int version)
{
    std::vector<std::string> names;
    for (const std::string &table : guardedTables(version)) {
        names.push_back(table + "_closed_insert");
        names.push_back(table + "_append_only_update");
        names.push_back(table + "_append_only_delete");
    }
    for (const char *table : {"meta", "closure"}) {
        names.push_back(std::string(table) + "_fixed_update");
        names.push_back(std::string(table) + "_fixed_delete");
    }
    return names;
}

std::string guardSql(int version)
{
    std::string sql;
    for (const std::string &t : guardedTables(version)) {
        sql += "CREATE TRIGGER " + t + "_closed_insert BEFORE INSERT ON " + t +
               " WHEN EXISTS (SELECT 1 FROM closure) BEGIN SELECT RAISE(ABORT, "
               "'session is closed and read-only'); END;\n";
        sql += "CREATE TRIGGER " + t + "_append_only_update BEFORE UPDATE ON " + t +
               " BEGIN SELECT RAISE(ABORT, 'raw data is append-only'); END;\n";
        sql += "CREATE TRIGGER " + t + "_append_only_delete BEFORE DELETE ON " + t +
               " BEGIN SELECT RAISE(ABORT, 'raw data is append-only'); END;\n";
    }
    for (const char *t : {"meta", "closure"}) {
        for (const char *op : {"update", "delete"}) {
            sql += std::string("CREATE TRIGGER ") + t + "_fixed_" + op + " BEFORE " +
                   (op[0] == 'u' ? "UPDATE" : "DELETE") + " ON " + t + " BEGIN SELECT RAISE(ABORT, '" + t +
                   " is fixed once written'); END;\n";
        }
    }
    return sql;
}

std::string hex32(std::uint32_t value)
{
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", value);
    return text;
}

[[noreturn]] void fail(const Database &db, const std::string &problem)
{
    throw SessionError("cannot open session '" + db.path() + "': " + problem);
}

int checkSessionUnguarded(const Database &db, const std::function<void(int version)> &meanwhile)
{
    const auto application_id = static_cast<std::uint32_t>(db.queryInteger("PRAGMA application_id"));
    if (application_id != kApplicationId)
        fail(db, "not a StarBench session (its SQLite application_id is " + hex32(application_id) +
                     ", a session's is " + hex32(kApplicationId) + ")");
    const auto version = db.queryInteger("PRAGMA user_version");
    if (version > kSchemaVersion)
        fail(db, "its schema version " + std::to_string(version) + " is newer than this StarBench reads (" +
                     std::to_string(kSchemaVersion) + "); open it with a newer StarBench");
    if (version < 1)
        fail(db, "its schema version " + std::to_string(version) + " is not valid");

    if (meanwhile)
        meanwhile(static_cast<int>(version));
    const std::string integrity = db.queryText("PRAGMA quick_check(1)");
    if (integrity != "ok")
        fail(db, "the file is damaged (truncated or corrupted): " + integrity);
    session_db::Statement has_table =
        db.prepare("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = ?");
    for (const std::string &table : allTables(static_cast<int>(version))) {
        has_table.reset();
        has_table.bindText(1, table);
        if (!has_table.step() || has_table.integer(0) != 1)
            fail(db, "the file is damaged: table '" + table + "' is missing");
    }
    const std::string format = db.queryText("SELECT value FROM meta WHERE key = 'format'");
    if (format != kFormatName)
        fail(db, "meta.format is '" + format + "', not '" + std::string(kFormatName) + "'");
    const std::string meta_version = db.queryText("SELECT value FROM meta WHERE key = 'schema_version'");
    if (meta_version != std::to_string(version))
        fail(db, "meta.schema_version '" + meta_version + "' does not match the file's user_version " +
                     std::to_string(version));
    if (db.queryInteger("SELECT count(*) FROM header") != 1)
        fail(db, "the file is damaged: the header row is missing");
    return static_cast<int>(version);
}

} // namespace

const std::vector<std::string> &rawTables()
{
    return kRawTables;
}

const char *attitudeColumns(int version)
{
    return version >= 3 ? kAttitudeColumnsV3 : kAttitudeColumnsV1;
}

void createSchema(Database &db, int version)
{
    if (version < 1 || version > kSchemaVersion)
        throw std::invalid_argument("session schema version " + std::to_string(version) +
                                    " does not exist (this StarBench writes versions 1 to " +
                                    std::to_string(kSchemaVersion) + ")");
    db.exec("PRAGMA application_id = " + std::to_string(kApplicationId), "stamping the application id");
    db.exec("PRAGMA user_version = " + std::to_string(version), "stamping the schema version");
    db.exec(kTablesBeforeCapturesV1 + captureTableSql() + kTablesAfterCapturesV1, "creating the tables");
    if (version >= 2)
        db.exec(kChainTableV2, "creating the commit chain");
    if (version >= 3)
        db.exec(captureColumnsAddedSql(3) + kAttitudeReadbackV3, "adding the readback of captures and attitudes");
    // A capture column of a later version is one entry in the column table.
    for (int later = 4; later <= version; ++later) {
        const std::string added = captureColumnsAddedSql(later);
        if (!added.empty())
            db.exec(added, "adding the capture columns of schema version " + std::to_string(later));
    }
    db.exec(guardSql(version), "creating the guards");
    db.exec("INSERT INTO meta (key, value) VALUES ('format', '" + std::string(kFormatName) +
                "'), ('schema_version', '" + std::to_string(version) + "')",
            "writing the meta table");
}

int checkSession(const Database &db, const std::function<void(int version)> &meanwhile)
{
    try {
        return checkSessionUnguarded(db, meanwhile);
    } catch (const DatabaseError &e) {
        switch (e.kind()) {
        case FailureKind::NotADatabase:
            fail(db, "not a StarBench session (not an SQLite database: " + e.detail() + ")");
        case FailureKind::Corrupt:
            fail(db, "the file is damaged (truncated or corrupted): " + e.detail());
        case FailureKind::Busy:
            fail(db, "the file is locked by another program: " + e.detail());
        case FailureKind::Other:
            break;
        }
        fail(db, e.detail());
    }
}

std::vector<std::string> missingGuards(const Database &db, int version)
{
    std::vector<std::string> present;
    session_db::Statement triggers = db.prepare("SELECT name FROM sqlite_schema WHERE type = 'trigger'");
    while (triggers.step())
        present.push_back(triggers.text(0));
    std::vector<std::string> missing;
    for (const std::string &name : guardNames(version)) {
        if (std::find(present.begin(), present.end(), name) == present.end())
            missing.push_back(name);
    }
    return missing;
}

std::size_t guardCount(int version)
{
    return guardNames(version).size();
}

} // namespace starbench::session_schema
