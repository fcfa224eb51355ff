#include "core/archive/archive_connection.h"
#include "core/archive/archive_schema.h"
#include "support/pg_cluster.h"

#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using testing_support::PgCluster;

// TLS with sslmode=verify-full: the server's certificate must chain to the CA the client
// trusts and name the host it dialled; a connection string (or service file) says so, and
// StarBench passes it to libpq as it is.
TEST(ArchiveTls, verifyFullConnectsToTheRightServerAndRefusesAWrongName)
{
    const std::string why = PgCluster::unavailable();
    if (!why.empty())
        GTEST_SKIP() << why;
    PgCluster cluster(/*tcp=*/true, /*durable=*/false, /*tls=*/true);
    const std::string port = std::to_string(cluster.port());
    archive::Connection c(archive::ArchiveTarget{
        "host=localhost port=" + port +
        " dbname=postgres user=postgres sslmode=verify-full sslrootcert=" + cluster.caFile()});
    EXPECT_EQ(c.exec("SELECT ssl::text FROM pg_stat_ssl WHERE pid = pg_backend_pid()", "asking").text(0, 0),
              "true");
    EXPECT_EQ(archive::migrate(c), archive::latestSchemaVersion());
    // The same server under a name its certificate does not carry: refused by the client.
    try {
        archive::Connection wrong(archive::ArchiveTarget{
            "host=127.0.0.1 port=" + port +
            " dbname=postgres user=postgres sslmode=verify-full sslrootcert=" + cluster.caFile()});
        ADD_FAILURE() << "connected although the certificate names localhost, not 127.0.0.1";
    } catch (const archive::ArchiveError &e) {
        EXPECT_NE(std::string(e.what()).find("does not match host name"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace starbench::archive_testing
