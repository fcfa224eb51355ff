#include "session_test_support.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace starbench {
namespace {

using session_testing::expectSameCapture;
using session_testing::sampleHeader;
using session_testing::sampleStep;

class SessionDurability : public session_testing::SessionTest {};

constexpr int kStepsBeforeKill = 5;
constexpr int kCapturesPerStep = 40;
constexpr int kSamplesPerStep = 3;
constexpr int kBigStep = kStepsBeforeKill; // the step being written when the process dies
constexpr int kBigStepCaptures = 60000;    // ~9 MB: more than the engine keeps in memory
constexpr std::uintmax_t kSpilledBytes = 1 << 20;
constexpr int kPlanSteps = 8;

std::uintmax_t sizeOf(const std::string &path)
{
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    return ec ? 0 : size;
}

// Runs in the forked child: no gtest, no return to the caller; ends by SIGKILL, or
// _exit(1) if something failed before. Reports through `report_fd`: "log <bytes>\n" once
// five steps are committed, "returned\n" if the big step's commit returned.
[[noreturn]] void recordAndDie(const std::string &path, int report_fd)
{
    try {
        auto storage = makeSqliteSessionStorage();
        auto session = storage->create(path, sampleHeader());
        for (int step = 0; step < kStepsBeforeKill; ++step)
            session->commitStep(sampleStep(step, kCapturesPerStep, kSamplesPerStep));
        const std::uintmax_t log_bytes = sizeOf(path + "-wal");
        const std::string committed = "log " + std::to_string(log_bytes) + "\n";
        (void)!write(report_fd, committed.data(), committed.size());

        // Dies once the uncommitted step has started to reach the log: inside the commit.
        std::thread killer([&] {
            while (sizeOf(path + "-wal") < log_bytes + kSpilledBytes)
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            raise(SIGKILL);
        });
        killer.detach();
        session->commitStep(sampleStep(kBigStep, kBigStepCaptures));
        (void)!write(report_fd, "returned\n", 9);
        raise(SIGKILL); // the step returned: die with the log still outstanding
    } catch (...) {
    }
    _exit(1);
}

void expectCommittedStepsComplete(const Session &session, bool big_step_returned)
{
    const std::vector<int> indices = session.committedStepIndices();
    ASSERT_GE(indices.size(), static_cast<std::size_t>(kStepsBeforeKill));
    for (int step = 0; step < kStepsBeforeKill; ++step) {
        EXPECT_EQ(indices[static_cast<std::size_t>(step)], step);
        const std::vector<CaptureRecord> captures = session.captures(step);
        ASSERT_EQ(captures.size(), static_cast<std::size_t>(kCapturesPerStep)) << "step " << step;
        const StepRecords expected = sampleStep(step, kCapturesPerStep, kSamplesPerStep);
        expectSameCapture(captures.front(), expected.captures.front());
        expectSameCapture(captures.back(), expected.captures.back());
    }
    EXPECT_EQ(session.attitudes().size(), static_cast<std::size_t>(kStepsBeforeKill * kSamplesPerStep));
    // The step being written is there whole or not at all; it must be there if its
    // commit returned.
    if (indices.size() == static_cast<std::size_t>(kStepsBeforeKill) + 1) {
        EXPECT_EQ(indices.back(), kBigStep);
        EXPECT_EQ(session.captures(kBigStep).size(), static_cast<std::size_t>(kBigStepCaptures));
    } else {
        EXPECT_EQ(indices.size(), static_cast<std::size_t>(kStepsBeforeKill));
        EXPECT_FALSE(big_step_returned) << "a step whose commit returned was lost";
        EXPECT_TRUE(session.captures(kBigStep).empty()) << "part of an uncommitted step is in the file";
    }
}

TEST_F(SessionDurability, aKilledRunKeepsEveryCommittedStepAndResumesToAVerifiedClose)
{
    const std::string path = pathOf("killed.starbench");
    int pipe_fds[2];
    ASSERT_EQ(pipe(pipe_fds), 0);
    std::fflush(nullptr);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        close(pipe_fds[0]);
        recordAndDie(path, pipe_fds[1]);
    }
    close(pipe_fds[1]);
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    std::string report;
    char byte = 0;
    while (read(pipe_fds[0], &byte, 1) == 1)
        report += byte;
    close(pipe_fds[0]);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child did not die by SIGKILL";
    ASSERT_EQ(report.rfind("log ", 0), 0u) << report;
    const std::uintmax_t log_after_five = std::stoull(report.substr(4));
    const bool big_step_returned = report.find("returned") != std::string::npos;
    // The log the killed process left holds the committed steps and the start of the
    // step it was writing.
    EXPECT_GE(sizeOf(path + "-wal"), log_after_five + kSpilledBytes);

    // A copy of the file and its log, without the shared-memory index, as a reviewer who
    // copied the files would have.
    const std::string copy = pathOf("copy.starbench");
    std::filesystem::copy_file(path, copy);
    std::filesystem::copy_file(path + "-wal", copy + "-wal");
    {
        SCOPED_TRACE("copy opened read-only");
        auto session = storage_->open(copy, SessionOpenMode::ReadOnly);
        expectCommittedStepsComplete(*session, big_step_returned);
    }
    bool big_step_kept = false;
    {
        SCOPED_TRACE("opened read-only");
        auto session = storage_->open(path, SessionOpenMode::ReadOnly);
        EXPECT_TRUE(session->isReadOnly());
        EXPECT_FALSE(session->integrity().closed);
        expectCommittedStepsComplete(*session, big_step_returned);
        big_step_kept = session->committedStepIndices().size() > static_cast<std::size_t>(kStepsBeforeKill);
    }

    auto session = storage_->open(path, SessionOpenMode::Resume);
    EXPECT_FALSE(session->isReadOnly());
    expectCommittedStepsComplete(*session, big_step_returned);
    const std::vector<int> done = session->committedStepIndices();
    for (int step = 0; step < kPlanSteps; ++step) {
        if (std::find(done.begin(), done.end(), step) == done.end())
            session->commitStep(sampleStep(step, kCapturesPerStep));
    }
    session->close();
    session.reset();

    auto closed = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(closed->integrity().verified) << closed->integrity().problem;
    EXPECT_EQ(closed->committedStepIndices(), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
    const std::size_t big_captures = big_step_kept ? kBigStepCaptures : kCapturesPerStep;
    EXPECT_EQ(closed->allCaptures().size(), 7u * kCapturesPerStep + big_captures);
    EXPECT_EQ(closed->captures(kBigStep).size(), big_captures);
}

} // namespace
} // namespace starbench
