#pragma once

#include "core/session/session_records.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {

// A session file could not be created, opened, read or written, or its content is not
// what it claims; the message names the file and what was wrong.
class SessionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The integrity of a session as found when it was opened, and what was checked.
struct SessionIntegrity {
    bool closed = false;           // closed sessions carry a digest and are read-only
    bool verified = false;         // closed, and every check below found nothing wrong
    std::string stored_sha256;     // hex, empty while open
    std::string computed_sha256;   // hex, over the raw data as it is now (see digest_recomputed)
    // The digest was computed over the raw data at this open. Otherwise the commit chain
    // vouched for it (every link matched its rows, the chain covers every raw row and its
    // closing link seals the stored digest), and computed_sha256 is the stored one; open
    // sessions then have none.
    bool digest_recomputed = false;
    std::string problem;           // empty, or every problem found ("; " between them)

    // Schema version 2 and later: every commit carries a chained digest.
    bool chain_present = false;
    std::int64_t chain_links = 0;       // links that match the rows, the header's included
    int chain_steps = 0;                // steps among them
    std::string chain_head_sha256;      // the last link that matches
    std::string chain_problem;          // the first link that does not ("step 3 differs ...")
    bool commit_record_checked = false; // an open session's PATH-head record was found and compared
    std::size_t guards_expected = 0;    // read-only guards (triggers) the file should have
    std::vector<std::string> missing_guards;
};

// The header written when a session is created.
struct SessionHeader {
    SessionIdentity identity;
    std::string procedure;          // "te-single", ..., "acceptance"
    std::string bench_json;         // bench description + effective profile or configuration
    std::string plan_json;          // core/plan planToJson; given to create(), then Session::planJson()
    std::string run_options_json;   // runner options (limits, policies)
};

// One session: a header, the steps committed so far, the environment and event logs and
// the analyses. Writing methods throw SessionError when the session is read-only (closed,
// or opened for reading). Each commitStep is durable when it returns: a crash after it
// loses nothing of that step, a crash inside it leaves no part of it.
// Records that do not fit together (a capture of another step, a capture or sample index
// given twice, a window whose pixels do not fill it, a value outside an enum) are refused
// with std::invalid_argument naming the record and the field, before anything is written.
// Read methods throw SessionError when the file cannot be read.
// Threading: one thread at a time per Session object.
class Session {
public:
    virtual ~Session() = default;

    virtual std::string path() const = 0;
    virtual int schemaVersion() const = 0;
    virtual bool isReadOnly() const = 0;  // raw data cannot be written (closed, or not opened to resume)
    // The header as written, without its plan: plan_json is empty here (planJson() reads it).
    virtual const SessionHeader &header() const = 0;
    // The plan's JSON as written, read from the session at each call and not kept: a plan
    // of 200 000 steps is 86 MB of text, parsed once and then only in the way.
    virtual std::string planJson() const = 0;
    virtual SessionIntegrity integrity() const = 0;

    // Raw data, written only through commitStep / appendEvents / appendEnvironment.
    // A step index already in the session is a SessionError naming the step.
    virtual void commitStep(const StepRecords &step) = 0;
    virtual void appendEvents(const std::vector<EventRecord> &events) = 0;
    virtual void appendEnvironment(const std::vector<EnvironmentRecord> &readings) = 0;

    virtual std::vector<StepOutcome> steps() const = 0;               // in step order
    virtual std::vector<int> committedStepIndices() const = 0;        // ascending
    virtual std::vector<CaptureRecord> captures(int step_index) const = 0;
    virtual std::vector<CaptureRecord> allCaptures() const = 0;       // by step, then capture
    // Every capture, by step then capture, one at a time: what an export of any size reads.
    // The record is valid during the call only.
    using CaptureVisitor = std::function<void(const CaptureRecord &capture)>;
    virtual void forEachCapture(const CaptureVisitor &visit) const
    {
        for (const CaptureRecord &capture : allCaptures())
            visit(capture);
    }
    // Every step's capture centroids, one step at a time, by step then capture, without
    // holding more than one step's: the bounded read an analysis of any size uses. The
    // span is valid during the call only; steps without captures are not visited.
    using StepCentroidVisitor = std::function<void(int step_index, std::span<const CaptureCentroid> captures)>;
    virtual void forEachStepCentroids(const StepCentroidVisitor &visit) const = 0;
    virtual std::vector<AttitudeRecord> attitudes() const = 0;        // by step, then sample
    virtual std::vector<EnvironmentRecord> environment() const = 0;   // by time
    virtual std::vector<EventRecord> events() const = 0;              // in order written

    // Analyses are not raw data: they may be added to a closed session, or to one opened
    // ReadOnly, and never change the raw data or the digest.
    virtual int addAnalysis(const AnalysisRecord &analysis) = 0;      // returns its id
    virtual std::vector<AnalysisRecord> analyses() const = 0;         // by id

    // Stores the SHA-256 over the raw data and makes the session read-only. The digest's
    // canonical encoding is in docs/SESSIONS.md.
    virtual void close() = 0;
};

enum class SessionOpenMode {
    ReadOnly,   // reviewing, analysing; writes to the file only in addAnalysis
    Verify,     // as ReadOnly, and the digest is recomputed even where the chain vouches for it
    Resume,     // continuing a run that did not close; refused for a closed session
};

// Where sessions live. The embedded default is one SQLite file per session; no detail of
// the storage engine appears outside its implementation.
class SessionStorage {
public:
    virtual ~SessionStorage() = default;
    // Refuses to overwrite an existing file (SessionError); a header whose equipment has no
    // name or a calibration_due that is not YYYY-MM-DD is a std::invalid_argument.
    virtual std::unique_ptr<Session> create(const std::string &path, const SessionHeader &header) = 0;
    // Verifies the integrity of a closed session when it opens; a mismatch is reported in
    // integrity(), not thrown, so that a reviewer can still see what is there. A file that
    // does not exist, is not a session, is truncated, or has a newer schema throws
    // SessionError naming the file and the problem.
    virtual std::unique_ptr<Session> open(const std::string &path, SessionOpenMode mode) = 0;
};

// The embedded storage: SQLite files (".starbench"), WAL journal, schema versioned.
std::unique_ptr<SessionStorage> makeSqliteSessionStorage();

} // namespace starbench
