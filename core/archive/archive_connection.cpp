#include "core/archive/archive_connection.h"

#include <charconv>
#include <cstdlib>
#include <libpq-fe.h>
#include <limits>
#include <optional>

namespace starbench::archive {
namespace {

std::string envOr(const char *name, const std::string &fallback)
{
    const char *value = std::getenv(name);
    return value != nullptr && *value != '\0' ? std::string(value) : fallback;
}

std::string serviceConninfo(const std::string &service)
{
    // A value with '=' is a whole connection string; a bare word names a service.
    if (service.empty() || service.find('=') != std::string::npos)
        return service;
    return "service=" + service;
}

std::string serverMessage(PGconn *conn, const PGresult *result)
{
    std::string text = result != nullptr ? PQresultErrorMessage(result) : PQerrorMessage(conn);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    return text;
}

std::string sqlstateOf(const PGresult *result)
{
    if (result == nullptr)
        return {};
    const char *state = PQresultErrorField(result, PG_DIAG_SQLSTATE);
    return state != nullptr ? std::string(state) : std::string();
}

struct ResultGuard {
    PGresult *result;
    ~ResultGuard() { PQclear(result); }
};

// Reads every result a finished COPY left on the connection (it takes no new command
// until they are read) and gives the first failure with its message and SQLSTATE.
std::optional<ArchiveError> copyFailure(PGconn *conn, std::string_view what)
{
    std::optional<ArchiveError> failure;
    while (PGresult *r = PQgetResult(conn)) {
        if (PQresultStatus(r) != PGRES_COMMAND_OK && !failure)
            failure.emplace("archive: " + std::string(what) + ": " + serverMessage(conn, r), sqlstateOf(r));
        PQclear(r);
    }
    return failure;
}

} // namespace

ArchiveTarget writeTarget(const std::string &service_option)
{
    return {
        serviceConninfo(service_option.empty() ? envOr("STARBENCH_ARCHIVE_SERVICE", "") : service_option)};
}

ArchiveTarget readTarget(const std::string &read_service_option, const std::string &service_option)
{
    const std::string read =
        read_service_option.empty() ? envOr("STARBENCH_ARCHIVE_READ_SERVICE", "") : read_service_option;
    if (!read.empty())
        return {serviceConninfo(read)};
    return writeTarget(service_option);
}

const std::string &QueryResult::text(int row, int column) const
{
    static const std::string empty;
    const auto &value = values_[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)];
    return value ? *value : empty;
}

std::int64_t QueryResult::integer(int row, int column) const
{
    const std::string &t = text(row, column);
    std::int64_t value = 0;
    std::from_chars(t.data(), t.data() + t.size(), value);
    return value;
}

double QueryResult::real(int row, int column) const
{
    if (isNull(row, column))
        return std::numeric_limits<double>::quiet_NaN();
    const std::string &t = text(row, column);
    double value = 0.0;
    std::from_chars(t.data(), t.data() + t.size(), value);
    return value;
}

struct Connection::Impl {
    PGconn *conn = nullptr;

    [[noreturn]] void fail(std::string_view what, const PGresult *result)
    {
        throw ArchiveError("archive: " + std::string(what) + ": " + serverMessage(conn, result),
                           sqlstateOf(result));
    }
};

Connection::Connection(const ArchiveTarget &target) : impl_(std::make_unique<Impl>())
{
    impl_->conn = PQconnectdb(target.conninfo.c_str());
    if (PQstatus(impl_->conn) != CONNECTION_OK) {
        const std::string message = serverMessage(impl_->conn, nullptr);
        PQfinish(impl_->conn);
        impl_->conn = nullptr;
        throw ArchiveError("archive: cannot connect (" +
                           (target.conninfo.empty() ? std::string("libpq's environment") : target.conninfo) +
                           "): " + message);
    }
    exec("SET client_min_messages = warning", "setting the message level");
}

Connection::~Connection()
{
    if (impl_ && impl_->conn != nullptr)
        PQfinish(impl_->conn);
}

