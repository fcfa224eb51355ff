#include "session_test_support.h"

#include <gtest/gtest.h>
#include <limits>
#include <map>
#include <stdexcept>

namespace starbench {
namespace {

using session_testing::sameDouble;
using session_testing::sampleHeader;
using session_testing::sampleStep;

class SessionCentroidRead : public session_testing::SessionTest {};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Steps committed out of order, with window images, lost captures, a step without any
// capture: the bounded read gives each step once, in step order, with exactly the
// centroids, energies and flags that the whole records hold.
TEST_F(SessionCentroidRead, visitsEveryStepInOrderWithTheCentroidsOfItsRecords)
{
    {
        auto session = storage_->create(pathOf("visit.starbench"), sampleHeader());
        StepRecords imaged = sampleStep(3, 4);
        for (CaptureRecord &c : imaged.captures) {
            c.window_x = 10;
            c.window_y = 20;
            c.window_width = 3;
            c.window_height = 2;
            c.window_pixels = {1, 2, 3, 65535, 0, 7};
        }
        imaged.captures[1].flags = kCaptureLost;
        imaged.captures[1].x_px = kNaN;
        imaged.captures[1].y_px = kNaN;
        imaged.captures[2].flags = kCaptureSaturated | kCaptureEdge;
        session->commitStep(imaged);
        session->commitStep(sampleStep(0, 3));
        StepRecords empty = sampleStep(1, 0);
        empty.outcome.status = StepStatus::Skipped;
        session->commitStep(empty);
        session->commitStep(sampleStep(2, 5));
        session->close();
    }
    auto session = storage_->open(pathOf("visit.starbench"), SessionOpenMode::ReadOnly);
    ASSERT_TRUE(session->integrity().verified) << session->integrity().problem;

    std::map<int, std::vector<CaptureRecord>> expected;
    for (CaptureRecord &c : session->allCaptures())
        expected[c.step_index].push_back(std::move(c));

    std::vector<int> visited;
    session->forEachStepCentroids([&](int step_index, std::span<const CaptureCentroid> captures) {
        visited.push_back(step_index);
        const std::vector<CaptureRecord> &records = expected.at(step_index);
        ASSERT_EQ(captures.size(), records.size()) << "step " << step_index;
        for (std::size_t k = 0; k < captures.size(); ++k) {
            SCOPED_TRACE("step " + std::to_string(step_index) + " capture " + std::to_string(k));
            EXPECT_EQ(captures[k].step_index, step_index);
            EXPECT_EQ(captures[k].capture_index, records[k].capture_index);
            EXPECT_TRUE(sameDouble(captures[k].x_px, records[k].x_px));
            EXPECT_TRUE(sameDouble(captures[k].y_px, records[k].y_px));
            EXPECT_TRUE(sameDouble(captures[k].energy_adu, records[k].energy_adu));
            EXPECT_EQ(captures[k].flags, records[k].flags);
            EXPECT_TRUE(sameDouble(captures[k].timestamp_s, records[k].timestamp_s));
        }
    });
    EXPECT_EQ(visited, (std::vector<int>{0, 2, 3})) << "step 1 has no capture and is not visited";
}

// The one-at-a-time read an export uses gives every whole record (window image, truth,
// lost ones) of every step in step, then capture order, as the per-step read does.
TEST_F(SessionCentroidRead, forEachCaptureGivesEveryRecordInStepThenCaptureOrder)
{
    {
        auto session = storage_->create(pathOf("each.starbench"), sampleHeader());
        StepRecords imaged = sampleStep(2, 3);
        imaged.captures[0].window_width = 2;
        imaged.captures[0].window_height = 1;
        imaged.captures[0].window_pixels = {9, 65535};
        imaged.captures[1].flags = kCaptureLost;
        imaged.captures[1].x_px = kNaN;
        imaged.captures[2].truth = CaptureTruthRecord{1.5, 2.5, 0.25, -0.5};
        session->commitStep(imaged);
        session->commitStep(sampleStep(0, 2));
        session->commitStep(sampleStep(1, 4));
        session->close();
    }
    auto session = storage_->open(pathOf("each.starbench"), SessionOpenMode::ReadOnly);
    std::vector<CaptureRecord> expected;
    for (int step = 0; step <= 2; ++step)
        for (CaptureRecord &c : session->captures(step))
            expected.push_back(std::move(c));
    ASSERT_EQ(expected.size(), 9u);
    std::size_t k = 0;
    session->forEachCapture([&](const CaptureRecord &c) {
        ASSERT_LT(k, expected.size());
        const CaptureRecord &e = expected[k++];
        SCOPED_TRACE("capture " + std::to_string(k - 1));
        EXPECT_EQ(c.step_index, e.step_index);
        EXPECT_EQ(c.capture_index, e.capture_index);
        EXPECT_TRUE(sameDouble(c.x_px, e.x_px));
        EXPECT_TRUE(sameDouble(c.y_px, e.y_px));
        EXPECT_EQ(c.flags, e.flags);
        EXPECT_EQ(c.window_pixels, e.window_pixels);
        EXPECT_EQ(c.truth.has_value(), e.truth.has_value());
    });
    EXPECT_EQ(k, expected.size());
    EXPECT_EQ(expected.front().step_index, 0);
    EXPECT_EQ(expected.back().step_index, 2);
    EXPECT_EQ(expected.back().window_pixels.size(), 0u);
    EXPECT_EQ(expected[6].window_pixels, (std::vector<std::uint16_t>{9, 65535}));
}

TEST_F(SessionCentroidRead, aVisitorThatThrowsStopsTheRead)
{
    {
        auto session = storage_->create(pathOf("stop.starbench"), sampleHeader());
        for (int step = 0; step < 4; ++step)
            session->commitStep(sampleStep(step, 2));
        session->close();
    }
    auto session = storage_->open(pathOf("stop.starbench"), SessionOpenMode::ReadOnly);
    int calls = 0;
    EXPECT_THROW(session->forEachStepCentroids([&](int step_index, std::span<const CaptureCentroid>) {
        ++calls;
        if (step_index == 1)
            throw std::runtime_error("enough");
    }),
                 std::runtime_error);
    EXPECT_EQ(calls, 2);
    // The session reads on afterwards.
    int steps = 0;
    session->forEachStepCentroids([&](int, std::span<const CaptureCentroid>) { ++steps; });
    EXPECT_EQ(steps, 4);
}

} // namespace
} // namespace starbench
