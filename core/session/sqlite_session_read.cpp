#include "core/session/capture_columns.h"
#include "core/session/session_digest.h"
#include "core/session/session_schema.h"
#include "core/session/sqlite_session.h"

namespace starbench::sqlite_session {
namespace {

using session_db::Statement;

int toInt(std::int64_t value)
{
    return static_cast<int>(value);
}

[[noreturn]] void damaged(const session_db::Database &db, const std::string &what)
{
    throw SessionError("session '" + db.path() + "' is damaged: " + what);
}

// A row of the file's capture columns (`columns`, in table order); a column the file's
// version lacks keeps the record's default (the readback: NaN).
CaptureRecord captureFromRow(const session_db::Database &db, const Statement &row,
                             const std::vector<const session_schema::CaptureColumn *> &columns)
{
    CaptureRecord r;
    try {
        int index = 0;
        for (const session_schema::CaptureColumn *column : columns)
            column->read(row, index++, r);
    } catch (const session_schema::CaptureColumnDamaged &e) {
        damaged(db, e.what());
    }
    return r;
}

} // namespace

std::vector<StepOutcome> SqliteSession::steps() const
{
    Statement rows = db_.prepare("SELECT step_index, status, attempts, reason, readback_rotation_deg, "
                                 "readback_tilt_deg, started_s, finished_s FROM steps ORDER BY step_index");
    std::vector<StepOutcome> out;
    while (rows.step()) {
        StepOutcome o;
        o.step_index = toInt(rows.integer(0));
        const std::string status = rows.text(1);
        const auto parsed = stepStatusFromName(status);
        if (!parsed)
            damaged(db_, "step " + std::to_string(o.step_index) + " has the status '" + status + "'");
        o.status = *parsed;
        o.attempts = toInt(rows.integer(2));
        o.reason = rows.text(3);
        o.readback_rotation_deg = rows.real(4);
        o.readback_tilt_deg = rows.real(5);
        o.started_s = rows.real(6);
        o.finished_s = rows.real(7);
        out.push_back(std::move(o));
    }
    return out;
}

std::vector<int> SqliteSession::committedStepIndices() const
{
    Statement rows = db_.prepare("SELECT step_index FROM steps ORDER BY step_index");
    std::vector<int> out;
    while (rows.step())
        out.push_back(toInt(rows.integer(0)));
    return out;
}

std::vector<CaptureRecord> SqliteSession::readCaptures(Statement &query) const
{
    const auto columns = session_schema::captureColumnsOf(schema_version_);
    std::vector<CaptureRecord> out;
    while (query.step())
        out.push_back(captureFromRow(db_, query, columns));
    return out;
}

std::vector<CaptureRecord> SqliteSession::captures(int step_index) const
{
    Statement query = db_.prepare("SELECT " + session_schema::captureColumnList(schema_version_) +
                                  " FROM captures WHERE step_index = ?1 ORDER BY capture_index");
    query.bindInteger(1, step_index);
    return readCaptures(query);
}

std::vector<CaptureRecord> SqliteSession::allCaptures() const
{
    const session_db::ReadSnapshot snapshot(db_);
    std::vector<CaptureRecord> out;
    out.reserve(static_cast<std::size_t>(db_.queryInteger("SELECT count(*) FROM captures")));
    Statement query = db_.prepare("SELECT " + session_schema::captureColumnList(schema_version_) +
                                  " FROM captures ORDER BY step_index, capture_index");
    const auto columns = session_schema::captureColumnsOf(schema_version_);
    while (query.step())
        out.push_back(captureFromRow(db_, query, columns));
    return out;
}

void SqliteSession::forEachCapture(const CaptureVisitor &visit) const
{
    const session_db::ReadSnapshot snapshot(db_);
    Statement query = db_.prepare("SELECT " + session_schema::captureColumnList(schema_version_) +
                                  " FROM captures ORDER BY step_index, capture_index");
    const auto columns = session_schema::captureColumnsOf(schema_version_);
    while (query.step())
        visit(captureFromRow(db_, query, columns));
}

void SqliteSession::forEachStepCentroids(const StepCentroidVisitor &visit) const
{
    const session_db::ReadSnapshot snapshot(db_);
    // The columns before the window image only: the row's image pages are never read.
    Statement query = db_.prepare(std::string("SELECT step_index, capture_index, x_px, y_px, energy_adu, flags, ")
                                  + session_schema::captureColumnOrNull("readback_rotation_deg", schema_version_) + ", "
                                  + session_schema::captureColumnOrNull("readback_tilt_deg", schema_version_)
                                  + ", timestamp_s FROM captures ORDER BY step_index, capture_index");
    std::vector<CaptureCentroid> step;
    while (query.step()) {
        const CaptureCentroid c{toInt(query.integer(0)), toInt(query.integer(1)), query.real(2),
                                query.real(3),           query.real(4),
                                static_cast<std::uint32_t>(query.integer(5)), query.real(6), query.real(7),
                                query.real(8)};
        if (!step.empty() && c.step_index != step.front().step_index) {
            visit(step.front().step_index, step);
            step.clear();
        }
        step.push_back(c);
    }
    if (!step.empty())
        visit(step.front().step_index, step);
}

std::vector<AttitudeRecord> SqliteSession::attitudes() const
{
    // A file older than version 3 has no readback, which reads as NaN (NULL).
    Statement rows = db_.prepare("SELECT " + std::string(session_schema::attitudeColumns(schema_version_))
                                 + (schema_version_ < 3 ? ", NULL, NULL" : "")
                                 + " FROM attitudes ORDER BY step_index, sample_index");
    std::vector<AttitudeRecord> out;
    while (rows.step()) {
        AttitudeRecord r;
        r.step_index = toInt(rows.integer(0));
        r.sample_index = toInt(rows.integer(1));
        r.timestamp_s = rows.real(2);
        r.q_wxyz = {rows.real(3), rows.real(4), rows.real(5), rows.real(6)};
        r.star_count = toInt(rows.integer(7));
        r.valid = rows.integer(8) != 0;
        if (rows.integer(9) != 0)
            r.true_q_wxyz = std::array<double, 4>{rows.real(10), rows.real(11), rows.real(12), rows.real(13)};
        r.readback_rotation_deg = rows.real(14);
        r.readback_tilt_deg = rows.real(15);
        out.push_back(r);
    }
    return out;
}

std::vector<EnvironmentRecord> SqliteSession::environment() const
{
    Statement rows = db_.prepare("SELECT timestamp_s, temperature_c, relative_humidity_pct, pressure_hpa, "
                                 "sensor_temperature_c, in_range FROM environment ORDER BY timestamp_s, id");
    std::vector<EnvironmentRecord> out;
    while (rows.step())
        out.push_back(
            {rows.real(0), rows.real(1), rows.real(2), rows.real(3), rows.real(4), rows.integer(5) != 0});
    return out;
}

std::vector<EventRecord> SqliteSession::events() const
{
    Statement rows = db_.prepare("SELECT id, timestamp_s, utc, level, text FROM events ORDER BY id");
    std::vector<EventRecord> out;
    while (rows.step()) {
        const std::string level = rows.text(3);
        const auto parsed = eventLevelFromName(level);
        if (!parsed)
            damaged(db_, "event " + std::to_string(rows.integer(0)) + " has the level '" + level + "'");
        out.push_back({rows.real(1), rows.text(2), *parsed, rows.text(4)});
    }
    return out;
}

std::vector<AnalysisRecord> SqliteSession::analyses() const
{
    Statement rows =
        db_.prepare("SELECT id, procedure, options_json, result_json, software_version, created_utc "
                    "FROM analyses ORDER BY id");
    std::vector<AnalysisRecord> out;
    while (rows.step())
        out.push_back(
            {toInt(rows.integer(0)), rows.text(1), rows.text(2), rows.text(3), rows.text(4), rows.text(5)});
    return out;
}

std::string readPlanJson(const session_db::Database &db)
{
    const session_db::ReadSnapshot snapshot(db);
    if (db.queryInteger("SELECT count(*) FROM header WHERE id = 1 AND typeof(plan_json) = 'text'") != 1)
        damaged(db, "the header row or its plan is missing");
    return db.readValue("header", "plan_json", 1);
}

SessionHeader readHeader(const session_db::Database &db)
{
    const session_db::ReadSnapshot snapshot(db);
    Statement row = db.prepare("SELECT operator_name, uut_model, uut_serial, uut_firmware, software_version, "
                               "created_utc, procedure, bench_json, run_options_json FROM header WHERE id = 1");
    if (!row.step())
        damaged(db, "the header row is missing");
    SessionHeader h;
    h.identity.operator_name = row.text(0);
    h.identity.uut_model = row.text(1);
    h.identity.uut_serial = row.text(2);
    h.identity.uut_firmware = row.text(3);
    h.identity.software_version = row.text(4);
    h.identity.created_utc = row.text(5);
    h.procedure = row.text(6);
    h.bench_json = row.text(7);
    h.run_options_json = row.text(8);
    Statement items = db.prepare("SELECT name, serial, calibration_due FROM equipment ORDER BY position");
    while (items.step())
        h.identity.equipment.push_back({items.text(0), items.text(1), items.text(2)});
    return h;
}

void writeHeader(session_db::Database &db, const SessionHeader &header)
{
    Statement row =
        db.prepare("INSERT INTO header (id, operator_name, uut_model, uut_serial, uut_firmware, "
                   "software_version, created_utc, procedure, bench_json, plan_json, run_options_json) "
                   "VALUES (1, ?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
    const SessionIdentity &id = header.identity;
    int k = 1;
    for (const std::string *text : {&id.operator_name, &id.uut_model, &id.uut_serial, &id.uut_firmware,
                                    &id.software_version, &id.created_utc, &header.procedure,
                                    &header.bench_json, &header.plan_json, &header.run_options_json}) {
        // The plan, tens of megabytes for a large one, is not copied for the statement.
        if (text == &header.plan_json)
            row.bindTextInPlace(k++, *text);
        else
            row.bindText(k++, *text);
    }
    row.run();
    Statement item = db.prepare("INSERT INTO equipment (position, name, serial, calibration_due) "
                                "VALUES (?1, ?2, ?3, ?4)");
    for (std::size_t i = 0; i < id.equipment.size(); ++i) {
        item.reset();
        item.bindInteger(1, static_cast<std::int64_t>(i));
        item.bindText(2, id.equipment[i].name);
        item.bindText(3, id.equipment[i].serial);
        item.bindText(4, id.equipment[i].calibration_due);
        item.run();
    }
}

bool isClosed(const session_db::Database &db)
{
    return db.queryInteger("SELECT count(*) FROM closure") > 0;
}

namespace {

std::string joined(const std::vector<std::string> &items, const char *separator)
{
    std::string out;
    for (const std::string &item : items)
        out += (out.empty() ? "" : separator) + item;
    return out;
}

// Schema 2: the chain, the closure against it, and the commit record of an open session.
void applyChainAndClosure(const session_db::Database &db, const session_chain::ChainCheck &chain,
                          SessionIntegrity &integrity, std::vector<std::string> &problems)
{
    integrity.chain_present = true;
    integrity.chain_links = chain.links;
    integrity.chain_steps = chain.steps;
    integrity.chain_head_sha256 = chain.head ? chain.head->sha256 : std::string();
    integrity.chain_problem = chain.problem;
    if (!chain.problem.empty())
        problems.push_back(chain.problem);
    if (chain.problem.empty() && chain.closed && !integrity.closed)
        problems.push_back("the closure row was removed outside StarBench (chain link " +
                           std::to_string(chain.head->seq) + " closed the session)");
    if (chain.problem.empty() && !chain.closed && integrity.closed)
        problems.push_back(
            "the closure was written outside StarBench (the commit chain has no closing link)");

    std::string record_problem;
    const std::optional<session_chain::HeadRecord> record =
        session_chain::readHeadRecord(db.path(), record_problem);
    if (!record_problem.empty())
        problems.push_back(record_problem);
    if (record && chain.problem.empty()) {
        integrity.commit_record_checked = true;
        const std::string lost = session_chain::compareHeadRecord(*record, db, chain);
        if (!lost.empty()) {
            integrity.chain_problem = lost;
            problems.push_back(lost);
        }
    }
}

} // namespace

SessionIntegrity verifyIntegrity(const session_db::Database &db, int schema_version, DigestCheck digest_check)
{
    const session_db::ReadSnapshot snapshot(db);
    SessionIntegrity integrity;
    std::string encoding;
    Statement closure = db.prepare("SELECT sha256, digest_encoding FROM closure WHERE id = 1");
    if (closure.step()) {
        integrity.closed = true;
        integrity.stored_sha256 = closure.text(0);
        encoding = closure.text(1);
    }
    const bool known_encoding = !integrity.closed || encoding == session_digest::kEncoding;

    // A chain that checks out against the stored digest (none while open) vouches for it;
    // any doubt, and the digest is recomputed so that what differs is reported as before.
    std::optional<session_chain::ChainCheck> chain;
    if (schema_version >= 2 && digest_check == DigestCheck::ChainVouches && known_encoding) {
        session_chain::ChainCheck vouching = session_chain::checkChain(db, integrity.stored_sha256);
        if (vouching.problem.empty() && vouching.closed == integrity.closed)
            chain = std::move(vouching);
    }
    integrity.digest_recomputed = !chain;
    integrity.computed_sha256 = chain ? integrity.stored_sha256 : session_digest::rawDataSha256(db);

    std::vector<std::string> problems;
    if (!known_encoding)
        problems.push_back("the digest's encoding '" + encoding + "' is not one this StarBench computes");
    else if (integrity.closed && integrity.stored_sha256 != integrity.computed_sha256)
        problems.push_back("the raw data does not match the digest stored when the session was closed "
                           "(digest mismatch: stored " +
                           integrity.stored_sha256 + ", computed " + integrity.computed_sha256 + ")");
    if (schema_version >= 2) {
        if (!chain)
            chain = session_chain::checkChain(db, integrity.computed_sha256);
        applyChainAndClosure(db, *chain, integrity, problems);
    }
    integrity.guards_expected = session_schema::guardCount(schema_version);
    integrity.missing_guards = session_schema::missingGuards(db, schema_version);
    if (!integrity.missing_guards.empty())
        problems.push_back("the file's read-only guards were removed outside StarBench (" +
                           joined(integrity.missing_guards, ", ") + ")");
    integrity.verified = integrity.closed && problems.empty();
    integrity.problem = joined(problems, "; ");
    return integrity;
}

} // namespace starbench::sqlite_session
