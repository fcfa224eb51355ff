#include "archive_test_support.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_push.h"

#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using archive::ArchiveError;
using archive::PushOutcome;
using session_testing::sampleHeader;

template <typename Call> std::string errorOf(Call call)
{
    try {
        call();
    } catch (const std::exception &e) {
        return e.what();
    }
    return "";
}

TEST_F(ArchiveTest, migrationsRunForwardOnceAndAreRecorded)
{
    auto c = connect();
    EXPECT_EQ(archive::archiveSchemaVersion(*c), archive::latestSchemaVersion());
    EXPECT_EQ(archive::migrate(*c), 0); // SetUp ran them; a second run finds nothing to do
    EXPECT_EQ(count("SELECT count(*) FROM schema_migrations"), archive::latestSchemaVersion());
    EXPECT_EQ(count("SELECT count(*) FROM schema_migrations WHERE version = 1 AND applied_by = 'postgres'"),
              1);
    // A database not yet migrated is refused by a push, saying what to do.
    archive::Connection admin(archive::ArchiveTarget{cluster().conninfo()});
    admin.exec("CREATE DATABASE " + database_ + "_empty", "creating");
    archive::Connection empty(archive::ArchiveTarget{cluster().conninfo(database_ + "_empty")});
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    EXPECT_NE(errorOf([&] { archive::pushSession(empty, path); }).find("starbench archive migrate"),
              std::string::npos);
}

TEST_F(ArchiveTest, anArchiveOfAnOlderVersionIsMigratedForwardKeepingItsSessions)
{
    archive::Connection admin(archive::ArchiveTarget{cluster().conninfo()});
    admin.exec("CREATE DATABASE " + database_ + "_v1", "creating");
    archive::Connection c(archive::ArchiveTarget{cluster().conninfo(database_ + "_v1")});
    EXPECT_EQ(archive::migrate(c, 1), 1);
    EXPECT_EQ(archive::archiveSchemaVersion(c), 1);
    // This build pushes only to an archive of its own version, and says what to do.
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    const std::string refused = errorOf([&] { archive::pushSession(c, path); });
    EXPECT_NE(refused.find("at version 1, this StarBench needs 2"), std::string::npos) << refused;
    // A session archived at version 1 (as a version-1 build wrote it).
    c.exec("INSERT INTO sessions (session_uuid, sha256, schema_version) VALUES (gen_random_uuid(), "
           "repeat('a', 64), 3)",
           "archiving at version 1");
    EXPECT_EQ(archive::migrate(c), 1);
    EXPECT_EQ(archive::archiveSchemaVersion(c), 2);
    EXPECT_EQ(c.exec("SELECT count(*) FROM sessions WHERE pushed_xid IS NULL", "counting").integer(0, 0), 1);
    EXPECT_EQ(
        c.exec("SELECT string_agg(version::text, ',' ORDER BY version) FROM schema_migrations", "reading")
            .text(0, 0),
        "1,2");
    EXPECT_EQ(archive::pushSession(c, path).outcome, PushOutcome::Archived);
}

TEST_F(ArchiveTest, aLabsOwnerRoleWithoutSuperuserRunsTheMigrations)
{
    // As docs/ARCHIVE.md sets a lab up: an owner with CREATEROLE, owning the database, on a
    // fresh server of its own (so the owner creates the three roles too).
    PgCluster fresh;
    const std::string owner = "starbench_owner";
    archive::Connection admin(archive::ArchiveTarget{fresh.conninfo()});
    admin.exec("CREATE ROLE " + owner + " LOGIN CREATEROLE", "creating the owner");
    admin.exec("CREATE DATABASE lab OWNER " + owner, "creating the lab's database");
    archive::Connection c(archive::ArchiveTarget{fresh.conninfo("lab", owner)});
    EXPECT_EQ(c.exec("SELECT count(*) FROM pg_roles WHERE rolname LIKE 'starbench\\_%' AND rolname <> $1",
                     "roles", {owner})
                  .integer(0, 0),
              0);
    EXPECT_EQ(archive::migrate(c), archive::latestSchemaVersion());
    EXPECT_EQ(
        c.exec("SELECT count(*) FROM pg_roles WHERE rolname IN ('starbench_bench', 'starbench_reviewer', "
               "'starbench_admin')",
               "roles")
            .integer(0, 0),
        3);
    EXPECT_EQ(c.exec("SELECT applied_by FROM schema_migrations", "reading").text(0, 0), owner);
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    EXPECT_EQ(archive::pushSession(c, path).outcome, PushOutcome::Archived);
}

