// A network cut mid-COPY: StarBench reaches the archive through a TCP proxy, which ends the
// link while the captures are being copied. The archive holds nothing of the session, the
// queue still holds it, and once the link is back the retry archives it whole.
#include "archive_test_support.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_push.h"
#include "core/archive/archive_queue.h"
#include "support/tcp_proxy.h"

#include <gtest/gtest.h>

namespace starbench::archive_testing {
namespace {

using archive::ArchiveQueue;
using session_testing::sampleHeader;
using testing_support::TcpProxy;

TEST_F(ArchiveTest, aNetworkCutMidCopyLeavesNothingPartialAndTheRetryCompletes)
{
    TcpProxy proxy(cluster().dir() + "/.s.PGSQL." + std::to_string(cluster().port()));
    const archive::ArchiveTarget through_proxy{"host=127.0.0.1 port=" + std::to_string(proxy.port()) +
                                               " dbname=" + database_ + " user=postgres connect_timeout=10"};
    // About 3 MB of captures: several COPY blocks, so the link dies between two of them.
    const std::string path = recordSession("cut.starbench", sampleHeader(), 200, 60);
    ArchiveQueue queue(pathOf("queue"));
    queue.enqueue(path);
    const std::string uuid = archive::sessionUuid(path);

    bool cut = false;
    archive::SyncOptions options;
    options.now_unix = 2'000'000;
    options.push.on_block = [&](std::uint64_t rows_sent) {
        if (!cut && rows_sent > 1000) { // inside the captures' COPY (204 rows come before)
            cut = true;
            proxy.cut();
        }
    };
    const auto first = archive::syncQueue(
        queue, [&] { return std::make_unique<archive::Connection>(through_proxy); }, options);
    ASSERT_TRUE(cut);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_FALSE(first[0].pushed);
    EXPECT_NE(first[0].error.find("captures"), std::string::npos) << first[0].error;

    // Nothing of the session in any table (read past the proxy, straight from the server).
    for (const char *table : {"sessions", "header", "equipment", "steps", "captures", "attitudes",
                              "environment", "events", "chain", "analyses", "closure", "figures"})
        EXPECT_EQ(count(std::string("SELECT count(*) FROM ") + table), 0) << table;
    auto held = queue.entries();
    ASSERT_EQ(held.size(), 1u);
    EXPECT_EQ(held[0].attempts, 1);
    EXPECT_EQ(held[0].next_attempt_unix, options.now_unix + archive::backoffSeconds(1));
    EXPECT_NE(held[0].last_error.find("captures"), std::string::npos) << held[0].last_error;

    // The link is back (the proxy accepts again): the retry, when due, archives it whole.
    options.push.on_block = nullptr;
    options.now_unix = held[0].next_attempt_unix;
    const auto retry = archive::syncQueue(
        queue, [&] { return std::make_unique<archive::Connection>(through_proxy); }, options);
    ASSERT_EQ(retry.size(), 1u);
    EXPECT_TRUE(retry[0].pushed) << retry[0].error;
    EXPECT_TRUE(queue.entries().empty());
    EXPECT_GT(proxy.bytesToServer(), 3'000'000u); // the retry went through the proxy too
    EXPECT_EQ(count("SELECT count(*) FROM sessions"), 1);
    EXPECT_EQ(count("SELECT count(*) FROM captures"), 200 * 60);
    auto c = connect();
    const archive::ArchiveVerification v = archive::verifyArchived(*c, uuid);
    EXPECT_TRUE(v.verified) << v.problem;
    EXPECT_EQ(v.computed_sha256, storage_->open(path, SessionOpenMode::Verify)->integrity().stored_sha256);
}

} // namespace
} // namespace starbench::archive_testing
