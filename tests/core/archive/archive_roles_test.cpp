#include "archive_test_support.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_push.h"
#include "core/archive/archive_read.h"
#include "core/archive/archive_registry.h"

#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using archive::ArchiveError;
using session_testing::sampleHeader;

// The server's SQLSTATE and message of a refused statement ("" when it was not refused).
struct Refusal {
    std::string sqlstate, message;
};
template <typename Call> Refusal refusalOf(Call call)
{
    try {
        call();
    } catch (const ArchiveError &e) {
        return {e.sqlstate(), e.what()};
    }
    return {};
}

// Login roles of this test's own (roles belong to the whole cluster), one per role.
class ArchiveRolesTest : public ArchiveTest {
protected:
    void SetUp() override
    {
        ArchiveTest::SetUp();
        if (IsSkipped())
            return;
        auto c = connect();
        for (const auto &[login, group] : {std::pair{"bench_a", "starbench_bench"},
                                           {"bench_b", "starbench_bench"},
                                           {"reviewer", "starbench_reviewer"},
                                           {"admin", "starbench_admin"}})
            c->exec("CREATE ROLE " + user(login) + " LOGIN IN ROLE " + group, "creating a login");
    }
    std::string user(const std::string &login) const { return database_ + "_" + login; }
    std::unique_ptr<archive::Connection> as(const std::string &login) const { return connect(user(login)); }
};

TEST_F(ArchiveRolesTest, aBenchInsertsAndReadsOnlyItsOwnSessions)
{
    const std::string a_path = recordSession("a.starbench", sampleHeader(), 3, 4);
    SessionHeader other = sampleHeader();
    other.identity.uut_serial = "SN-0043";
    const std::string b_path = recordSession("b.starbench", other, 3, 4);
    auto a = as("bench_a"), b = as("bench_b");
    const archive::PushResult pushed = archive::pushSession(*a, a_path);
    EXPECT_EQ(archive::listSessions(*a).size(), 1u);
    EXPECT_EQ(archive::listSessions(*a)[0].bench_role, user("bench_a"));
    EXPECT_TRUE(archive::verifyArchived(*a, pushed.session_uuid).verified);

    EXPECT_EQ(archive::listSessions(*b).size(), 0u);
    EXPECT_EQ(b->exec("SELECT count(*) FROM captures", "counting").integer(0, 0), 0);
    // Another bench's session under the same identity: the unique key refuses it.
    const Refusal taken = refusalOf([&] { archive::pushSession(*b, a_path); });
    EXPECT_EQ(taken.sqlstate, "23505") << taken.message;
    EXPECT_NE(taken.message.find("REFUSED"), std::string::npos);
    archive::pushSession(*b, b_path);
    EXPECT_EQ(archive::listSessions(*b).size(), 1u);

    // Rows into another bench's session, or a session in another bench's name.
    const Refusal foreign = refusalOf([&] {
        b->exec("INSERT INTO events (session_id, id, utc, level, text) VALUES (1, 99, 'x', 'info', 'forged')",
                "forging");
    });
    EXPECT_EQ(foreign.sqlstate, "42501") << foreign.message;
    EXPECT_NE(foreign.message.find("row-level security"), std::string::npos) << foreign.message;
    const Refusal impersonated = refusalOf([&] {
        b->exec("INSERT INTO sessions (session_uuid, sha256, schema_version, bench_role) VALUES "
                "(gen_random_uuid(), repeat('0', 64), 3, '" +
                    user("bench_a") + "')",
                "impersonating");
    });
    EXPECT_EQ(impersonated.sqlstate, "42501") << impersonated.message;
}

TEST_F(ArchiveRolesTest, aBenchsOwnSessionIsSealedOnceItsPushHasCommitted)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    auto a = as("bench_a");
    archive::pushSession(*a, path);
    const std::string id = a->exec("SELECT id FROM sessions", "reading").text(0, 0);
    for (const std::string &sql :
         {"INSERT INTO events (session_id, id, utc, level, text) VALUES (" + id +
              ", 99, 'x', 'info', 'added later')",
          "INSERT INTO steps (session_id, step_index, status, attempts, reason) VALUES (" + id +
              ", 7, 'done', 1, '')"}) {
        const Refusal r = refusalOf([&] { a->exec(sql, "adding to a sealed session"); });
        EXPECT_EQ(r.sqlstate, "42501") << sql << ": " << r.message;
        EXPECT_NE(r.message.find("row-level security"), std::string::npos) << r.message;
    }
    // Nor can a bench forge the push's transaction into a session row of its own.
    const Refusal forged = refusalOf([&] {
        a->exec("INSERT INTO sessions (session_uuid, sha256, schema_version, pushed_xid) VALUES "
                "(gen_random_uuid(), "
                "repeat('0', 64), 3, ((pg_current_xact_id()::text::bigint + 5)::text)::xid8)",
                "forging");
    });
    EXPECT_EQ(forged.sqlstate, "42501") << forged.message;
    EXPECT_NE(forged.message.find("row-level security"), std::string::npos) << forged.message;
    // A re-analysis is still appended, and the session still verifies.
    storage_->open(path, SessionOpenMode::ReadOnly)
        ->addAnalysis(AnalysisRecord{0, "te-single", "{}", resultJson({{"lsfe.x", 1.5}}), "0.9.1",
                                     "2025-07-01T00:00:00Z"});
    EXPECT_EQ(archive::pushSession(*a, path).analyses_added, 1);
    EXPECT_TRUE(archive::verifyArchived(*a, archive::sessionUuid(path)).verified);
    EXPECT_EQ(count("SELECT count(*) FROM events WHERE text = 'added later'"), 0);
}

