#include "session_test_support.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <random>
#include <sqlite3.h>

namespace starbench {
namespace {

using session_testing::expectSessionError;
using session_testing::readBytes;
using session_testing::sampleHeader;
using session_testing::sampleStep;
using session_testing::writeBytes;

class SessionBadFiles : public session_testing::SessionTest {
protected:
    // A real closed session of a few hundred kilobytes.
    std::string realSessionBytes()
    {
        const std::string path = pathOf("real.starbench");
        auto session = storage_->create(path, sampleHeader());
        for (int step = 0; step < 10; ++step)
            session->commitStep(sampleStep(step, 200, 5));
        session->close();
        session.reset();
        return readBytes(path);
    }

    // Both modes refuse the file with a message that names it and the problem, and leave
    // it as it was.
    void expectRefused(const std::string &path, const std::string &problem)
    {
        const bool existed = std::filesystem::is_regular_file(path);
        const std::string before = existed ? readBytes(path) : "";
        expectSessionError([&] { storage_->open(path, SessionOpenMode::ReadOnly); }, {path, problem});
        expectSessionError([&] { storage_->open(path, SessionOpenMode::Resume); }, {path, problem});
        if (existed) {
            EXPECT_EQ(readBytes(path), before) << "opening changed " << path;
        }
        EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
    }
};

TEST_F(SessionBadFiles, aMissingFileIsRefused)
{
    expectRefused(pathOf("missing.starbench"), "does not exist");
    EXPECT_FALSE(std::filesystem::exists(pathOf("missing.starbench")));
}

TEST_F(SessionBadFiles, aDirectoryIsRefused)
{
    std::filesystem::create_directory(pathOf("folder.starbench"));
    expectRefused(pathOf("folder.starbench"), "not a regular file");
}

TEST_F(SessionBadFiles, anEmptyFileIsRefused)
{
    writeBytes(pathOf("empty.starbench"), "");
    expectRefused(pathOf("empty.starbench"), "empty");
}

TEST_F(SessionBadFiles, aTruncatedSessionIsRefused)
{
    const std::string bytes = realSessionBytes();
    ASSERT_GT(bytes.size(), 100000u);
    writeBytes(pathOf("first-1000.starbench"), bytes.substr(0, 1000));
    expectRefused(pathOf("first-1000.starbench"), "damaged");
    writeBytes(pathOf("half.starbench"), bytes.substr(0, bytes.size() / 2));
    expectRefused(pathOf("half.starbench"), "damaged");
}

TEST_F(SessionBadFiles, randomBytesAreRefused)
{
    std::mt19937 generator(7);
    std::string bytes(16384, '\0');
    for (char &byte : bytes)
        byte = static_cast<char>(generator() & 0xffu);
    writeBytes(pathOf("random.starbench"), bytes);
    expectRefused(pathOf("random.starbench"), "not a StarBench session");
}

TEST_F(SessionBadFiles, aForeignSqliteDatabaseIsRefused)
{
    const std::string path = pathOf("foreign.db");
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE steps (step_index INTEGER); INSERT INTO steps VALUES (1);",
                           nullptr, nullptr, nullptr),
              SQLITE_OK);
    sqlite3_close(db);
    expectRefused(path, "not a StarBench session");
    expectRefused(path, "application_id is 0x00000000");
}

TEST_F(SessionBadFiles, aNewerSchemaIsRefusedAndNamesBothVersions)
{
    const std::string path = pathOf("future.starbench");
    writeBytes(path, realSessionBytes());
    sqlite3 *db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version = 4", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    expectRefused(path, "schema version 4 is newer than this StarBench reads (3)");
}

TEST_F(SessionBadFiles, createRefusesToOverwriteAnExistingFile)
{
    const std::string path = pathOf("existing.starbench");
    writeBytes(path, "precious");
    expectSessionError([&] { storage_->create(path, sampleHeader()); }, {path, "already exists"});
    EXPECT_EQ(readBytes(path), "precious");
    const std::string session_path = pathOf("session.starbench");
    storage_->create(session_path, sampleHeader())->commitStep(sampleStep(0, 3));
    expectSessionError([&] { storage_->create(session_path, sampleHeader()); },
                       {session_path, "already exists"});
    EXPECT_EQ(storage_->open(session_path, SessionOpenMode::ReadOnly)->allCaptures().size(), 3u);
}

TEST_F(SessionBadFiles, createRefusesANameBesideWhichAnEarlierSessionsLogRemains)
{
    const std::string path = pathOf("reused.starbench");
    writeBytes(path + "-wal", "the log of a session that was deleted");
    expectSessionError([&] { storage_->create(path, sampleHeader()); }, {path + "-wal", "earlier session"});
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_EQ(readBytes(path + "-wal"), "the log of a session that was deleted");
}

TEST_F(SessionBadFiles, createInAMissingFolderNamesThePath)
{
    const std::string path = pathOf("no/such/folder/a.starbench");
    expectSessionError([&] { storage_->create(path, sampleHeader()); }, {path, "cannot create"});
}

} // namespace
} // namespace starbench
