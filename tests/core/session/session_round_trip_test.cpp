#include "session_test_support.h"

#include <gtest/gtest.h>
#include <limits>

namespace starbench {
namespace {

using session_testing::expectSameCapture;
using session_testing::sameDouble;
using session_testing::sampleHeader;
using session_testing::sampleStep;

class SessionRoundTrip : public session_testing::SessionTest {};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Step 2 has every kind of capture: a lost one (NaN centroid), one with truth and a
// window image, a saturated one at the edge with an extreme frame sequence; its captures
// and samples are given out of order.
StepRecords richStep()
{
    StepRecords s = sampleStep(2, 0);
    s.outcome.status = StepStatus::Failed;
    s.outcome.attempts = 3;
    s.outcome.reason = "star lost after 3 attempts";

    CaptureRecord lost;
    lost.step_index = 2;
    lost.capture_index = 2;
    lost.timestamp_s = 201.5;
    lost.frame_sequence = 77;
    lost.x_px = kNaN;
    lost.y_px = kNaN;
    lost.energy_adu = 0.0;
    lost.peak_adu = 12.0;
    lost.snr = 0.0;
    lost.flags = kCaptureLost;

    CaptureRecord imaged;
    imaged.step_index = 2;
    imaged.capture_index = 0;
    imaged.timestamp_s = 200.125;
    imaged.frame_sequence = 75;
    imaged.x_px = 100.25;
    imaged.y_px = -0.5;
    imaged.energy_adu = 12345.5;
    imaged.peak_adu = 999.0;
    imaged.snr = 87.25;
    imaged.truth = CaptureTruthRecord{100.2501, -0.4999, 12.5, -3.25};
    imaged.window_x = 93;
    imaged.window_y = -7;
    imaged.window_width = 3;
    imaged.window_height = 2;
    imaged.window_pixels = {0, 1, 65535, 256, 4095, 32768};

    CaptureRecord saturated;
    saturated.step_index = 2;
    saturated.capture_index = 1;
    saturated.timestamp_s = 200.75;
    saturated.frame_sequence = std::numeric_limits<std::uint64_t>::max() - 1;
    saturated.x_px = 0.0;
    saturated.y_px = 1023.999999999;
    saturated.energy_adu = std::numeric_limits<double>::infinity();
    saturated.peak_adu = 65535.0;
    saturated.snr = 1e300;
    saturated.flags = kCaptureSaturated | kCaptureEdge;
    saturated.truth = CaptureTruthRecord{kNaN, 1.0, 0.0, 0.0};

    s.captures = {lost, imaged, saturated};

    AttitudeRecord with_truth;
    with_truth.step_index = 2;
    with_truth.sample_index = 1;
    with_truth.timestamp_s = 200.2;
    with_truth.q_wxyz = {0.70710678118654757, 0.0, 0.70710678118654746, -1e-9};
    with_truth.star_count = 11;
    with_truth.valid = true;
    with_truth.true_q_wxyz = std::array<double, 4>{0.7071067811865476, 1e-7, 0.7071067811865475, 0.0};
    AttitudeRecord invalid;
    invalid.step_index = 2;
    invalid.sample_index = 0;
    invalid.timestamp_s = 200.0;
    invalid.q_wxyz = {kNaN, kNaN, kNaN, kNaN};
    invalid.star_count = 2;
    invalid.valid = false;
    s.attitudes = {with_truth, invalid};

    s.environment = {{205.0, 20.5, 55.25, 1013.25, 24.75, true}, {201.0, 23.5, 81.0, 1001.5, 30.0, false}};
    s.events = {{200.0, "2025-06-01T09:00:00Z", EventLevel::Warning, "retrying: star lost"},
                {201.0, "2025-06-01T09:00:01Z", EventLevel::Error, "step failed: \"lost\" ∆ unicode"}};
    return s;
}

void expectSameSession(const Session &session)
{
    const SessionHeader expected_header = sampleHeader();
    const SessionHeader header = session.header();
    EXPECT_EQ(header.identity.operator_name, expected_header.identity.operator_name);
    EXPECT_EQ(header.identity.uut_model, expected_header.identity.uut_model);
    EXPECT_EQ(header.identity.uut_serial, expected_header.identity.uut_serial);
    EXPECT_EQ(header.identity.uut_firmware, expected_header.identity.uut_firmware);
    EXPECT_EQ(header.identity.software_version, expected_header.identity.software_version);
    EXPECT_EQ(header.identity.created_utc, expected_header.identity.created_utc);
    ASSERT_EQ(header.identity.equipment.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(header.identity.equipment[i].name, expected_header.identity.equipment[i].name);
        EXPECT_EQ(header.identity.equipment[i].serial, expected_header.identity.equipment[i].serial);
        EXPECT_EQ(header.identity.equipment[i].calibration_due,
                  expected_header.identity.equipment[i].calibration_due);
    }
    EXPECT_EQ(header.procedure, "te-single");
    EXPECT_EQ(header.bench_json, expected_header.bench_json);
    // The plan is read from the file when asked, not held with the header.
    EXPECT_TRUE(header.plan_json.empty());
    EXPECT_EQ(session.planJson(), expected_header.plan_json);
    EXPECT_EQ(header.run_options_json, expected_header.run_options_json);
    EXPECT_EQ(session.schemaVersion(), 3);

    // Steps in step order although committed 2, 0, 1.
    EXPECT_EQ(session.committedStepIndices(), (std::vector<int>{0, 1, 2}));
    const std::vector<StepOutcome> steps = session.steps();
    ASSERT_EQ(steps.size(), 3u);
    const StepRecords rich = richStep();
    EXPECT_EQ(steps[2].step_index, 2);
    EXPECT_EQ(steps[2].status, StepStatus::Failed);
    EXPECT_EQ(steps[2].attempts, 3);
    EXPECT_EQ(steps[2].reason, rich.outcome.reason);
    EXPECT_EQ(steps[2].readback_rotation_deg, rich.outcome.readback_rotation_deg);
    EXPECT_EQ(steps[2].readback_tilt_deg, rich.outcome.readback_tilt_deg);
    EXPECT_EQ(steps[2].started_s, rich.outcome.started_s);
    EXPECT_EQ(steps[2].finished_s, rich.outcome.finished_s);
    EXPECT_EQ(steps[1].status, StepStatus::Skipped);
    EXPECT_EQ(steps[1].reason, "out of the field");
    EXPECT_EQ(steps[0].status, StepStatus::Done);

    // Captures by capture index.
    const std::vector<CaptureRecord> captures = session.captures(2);
    ASSERT_EQ(captures.size(), 3u);
    expectSameCapture(captures[0], rich.captures[1]);
    expectSameCapture(captures[1], rich.captures[2]);
    expectSameCapture(captures[2], rich.captures[0]);
    EXPECT_TRUE(std::isnan(captures[2].x_px));
    EXPECT_TRUE(session.captures(1).empty());
    EXPECT_TRUE(session.captures(7).empty());

    const std::vector<CaptureRecord> all = session.allCaptures();
    ASSERT_EQ(all.size(), 5u);
    const StepRecords first = sampleStep(0, 2, 1);
    expectSameCapture(all[0], first.captures[0]);
    expectSameCapture(all[1], first.captures[1]);
    expectSameCapture(all[2], rich.captures[1]);
    expectSameCapture(all[4], rich.captures[0]);

    const std::vector<AttitudeRecord> attitudes = session.attitudes();
    ASSERT_EQ(attitudes.size(), 3u);
    EXPECT_EQ(attitudes[0].step_index, 0);
    EXPECT_EQ(attitudes[1].sample_index, 0);
    EXPECT_FALSE(attitudes[1].valid);
    EXPECT_TRUE(std::isnan(attitudes[1].q_wxyz[0]));
    EXPECT_FALSE(attitudes[1].true_q_wxyz.has_value());
    EXPECT_EQ(attitudes[1].star_count, 2);
    const AttitudeRecord &sample = attitudes[2];
    EXPECT_EQ(sample.sample_index, 1);
    EXPECT_EQ(sample.timestamp_s, 200.2);
    EXPECT_EQ(sample.q_wxyz, rich.attitudes[0].q_wxyz);
    EXPECT_EQ(sample.star_count, 11);
    EXPECT_TRUE(sample.valid);
    ASSERT_TRUE(sample.true_q_wxyz.has_value());
    EXPECT_EQ(*sample.true_q_wxyz, *rich.attitudes[0].true_q_wxyz);

    // Environment by time: the step's two readings and the two appended ones interleave.
    const std::vector<EnvironmentRecord> environment = session.environment();
    ASSERT_EQ(environment.size(), 4u);
    std::vector<double> times;
    for (const EnvironmentRecord &reading : environment)
        times.push_back(reading.timestamp_s);
    EXPECT_EQ(times, (std::vector<double>{150.0, 201.0, 205.0, 300.0}));
    EXPECT_EQ(environment[1].temperature_c, 23.5);
    EXPECT_EQ(environment[1].relative_humidity_pct, 81.0);
    EXPECT_EQ(environment[1].pressure_hpa, 1001.5);
    EXPECT_EQ(environment[1].sensor_temperature_c, 30.0);
    EXPECT_FALSE(environment[1].in_range);
    EXPECT_TRUE(environment[2].in_range);
    EXPECT_TRUE(std::isnan(environment[3].pressure_hpa));

    // Events in the order written: the appended one, then the step's.
    const std::vector<EventRecord> events = session.events();
    ASSERT_EQ(events.size(), 3u);
    EXPECT_EQ(events[0].text, "run started");
    EXPECT_EQ(events[0].level, EventLevel::Info);
    EXPECT_EQ(events[1].level, EventLevel::Warning);
    EXPECT_EQ(events[2].text, rich.events[1].text);
    EXPECT_EQ(events[2].utc, "2025-06-01T09:00:01Z");
    EXPECT_EQ(events[2].timestamp_s, 201.0);
    EXPECT_EQ(events[2].level, EventLevel::Error);

    const std::vector<AnalysisRecord> analyses = session.analyses();
    ASSERT_EQ(analyses.size(), 2u);
    EXPECT_EQ(analyses[0].id, 1);
    EXPECT_EQ(analyses[1].id, 2);
    EXPECT_EQ(analyses[1].procedure, "te-single");
    EXPECT_EQ(analyses[1].options_json, R"({"estimator":"iwc"})");
    EXPECT_EQ(analyses[1].result_json, R"({"te_x_arcsec":0.31})");
    EXPECT_EQ(analyses[1].software_version, "0.9.0");
    EXPECT_EQ(analyses[1].created_utc, "2025-06-01T10:00:00Z");
}

TEST_F(SessionRoundTrip, everyFieldOfEveryRecordReadsBackAsWrittenBeforeAndAfterReopening)
{
    const std::string path = pathOf("round.starbench");
    {
        auto session = storage_->create(path, sampleHeader());
        EXPECT_EQ(session->path(), path);
        EXPECT_FALSE(session->isReadOnly());
        EXPECT_FALSE(session->integrity().closed);
        session->appendEvents({{1.0, "2025-06-01T08:00:01Z", EventLevel::Info, "run started"}});
        session->commitStep(richStep());
        StepRecords skipped = sampleStep(1, 0);
        skipped.outcome.status = StepStatus::Skipped;
        skipped.outcome.reason = "out of the field";
        session->commitStep(sampleStep(0, 2, 1));
        session->commitStep(skipped);
        session->appendEnvironment(
            {{300.0, 20.0, 50.0, kNaN, 25.0, true}, {150.0, 20.1, 50.5, 1010.0, 25.1, true}});
        EXPECT_EQ(session->addAnalysis({0, "te-single", "{}", "{}", "0.9.0", "2025-06-01T09:59:00Z"}), 1);
        EXPECT_EQ(session->addAnalysis({99, "te-single", R"({"estimator":"iwc"})", R"({"te_x_arcsec":0.31})",
                                        "0.9.0", "2025-06-01T10:00:00Z"}),
                  2);
        expectSameSession(*session);
    }
    auto reopened = storage_->open(path, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(reopened->isReadOnly());
    EXPECT_FALSE(reopened->integrity().closed);
    EXPECT_FALSE(reopened->integrity().verified);
    EXPECT_TRUE(reopened->integrity().problem.empty()) << reopened->integrity().problem;
    expectSameSession(*reopened);
}

TEST_F(SessionRoundTrip, aClosedSessionIsOneSelfContainedFileThatReadsAnywhere)
{
    const std::string path = pathOf("closed.starbench");
    {
        auto session = storage_->create(path, sampleHeader());
        session->commitStep(sampleStep(0, 20, 3));
        session->close();
    }
    EXPECT_FALSE(std::filesystem::exists(path + "-wal"));
    const std::string copy = pathOf("copy.starbench");
    std::filesystem::copy_file(path, copy);
    std::filesystem::permissions(copy, std::filesystem::perms::owner_read);
    auto session = storage_->open(copy, SessionOpenMode::ReadOnly);
    EXPECT_TRUE(session->integrity().verified) << session->integrity().problem;
    EXPECT_EQ(session->allCaptures().size(), 20u);
    EXPECT_EQ(session->attitudes().size(), 3u);
}

} // namespace
} // namespace starbench