TEST_F(ArchiveRolesTest, noRoleMayChangeOrRemoveArchivedData)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    archive::pushSession(*as("bench_a"), path);
    for (const char *login : {"bench_a", "reviewer", "admin"}) {
        SCOPED_TRACE(login);
        auto c = as(login);
        for (const char *sql :
             {"UPDATE captures SET x_px = 0", "DELETE FROM captures", "DELETE FROM sessions",
              "UPDATE analyses SET result_json = '{}'", "TRUNCATE events"}) {
            const Refusal r = refusalOf([&] { c->exec(sql, "changing raw data"); });
            EXPECT_EQ(r.sqlstate, "42501") << sql << ": " << r.message;
            EXPECT_NE(r.message.find("permission denied"), std::string::npos) << r.message;
        }
    }
    // Not even the archive's owner: the guards refuse what the grants would allow it.
    auto owner = connect();
    for (const char *sql : {"UPDATE captures SET x_px = 0", "DELETE FROM sessions", "TRUNCATE captures",
                            "DELETE FROM sign_offs"}) {
        const Refusal r = refusalOf([&] { owner->exec(sql, "changing raw data"); });
        if (std::string(sql) == "DELETE FROM sign_offs") {
            EXPECT_EQ(r.sqlstate, "") << "no sign-off to delete, so no row reaches the guard";
            continue;
        }
        EXPECT_EQ(r.sqlstate, "SBA01") << sql << ": " << r.message;
        EXPECT_NE(r.message.find("append-only"), std::string::npos) << r.message;
    }
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 6);
}

TEST_F(ArchiveRolesTest, aReviewerReadsEverythingAndOnlyAddsSignOffs)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    const archive::PushResult pushed = archive::pushSession(*as("bench_a"), path);
    auto r = as("reviewer");
    EXPECT_EQ(archive::listSessions(*r).size(), 1u);
    EXPECT_TRUE(archive::verifyArchived(*r, pushed.session_uuid).verified);
    r->exec(
        "INSERT INTO sign_offs (session_id, reviewed_sha256, verdict, note) VALUES (1, $1, 'accepted', 'ok')",
        "signing off", {pushed.sha256});
    EXPECT_EQ(count("SELECT count(*) FROM sign_offs WHERE signed_by = '" + user("reviewer") + "'"), 1);
    const Refusal amend =
        refusalOf([&] { r->exec("UPDATE sign_offs SET verdict = 'rejected'", "amending"); });
    EXPECT_EQ(amend.sqlstate, "42501") << amend.message;
    const Refusal forged = refusalOf([&] {
        r->exec("INSERT INTO sign_offs (session_id, signed_by, reviewed_sha256, verdict) VALUES (1, "
                "'someone', 'x', "
                "'accepted')",
                "signing for another");
    });
    EXPECT_FALSE(forged.sqlstate.empty());
    EXPECT_TRUE(forged.sqlstate == "42501" || forged.sqlstate == "23514") << forged.message;
    const Refusal push = refusalOf([&] {
        SessionHeader h = sampleHeader();
        h.identity.uut_serial = "SN-9";
        archive::pushSession(*r, recordSession("r.starbench", h, 1, 1));
    });
    EXPECT_EQ(push.sqlstate, "42501") << push.message;
    const Refusal registry = refusalOf([&] {
        r->exec("INSERT INTO equipment_registry VALUES ('collimator', 'COL-2', 'CERT-1', '2030-01-01')",
                "registering");
    });
    EXPECT_EQ(registry.sqlstate, "42501") << registry.message;
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 1);
}

