#include "core/session/capture_columns.h"
#include "core/session/session_digest.h"
#include "core/session/session_schema.h"
#include "core/session/session_validation.h"
#include "core/session/sqlite_session.h"
#include "core/units/utc_time.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace starbench::sqlite_session {
namespace {

using session_db::Statement;

void bindOptionalStep(Statement &statement, int index, std::optional<int> step_index)
{
    if (step_index)
        statement.bindInteger(index, *step_index);
    else
        statement.bindNull(index);
}

void bindOptionalReal(Statement &statement, int index, bool present, double value)
{
    if (present)
        statement.bindReal(index, value);
    else
        statement.bindNull(index);
}

// INSERT INTO `table` with `columns` (every column a file of the session's schema version
// has), bound ?1, ?2, ... in order: a session of an older version is resumed in its own layout.
std::string insertOf(const char *table, const std::string &columns)
{
    std::string values;
    const auto count = static_cast<int>(std::count(columns.begin(), columns.end(), ',')) + 1;
    for (int i = 1; i <= count; ++i)
        values += (i > 1 ? ", ?" : "?") + std::to_string(i);
    return std::string("INSERT INTO ") + table + " (" + columns + ") VALUES (" + values + ")";
}

std::string captureInsert(int version)
{
    return insertOf("captures", session_schema::captureColumnList(version));
}

std::string attitudeInsert(int version)
{
    return insertOf("attitudes", session_schema::attitudeColumns(version));
}

int insertAnalysis(session_db::Database &db, const AnalysisRecord &analysis)
{
    Statement insert =
        db.prepare("INSERT INTO analyses (procedure, options_json, result_json, software_version, "
                   "created_utc) VALUES (?1, ?2, ?3, ?4, ?5)");
    insert.bindText(1, analysis.procedure);
    insert.bindText(2, analysis.options_json);
    insert.bindText(3, analysis.result_json);
    insert.bindText(4, analysis.software_version);
    insert.bindText(5, analysis.created_utc);
    insert.run();
    return static_cast<int>(db.lastInsertId());
}

} // namespace

// Prepared once per writable session: a campaign commits tens of thousands of rows.
struct SqliteSession::WriteStatements {
    int version;  // of the file's schema
    std::vector<const session_schema::CaptureColumn *> capture_columns;  // the file's, in table order
    Statement step_exists;
    Statement insert_step;
    Statement insert_capture;
    Statement insert_attitude;
    Statement insert_environment;
    Statement insert_event;

    WriteStatements(const session_db::Database &db, int schema_version)
        : version(schema_version), capture_columns(session_schema::captureColumnsOf(schema_version)),
          step_exists(db.prepare("SELECT 1 FROM steps WHERE step_index = ?1")),
          insert_step(db.prepare(
              "INSERT INTO steps (step_index, status, attempts, reason, readback_rotation_deg, "
              "readback_tilt_deg, started_s, finished_s) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)")),
          insert_capture(db.prepare(captureInsert(schema_version))),
          insert_attitude(db.prepare(attitudeInsert(schema_version))),
          insert_environment(db.prepare(
              "INSERT INTO environment (step_index, timestamp_s, temperature_c, relative_humidity_pct, "
              "pressure_hpa, sensor_temperature_c, in_range) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)")),
          insert_event(db.prepare("INSERT INTO events (step_index, timestamp_s, utc, level, text) "
                                  "VALUES (?1, ?2, ?3, ?4, ?5)"))
    {
    }
};

SqliteSession::SqliteSession(session_db::Database db, int schema_version, Access access, SessionHeader header,
                             SessionIntegrity integrity)
    : db_(std::move(db)), schema_version_(schema_version), access_(access), header_(std::move(header)),
      integrity_(std::move(integrity)), last_sync_(std::chrono::steady_clock::now() - kSyncInterval)
{
    // In the file; planJson() reads it when asked. Swapped out, not assigned: an empty
    // string assigned keeps the capacity, tens of megabytes for a large plan.
    std::string().swap(header_.plan_json);
    if (access_ == Access::Record && !integrity_.closed) {
        writes_ = std::make_unique<WriteStatements>(db_, schema_version_);
        if (schema_version_ >= 2) {
            hasher_ = std::make_unique<session_chain::LinkHasher>(db_);
            chain_head_ = session_chain::readLastLink(db_);
            chain_steps_ =
                static_cast<int>(db_.queryInteger("SELECT count(*) FROM chain WHERE kind = 'step'"));
            if (!chain_head_)
                throw SessionError("session '" + db_.path() + "' is damaged: its commit chain is empty");
            head_writer_ = std::make_unique<session_chain::HeadRecordWriter>(db_.path());
            recordHead();
        }
    }
}

SqliteSession::SqliteSession(session_db::Database db, int schema_version, SessionHeader header,
                             std::future<SessionIntegrity> pending)
    : SqliteSession(std::move(db), schema_version, Access::Read, std::move(header), SessionIntegrity{})
{
    pending_integrity_ = std::move(pending);
}

