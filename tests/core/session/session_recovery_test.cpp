// Readers recover what a killed writer left (a hot rollback journal), and the errors of
// the file system reach the message with the operating system's reason.
#include "session_test_support.h"

#include <csignal>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace starbench {
namespace {

using session_testing::sampleHeader;
using session_testing::sampleStep;

class SessionRecovery : public session_testing::SessionTest {};

// In a forked child: a writer adds a large analysis to the closed session and is killed
// before its commit, after the engine has spilled pages into the file (journal mode
// DELETE: the journal beside it is what undoes them).
void killWriterMidTransaction(const std::string &path)
{
    const pid_t child = fork();
    if (child == 0) {
        sqlite3 *db = nullptr;
        sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
        sqlite3_exec(db,
                     "PRAGMA cache_size = 2; BEGIN; INSERT INTO analyses (procedure, options_json, "
                     "result_json, software_version, created_utc) VALUES ('te-single', '{}', "
                     "hex(zeroblob(2000000)), '0', '');",
                     nullptr, nullptr, nullptr);
        raise(SIGKILL);
        _exit(1);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
}

TEST_F(SessionRecovery, aWriteKilledInAClosedSessionIsRolledBackWhenTheSessionIsRead)
{
    const std::string path = pathOf("closed.starbench");
    {
        auto session = storage_->create(path, sampleHeader());
        session->commitStep(sampleStep(0, 20, 2));
        session->close();
    }
    killWriterMidTransaction(path);
    ASSERT_TRUE(std::filesystem::exists(path + "-journal")) << "the killed writer left no journal";
    auto review = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(review->integrity().verified) << review->integrity().problem;
    EXPECT_TRUE(review->analyses().empty()) << "part of an uncommitted analysis is in the file";
    EXPECT_FALSE(std::filesystem::exists(path + "-journal"));
    EXPECT_EQ(review->captures(0).size(), 20u);
}

TEST_F(SessionRecovery, aCommitTheFileSystemRefusesSaysWhyInTheOperatingSystemsWords)
{
    const std::string path = pathOf("limited.starbench");
    int report[2];
    ASSERT_EQ(pipe(report), 0);
    const pid_t child = fork();
    if (child == 0) {
        close(report[0]);
        std::string message = "no error";
        try {
            auto session = storage_->create(path, sampleHeader());
            // Files may grow no further than a few pages past their size now.
            signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{256 * 1024, 256 * 1024};
            setrlimit(RLIMIT_FSIZE, &limit);
            session->commitStep(sampleStep(0, 20000));
        } catch (const std::exception &e) {
            message = e.what();
        }
        (void)!write(report[1], message.data(), message.size());
        _exit(0);
    }
    close(report[1]);
    std::string message;
    char buffer[512];
    ssize_t n = 0;
    while ((n = read(report[0], buffer, sizeof buffer)) > 0)
        message.append(buffer, static_cast<std::size_t>(n));
    close(report[0]);
    waitpid(child, nullptr, 0);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
}

} // namespace
} // namespace starbench