TEST_F(ArchiveRolesTest, onlyTheAdminChangesTheRegistries)
{
    const char *insert =
        "INSERT INTO equipment_registry VALUES ('collimator', 'COL-2', 'CERT-1', '2030-01-01')";
    for (const char *login : {"bench_a", "reviewer"}) {
        const Refusal r = refusalOf([&] { as(login)->exec(insert, "registering"); });
        EXPECT_EQ(r.sqlstate, "42501") << login << ": " << r.message;
        const Refusal u = refusalOf([&] {
            as(login)->exec("INSERT INTO units (model, serial) VALUES ('ST-16', 'SN-1')", "registering");
        });
        EXPECT_EQ(u.sqlstate, "42501") << login << ": " << u.message;
    }
    auto admin = as("admin");
    admin->exec(insert, "registering");
    admin->exec("UPDATE equipment_registry SET calibration_due = '2031-01-01', certificate = 'CERT-2'",
                "recalibrating");
    admin->exec("INSERT INTO units (model, serial) VALUES ('ST-16', 'SN-0042')", "registering a unit");
    admin->exec("INSERT INTO unit_firmware (unit_id, firmware, installed_on) SELECT id, '3.1.4', "
                "'2025-05-01' FROM units",
                "recording firmware");
    EXPECT_EQ(count("SELECT count(*) FROM equipment_registry WHERE certificate = 'CERT-2'"), 1);
    EXPECT_EQ(count("SELECT count(*) FROM unit_firmware"), 1);
    // The admin does not push sessions.
    const Refusal push =
        refusalOf([&] { archive::pushSession(*admin, recordSession("x.starbench", sampleHeader(), 1, 1)); });
    EXPECT_EQ(push.sqlstate, "42501") << push.message;
}

TEST_F(ArchiveRolesTest, aSignOffRecordsWhatWasVerifiedAndOnlyAReviewerMayGiveIt)
{
    const std::string path = recordSession("a.starbench", sampleHeader(), 2, 3);
    const archive::PushResult pushed = archive::pushSession(*as("bench_a"), path);
    EXPECT_EQ(archive::signOff(*as("reviewer"), pushed.session_uuid, "accepted", "within limits"), pushed.sha256);
    EXPECT_EQ(count("SELECT count(*) FROM sign_offs WHERE verdict = 'accepted' AND reviewed_sha256 = '" +
                    pushed.sha256 + "' AND signed_by = '" + user("reviewer") + "'"),
              1);
    const Refusal bench = refusalOf([&] { archive::signOff(*as("bench_a"), pushed.session_uuid, "accepted", ""); });
    EXPECT_EQ(bench.sqlstate, "42501") << bench.message;
    const Refusal verdict = refusalOf([&] { archive::signOff(*as("reviewer"), pushed.session_uuid, "maybe", ""); });
    EXPECT_EQ(verdict.sqlstate, "23514") << verdict.message;  // check_violation
    // A session changed behind the archive's back is not signed off.
    auto owner = connect();
    owner->exec("ALTER TABLE steps DISABLE TRIGGER steps_append_only", "disabling the guard");
    owner->exec("UPDATE steps SET attempts = 2 WHERE step_index = 0", "tampering");
    try {
        archive::signOff(*as("reviewer"), pushed.session_uuid, "accepted", "");
        ADD_FAILURE() << "signed off a session that does not verify";
    } catch (const archive::ArchiveError &e) {
        EXPECT_NE(std::string(e.what()).find("does not verify"), std::string::npos) << e.what();
    }
    EXPECT_EQ(count("SELECT count(*) FROM sign_offs"), 1);
}

TEST_F(ArchiveRolesTest, theAdminKeepsTheRegistriesThroughTheirFunctions)
{
    auto admin = as("admin");
    archive::registerEquipment(*admin, {"collimator", "COL-2", "CERT-1", "2026-01-31"});
    archive::registerEquipment(*admin, {"collimator", "COL-2", "CERT-2", "2027-01-31"});  // recalibrated
    const auto found = archive::findEquipment(*as("bench_a"), "collimator", "COL-2");
    ASSERT_TRUE(found);
    EXPECT_EQ(found->certificate, "CERT-2");
    EXPECT_EQ(found->calibration_due, "2027-01-31");
    EXPECT_FALSE(archive::findEquipment(*admin, "collimator", "COL-9"));
    archive::registerUnit(*admin, "ST-16", "SN-0042", "3.1.4", "2025-05-01");
    archive::registerUnit(*admin, "ST-16", "SN-0042", "3.2.0");
    EXPECT_EQ(count("SELECT count(*) FROM units"), 1);
    EXPECT_EQ(count("SELECT count(*) FROM unit_firmware"), 2);
    const Refusal bench =
        refusalOf([&] { archive::registerEquipment(*as("bench_a"), {"collimator", "COL-2", "FORGED", "2099-01-01"}); });
    EXPECT_EQ(bench.sqlstate, "42501") << bench.message;
    const Refusal reviewer = refusalOf([&] { archive::registerUnit(*as("reviewer"), "ST-16", "SN-0043"); });
    EXPECT_EQ(reviewer.sqlstate, "42501") << reviewer.message;
    EXPECT_EQ(archive::findEquipment(*admin, "collimator", "COL-2")->certificate, "CERT-2");
}

} // namespace
} // namespace starbench::archive_testing
