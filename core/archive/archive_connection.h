#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

// One connection to the lab archive (PostgreSQL through libpq); no libpq type appears here.
namespace starbench::archive {

// A failure of the archive: the message says what was being done and the server's words;
// sqlstate() is the server's five-character SQLSTATE ("42501": not allowed), empty when
// the failure was not the server's (no connection, a broken link).
class ArchiveError : public std::runtime_error {
public:
    ArchiveError(const std::string &message, std::string sqlstate = {})
        : std::runtime_error(message), sqlstate_(std::move(sqlstate))
    {
    }
    const std::string &sqlstate() const { return sqlstate_; }

private:
    std::string sqlstate_;
};

// Where to connect: a libpq connection string ("service=lab-archive", "host=/tmp/x
// dbname=archive"); empty takes libpq's environment (PGSERVICE, PGHOST, PGDATABASE, ...).
// No password is ever part of StarBench's own settings: libpq finds it in ~/.pgpass
// (PGPASSFILE), the service file (PGSERVICEFILE) or a client certificate.
struct ArchiveTarget {
    std::string conninfo;
};

// The write target (`--service`, else STARBENCH_ARCHIVE_SERVICE, else libpq's environment)
// and the read target (`--read-service`, else STARBENCH_ARCHIVE_READ_SERVICE, else the write
// target): a lab with a streaming replica lets its reviewers read there.
ArchiveTarget writeTarget(const std::string &service_option = {});
ArchiveTarget readTarget(const std::string &read_service_option = {}, const std::string &service_option = {});

// A result of a query: every value as text (or null), as the server sent it.
class QueryResult {
public:
    int rows() const { return static_cast<int>(values_.size()); }
    int columns() const { return columns_; }
    bool isNull(int row, int column) const
    {
        return !values_[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
    }
    const std::string &text(int row, int column) const;
    std::int64_t integer(int row, int column) const;
    double real(int row, int column) const;

private:
    friend class Connection;
    int columns_ = 0;
    std::vector<std::vector<std::optional<std::string>>> values_;
};

class Connection {
public:
    explicit Connection(const ArchiveTarget &target);
    ~Connection();
    Connection(const Connection &) = delete;
    Connection &operator=(const Connection &) = delete;

    // `what` names the statement in an error message. Parameters are text ($1, $2, ...);
    // std::nullopt is NULL.
    QueryResult exec(std::string_view sql, std::string_view what,
                     const std::vector<std::optional<std::string>> &params = {});
    // COPY ... FROM STDIN: `produce` is called with a sink for blocks of COPY text until it
    // returns; an exception inside ends the COPY with an error (the transaction then fails).
    using CopySink = std::function<void(std::string_view block)>;
    std::uint64_t copyIn(std::string_view copy_sql, std::string_view what,
                         const std::function<void(const CopySink &put)> &produce);
    // COPY ... TO STDOUT: `consume` is called with every chunk of COPY data as it arrives
    // (a row, or in binary format the header or the trailer with a row).
    void copyOut(std::string_view copy_sql, std::string_view what,
                 const std::function<void(std::string_view chunk)> &consume);
    // The role the server knows this connection as.
    std::string currentUser();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// BEGIN ... COMMIT; rolled back unless commit() returned.
class ArchiveTransaction {
public:
    explicit ArchiveTransaction(Connection &connection);
    ~ArchiveTransaction();
    ArchiveTransaction(const ArchiveTransaction &) = delete;
    ArchiveTransaction &operator=(const ArchiveTransaction &) = delete;
    void commit();

private:
    Connection &connection_;
    bool open_ = true;
};

} // namespace starbench::archive
