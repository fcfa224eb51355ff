// Sessions recorded in earlier session schemas (1: no commit chain, 2: no table readback
// with the captures) are archived and pulled back in the schema they were recorded in: the
// copy is that layout, guards included, and verifies with the file's own digest.
#include "archive_test_support.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_push.h"
#include "core/session/session_schema.h"

#include <cmath>
#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using session_testing::runSql;
using session_testing::sampleHeader;
using session_testing::sampleStep;

constexpr const char *kDropReadback = "ALTER TABLE captures DROP COLUMN readback_rotation_deg; "
                                      "ALTER TABLE captures DROP COLUMN readback_tilt_deg; "
                                      "ALTER TABLE attitudes DROP COLUMN readback_rotation_deg; "
                                      "ALTER TABLE attitudes DROP COLUMN readback_tilt_deg;";

std::string stampVersion(int version)
{
    const std::string v = std::to_string(version);
    return "DROP TRIGGER meta_fixed_update; UPDATE meta SET value = '" + v +
           "' WHERE key = 'schema_version'; CREATE TRIGGER meta_fixed_update BEFORE UPDATE ON meta BEGIN "
           "SELECT RAISE(ABORT, 'meta is fixed once written'); END; PRAGMA user_version = " +
           v + ";";
}

class ArchivePull : public ArchiveTest {
protected:
    // A closed session of schema `version` as a StarBench of that version recorded it: the
    // file is laid out in that schema before its steps are committed.
    std::string recordInVersion(int version, int steps)
    {
        const std::string path = pathOf("v" + std::to_string(version) + ".starbench");
        SessionHeader header = sampleHeader();
        header.identity.uut_serial = "SN-V" + std::to_string(version);
        storage_->create(path, header);
        std::string sql = kDropReadback;
        if (version == 1)
            sql += "DROP TRIGGER chain_closed_insert; DROP TRIGGER chain_append_only_update; "
                   "DROP TRIGGER chain_append_only_delete; DROP TABLE chain;";
        EXPECT_EQ(runSql(path, sql + stampVersion(version)), "");
        if (version == 1)
            std::filesystem::remove(path + "-head"); // version 1 kept no commit record
        auto session = storage_->open(path, SessionOpenMode::Resume);
        EXPECT_EQ(session->schemaVersion(), version);
        for (int s = 0; s < steps; ++s) {
            session->commitStep(sampleStep(s, 12, 3));
            session->appendEvents({{1.0 * s, "2025-06-01T08:00:05Z", EventLevel::Info, "between steps"}});
        }
        session->close();
        session->addAnalysis(AnalysisRecord{0, header.procedure, R"({"o":"1"})",
                                            resultJson({{"lsfe.x", 1.5}}), "0.8.0", "2025-06-02T00:00:00Z"});
        return path;
    }
};

TEST_F(ArchivePull, sessionsOfEarlierSchemaVersionsArePulledInTheirOwnSchemaAndVerify)
{
    auto c = connect();
    for (const int version : {1, 2}) {
        SCOPED_TRACE("schema version " + std::to_string(version));
        const std::string path = recordInVersion(version, 4);
        const SessionIntegrity file = storage_->open(path, SessionOpenMode::Verify)->integrity();
        ASSERT_TRUE(file.verified) << file.problem;
        const archive::PushResult pushed = archive::pushSession(*c, path);
        ASSERT_EQ(pushed.sha256, file.stored_sha256);
        EXPECT_EQ(c->exec("SELECT schema_version FROM sessions WHERE session_uuid = $1", "reading",
                          {pushed.session_uuid})
                      .integer(0, 0),
                  version);

        const std::string back = pathOf("back-v" + std::to_string(version) + ".starbench");
        archive::pullSession(*c, pushed.session_uuid, back);
        auto original = storage_->open(path, SessionOpenMode::ReadOnly);
        auto pulled = storage_->open(back, SessionOpenMode::Verify);
        EXPECT_EQ(pulled->schemaVersion(), version);
        const SessionIntegrity integrity = pulled->integrity();
        EXPECT_TRUE(integrity.verified) << integrity.problem;
        EXPECT_TRUE(integrity.digest_recomputed);
        EXPECT_EQ(integrity.computed_sha256, file.stored_sha256);
        EXPECT_EQ(integrity.chain_present, version >= 2);
        EXPECT_TRUE(integrity.chain_problem.empty()) << integrity.chain_problem;
        EXPECT_TRUE(integrity.missing_guards.empty());
        EXPECT_EQ(integrity.guards_expected, session_schema::guardCount(version));
        // The layout of that version: no readback columns, and in version 1 no chain table.
        EXPECT_EQ(runSql(back, "SELECT readback_tilt_deg FROM captures LIMIT 1").find("no such column") !=
                      std::string::npos,
                  true);
        EXPECT_EQ(runSql(back, "SELECT count(*) FROM chain").find("no such table") != std::string::npos,
                  version == 1);
        const auto a = original->allCaptures(), b = pulled->allCaptures();
        ASSERT_EQ(a.size(), 4u * 12u);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i)
            session_testing::expectSameCapture(a[i], b[i]);
        EXPECT_TRUE(std::isnan(b[5].readback_rotation_deg));
        ASSERT_EQ(pulled->analyses().size(), 1u);
        EXPECT_EQ(pulled->analyses()[0].result_json, original->analyses()[0].result_json);
    }
}

TEST_F(ArchivePull, aSessionOfASchemaThisBuildCannotWriteIsRefusedNamingTheVersion)
{
    auto c = connect();
    c->exec("INSERT INTO sessions (session_uuid, sha256, schema_version) VALUES "
            "('00000000-0000-8000-8000-000000000009', repeat('a', 64), 9)",
            "adding a session of a later schema");
    const std::string out = pathOf("later.starbench");
    std::string error;
    try {
        archive::pullSession(*c, "00000000-0000-8000-8000-000000000009", out);
    } catch (const std::exception &e) {
        error = e.what();
    }
    EXPECT_NE(error.find("session schema version 9"), std::string::npos) << error;
    EXPECT_NE(error.find("versions 1 to " + std::to_string(session_schema::kSchemaVersion)), std::string::npos)
        << error;
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(out + ".pull-partial"));
}

} // namespace
} // namespace starbench::archive_testing
