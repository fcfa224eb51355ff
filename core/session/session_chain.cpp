#include "core/session/session_chain.h"

#include "core/session/session_digest.h"
#include "core/session/session_encoder.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <set>
#include <sstream>
#include <unistd.h>
#include <vector>

namespace starbench::session_chain {
namespace {

using session_db::Database;
using session_db::Statement;
using session_encoding::Encoder;

const char *kindName(LinkKind kind)
{
    switch (kind) {
    case LinkKind::Header:
        return "header";
    case LinkKind::Step:
        return "step";
    case LinkKind::Log:
        return "log";
    case LinkKind::Close:
        return "close";
    }
    return "?";
}

std::optional<LinkKind> kindFromName(const std::string &name)
{
    for (LinkKind kind : {LinkKind::Header, LinkKind::Step, LinkKind::Log, LinkKind::Close}) {
        if (name == kindName(kind))
            return kind;
    }
    return std::nullopt;
}

// The rows of one raw table that one link covers: their count, then the rows. A whole
// table (the header, whose plan may be tens of megabytes) is counted first and streamed;
// a link's few rows are encoded ahead of their count, with one query.
struct TableSlice {
    const Database *db = nullptr;
    const session_digest::DigestTable *table = nullptr;
    Statement rows;
    session_encoding::RowBuffer buffer;
    bool whole_table = false;

    TableSlice(const Database &database, std::string_view name, const std::string &where, int version)
        : db(&database), table(&session_digest::digestTable(name, version)), whole_table(where.empty())
    {
        if (!whole_table)
            rows = db->prepare(std::string("SELECT ") + table->columns + " FROM " + table->name + where +
                               " ORDER BY " + table->order_by);
    }

    // Returns the number of rows encoded.
    template <typename Bind> std::uint64_t encode(Encoder &out, Bind bind)
    {
        if (whole_table)
            return session_digest::encodeWholeTable(out, *db, *table);
        rows.reset();
        bind(rows);
        buffer.take(rows);
        rows.reset();
        out.table(table->name, buffer);
        return buffer.rowCount();
    }
};

} // namespace

struct LinkHasher::Statements {
    TableSlice header, equipment, step, captures, attitudes, environment, events;