SqliteSession::~SqliteSession() = default;  // a pending check finishes first (its future waits)

SessionIntegrity SqliteSession::integrity() const
{
    if (pending_integrity_.valid()) {
        try {
            integrity_ = pending_integrity_.get();
        } catch (const std::exception &e) {
            // What a read of all the raw data found wrong with the file is the problem.
            integrity_ = SessionIntegrity{};
            integrity_.problem = e.what();
        }
    }
    return integrity_;
}

void SqliteSession::setSyncOnCommit(bool sync)
{
    if (sync == sync_on_commit_)
        return;
    db_.exec(sync ? "PRAGMA synchronous = FULL" : "PRAGMA synchronous = NORMAL", "choosing how commits sync");
    sync_on_commit_ = sync;
}

void SqliteSession::writeTransaction(const std::function<void()> &body, bool force_sync)
{
    const bool sync = force_sync || std::chrono::steady_clock::now() - last_sync_ >= kSyncInterval;
    setSyncOnCommit(sync);
    session_db::Transaction transaction(db_);
    body();
    transaction.commit();
    if (sync)
        last_sync_ = std::chrono::steady_clock::now();
}

void SqliteSession::rawTransaction(const std::function<void()> &body, session_chain::LinkKind kind,
                                   std::optional<int> step_index)
{
    std::optional<session_chain::Link> link;
    writeTransaction([&] {
        body();
        if (hasher_)
            link = session_chain::appendLink(db_, *hasher_, &*chain_head_, kind, step_index);
    });
    if (!link)
        return;
    chain_head_ = std::move(link);
    chain_steps_ += kind == session_chain::LinkKind::Step ? 1 : 0;
    recordHead();
}

void SqliteSession::recordHead()
{
    head_writer_->write({chain_head_->seq, chain_steps_, chain_head_->sha256});
}

std::string SqliteSession::path() const
{
    return db_.path();
}

std::string SqliteSession::planJson() const
{
    return sqlite_session::readPlanJson(db_);
}

bool SqliteSession::isReadOnly() const
{
    return access_ != Access::Record || integrity_.closed;
}

void SqliteSession::requireRawWritable(std::string_view action) const
{
    const std::string prefix = "cannot " + std::string(action) + ": session '" + db_.path() + "'";
    // Opened for reading, the integrity may still be being checked: the file says.
    if (integrity_.closed || (access_ == Access::Read && isClosed(db_)))
        throw SessionError(prefix + " is closed and read-only");
    if (access_ == Access::Read)
        throw SessionError(prefix + " is opened read-only");
}

void SqliteSession::commitStep(const StepRecords &step)
{
    const int index = step.outcome.step_index;
    requireRawWritable("commit step " + std::to_string(index));
    validateStepRecords(step);
    rawTransaction([&] { insertStep(step); }, session_chain::LinkKind::Step, index);
}

void SqliteSession::insertStep(const StepRecords &step)
{
    const int index = step.outcome.step_index;
    WriteStatements &w = *writes_;
    w.step_exists.reset();
    w.step_exists.bindInteger(1, index);
    const bool exists = w.step_exists.step();
    w.step_exists.reset();
    if (exists)
        throw SessionError("cannot commit step " + std::to_string(index) + ": session '" + db_.path() +
                           "' already holds step " + std::to_string(index));

    const StepOutcome &o = step.outcome;
    Statement &s = w.insert_step;
    s.reset();
    s.bindInteger(1, index);
    s.bindText(2, stepStatusName(o.status));
    s.bindInteger(3, o.attempts);
    s.bindText(4, o.reason);
    s.bindReal(5, o.readback_rotation_deg);
    s.bindReal(6, o.readback_tilt_deg);
    s.bindReal(7, o.started_s);
    s.bindReal(8, o.finished_s);
    s.run();

    Statement &c = w.insert_capture;
    for (const CaptureRecord &r : step.captures) {
        c.reset();
        int parameter = 0;
        for (const session_schema::CaptureColumn *column : w.capture_columns)
            column->bind(c, ++parameter, r);
        c.run();
    }

    Statement &a = w.insert_attitude;
    for (const AttitudeRecord &r : step.attitudes) {
        a.reset();
        a.bindInteger(1, r.step_index);
        a.bindInteger(2, r.sample_index);
        a.bindReal(3, r.timestamp_s);
        for (int k = 0; k < 4; ++k)
            a.bindReal(4 + k, r.q_wxyz[static_cast<std::size_t>(k)]);
        a.bindInteger(8, r.star_count);
        a.bindInteger(9, r.valid ? 1 : 0);
        a.bindInteger(10, r.true_q_wxyz ? 1 : 0);
        for (int k = 0; k < 4; ++k)
            bindOptionalReal(a, 11 + k, r.true_q_wxyz.has_value(),
                             r.true_q_wxyz ? (*r.true_q_wxyz)[static_cast<std::size_t>(k)] : 0.0);
        if (w.version >= 3) {
            a.bindReal(15, r.readback_rotation_deg);  // NaN: the table reported none
            a.bindReal(16, r.readback_tilt_deg);
        }
        a.run();
    }

    for (const EnvironmentRecord &reading : step.environment)
        insertEnvironment(reading, index);
    for (const EventRecord &event : step.events)
        insertEvent(event, index);
}

