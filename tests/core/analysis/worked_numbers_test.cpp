// The worked numbers of the method (METHOD.md, "Worked numbers every implementation
// must reproduce") that need no bench: the pixel angle, TE and HSFE from 3 sigma in
// pixels, their root-sum-square combination and the N-star scaling.
#include "core/analysis/error_budget.h"
#include "core/units/pixel_scale.h"

#include <gtest/gtest.h>
#include <limits>

namespace starbench {
namespace {

const PixelScale kPaperScale = PixelScale::fromPixelAngle(Angle::arcseconds(35.2));

TEST(WorkedNumbers, pixelAngleOfTwentyDegreesOver2048Pixels)
{
    const PixelScale scale = PixelScale::fromFieldOfView(Angle::degrees(20.0), 2048);
    EXPECT_NEAR(scale.pixelAngle().inArcseconds(), 35.15625, 1e-9);
}

TEST(WorkedNumbers, singleStarTemporalErrorFromThreeSigmaInPixels)
{
    EXPECT_NEAR(kPaperScale.toAngle(0.015).inArcseconds(), 0.528, 1e-9);
    EXPECT_NEAR(kPaperScale.toAngle(0.023).inArcseconds(), 0.81, 5e-4); // 0.8096
}

TEST(WorkedNumbers, thirteenStarTemporalErrorIsSingleStarOverRootThirteen)
{
    const AxisErrors te = scaleToStarCount(AxisErrors{Angle::arcseconds(0.528), Angle::arcseconds(0.81)}, 13);
    // The paper prints 0.1467" / 0.2249"; 0.528 / sqrt(13) = 0.14644 and 0.81 / sqrt(13) = 0.22465.
    EXPECT_NEAR(te.x.inArcseconds(), 0.1467, 5e-4);
    EXPECT_NEAR(te.y.inArcseconds(), 0.2249, 5e-4);
    EXPECT_NEAR(te.x.inArcseconds(), 0.528 / std::sqrt(13.0), 1e-12);
}

TEST(WorkedNumbers, highSpatialFrequencyErrorFromThreeSigmaInPixels)
{
    EXPECT_NEAR(kPaperScale.toAngle(0.017).inArcseconds(), 0.5984, 1e-9);
    EXPECT_NEAR(kPaperScale.toAngle(0.019).inArcseconds(), 0.6688, 1e-9);
}

TEST(WorkedNumbers, combinedSingleStarErrorIsRootSumSquare)
{
    const AxisErrors te{Angle::arcseconds(0.528), Angle::arcseconds(0.81)};
    const AxisErrors hsfe{Angle::arcseconds(0.5984), Angle::arcseconds(0.6688)};
    const AxisErrors lsfe{Angle::arcseconds(2.23), Angle::arcseconds(2.25)};
    const AxisErrors combined = combineSingleStar(te, hsfe, lsfe);
    EXPECT_NEAR(combined.x.inArcseconds(), 2.37, 0.005);
    EXPECT_NEAR(combined.y.inArcseconds(), 2.48, 0.005);
}

TEST(WorkedNumbers, nineStarErrorIsCombinedOverThree)
{
    const AxisErrors nine = scaleToStarCount(AxisErrors{Angle::arcseconds(2.37), Angle::arcseconds(2.48)}, 9);
    EXPECT_NEAR(nine.x.inArcseconds(), 0.79, 0.005);
    EXPECT_NEAR(nine.y.inArcseconds(), 0.83, 0.005);
}

TEST(WorkedNumbers, combinationWithIntervalsKeepsThePapersValues)
{
    // The paper's figures carry no sample counts: taken as exact, the interval-carrying
    // combination must give the same numbers as the plain one, with collapsed intervals.
    const double exact = std::numeric_limits<double>::infinity();
    auto paper = [&](double arcsec) { return makeErrorFigure(Angle::arcseconds(arcsec), exact); };
    const AxisErrorFigures te{paper(0.528), paper(0.81)};
    const AxisErrorFigures hsfe{paper(0.5984), paper(0.6688)};
    const AxisErrorFigures lsfe{paper(2.23), paper(2.25)};
    const AxisErrorFigures single = combineSingleStar(te, hsfe, lsfe);
    const AxisErrorFigures nine = scaleToStarCount(single, 9);
    EXPECT_NEAR(single.x.three_sigma.inArcseconds(), 2.37, 0.005);
    EXPECT_NEAR(single.y.three_sigma.inArcseconds(), 2.48, 0.005);
    EXPECT_NEAR(nine.x.three_sigma.inArcseconds(), 0.79, 0.005);
    EXPECT_NEAR(nine.y.three_sigma.inArcseconds(), 0.83, 0.005);
    EXPECT_DOUBLE_EQ(nine.y.interval_arcsec.lower, nine.y.three_sigma.inArcseconds());
    EXPECT_NEAR(scaleToStarCount(te, 13).x.three_sigma.inArcseconds(), 0.1464, 5e-5);
}

TEST(ErrorBudget, rejectsAStarCountBelowOne)
{
    EXPECT_THROW(scaleToStarCount(Angle::arcseconds(1.0), 0), std::invalid_argument);
}

TEST(PixelScale, rejectsImpossibleFieldsOfView)
{
    EXPECT_THROW(PixelScale::fromFieldOfView(Angle::degrees(0.0), 2048), std::invalid_argument);
    EXPECT_THROW(PixelScale::fromFieldOfView(Angle::degrees(200.0), 2048), std::invalid_argument);
    EXPECT_THROW(PixelScale::fromFieldOfView(Angle::degrees(20.0), 0), std::invalid_argument);
    EXPECT_THROW(PixelScale::fromPixelAngle(Angle::arcseconds(-1.0)), std::invalid_argument);
}

TEST(Angle, convertsBetweenUnits)
{
    EXPECT_NEAR(Angle::degrees(1.0).inArcseconds(), 3600.0, 1e-9);
    EXPECT_NEAR(Angle::arcseconds(3600.0).inDegrees(), 1.0, 1e-12);
    EXPECT_NEAR(Angle::degrees(180.0).inRadians(), std::numbers::pi, 1e-15);
    EXPECT_LT(Angle::arcseconds(1.0), Angle::arcseconds(2.0));
    EXPECT_NEAR((Angle::degrees(1.0) / Angle::arcseconds(1.0)), 3600.0, 1e-9);
}

} // namespace
} // namespace starbench