    explicit Statements(const Database &db) : Statements(db, session_digest::schemaVersionOf(db)) {}
    Statements(const Database &db, int version)
        : header(db, "header", "", version), equipment(db, "equipment", "", version),
          step(db, "steps", " WHERE step_index = ?1", version),
          captures(db, "captures", " WHERE step_index = ?1", version),
          attitudes(db, "attitudes", " WHERE step_index = ?1", version),
          environment(db, "environment", " WHERE id > ?1 AND id <= ?2", version),
          events(db, "events", " WHERE id > ?1 AND id <= ?2", version)
    {
    }
};

LinkHasher::LinkHasher(const Database &db) : s_(std::make_unique<Statements>(db)) {}
LinkHasher::~LinkHasher() = default;
LinkHasher::LinkHasher(LinkHasher &&) noexcept = default;
LinkHasher &LinkHasher::operator=(LinkHasher &&) noexcept = default;

std::string LinkHasher::sha256(const Link *previous, const Link &link, std::string_view raw_digest, LinkRows *rows)
{
    LinkRows counted;
    Encoder out;
    out.bytes(kChainEncoding);
    out.bytes(previous != nullptr ? std::string_view(previous->sha256) : std::string_view());
    out.u64(static_cast<std::uint64_t>(link.seq));
    out.bytes(std::string_view(kindName(link.kind)));
    const auto none = [](Statement &) {};
    switch (link.kind) {
    case LinkKind::Header:
        s_->header.encode(out, none);
        s_->equipment.encode(out, none);
        break;
    case LinkKind::Step:
    case LinkKind::Log: {
        if (link.kind == LinkKind::Step) {
            const std::int64_t index = link.step_index.value_or(-1);
            out.u64(static_cast<std::uint64_t>(index));
            const auto byStep = [index](Statement &s) { s.bindInteger(1, index); };
            counted.steps = s_->step.encode(out, byStep);
            counted.captures = s_->captures.encode(out, byStep);
            counted.attitudes = s_->attitudes.encode(out, byStep);
        }
        const std::int64_t env_from = previous != nullptr ? previous->environment_last_id : 0;
        const std::int64_t events_from = previous != nullptr ? previous->events_last_id : 0;
        s_->environment.encode(out, [&](Statement &s) {
            s.bindInteger(1, env_from);
            s.bindInteger(2, link.environment_last_id);
        });
        s_->events.encode(out, [&](Statement &s) {
            s.bindInteger(1, events_from);
            s.bindInteger(2, link.events_last_id);
        });
        break;
    }
    case LinkKind::Close:
        out.bytes(raw_digest);
        break;
    }
    if (rows != nullptr)
        *rows = counted;
    return out.finish();
}

std::string describeLink(const Link &link)
{
    switch (link.kind) {
    case LinkKind::Header:
        return "the header";
    case LinkKind::Step:
        return "step " + std::to_string(link.step_index.value_or(-1));
    case LinkKind::Log:
        return "the events and readings of chain link " + std::to_string(link.seq);
    case LinkKind::Close:
        return "the raw data sealed by the closing link";
    }
    return "?";
}

Link appendLink(Database &db, LinkHasher &hasher, const Link *previous, LinkKind kind,
                std::optional<int> step_index, std::string_view raw_digest)
{
    Link link;
    link.seq = previous != nullptr ? previous->seq + 1 : 0;
    link.kind = kind;
    link.step_index = step_index;
    link.environment_last_id = db.queryInteger("SELECT coalesce(max(id), 0) FROM environment");
    link.events_last_id = db.queryInteger("SELECT coalesce(max(id), 0) FROM events");
    link.sha256 = hasher.sha256(previous, link, raw_digest);
    Statement insert = db.prepare("INSERT INTO chain (seq, kind, step_index, environment_last_id, "
                                  "events_last_id, sha256) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
    insert.bindInteger(1, link.seq);
    insert.bindText(2, kindName(kind));
    if (step_index)
        insert.bindInteger(3, *step_index);
    else
        insert.bindNull(3);
    insert.bindInteger(4, link.environment_last_id);
    insert.bindInteger(5, link.events_last_id);
    insert.bindText(6, link.sha256);
    insert.run();
    return link;
}

namespace {

// The steps links have named so far. A run commits its plan in step order, so they come
// ascending and are kept in a vector (a fifth of the memory of a set, at 200 000 steps);
// any that come out of order go to a set.
class ChainedSteps {
public:
    // True the first time `index` is given.
    bool firstLinkOf(int index)
    {
        if (ascending_.empty() || index > ascending_.back()) {
            ascending_.push_back(index); // above every index seen, those in others_ too
            return true;
        }
        if (std::binary_search(ascending_.begin(), ascending_.end(), index))
            return false;
        return others_.insert(index).second;
    }

private:
    std::vector<int> ascending_;
    std::set<int> others_;
};

constexpr const char *kLinkColumns = "seq, kind, step_index, environment_last_id, events_last_id, sha256";

// A row of kLinkColumns; the kind is nullopt when it is not one of the four.
Link linkFromRow(const Statement &row, std::optional<LinkKind> &kind)
{
    Link link;
    link.seq = row.integer(0);
    kind = kindFromName(row.text(1));
    link.kind = kind.value_or(LinkKind::Log);
    if (row.columnType(2) != session_db::ValueType::Null)
        link.step_index = static_cast<int>(row.integer(2));
    link.environment_last_id = row.integer(3);
    link.events_last_id = row.integer(4);
    link.sha256 = row.text(5);
    return link;
}

std::string checkCoverage(const Database &db, const ChainCheck &check)
{
    const Link &head = *check.head;
    Statement unchained = db.prepare("SELECT min(step_index) FROM steps WHERE step_index NOT IN "
                                     "(SELECT step_index FROM chain WHERE step_index IS NOT NULL)");
    if (unchained.step() && unchained.columnType(0) != session_db::ValueType::Null)
        return "step " + std::to_string(unchained.integer(0)) +
               " is not in the commit chain (it was written outside StarBench)";
    // Rows of a step the chain never committed are in no link: the chain vouches for the
    // digest only when every raw row is in one. Counting is cheap; naming the step is not.
    const std::pair<const char *, std::uint64_t> chained_rows[] = {{"captures", check.captures_chained},
                                                                   {"attitudes", check.attitudes_chained}};
    for (const auto &[table, chained] : chained_rows) {
        if (static_cast<std::uint64_t>(db.queryInteger(std::string("SELECT count(*) FROM ") + table)) == chained)
            continue;
        Statement orphan = db.prepare(std::string("SELECT min(step_index) FROM ") + table +
                                      " WHERE step_index NOT IN "
                                      "(SELECT step_index FROM chain WHERE step_index IS NOT NULL)");
        const bool named = orphan.step() && orphan.columnType(0) != session_db::ValueType::Null;
        return std::string(table) + (named ? " of step " + std::to_string(orphan.integer(0)) : std::string()) +
               " are not in the commit chain (written outside StarBench)";
    }
    for (const char *table : {"environment", "events"}) {
        if (db.queryInteger(std::string("SELECT coalesce(min(id), 1) FROM ") + table) < 1)
            return std::string(table) + " rows numbered below 1 are not in the commit chain (written outside "
                                        "StarBench)";
    }
    if (db.queryInteger("SELECT coalesce(max(id), 0) FROM environment") > head.environment_last_id)
        return "environment readings after chain link " + std::to_string(head.seq) +
               " are not in the commit chain (written outside StarBench)";
    if (db.queryInteger("SELECT coalesce(max(id), 0) FROM events") > head.events_last_id)
        return "events after chain link " + std::to_string(head.seq) +
               " are not in the commit chain (written outside StarBench)";
    return {};
}

} // namespace

ChainCheck checkChain(const Database &db, std::string_view raw_digest)
{
    const session_db::ReadSnapshot snapshot(db);
    ChainCheck check;
    LinkHasher hasher(db);
    Statement links = db.prepare(std::string("SELECT ") + kLinkColumns + " FROM chain ORDER BY seq");
    ChainedSteps chained_steps;  // a step's rows count once, however many links name it
    bool close_differs = false;   // every link matched but the closing one
    while (links.step()) {
        std::optional<LinkKind> parsed;
        Link link = linkFromRow(links, parsed);
        const std::string at = " (chain link " + std::to_string(link.seq) + ")";
        if (link.seq != check.links) {
            check.problem = "chain link " + std::to_string(check.links) + " is missing";
            break;
        }
        if (!parsed || (link.seq == 0) != (*parsed == LinkKind::Header) ||
            (*parsed == LinkKind::Step) != link.step_index.has_value()) {
            check.problem = "chain link " + std::to_string(link.seq) + " is not a valid link";
            break;
        }
        if (check.closed) {
            check.problem = "chain link " + std::to_string(link.seq) + " follows the closing link";
            break;
        }
        LinkRows rows;
        const std::string computed = hasher.sha256(check.head ? &*check.head : nullptr, link, raw_digest, &rows);
        if (link.kind == LinkKind::Step && rows.steps != 1) {
            check.problem = describeLink(link) + " was removed" + at;
            break;
        }
        if (link.kind == LinkKind::Step && chained_steps.firstLinkOf(*link.step_index)) {
            check.captures_chained += rows.captures;
            check.attitudes_chained += rows.attitudes;
        }
        if (computed != link.sha256) {
            check.problem = describeLink(link) + " differs from what was committed" + at;
            close_differs = link.kind == LinkKind::Close;
            break;
        }
        ++check.links;
        check.steps += link.kind == LinkKind::Step ? 1 : 0;
        check.closed = link.kind == LinkKind::Close;
        check.head = std::move(link);
    }
    if (check.problem.empty() && !check.head)
        check.problem = "the commit chain is empty (its header link is missing)";
    if (check.problem.empty()) {
        check.problem = checkCoverage(db, check);
    } else if (close_differs) {
        // Rows added outside every link change the digest the closing link seals: say which.
        const std::string uncovered = checkCoverage(db, check);
        if (!uncovered.empty())
            check.problem += "; " + uncovered;
    }
    return check;
}

std::optional<Link> readLastLink(const Database &db)
{
    Statement last =
        db.prepare(std::string("SELECT ") + kLinkColumns + " FROM chain ORDER BY seq DESC LIMIT 1");
    if (!last.step())
        return std::nullopt;
    std::optional<LinkKind> kind;
    return linkFromRow(last, kind);
}

std::string headRecordPath(const std::string &session_path)
{
    return session_path + "-head";
}

namespace {

constexpr const char *kHeadMagic = "starbench-head";

std::string formatHead(const HeadRecord &record)
{
    // Fixed width, so that rewriting it in place never leaves a longer old tail.
    char line[160];
    std::snprintf(line, sizeof line, "%s 1 %012lld %09d %s\n", kHeadMagic, static_cast<long long>(record.seq),
                  record.steps, record.sha256.c_str());
    return line;
}

} // namespace

std::optional<HeadRecord> readHeadRecord(const std::string &session_path, std::string &problem)
{
    const std::string path = headRecordPath(session_path);
    std::FILE *file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) {
        if (errno != ENOENT)
            problem = "its commit record '" + path + "' cannot be read: " + std::strerror(errno);
        return std::nullopt;
    }
    std::array<char, 256> buffer{};
    const std::size_t size = std::fread(buffer.data(), 1, buffer.size() - 1, file);
    std::fclose(file);
    if (size == 0)
        return std::nullopt; // created, and killed before its first record: none yet
    std::istringstream in(std::string(buffer.data(), size));
    std::string magic, sha;
    int version = 0;
    long long seq = -1;
    int steps = -1;
    in >> magic >> version >> seq >> steps >> sha;
    if (!in || magic != kHeadMagic || version != 1 || seq < 0 || steps < 0 || sha.size() != 64) {
        problem = "its commit record '" + path + "' is not readable (not a StarBench commit record)";
        return std::nullopt;
    }
    return HeadRecord{seq, steps, sha};
}

std::string compareHeadRecord(const HeadRecord &record, const Database &db, const ChainCheck &chain)
{
    const std::int64_t file_seq = chain.head ? chain.head->seq : -1;
    if (record.seq > file_seq) {
        const int lost = record.steps - chain.steps;
        return "commits are missing: the last commit made was chain link " + std::to_string(record.seq) +
               " with " + std::to_string(record.steps) + " steps, the file holds links up to " +
               std::to_string(file_seq) + " with " + std::to_string(chain.steps) + " steps (" +
               std::to_string(lost > 0 ? lost : 0) + " committed steps lost: its write-ahead log '" +
               db.path() + "-wal' is damaged or missing)";
    }
    Statement link = db.prepare("SELECT sha256 FROM chain WHERE seq = ?1");
    link.bindInteger(1, record.seq);
    if (!link.step() || link.text(0) != record.sha256)
        return "chain link " + std::to_string(record.seq) + " is not the one its commit record '" +
               headRecordPath(db.path()) + "' holds";
    return {};
}

HeadRecordWriter::HeadRecordWriter(const std::string &session_path) : path_(headRecordPath(session_path))
{
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw SessionError("session '" + session_path + "': cannot open its commit record '" + path_ +
                           "': " + std::strerror(errno));
}

HeadRecordWriter::~HeadRecordWriter()
{
    if (fd_ >= 0)
        ::close(fd_);
}

void HeadRecordWriter::write(const HeadRecord &record)
{
    const std::string line = formatHead(record);
    const ssize_t written = ::pwrite(fd_, line.data(), line.size(), 0);
    if (written != static_cast<ssize_t>(line.size()))
        throw SessionError("chain link " + std::to_string(record.seq) +
                           " is committed, but its commit record '" + path_ +
                           "' could not be written: " + (written < 0 ? std::strerror(errno) : "short write"));
}

void HeadRecordWriter::remove()
{
    ::unlink(path_.c_str());
}

} // namespace starbench::session_chain