void SqliteSession::insertEnvironment(const EnvironmentRecord &reading, std::optional<int> step_index)
{
    Statement &e = writes_->insert_environment;
    e.reset();
    bindOptionalStep(e, 1, step_index);
    e.bindReal(2, reading.timestamp_s);
    e.bindReal(3, reading.temperature_c);
    e.bindReal(4, reading.relative_humidity_pct);
    e.bindReal(5, reading.pressure_hpa);
    e.bindReal(6, reading.sensor_temperature_c);
    e.bindInteger(7, reading.in_range ? 1 : 0);
    e.run();
}

void SqliteSession::insertEvent(const EventRecord &event, std::optional<int> step_index)
{
    Statement &e = writes_->insert_event;
    e.reset();
    bindOptionalStep(e, 1, step_index);
    e.bindReal(2, event.timestamp_s);
    e.bindText(3, event.utc);
    e.bindText(4, eventLevelName(event.level));
    e.bindText(5, event.text);
    e.run();
}

void SqliteSession::appendEvents(const std::vector<EventRecord> &events)
{
    requireRawWritable("append events");
    for (const EventRecord &event : events)
        validateEvent(event);
    rawTransaction(
        [&] {
            for (const EventRecord &event : events)
                insertEvent(event, std::nullopt);
        },
        session_chain::LinkKind::Log);
}

void SqliteSession::appendEnvironment(const std::vector<EnvironmentRecord> &readings)
{
    requireRawWritable("append environment readings");
    rawTransaction(
        [&] {
            for (const EnvironmentRecord &reading : readings)
                insertEnvironment(reading, std::nullopt);
        },
        session_chain::LinkKind::Log);
}

int SqliteSession::addAnalysis(const AnalysisRecord &analysis)
{
    (void)integrity();  // the check's long read would keep this write waiting
    if (analysis.procedure.empty())
        throw std::invalid_argument("analysis: procedure is empty");
    if (access_ == Access::Record) {
        int id = 0;
        writeTransaction([&] { id = insertAnalysis(db_, analysis); }, true);
        return id;
    }
    // A session opened for reading keeps its read-only connection; the analysis goes in
    // through one of its own, which touches nothing but the analyses table.
    try {
        session_db::Database writer(db_.path(), session_db::Database::Access::ReadWrite);
        writer.exec("PRAGMA synchronous = FULL", "setting durable commits");
        session_db::Transaction transaction(writer);
        const int id = insertAnalysis(writer, analysis);
        transaction.commit();
        return id;
    } catch (const session_db::DatabaseError &e) {
        throw SessionError("cannot add an analysis to session '" + db_.path() + "': " + e.detail());
    }
}

void SqliteSession::close()
{
    requireRawWritable("close");
    std::string digest;
    std::optional<session_chain::Link> link;
    writeTransaction(
        [&] {
            digest = session_digest::rawDataSha256(db_);
            if (hasher_)
                link = session_chain::appendLink(db_, *hasher_, &*chain_head_, session_chain::LinkKind::Close,
                                                 std::nullopt, digest);
            Statement insert = db_.prepare("INSERT INTO closure (id, sha256, digest_encoding, closed_utc) "
                                           "VALUES (1, ?1, ?2, ?3)");
            insert.bindText(1, digest);
            insert.bindText(2, session_digest::kEncoding);
            insert.bindText(3, utcNow());
            insert.run();
        },
        true);
    writes_.reset();
    hasher_.reset();
    integrity_.closed = true;
    integrity_.verified = integrity_.problem.empty();
    integrity_.stored_sha256 = digest;
    integrity_.computed_sha256 = digest;
    if (link) {
        chain_head_ = std::move(link);
        recordHead();
        integrity_.chain_links = chain_head_->seq + 1;
        integrity_.chain_steps = chain_steps_;
        integrity_.chain_head_sha256 = chain_head_->sha256;
    }

    // A closed session is one self-contained file: fold the write-ahead log into it and
    // leave WAL mode, so that it reads anywhere (read-only media, a copy of the file
    // alone). Another connection reading it keeps the log; the file is complete either way.
    db_.setLockWait_ms(0);
    try {
        db_.exec("PRAGMA wal_checkpoint(TRUNCATE)", "folding the log into the file");
        db_.exec("PRAGMA journal_mode = DELETE", "leaving WAL mode");
    } catch (const SessionError &) {
        // The data is committed; only the tidying waits for the readers to go.
    }
    db_.setLockWait_ms(session_db::kDefaultLockWait_ms);
    setSyncOnCommit(true); // rollback-journal mode: every commit syncs
    // Without a log there is nothing a commit record could find missing.
    if (head_writer_ && db_.queryText("PRAGMA journal_mode") == "delete")
        head_writer_->remove();
    head_writer_.reset();
}

} // namespace starbench::sqlite_session
