#pragma once

#include "core/session/session_chain.h"
#include "core/session/session_db.h"
#include "core/session/session_store.h"

#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace starbench::sqlite_session {

// What a session may write.
enum class Access {
    Record, // raw data and analyses (created, or resumed)
    Read,   // analyses only, each through a connection of its own: the session's is read-only
};

// The longest a committed step waits for a commit that syncs the disk: commits that come
// faster (a burst of short steps) share one sync per interval.
constexpr std::chrono::milliseconds kSyncInterval{1000};

// The embedded Session: one SQLite file. Reads run on demand against the file; the header
// and the integrity found at opening are kept. Every raw-data write is one transaction
// and is checked here before the file's own guards see it.
class SqliteSession final : public Session {
public:
    SqliteSession(session_db::Database db, int schema_version, Access access, SessionHeader header,
                  SessionIntegrity integrity);
    // Opened for reading while `pending` checks the integrity on a connection of its own;
    // integrity() and addAnalysis() wait for it.
    SqliteSession(session_db::Database db, int schema_version, SessionHeader header,
                  std::future<SessionIntegrity> pending);
    ~SqliteSession() override;

    std::string path() const override;
    int schemaVersion() const override { return schema_version_; }
    bool isReadOnly() const override;
    const SessionHeader &header() const override { return header_; }
    std::string planJson() const override;
    SessionIntegrity integrity() const override;

    void commitStep(const StepRecords &step) override;
    void appendEvents(const std::vector<EventRecord> &events) override;
    void appendEnvironment(const std::vector<EnvironmentRecord> &readings) override;

    std::vector<StepOutcome> steps() const override;
    std::vector<int> committedStepIndices() const override;
    std::vector<CaptureRecord> captures(int step_index) const override;
    std::vector<CaptureRecord> allCaptures() const override;
    void forEachCapture(const CaptureVisitor &visit) const override;
    void forEachStepCentroids(const StepCentroidVisitor &visit) const override;
    std::vector<AttitudeRecord> attitudes() const override;
    std::vector<EnvironmentRecord> environment() const override;
    std::vector<EventRecord> events() const override;

    int addAnalysis(const AnalysisRecord &analysis) override;
    std::vector<AnalysisRecord> analyses() const override;

    void close() override;

private:
    struct WriteStatements;
    void requireRawWritable(std::string_view action) const;
    // Runs `body` in one transaction. The commit waits for the disk when `force_sync` or
    // when the last such commit is older than kSyncInterval; in between it is in the
    // operating system's hands, which a killed process cannot lose.
    void writeTransaction(const std::function<void()> &body, bool force_sync = false);
    // A transaction of raw data: `body`, then (schema 2) the chain link of what it wrote,
    // and after the commit the commit record.
    void rawTransaction(const std::function<void()> &body, session_chain::LinkKind kind,
                        std::optional<int> step_index = std::nullopt);
    void recordHead();
    void setSyncOnCommit(bool sync);
    void insertStep(const StepRecords &step);
    void insertEnvironment(const EnvironmentRecord &reading, std::optional<int> step_index);
    void insertEvent(const EventRecord &event, std::optional<int> step_index);
    std::vector<CaptureRecord> readCaptures(session_db::Statement &query) const;

    session_db::Database db_; // first: outlives the statements below
    int schema_version_;
    Access access_;
    SessionHeader header_;
    mutable SessionIntegrity integrity_;
    mutable std::future<SessionIntegrity> pending_integrity_;  // valid until integrity() took it
    std::unique_ptr<WriteStatements> writes_; // only while raw data may be written
    bool sync_on_commit_ = true;              // the connection's synchronous setting is FULL
    std::chrono::steady_clock::time_point last_sync_;
    // The commit chain (schema 2), while raw data may be written.
    std::unique_ptr<session_chain::LinkHasher> hasher_;
    std::unique_ptr<session_chain::HeadRecordWriter> head_writer_;
    std::optional<session_chain::Link> chain_head_;
    int chain_steps_ = 0;
};

// The header as the file holds it, but for its plan (plan_json is empty); throws
// SessionError when it cannot be read.
SessionHeader readHeader(const session_db::Database &db);
std::string readPlanJson(const session_db::Database &db);
// Inside the creating transaction.
void writeHeader(session_db::Database &db, const SessionHeader &header);
// How the raw-data digest of a session with a commit chain is checked.
enum class DigestCheck {
    // From the chain when it can vouch for it: a chain whose every link matches its rows,
    // that covers every raw row and whose closing link seals the stored digest proves the
    // digest without a second pass over the data. Otherwise recomputed.
    ChainVouches,
    Recompute,  // always over the whole raw data, independently of the chain
};

// Checks the digest and (schema 2) the commit chain, the closure, the commit record and
// the guards against the file.
SessionIntegrity verifyIntegrity(const session_db::Database &db, int schema_version,
                                 DigestCheck digest_check = DigestCheck::Recompute);
bool isClosed(const session_db::Database &db);

} // namespace starbench::sqlite_session