QueryResult Connection::exec(std::string_view sql, std::string_view what,
                             const std::vector<std::optional<std::string>> &params)
{
    std::vector<const char *> values;
    values.reserve(params.size());
    for (const auto &p : params)
        values.push_back(p ? p->c_str() : nullptr);
    const std::string statement(sql);
    ResultGuard guard{params.empty()
                          ? PQexec(impl_->conn, statement.c_str())
                          : PQexecParams(impl_->conn, statement.c_str(), static_cast<int>(params.size()),
                                         nullptr, values.data(), nullptr, nullptr, 0)};
    const ExecStatusType status = guard.result != nullptr ? PQresultStatus(guard.result) : PGRES_FATAL_ERROR;
    if (status != PGRES_COMMAND_OK && status != PGRES_TUPLES_OK)
        impl_->fail(what, guard.result);
    QueryResult out;
    out.columns_ = PQnfields(guard.result);
    const int rows = PQntuples(guard.result);
    out.values_.resize(static_cast<std::size_t>(rows));
    for (int r = 0; r < rows; ++r) {
        auto &row = out.values_[static_cast<std::size_t>(r)];
        row.reserve(static_cast<std::size_t>(out.columns_));
        for (int c = 0; c < out.columns_; ++c) {
            if (PQgetisnull(guard.result, r, c))
                row.emplace_back(std::nullopt);
            else
                row.emplace_back(std::string(PQgetvalue(guard.result, r, c),
                                             static_cast<std::size_t>(PQgetlength(guard.result, r, c))));
        }
    }
    return out;
}

std::uint64_t Connection::copyIn(std::string_view copy_sql, std::string_view what,
                                 const std::function<void(const CopySink &put)> &produce)
{
    const std::string statement(copy_sql);
    {
        ResultGuard start{PQexec(impl_->conn, statement.c_str())};
        if (start.result == nullptr || PQresultStatus(start.result) != PGRES_COPY_IN)
            impl_->fail(what, start.result);
    }
    std::uint64_t bytes = 0;
    const CopySink put = [&](std::string_view block) {
        if (block.empty())
            return;
        if (PQputCopyData(impl_->conn, block.data(), static_cast<int>(block.size())) != 1)
            impl_->fail(what, nullptr);
        bytes += block.size();
    };
    try {
        produce(put);
    } catch (const std::exception &e) {
        PQputCopyEnd(impl_->conn, e.what());
        while (PGresult *r = PQgetResult(impl_->conn))
            PQclear(r);
        throw;
    }
    if (PQputCopyEnd(impl_->conn, nullptr) != 1)
        impl_->fail(what, nullptr);
    if (std::optional<ArchiveError> failure = copyFailure(impl_->conn, what))
        throw *failure;
    if (PQstatus(impl_->conn) != CONNECTION_OK)
        impl_->fail(what, nullptr);
    return bytes;
}

void Connection::copyOut(std::string_view copy_sql, std::string_view what,
                         const std::function<void(std::string_view line)> &consume)
{
    const std::string statement(copy_sql);
    {
        ResultGuard start{PQexec(impl_->conn, statement.c_str())};
        if (start.result == nullptr || PQresultStatus(start.result) != PGRES_COPY_OUT)
            impl_->fail(what, start.result);
    }
    std::exception_ptr failure;
    for (;;) {
        char *buffer = nullptr;
        const int n = PQgetCopyData(impl_->conn, &buffer, 0);
        if (n == -1)
            break;
        if (n < 0)
            impl_->fail(what, nullptr);
        if (!failure) {
            try {
                consume(std::string_view(buffer, static_cast<std::size_t>(n)));
            } catch (...) {
                failure = std::current_exception(); // drain the rest, then rethrow
            }
        }
        PQfreemem(buffer);
    }
    const std::optional<ArchiveError> server_failure = copyFailure(impl_->conn, what);
    if (failure)
        std::rethrow_exception(failure);
    if (server_failure)
        throw *server_failure;
}

std::string Connection::currentUser()
{
    return exec("SELECT current_user", "reading the role").text(0, 0);
}

ArchiveTransaction::ArchiveTransaction(Connection &connection) : connection_(connection)
{
    connection_.exec("BEGIN", "starting a transaction");
}

ArchiveTransaction::~ArchiveTransaction()
{
    if (open_) {
        try {
            connection_.exec("ROLLBACK", "rolling back");
        } catch (...) {
            // a broken connection has already lost the transaction
        }
    }
}

void ArchiveTransaction::commit()
{
    connection_.exec("COMMIT", "committing");
    open_ = false;
}

} // namespace starbench::archive
