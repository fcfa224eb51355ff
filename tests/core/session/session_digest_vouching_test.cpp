// Opening a closed session with a commit chain checks the digest through the chain: every
// link matches its rows, every raw row is in a link, and the closing link seals the stored
// digest. Rows no link covers are found either way; `Verify` recomputes the digest always.
#include "session_test_support.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

using session_testing::sampleHeader;
using session_testing::sampleStep;
using session_testing::withoutGuard;

class DigestVouching : public session_testing::SessionTest {
protected:
    std::string makeClosed(const std::string &path)
    {
        auto session = storage_->create(path, sampleHeader());
        for (int step = 0; step < 3; ++step) {
            session->commitStep(sampleStep(step, 10, 2));
            session->appendEvents({{1.0 * step, "2025-06-01T08:00:05Z", EventLevel::Info, "between steps"}});
        }
        session->close();
        return session->integrity().stored_sha256;
    }
};

TEST_F(DigestVouching, anIntactSessionIsVouchedForByItsChainAndVerifyRecomputes)
{
    const std::string path = pathOf("intact.starbench");
    const std::string digest = makeClosed(path);
    {
        const SessionIntegrity read = storage_->open(path, SessionOpenMode::ReadOnly)->integrity();
        EXPECT_TRUE(read.verified) << read.problem;
        EXPECT_FALSE(read.digest_recomputed);
        EXPECT_EQ(read.computed_sha256, digest);
        EXPECT_EQ(read.chain_steps, 3);
    }
    const SessionIntegrity verify = storage_->open(path, SessionOpenMode::Verify)->integrity();
    EXPECT_TRUE(verify.verified) << verify.problem;
    EXPECT_TRUE(verify.digest_recomputed);
    EXPECT_EQ(verify.computed_sha256, digest);
}

struct OutsideRow {
    const char *name;
    const char *guard;
    const char *insert;
    const char *named;  // what the problem must say
};

TEST_F(DigestVouching, aRowNoLinkCoversIsFoundWhetherOrNotTheDigestIsRecomputed)
{
    const OutsideRow cases[] = {
        {"capture of a step never committed", "captures_closed_insert",
         "INSERT INTO captures (step_index, capture_index, frame_sequence, flags, has_truth, window_x, window_y, "
         "window_width, window_height) VALUES (999, 0, 1, 0, 0, 0, 0, 0, 0)",
         "captures of step 999 are not in the commit chain"},
        {"attitude sample of a step never committed", "attitudes_closed_insert",
         "INSERT INTO attitudes (step_index, sample_index, star_count, valid, has_true_q) VALUES (7, 0, 5, 1, 0)",
         "attitudes of step 7 are not in the commit chain"},
        {"reading numbered 0", "environment_closed_insert",
         "INSERT INTO environment (id, in_range) VALUES (0, 1)", "environment rows numbered below 1"},
        {"event numbered -4", "events_closed_insert",
         "INSERT INTO events (id, timestamp_s, utc, level, text) VALUES (-4, 0.0, '', 'info', 'early')",
         "events rows numbered below 1"},
    };
    int n = 0;
    for (const OutsideRow &row : cases) {
        SCOPED_TRACE(row.name);
        const std::string path = pathOf("outside-" + std::to_string(n++) + ".starbench");
        const std::string digest = makeClosed(path);
        ASSERT_EQ(withoutGuard(path, row.guard, row.insert), "");
        for (const SessionOpenMode mode : {SessionOpenMode::ReadOnly, SessionOpenMode::Verify}) {
            const SessionIntegrity integrity = storage_->open(path, mode)->integrity();
            EXPECT_FALSE(integrity.verified);
            EXPECT_TRUE(integrity.digest_recomputed);
            EXPECT_NE(integrity.computed_sha256, digest);
            EXPECT_NE(integrity.problem.find("digest mismatch"), std::string::npos) << integrity.problem;
            EXPECT_NE(integrity.problem.find(row.named), std::string::npos) << integrity.problem;
        }
    }
}

TEST_F(DigestVouching, anEditedStepIsReportedAsBeforeWithTheRecomputedDigest)
{
    const std::string path = pathOf("edited.starbench");
    const std::string digest = makeClosed(path);
    ASSERT_EQ(withoutGuard(path, "captures_append_only_update",
                           "UPDATE captures SET y_px = y_px + 0.25 WHERE step_index = 2 AND capture_index = 3"),
              "");
    const SessionIntegrity integrity = storage_->open(path, SessionOpenMode::ReadOnly)->integrity();
    EXPECT_FALSE(integrity.verified);
    EXPECT_TRUE(integrity.digest_recomputed);
    EXPECT_NE(integrity.computed_sha256, digest);
    EXPECT_NE(integrity.problem.find("step 2 differs from what was committed"), std::string::npos)
        << integrity.problem;
}

} // namespace
} // namespace starbench
