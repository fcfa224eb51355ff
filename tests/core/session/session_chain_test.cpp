// The commit chain (schema version 2): an edit of any committed step is found at open and
// refused at resume, naming the step; the closure and the guards are checked at every
// open; commits a damaged log lost are reported; version-1 files read as before.
#include "session_test_support.h"

#include <algorithm>
#include <filesystem>
#include <gtest/gtest.h>

#include <cmath>
#include <span>
#include <sqlite3.h>

namespace starbench {
namespace {

using session_testing::expectSessionError;
using session_testing::readBytes;
using session_testing::runSql;
using session_testing::sampleHeader;
using session_testing::sampleStep;
using session_testing::writeBytes;

// Changes one centroid of `step` the way a careful tool would: the guard is dropped for
// the edit and put back as it was, so only the data differs.
void editCentroid(const std::string &path, int step)
{
    ASSERT_EQ(session_testing::withoutGuard(path, "captures_append_only_update",
                                            "UPDATE captures SET x_px = x_px + 0.5 WHERE step_index = " +
                                                std::to_string(step) + " AND capture_index = 1"),
              "");
}

class SessionChain : public session_testing::SessionTest {
protected:
    // A session of `steps` steps with an event between them, left open (as a killed run leaves it).
    void recordOpen(const std::string &path, int steps)
    {
        auto session = storage_->create(path, sampleHeader());
        for (int step = 0; step < steps; ++step) {
            session->commitStep(sampleStep(step, 10, 2));
            session->appendEvents({{1.0 * step, "2025-06-01T08:00:05Z", EventLevel::Info, "between steps"}});
        }
    }
    void recordClosed(const std::string &path, int steps)
    {
        recordOpen(path, steps);
        storage_->open(path, SessionOpenMode::Resume)->close();
    }
};

TEST_F(SessionChain, anEditedOpenSessionIsRefusedAtResumeNamingTheFirstStepThatDiffers)
{
    const std::string path = pathOf("edited.starbench");
    recordOpen(path, 5);
    {
        auto intact = storage_->open(path, SessionOpenMode::ReadOnly);
        EXPECT_TRUE(intact->integrity().problem.empty()) << intact->integrity().problem;
        EXPECT_EQ(intact->integrity().chain_links, 1 + 2 * 5);
        EXPECT_EQ(intact->integrity().chain_steps, 5);
        EXPECT_TRUE(intact->integrity().commit_record_checked);
    }
    editCentroid(path, 2);
    editCentroid(path, 4);
    const std::string before = readBytes(path);
    expectSessionError([&] { storage_->open(path, SessionOpenMode::Resume); },
                       {"cannot resume", "step 2 differs from what was committed"});
    EXPECT_EQ(readBytes(path), before) << "a refused resume changed the file";
    auto review = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_EQ(review->integrity().chain_problem, "step 2 differs from what was committed (chain link 5)");
    EXPECT_TRUE(review->integrity().missing_guards.empty());
}

TEST_F(SessionChain, aDeletedClosureWithAnEditedCentroidIsNeitherVerifiedNorResumed)
{
    const std::string path = pathOf("unsealed.starbench");
    recordClosed(path, 4);
    ASSERT_EQ(runSql(path, "DROP TRIGGER closure_fixed_delete; DELETE FROM closure;"), "");
    editCentroid(path, 3);
    expectSessionError([&] { storage_->open(path, SessionOpenMode::Resume); },
                       {"cannot resume", "step 3 differs from what was committed", "closure_fixed_delete"});
    auto review = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_FALSE(review->integrity().verified);
}

TEST_F(SessionChain, aClosureRemovedFromIntactDataIsReportedAndTheSessionIsNotResealed)
{
    const std::string path = pathOf("reopened.starbench");
    recordClosed(path, 3);
    ASSERT_EQ(runSql(path, "DROP TRIGGER closure_fixed_delete; DELETE FROM closure; CREATE TRIGGER "
                        "closure_fixed_delete BEFORE DELETE ON closure BEGIN SELECT RAISE(ABORT, "
                        "'closure is fixed once written'); END;"),
              "");
    expectSessionError([&] { storage_->open(path, SessionOpenMode::Resume); },
                       {"the closure row was removed outside StarBench (chain link 7 closed the session)"});
    auto review = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_FALSE(review->integrity().closed);
    EXPECT_FALSE(review->integrity().problem.empty());
}

TEST_F(SessionChain, everyDroppedGuardIsReportedByNameAndTheSessionIsNotVerified)
{
    const std::string path = pathOf("unguarded.starbench");
    recordClosed(path, 2);
    std::vector<std::string> names;
    {
        sqlite3 *db = nullptr;
        sqlite3_open(path.c_str(), &db);
        sqlite3_stmt *rows = nullptr;
        sqlite3_prepare_v2(db, "SELECT name FROM sqlite_schema WHERE type = 'trigger'", -1, &rows, nullptr);
        while (sqlite3_step(rows) == SQLITE_ROW)
            names.emplace_back(reinterpret_cast<const char *>(sqlite3_column_text(rows, 0)));
        sqlite3_finalize(rows);
        sqlite3_close(db);
    }
    ASSERT_EQ(names.size(), 8u * 3u + 4u); // 7 raw tables and the chain, meta and closure
    std::string drop;
    for (const std::string &name : names)
        drop += "DROP TRIGGER " + name + ";";
    ASSERT_EQ(runSql(path, drop), "");
    auto review = storage_->open(path, SessionOpenMode::ReadOnly);
    const SessionIntegrity integrity = review->integrity();
    EXPECT_TRUE(integrity.closed);
    EXPECT_FALSE(integrity.verified) << "verified with every guard dropped";
    EXPECT_EQ(integrity.guards_expected, names.size());
    EXPECT_EQ(integrity.missing_guards.size(), names.size());
    for (const std::string &name : names)
        EXPECT_NE(integrity.problem.find(name), std::string::npos)
            << name << " not named in " << integrity.problem;
}

// Damages one frame of the log: SQLite replays the log up to that frame and silently
// drops every commit after it.
void damageLogFrame(const std::string &wal, std::size_t frame)
{
    constexpr std::size_t kHeader = 32, kFrameHeader = 24, kPage = 4096;
    std::string bytes = readBytes(wal);
    const std::size_t at = kHeader + frame * (kFrameHeader + kPage) + kFrameHeader + 100;
    ASSERT_LT(at, bytes.size());
    bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
    writeBytes(wal, bytes);
}

TEST_F(SessionChain, commitsADamagedLogDroppedAreReportedAndNotResumed)
{
    const std::string path = pathOf("live.starbench");
    auto session = storage_->create(path, sampleHeader());
    for (int step = 0; step < 70; ++step)
        session->commitStep(sampleStep(step, 10, 2));
    // A copy of the open session as a crash leaves it: the file, its log, its commit record.
    const std::string copy = pathOf("crashed.starbench");
    for (const char *suffix : {"", "-wal", "-head"})
        std::filesystem::copy_file(path + suffix, copy + suffix);
    const std::size_t frames = (std::filesystem::file_size(copy + "-wal") - 32) / (24 + 4096);
    ASSERT_GT(frames, 20u) << "the log was folded into the file; the test needs the steps in the log";
    damageLogFrame(copy + "-wal", frames * 4 / 7);

    auto review = storage_->open(copy, SessionOpenMode::ReadOnly);
    const SessionIntegrity integrity = review->integrity();
    const std::size_t kept = review->committedStepIndices().size();
    ASSERT_LT(kept, 70u) << "the damaged frame did not drop any commit";
    EXPECT_NE(integrity.problem.find("commits are missing"), std::string::npos) << integrity.problem;
    EXPECT_NE(integrity.problem.find("with 70 steps"), std::string::npos) << integrity.problem;
    EXPECT_NE(integrity.problem.find(std::to_string(70 - kept) + " committed steps lost"), std::string::npos)
        << integrity.problem;
    expectSessionError([&] { storage_->open(copy, SessionOpenMode::Resume); }, {"commits are missing"});
}

// The layout of schema 2 (no readback with the captures): what the file's data allows
// only before any capture or chain link covers the columns, so an empty or unchained file.
void dropCaptureReadback(const std::string &path)
{
    ASSERT_EQ(runSql(path, "ALTER TABLE captures DROP COLUMN readback_rotation_deg; "
                           "ALTER TABLE captures DROP COLUMN readback_tilt_deg;"),
              "");
}

void stampVersion(const std::string &path, int version)
{
    const std::string v = std::to_string(version);
    ASSERT_EQ(runSql(path, "DROP TRIGGER meta_fixed_update; UPDATE meta SET value = '" + v
                               + "' WHERE key = 'schema_version'; CREATE TRIGGER meta_fixed_update BEFORE UPDATE ON "
                                 "meta BEGIN SELECT RAISE(ABORT, 'meta is fixed once written'); END; PRAGMA "
                                 "user_version = "
                               + v + ";"),
              "");
}

// A version-1 file: the layout of schema 1 (no chain), as StarBench 1 wrote it.
void downgradeToVersion1(const std::string &path)
{
    dropCaptureReadback(path);
    ASSERT_EQ(runSql(path, "DROP TRIGGER chain_closed_insert; DROP TRIGGER chain_append_only_update; "
                        "DROP TRIGGER chain_append_only_delete; DROP TABLE chain; "
                        "DROP TRIGGER meta_fixed_update; UPDATE meta SET value = '1' WHERE key = "
                        "'schema_version'; CREATE TRIGGER meta_fixed_update BEFORE UPDATE ON meta BEGIN "
                        "SELECT RAISE(ABORT, 'meta is fixed once written'); END; PRAGMA user_version = 1;"),
              "");
    std::filesystem::remove(path + "-head");
}

TEST_F(SessionChain, aVersion1SessionOpensVerifiesAndResumesAsBefore)
{
    // Recorded and closed in the layout of version 1, which the digest covers.
    const std::string closed = pathOf("v1-closed.starbench");
    recordOpen(closed, 3);
    downgradeToVersion1(closed);
    storage_->open(closed, SessionOpenMode::Resume)->close();
    {
        auto review = storage_->open(closed, SessionOpenMode::ReadOnly);
        EXPECT_EQ(review->schemaVersion(), 1);
        EXPECT_TRUE(review->integrity().verified) << review->integrity().problem;
        EXPECT_FALSE(review->integrity().chain_present);
        EXPECT_EQ(review->integrity().guards_expected, 7u * 3u + 4u);
    }
    editCentroid(closed, 1);
    EXPECT_NE(storage_->open(closed, SessionOpenMode::ReadOnly)->integrity().problem.find("digest mismatch"),
              std::string::npos);

    const std::string open = pathOf("v1-open.starbench");
    recordOpen(open, 2);
    downgradeToVersion1(open);
    auto resumed = storage_->open(open, SessionOpenMode::Resume);
    resumed->commitStep(sampleStep(2, 10, 2));
    resumed->close();
    auto review = storage_->open(open, SessionOpenMode::ReadOnly);
    EXPECT_EQ(review->schemaVersion(), 1);
    EXPECT_TRUE(review->integrity().verified) << review->integrity().problem;
    EXPECT_EQ(review->committedStepIndices().size(), 3u);
}

// A version-2 file (the chain, no readback with the captures) is recorded, closed,
// verified and read as before: its captures have no readback, which reads as NaN.
TEST_F(SessionChain, aVersion2SessionRecordsVerifiesAndReadsWithoutReadback)
{
    const std::string path = pathOf("v2.starbench");
    storage_->create(path, sampleHeader());
    dropCaptureReadback(path);
    stampVersion(path, 2);
    {
        auto resumed = storage_->open(path, SessionOpenMode::Resume);
        EXPECT_EQ(resumed->schemaVersion(), 2);
        resumed->commitStep(sampleStep(0, 10, 2));
        resumed->commitStep(sampleStep(1, 10, 2));
        resumed->close();
    }
    auto review = storage_->open(path, SessionOpenMode::Verify);
    EXPECT_EQ(review->schemaVersion(), 2);
    EXPECT_TRUE(review->integrity().verified) << review->integrity().problem;
    EXPECT_TRUE(review->integrity().chain_present);
    const std::vector<CaptureRecord> captures = review->captures(1);
    ASSERT_EQ(captures.size(), 10u);
    EXPECT_EQ(captures[2].x_px, sampleStep(1, 10).captures[2].x_px);
    EXPECT_TRUE(std::isnan(captures[2].readback_rotation_deg));
    EXPECT_TRUE(std::isnan(captures[2].readback_tilt_deg));
    int visited = 0;
    review->forEachStepCentroids([&](int, std::span<const CaptureCentroid> step) {
        for (const CaptureCentroid &c : step)
            visited += std::isnan(c.readback_rotation_deg) && std::isnan(c.readback_tilt_deg) ? 1 : 0;
    });
    EXPECT_EQ(visited, 20);
}

// Version 3 records the table's readback with every capture: the writer, the reader, the
// bounded read and the digest all carry it (the digest: the documented-encoding test).
TEST_F(SessionChain, aVersion3SessionKeepsEachCapturesReadbackAndNaNWhereNoneWasReported)
{
    const std::string path = pathOf("v3.starbench");
    recordClosed(path, 2);
    auto review = storage_->open(path, SessionOpenMode::Verify);
    EXPECT_EQ(review->schemaVersion(), 3);
    EXPECT_TRUE(review->integrity().verified) << review->integrity().problem;
    const StepRecords written = sampleStep(1, 10, 2);
    const std::vector<CaptureRecord> captures = review->captures(1);
    ASSERT_EQ(captures.size(), 10u);
    EXPECT_EQ(captures[5].readback_rotation_deg, written.captures[5].readback_rotation_deg);
    EXPECT_EQ(captures[5].readback_tilt_deg, written.captures[5].readback_tilt_deg);
    EXPECT_TRUE(std::isnan(captures[3].readback_rotation_deg));  // the table reported none
    std::vector<double> tilts;
    review->forEachStepCentroids([&](int step_index, std::span<const CaptureCentroid> step) {
        if (step_index == 1)
            for (const CaptureCentroid &c : step)
                tilts.push_back(c.readback_tilt_deg);
    });
    ASSERT_EQ(tilts.size(), 10u);
    EXPECT_EQ(tilts[5], written.captures[5].readback_tilt_deg);
    EXPECT_TRUE(std::isnan(tilts[3]));

    // An edit of a readback alone is found: the chain and the digest cover the columns.
    ASSERT_EQ(runSql(path, "DROP TRIGGER captures_append_only_update; UPDATE captures SET readback_tilt_deg = "
                           "readback_tilt_deg + 1e-9 WHERE step_index = 1 AND capture_index = 5;"),
              "");
    EXPECT_FALSE(storage_->open(path, SessionOpenMode::Verify)->integrity().verified);
}

TEST_F(SessionChain, creatingLeavesOnlyTheSessionAndAClosedSessionOnlyItsFile)
{
    const std::string path = pathOf("new.starbench");
    auto session = storage_->create(path, sampleHeader());
    session->commitStep(sampleStep(0, 3));
    std::vector<std::string> names;
    for (const auto &entry : std::filesystem::directory_iterator(dir_))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"new.starbench", "new.starbench-head", "new.starbench-shm",
                                               "new.starbench-wal"}));
    session->close();
    names.clear();
    for (const auto &entry : std::filesystem::directory_iterator(dir_))
        names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, (std::vector<std::string>{"new.starbench"}));
}

} // namespace
} // namespace starbench
