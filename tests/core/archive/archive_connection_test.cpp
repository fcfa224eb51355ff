#include "archive_test_support.h"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using archive::readTarget;
using archive::writeTarget;

// The environment variables of one test, put back as they were.
class ScopedEnv {
public:
    ScopedEnv(const char *name, const char *value) : name_(name)
    {
        if (const char *old = std::getenv(name))
            old_ = old;
        value ? setenv(name, value, 1) : unsetenv(name);
    }
    ~ScopedEnv() { old_.empty() ? unsetenv(name_) : setenv(name_, old_.c_str(), 1); }

private:
    const char *name_;
    std::string old_;
};

TEST(ArchiveTargets, aServiceNameAConnectionStringOrTheEnvironment)
{
    ScopedEnv write("STARBENCH_ARCHIVE_SERVICE", nullptr), read("STARBENCH_ARCHIVE_READ_SERVICE", nullptr);
    EXPECT_EQ(writeTarget().conninfo, ""); // libpq's own PG* environment
    EXPECT_EQ(writeTarget("lab").conninfo, "service=lab");
    EXPECT_EQ(writeTarget("host=db.lab dbname=archive").conninfo, "host=db.lab dbname=archive");
    EXPECT_EQ(readTarget().conninfo, "");
    EXPECT_EQ(readTarget("", "lab").conninfo, "service=lab"); // no read service: the write one
    EXPECT_EQ(readTarget("replica", "lab").conninfo, "service=replica");
    ScopedEnv w("STARBENCH_ARCHIVE_SERVICE", "lab-primary");
    EXPECT_EQ(writeTarget().conninfo, "service=lab-primary");
    EXPECT_EQ(readTarget().conninfo, "service=lab-primary");
    ScopedEnv r("STARBENCH_ARCHIVE_READ_SERVICE", "lab-replica");
    EXPECT_EQ(readTarget().conninfo, "service=lab-replica");
    EXPECT_EQ(writeTarget().conninfo, "service=lab-primary");
    EXPECT_EQ(readTarget("other").conninfo, "service=other"); // the option before the environment
}

TEST_F(ArchiveTest, aServiceFileNamesTheServerAndNoPasswordIsGiven)
{
    const std::string file = pathOf("pg_service.conf");
    std::ofstream(file) << "[lab]\nhost=" << cluster().dir() << "\nport=5432\ndbname=" << database_
                        << "\nuser=postgres\n";
    ScopedEnv service_file("PGSERVICEFILE", file.c_str());
    archive::Connection c(writeTarget("lab"));
    EXPECT_EQ(c.exec("SELECT current_database()", "asking").text(0, 0), database_);
    ScopedEnv env_service("STARBENCH_ARCHIVE_SERVICE", "lab");
    archive::Connection from_env(writeTarget());
    EXPECT_EQ(archive::archiveSchemaVersion(from_env), archive::latestSchemaVersion());
}

} // namespace
} // namespace starbench::archive_testing
