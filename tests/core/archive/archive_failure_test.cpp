#include "archive_test_support.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_push.h"
#include "core/archive/archive_queue.h"

#include <gtest/gtest.h>
#include <thread>

namespace starbench::archive_testing {
namespace {

using archive::ArchiveQueue;
using session_testing::sampleHeader;

TEST_F(ArchiveTest, aServerKilledMidCopyLeavesNothingPartialAndTheQueueRetries)
{
    // About 3 MB of captures: several COPY blocks, so the server dies between two of them.
    const std::string path = recordSession("big.starbench", sampleHeader(), 200, 60);
    ArchiveQueue queue(pathOf("queue"));
    queue.enqueue(path);
    const std::string uuid = archive::sessionUuid(path);

    bool killed = false;
    archive::SyncOptions options;
    options.now_unix = 1'000'000;
    options.push.on_block = [&](std::uint64_t rows_sent) {
        if (!killed && rows_sent > 1000) { // inside the captures' COPY (204 rows come before)
            killed = true;
            cluster().stopImmediately();
        }
    };
    const auto first = archive::syncQueue(
        queue, [&] { return connect(); }, options);
    ASSERT_TRUE(killed);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_FALSE(first[0].pushed);
    EXPECT_NE(first[0].error.find("copying captures"), std::string::npos) << first[0].error;

    auto held = queue.entries();
    ASSERT_EQ(held.size(), 1u);
    EXPECT_EQ(held[0].attempts, 1);
    EXPECT_EQ(held[0].next_attempt_unix, 1'000'000 + archive::backoffSeconds(1));
    EXPECT_EQ(archive::backoffSeconds(1), 30);
    EXPECT_EQ(archive::backoffSeconds(2), 60);
    EXPECT_EQ(archive::backoffSeconds(20), 3600);

    // While the server is down, a sync counts another failure and backs off further.
    options.push.on_block = nullptr;
    options.now_unix = held[0].next_attempt_unix;
    const auto down = archive::syncQueue(
        queue, [&] { return connect(); }, options);
    ASSERT_EQ(down.size(), 1u);
    EXPECT_FALSE(down[0].pushed);
    EXPECT_NE(down[0].error.find("cannot connect"), std::string::npos) << down[0].error;
    held = queue.entries();
    ASSERT_EQ(held.size(), 1u);
    EXPECT_EQ(held[0].attempts, 2);
    EXPECT_EQ(held[0].next_attempt_unix, options.now_unix + 60);

    cluster().start();
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 0);
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 0);
    EXPECT_EQ(count("SELECT count(*) FROM header"), 0);

    // Not yet due: the entry waits.
    const auto early = archive::syncQueue(
        queue, [&] { return connect(); }, options);
    ASSERT_EQ(early.size(), 1u);
    EXPECT_TRUE(early[0].waiting);
    EXPECT_EQ(queue.entries().size(), 1u);

    options.now_unix = held[0].next_attempt_unix;
    const auto retry = archive::syncQueue(
        queue, [&] { return connect(); }, options);
    ASSERT_EQ(retry.size(), 1u);
    EXPECT_TRUE(retry[0].pushed) << retry[0].error;
    EXPECT_TRUE(queue.entries().empty());
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 200 * 60);
    auto c = connect();
    EXPECT_TRUE(archive::verifyArchived(*c, uuid).verified);
}

TEST_F(ArchiveTest, fourBenchesPushingAtOnceEachArchiveWholeSessions)
{
    std::vector<std::string> paths;
    for (int bench = 0; bench < 4; ++bench) {
        SessionHeader h = sampleHeader();
        h.identity.uut_serial = "SN-" + std::to_string(100 + bench);
        paths.push_back(
            recordSession("bench" + std::to_string(bench) + ".starbench", h, 40, 20, 1.0 + bench));
    }
    const std::string shared = recordSession("shared.starbench", sampleHeader(), 30, 20);
    std::vector<std::string> errors(4);
    std::vector<std::thread> threads;
    for (int bench = 0; bench < 4; ++bench) {
        threads.emplace_back([&, bench] {
            try {
                auto c = connect();
                archive::pushSession(*c, paths[static_cast<std::size_t>(bench)]);
                archive::pushSession(*c, shared); // all four at once: one archives, three find it there
            } catch (const std::exception &e) {
                errors[static_cast<std::size_t>(bench)] = e.what();
            }
        });
    }
    for (std::thread &t : threads)
        t.join();
    for (const std::string &e : errors)
        EXPECT_EQ(e, "");
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 5);
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 4 * 40 * 20 + 30 * 20);
    auto c = connect();
    for (const std::string &p : paths)
        EXPECT_TRUE(archive::verifyArchived(*c, archive::sessionUuid(p)).verified) << p;
    EXPECT_TRUE(archive::verifyArchived(*c, archive::sessionUuid(shared)).verified);
}

} // namespace
} // namespace starbench::archive_testing
