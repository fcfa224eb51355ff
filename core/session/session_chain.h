#pragma once

#include "core/session/session_db.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

// The commit chain (schema version 2, docs/SESSIONS.md "The commit chain"): every
// raw-data commit adds one link, link_k = SHA-256(link_{k-1} || the canonical bytes of
// the rows that commit wrote), in the same transaction. An edit of any committed row
// breaks the chain at that commit; the link of the header is link 0.
namespace starbench::session_chain {

constexpr std::string_view kChainEncoding = "starbench-chain-v1";

enum class LinkKind {
    Header, // link 0: the header and the equipment, written when the session is created
    Step,   // one commitStep: the step, its captures, samples, readings and events
    Log,    // appendEvents / appendEnvironment between steps
    Close,  // close(): the raw-data digest stored in `closure`
};

// One row of the `chain` table.
struct Link {
    std::int64_t seq = 0;
    LinkKind kind = LinkKind::Header;
    std::optional<int> step_index;        // Step links only
    std::int64_t environment_last_id = 0; // the environment rows chained so far end at this id
    std::int64_t events_last_id = 0;
    std::string sha256; // lower-case hex
};

// "the header", "step 3", "the events and readings of chain link 7", "the closure".
std::string describeLink(const Link &link);

// The rows of its step's tables a link was computed over.
struct LinkRows {
    std::uint64_t steps = 0, captures = 0, attitudes = 0;
};

// Computes links from the rows in the file; statements are prepared once.
class LinkHasher {
public:
    explicit LinkHasher(const session_db::Database &db);
    ~LinkHasher();
    LinkHasher(LinkHasher &&) noexcept;
    LinkHasher &operator=(LinkHasher &&) noexcept;

    // The SHA-256 of `link` (its sha256 field is not read) after `previous` (none for
    // link 0). A Close link hashes `raw_digest`.
    std::string sha256(const Link *previous, const Link &link, std::string_view raw_digest = {},
                       LinkRows *rows = nullptr);

private:
    struct Statements;
    std::unique_ptr<Statements> s_;
};

// Inside the committing transaction: the link of the rows written since `previous`
// (computed from the file, so writer and checker read the same bytes), inserted into
// `chain`. Returns it.
Link appendLink(session_db::Database &db, LinkHasher &hasher, const Link *previous, LinkKind kind,
                std::optional<int> step_index, std::string_view raw_digest = {});

// The last link of the file's chain, as stored (not checked).
std::optional<Link> readLastLink(const session_db::Database &db);

// What checking the chain of a file found.
struct ChainCheck {
    std::int64_t links = 0;   // links that match the rows, link 0 included
    int steps = 0;            // steps among them
    std::optional<Link> head; // the last link that matches
    bool closed = false;      // the chain ends with a Close link
    std::uint64_t captures_chained = 0;   // capture rows of the chained steps
    std::uint64_t attitudes_chained = 0;
    std::string problem;      // empty, or the first thing that does not match
};

// Recomputes every link in order and checks that every raw row is covered by one; stops
// at the first link that differs. `raw_digest` is the digest of the data as it is now.
ChainCheck checkChain(const session_db::Database &db, std::string_view raw_digest);

// The last link committed, kept beside an open session in `PATH-head` (outside the
// database and its log), so that commits a damaged or missing log lost are noticed.
struct HeadRecord {
    std::int64_t seq = 0;
    int steps = 0; // steps committed up to that link
    std::string sha256;
};

std::string headRecordPath(const std::string &session_path);

// Absent: nullopt. Unreadable: nullopt and `problem` says why.
std::optional<HeadRecord> readHeadRecord(const std::string &session_path, std::string &problem);

// Empty when the file holds the recorded head (or more: a kill between a commit and its
// record); otherwise what was lost.
std::string compareHeadRecord(const HeadRecord &record, const session_db::Database &db,
                              const ChainCheck &chain);

// Rewrites the record in place after each commit (one short write; no sync: a record
// older than the file is read as "the file has more", never as a loss).
class HeadRecordWriter {
public:
    explicit HeadRecordWriter(const std::string &session_path);
    ~HeadRecordWriter();
    HeadRecordWriter(const HeadRecordWriter &) = delete;
    HeadRecordWriter &operator=(const HeadRecordWriter &) = delete;
    void write(const HeadRecord &record);
    // The session is closed and folded into one file: the record is no longer needed.
    void remove();

private:
    std::string path_;
    int fd_ = -1;
};

} // namespace starbench::session_chain