TEST_F(ArchiveTest, roundTripFileArchiveFileKeepsTheDigest)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 5, 7);
    const std::string file_sha = storage_->open(path, SessionOpenMode::Verify)->integrity().stored_sha256;
    auto c = connect();
    const archive::PushResult pushed = archive::pushSession(*c, path);
    EXPECT_EQ(pushed.outcome, PushOutcome::Archived);
    EXPECT_EQ(pushed.sha256, file_sha);
    EXPECT_EQ(pushed.session_uuid, archive::sessionUuid(path));
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 35);
    EXPECT_EQ(count("SELECT count(*) FROM attitudes"), 10);
    EXPECT_EQ(count("SELECT count(*) FROM events"), 6);
    EXPECT_EQ(count("SELECT count(*) FROM environment"), 6);
    EXPECT_EQ(count("SELECT count(*) FROM chain"), count("SELECT count(*) FROM chain WHERE session_id = 1"));

    const archive::ArchiveVerification v = archive::verifyArchived(*c, pushed.session_uuid);
    EXPECT_TRUE(v.verified) << v.problem;
    EXPECT_EQ(v.computed_sha256, file_sha);

    const std::string back = pathOf("back.starbench");
    archive::pullSession(*c, pushed.session_uuid, back);
    auto original = storage_->open(path, SessionOpenMode::ReadOnly);
    auto pulled = storage_->open(back, SessionOpenMode::Verify);
    const SessionIntegrity integrity = pulled->integrity();
    EXPECT_TRUE(integrity.verified) << integrity.problem;
    EXPECT_TRUE(integrity.digest_recomputed);
    EXPECT_EQ(integrity.computed_sha256, file_sha);
    EXPECT_TRUE(integrity.chain_present);
    EXPECT_TRUE(integrity.chain_problem.empty()) << integrity.chain_problem;
    const auto a = original->allCaptures(), b = pulled->allCaptures();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        session_testing::expectSameCapture(a[i], b[i]);
    EXPECT_EQ(pulled->planJson(), original->planJson());
    ASSERT_EQ(pulled->analyses().size(), 1u);
    EXPECT_EQ(pulled->analyses()[0].result_json, original->analyses()[0].result_json);
    EXPECT_EQ(pulled->events().back().text, "between steps\ttab\nline");
    // A pulled file is never written over.
    EXPECT_NE(errorOf([&] { archive::pullSession(*c, pushed.session_uuid, back); }).find("exists"),
              std::string::npos);
}

TEST_F(ArchiveTest, aSecondPushOfTheSameFileIsANoOp)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 3, 4);
    auto c = connect();
    EXPECT_EQ(archive::pushSession(*c, path).outcome, PushOutcome::Archived);
    const std::int64_t rows = count("SELECT count(*) FROM captures");
    const archive::PushResult again = archive::pushSession(*c, path);
    EXPECT_EQ(again.outcome, PushOutcome::AlreadyArchived);
    EXPECT_EQ(again.rows, 0u);
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 1);
    EXPECT_EQ(count("SELECT count(*) FROM captures"), rows);
}

TEST_F(ArchiveTest, aDifferentFileUnderTheSameUuidIsRefusedLoudly)
{
    // The same header (and so the same identity), different raw data.
    const std::string first = recordSession("a.starbench", sampleHeader(), 3, 4);
    const std::string second = recordSession("b.starbench", sampleHeader(), 3, 5);
    ASSERT_EQ(archive::sessionUuid(first), archive::sessionUuid(second));
    auto c = connect();
    const archive::PushResult pushed = archive::pushSession(*c, first);
    const std::string error = errorOf([&] { archive::pushSession(*c, second); });
    EXPECT_NE(error.find("REFUSED"), std::string::npos) << error;
    EXPECT_NE(error.find(pushed.sha256), std::string::npos) << error;
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 1);
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 12);
    EXPECT_TRUE(archive::verifyArchived(*c, pushed.session_uuid).verified);
}

TEST_F(ArchiveTest, laterAnalysesAreAppendedAndTheirFiguresExtracted)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3, 1.25);
    auto c = connect();
    archive::pushSession(*c, path);
    EXPECT_EQ(count("SELECT count(*) FROM figures WHERE quantity = 'lsfe.x' AND value_arcsec = 1.25"), 1);
    storage_->open(path, SessionOpenMode::ReadOnly)
        ->addAnalysis(AnalysisRecord{0, "te-single", "{}", resultJson({{"lsfe.x", 1.5}}), "0.9.1",
                                     "2025-07-01T00:00:00Z"});
    const archive::PushResult again = archive::pushSession(*c, path);
    EXPECT_EQ(again.outcome, PushOutcome::AnalysesAppended);
    EXPECT_EQ(again.analyses_added, 1);
    EXPECT_EQ(count("SELECT count(*) FROM analyses"), 2);
    EXPECT_EQ(count("SELECT count(*) FROM figures WHERE quantity = 'lsfe.x' AND analysis_id = 2 AND "
                    "value_arcsec = 1.5"),
              1);
    EXPECT_EQ(archive::pushSession(*c, path).outcome, PushOutcome::AlreadyArchived);
    // Analyses are not raw data: the archived session still verifies.
    EXPECT_TRUE(archive::verifyArchived(*c, again.session_uuid).verified);
}

TEST_F(ArchiveTest, anOpenSessionIsNotArchived)
{
    const std::string path = pathOf("open.starbench");
    auto session = storage_->create(path, sampleHeader());
    session->commitStep(session_testing::sampleStep(0, 3));
    session.reset();
    auto c = connect();
    EXPECT_NE(errorOf([&] { archive::pushSession(*c, path); }).find("still open"), std::string::npos);
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 0);
}

TEST_F(ArchiveTest, anArchivedRowChangedBehindTheArchivesBackFailsVerification)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    auto c = connect();
    const archive::PushResult pushed = archive::pushSession(*c, path);
    c->exec("ALTER TABLE captures DISABLE TRIGGER captures_append_only", "disabling the guard");
    c->exec("UPDATE captures SET x_px = x_px + 1e-9 WHERE step_index = 1 AND capture_index = 0", "tampering");
    const archive::ArchiveVerification v = archive::verifyArchived(*c, pushed.session_uuid);
    EXPECT_FALSE(v.verified);
    EXPECT_NE(v.problem.find("digest"), std::string::npos) << v.problem;
}

} // namespace
} // namespace starbench::archive_testing
