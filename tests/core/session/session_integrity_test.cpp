#include "core/session/sha256.h"
#include "session_test_support.h"

#include <bit>
#include <cstring>
#include <gtest/gtest.h>
#include <sqlite3.h>

namespace starbench {
namespace {

using session_testing::expectSessionError;
using session_testing::runSql;
using session_testing::sampleHeader;
using session_testing::sampleStep;

class SessionIntegrityTest : public session_testing::SessionTest {
protected:
    // A closed session of three steps; returns its digest.
    std::string makeClosed(const std::string &path)
    {
        auto session = storage_->create(path, sampleHeader());
        for (int step = 0; step < 3; ++step)
            session->commitStep(sampleStep(step, 10, 2));
        session->appendEvents({{5.0, "2025-06-01T08:00:05Z", EventLevel::Info, "run finished"}});
        session->close();
        return session->integrity().stored_sha256;
    }
};

TEST_F(SessionIntegrityTest, closingStoresTheDigestAndReopeningVerifiesIt)
{
    const std::string path = pathOf("closed.starbench");
    const std::string digest = makeClosed(path);
    EXPECT_EQ(digest.size(), 64u);
    auto session = storage_->open(path, SessionOpenMode::ReadOnly);
    const SessionIntegrity integrity = session->integrity();
    EXPECT_TRUE(integrity.closed);
    EXPECT_TRUE(integrity.verified);
    EXPECT_EQ(integrity.stored_sha256, digest);
    EXPECT_EQ(integrity.computed_sha256, digest);
    EXPECT_TRUE(integrity.problem.empty()) << integrity.problem;
}

TEST_F(SessionIntegrityTest, theDigestDependsOnTheRawDataOnly)
{
    // Same raw data, different files and closing times: the same digest.
    const std::string a = makeClosed(pathOf("a.starbench"));
    const std::string b = makeClosed(pathOf("b.starbench"));
    EXPECT_EQ(a, b);
    // One capture value different: another digest.
    auto session = storage_->create(pathOf("c.starbench"), sampleHeader());
    for (int step = 0; step < 3; ++step) {
        StepRecords records = sampleStep(step, 10, 2);
        if (step == 2)
            records.captures[7].snr += 1e-9;
        session->commitStep(records);
    }
    session->appendEvents({{5.0, "2025-06-01T08:00:05Z", EventLevel::Info, "run finished"}});
    session->close();
    EXPECT_NE(session->integrity().stored_sha256, a);
}

TEST_F(SessionIntegrityTest, aCaptureChangedByAToolThatDropsTheGuardFailsVerification)
{
    const std::string path = pathOf("tampered.starbench");
    const std::string digest = makeClosed(path);
    // The guard stops a plain edit...
    EXPECT_NE(
        runSql(path, "UPDATE captures SET x_px = x_px + 0.01 WHERE step_index = 1 AND capture_index = 4")
            .find("append-only"),
        std::string::npos);
    EXPECT_NE(runSql(path, "INSERT INTO events (step_index, timestamp_s, utc, level, text) "
                           "VALUES (NULL, 6.0, '', 'info', 'added later')")
                  .find("closed and read-only"),
              std::string::npos);
    {
        auto untouched = storage_->open(path, SessionOpenMode::ReadOnly);
        EXPECT_TRUE(untouched->integrity().verified) << untouched->integrity().problem;
    }
    // ...a tool that removes it first gets through, and the digest shows it.
    ASSERT_EQ(runSql(path,
                     "DROP TRIGGER captures_append_only_update; "
                     "UPDATE captures SET x_px = x_px + 0.01 WHERE step_index = 1 AND capture_index = 4"),
              "");
    auto session = storage_->open(path, SessionOpenMode::ReadOnly);
    const SessionIntegrity integrity = session->integrity();
    EXPECT_TRUE(integrity.closed);
    EXPECT_FALSE(integrity.verified);
    EXPECT_EQ(integrity.stored_sha256, digest);
    EXPECT_NE(integrity.computed_sha256, digest);
    EXPECT_NE(integrity.problem.find("digest mismatch"), std::string::npos) << integrity.problem;
    EXPECT_NE(integrity.problem.find("captures_append_only_update"), std::string::npos) << integrity.problem;
    // The reviewer still sees what is there.
    EXPECT_DOUBLE_EQ(session->captures(1)[4].x_px, sampleStep(1, 10).captures[4].x_px + 0.01);
}

TEST_F(SessionIntegrityTest, aClosedSessionRefusesRawWritesButTakesAnalysesWithoutChangingTheDigest)
{
    const std::string path = pathOf("closed.starbench");
    auto session = storage_->create(path, sampleHeader());
    session->commitStep(sampleStep(0, 5));
    session->close();
    EXPECT_TRUE(session->isReadOnly());
    EXPECT_TRUE(session->integrity().verified);
    const std::string digest = session->integrity().stored_sha256;
    const std::vector<std::string> closed = {path, "closed and read-only"};
    expectSessionError([&] { session->commitStep(sampleStep(1, 5)); }, closed);
    expectSessionError([&] { session->appendEvents({{}}); }, closed);
    expectSessionError([&] { session->appendEnvironment({{}}); }, closed);
    expectSessionError([&] { session->close(); }, closed);
    EXPECT_EQ(session->addAnalysis(
                  {0, "te-single", "{}", R"({"te_x_arcsec":0.2})", "0.9.0", "2025-06-02T00:00:00Z"}),
              1);
    EXPECT_EQ(session->committedStepIndices(), std::vector<int>{0});
    session.reset();

    expectSessionError([&] { storage_->open(path, SessionOpenMode::Resume); },
                       {path, "closed and read-only"});

    auto reading = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(reading->isReadOnly());
    expectSessionError([&] { reading->commitStep(sampleStep(1, 5)); }, closed);
    EXPECT_EQ(reading->addAnalysis({0, "te-single", "{}", "{}", "0.9.1", "2025-06-03T00:00:00Z"}), 2);
    EXPECT_EQ(reading->analyses().size(), 2u);
    reading.reset();

    auto again = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(again->integrity().verified) << again->integrity().problem;
    EXPECT_EQ(again->integrity().computed_sha256, digest);
    EXPECT_EQ(again->integrity().stored_sha256, digest);
    const std::vector<AnalysisRecord> analyses = again->analyses();
    ASSERT_EQ(analyses.size(), 2u);
    EXPECT_EQ(analyses[0].result_json, R"({"te_x_arcsec":0.2})");
    EXPECT_EQ(analyses[1].software_version, "0.9.1");
}

TEST_F(SessionIntegrityTest, anOpenSessionOpenedReadOnlyRefusesRawWritesAndTakesAnalyses)
{
    const std::string path = pathOf("open.starbench");
    auto recording = storage_->create(path, sampleHeader());
    recording->commitStep(sampleStep(0, 3));
    auto reading = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(reading->isReadOnly());
    expectSessionError([&] { reading->commitStep(sampleStep(1, 3)); }, {path, "opened read-only"});
    expectSessionError([&] { reading->appendEvents({}); }, {path, "opened read-only"});
    expectSessionError([&] { reading->close(); }, {path, "opened read-only"});
    EXPECT_EQ(reading->addAnalysis({0, "te-single", "{}", "{}", "0.9.0", ""}), 1);
    // The recording goes on beside the reader, which sees it.
    recording->commitStep(sampleStep(1, 3));
    EXPECT_EQ(reading->committedStepIndices(), (std::vector<int>{0, 1}));
    EXPECT_EQ(recording->analyses().size(), 1u);
}

// The digest as docs/SESSIONS.md defines it, computed here from the file with the engine
// alone, as a third party would.
std::string documentedDigest(const std::string &path)
{
    struct Table {
        const char *name;
        const char *select;
    };
    const Table tables[] = {
        {"header",
         "SELECT id, operator_name, uut_model, uut_serial, uut_firmware, software_version, created_utc, "
         "procedure, bench_json, plan_json, run_options_json FROM header ORDER BY id"},
        {"equipment", "SELECT position, name, serial, calibration_due FROM equipment ORDER BY position"},
        {"steps", "SELECT step_index, status, attempts, reason, readback_rotation_deg, readback_tilt_deg, "
                  "started_s, finished_s FROM steps ORDER BY step_index"},
        {"captures", "SELECT step_index, capture_index, timestamp_s, frame_sequence, x_px, y_px, energy_adu, "
                     "peak_adu, snr, flags, has_truth, truth_star_x_px, truth_star_y_px, "
                     "truth_table_rotation_deg, truth_table_tilt_deg, window_x, window_y, window_width, "
                     "window_height, window_pixels, readback_rotation_deg, readback_tilt_deg FROM captures "
                     "ORDER BY step_index, capture_index"},
        {"attitudes", "SELECT step_index, sample_index, timestamp_s, q_w, q_x, q_y, q_z, star_count, valid, "
                      "has_true_q, true_q_w, true_q_x, true_q_y, true_q_z, readback_rotation_deg, "
                      "readback_tilt_deg FROM attitudes ORDER BY step_index, sample_index"},
        {"environment",
         "SELECT id, step_index, timestamp_s, temperature_c, relative_humidity_pct, pressure_hpa, "
         "sensor_temperature_c, in_range FROM environment ORDER BY id"},
        {"events", "SELECT id, step_index, timestamp_s, utc, level, text FROM events ORDER BY id"},
    };
    Sha256 hash;
    auto u64 = [&](std::uint64_t v) {
        unsigned char bytes[8];
        for (int i = 0; i < 8; ++i)
            bytes[i] = static_cast<unsigned char>(v >> (8 * i));
        hash.add(bytes, 8);
    };
    auto tag = [&](unsigned char t) { hash.add(&t, 1); };
    auto text = [&](const void *data, std::size_t size) {
        u64(size);
        hash.add(data, size);
    };
    sqlite3 *db = nullptr;
    sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
    text("starbench-raw-v1", 16);
    for (const Table &table : tables) {
        text(table.name, std::strlen(table.name));
        sqlite3_stmt *stmt = nullptr;
        sqlite3_prepare_v2(db, table.select, -1, &stmt, nullptr);
        std::uint64_t count = 0;
        while (sqlite3_step(stmt) == SQLITE_ROW)
            ++count;
        u64(count);
        sqlite3_reset(stmt);
        while (sqlite3_step(stmt) == SQLITE_ROW) {
            for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
                switch (sqlite3_column_type(stmt, c)) {
                case SQLITE_NULL:
                    tag(0);
                    break;
                case SQLITE_INTEGER:
                    tag(1);
                    u64(static_cast<std::uint64_t>(sqlite3_column_int64(stmt, c)));
                    break;
                case SQLITE_FLOAT:
                    tag(2);
                    u64(std::bit_cast<std::uint64_t>(sqlite3_column_double(stmt, c)));
                    break;
                case SQLITE_TEXT:
                    tag(3);
                    text(sqlite3_column_text(stmt, c),
                         static_cast<std::size_t>(sqlite3_column_bytes(stmt, c)));
                    break;
                default:
                    tag(4);
                    text(sqlite3_column_blob(stmt, c),
                         static_cast<std::size_t>(sqlite3_column_bytes(stmt, c)));
                }
            }
        }
        sqlite3_finalize(stmt);
    }
    sqlite3_close(db);
    return hash.hex();
}

TEST_F(SessionIntegrityTest, theStoredDigestIsTheDocumentedEncodingOfTheRawData)
{
    const std::string path = pathOf("documented.starbench");
    auto session = storage_->create(path, sampleHeader());
    StepRecords step = sampleStep(0, 4, 2);
    step.captures[1].x_px = std::numeric_limits<double>::quiet_NaN();
    step.captures[2].truth = CaptureTruthRecord{1.0, 2.0, 3.0, 4.0};
    step.captures[3].window_width = 2;
    step.captures[3].window_height = 1;
    step.captures[3].window_pixels = {7, 65000};
    step.environment = {{1.0, 20.0, 50.0, 1013.0, 25.0, true}};
    step.events = {{1.0, "2025-06-01T08:00:01Z", EventLevel::Info, "step 0"}};
    session->commitStep(step);
    session->close();
    EXPECT_EQ(session->integrity().stored_sha256, documentedDigest(path));
}

// The plan is read from the file in blocks of a megabyte as it is hashed, never whole: a
// plan of several blocks (and a tail) gives the documented digest, and the chain's first
// link, which hashes the header the same way, checks out when the session is verified.
TEST_F(SessionIntegrityTest, aPlanOfManyBlocksIsHashedAsTheDocumentedEncoding)
{
    const std::string path = pathOf("large-plan.starbench");
    SessionHeader header = sampleHeader();
    header.plan_json = "{\"steps\":[";
    for (int i = 0; header.plan_json.size() < 3 * 1024 * 1024 + 12345; ++i)
        header.plan_json += (i ? ",{\"index\":" : "{\"index\":") + std::to_string(i) + ",\"note\":\"\u00e9t\u00e9\"}";
    header.plan_json += "]}";
    auto session = storage_->create(path, header);
    session->commitStep(sampleStep(0, 3));
    session->close();
    EXPECT_EQ(session->planJson(), header.plan_json);
    EXPECT_EQ(session->integrity().stored_sha256, documentedDigest(path));
    session.reset();
    const auto verified = storage_->open(path, SessionOpenMode::Verify);
    EXPECT_TRUE(verified->integrity().verified) << verified->integrity().problem;
    EXPECT_TRUE(verified->integrity().digest_recomputed);
    const auto vouched = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(vouched->integrity().verified) << vouched->integrity().problem;
    EXPECT_FALSE(vouched->integrity().digest_recomputed) << "the chain, its header link included, vouches";
}

} // namespace
} // namespace starbench
