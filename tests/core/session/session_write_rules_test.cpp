#include "session_test_support.h"
#include "support/expect_invalid.h"

#include <gtest/gtest.h>

namespace starbench {
namespace {

using session_testing::expectSessionError;
using session_testing::sampleHeader;
using session_testing::sampleStep;
using testing_support::expectInvalid;

class SessionWriteRules : public session_testing::SessionTest {};

TEST_F(SessionWriteRules, aStepCommittedTwiceIsRefusedNamingTheStepAndTheFirstStays)
{
    const std::string path = pathOf("twice.starbench");
    {
        auto session = storage_->create(path, sampleHeader());
        session->commitStep(sampleStep(3, 4));
        expectSessionError([&] { session->commitStep(sampleStep(3, 9)); }, {path, "step 3"});
        EXPECT_EQ(session->captures(3).size(), 4u);
        session->commitStep(sampleStep(4, 2)); // the session still records after the refusal
    }
    auto resumed = storage_->open(path, SessionOpenMode::Resume);
    EXPECT_EQ(resumed->committedStepIndices(), (std::vector<int>{3, 4}));
    expectSessionError([&] { resumed->commitStep(sampleStep(4, 1)); }, {path, "step 4"});
    EXPECT_EQ(resumed->allCaptures().size(), 6u);
}

TEST_F(SessionWriteRules, recordsThatDoNotFitTogetherAreRefusedBeforeAnythingIsWritten)
{
    auto session = storage_->create(pathOf("bad.starbench"), sampleHeader());

    StepRecords foreign_capture = sampleStep(1, 3);
    foreign_capture.captures[2].step_index = 2;
    expectInvalid([&] { session->commitStep(foreign_capture); },
                  "capture 2 of step 2 belongs to another step");

    StepRecords repeated = sampleStep(1, 3);
    repeated.captures[2].capture_index = 0;
    expectInvalid([&] { session->commitStep(repeated); }, "capture_index 0 appears more than once");

    StepRecords short_window = sampleStep(1, 1);
    short_window.captures[0].window_width = 3;
    short_window.captures[0].window_height = 3;
    short_window.captures[0].window_pixels = {1, 2, 3};
    expectInvalid([&] { session->commitStep(short_window); }, "window_pixels holds 3 pixels");

    StepRecords foreign_sample = sampleStep(1, 0, 2);
    foreign_sample.attitudes[1].step_index = 0;
    expectInvalid([&] { session->commitStep(foreign_sample); }, "attitude sample 1 has step_index 0");

    StepRecords negative = sampleStep(-1, 0);
    expectInvalid([&] { session->commitStep(negative); }, "step -1: step_index is negative");

    StepRecords bad_status = sampleStep(1, 0);
    bad_status.outcome.status = static_cast<StepStatus>(7);
    expectInvalid([&] { session->commitStep(bad_status); }, "step status 7");

    expectInvalid(
        [&] {
            session->appendEvents({{0.0, "", static_cast<EventLevel>(9), "x"}});
        },
        "event level 9");

    EXPECT_TRUE(session->committedStepIndices().empty());
    EXPECT_TRUE(session->allCaptures().empty());
    EXPECT_TRUE(session->events().empty());
}

TEST_F(SessionWriteRules, aHeaderWithABadCalibrationDateCreatesNoFile)
{
    SessionHeader header = sampleHeader();
    header.identity.equipment[1].calibration_due = "2025-02-29";
    const std::string path = pathOf("header.starbench");
    expectInvalid([&] { storage_->create(path, header); },
                  "equipment 'collimator': calibration_due '2025-02-29'");
    EXPECT_FALSE(std::filesystem::exists(path));
    header.identity.equipment[1].calibration_due = "01/12/2025";
    expectInvalid([&] { storage_->create(path, header); }, "is not a date (YYYY-MM-DD)");
    header.identity.equipment[1].calibration_due = "";
    EXPECT_TRUE(storage_->create(path, header)->header().identity.equipment[1].calibration_due.empty());
}

TEST_F(SessionWriteRules, anEmptyAnalysisProcedureIsRefused)
{
    auto session = storage_->create(pathOf("analysis.starbench"), sampleHeader());
    expectInvalid([&] { session->addAnalysis({}); }, "procedure is empty");
    EXPECT_TRUE(session->analyses().empty());
}

} // namespace
} // namespace starbench
