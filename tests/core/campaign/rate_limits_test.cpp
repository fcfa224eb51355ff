#include "core/campaign/campaign_checks.h"
#include "core/campaign/campaign_json.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace starbench {
namespace {

CampaignResult resultWithRates(bool lost)
{
    CampaignResult r;
    r.procedure = "rate";
    RateResult rate;
    for (const char *axis : {"azimuth", "tilt"})
        for (double w : {0.5, 1.0, 2.0}) {
            RateAtAxis a;
            a.axis = axis;
            a.rate_deg_s = w;
            a.samples = a.valid = 20;
            a.valid_share = 1.0;
            // The tilt sweeps are the noisier in x, the azimuth ones in y.
            a.noise_x_arcsec = (std::string(axis) == "tilt" ? 2.0 : 1.0) * w;
            a.noise_y_arcsec = (std::string(axis) == "azimuth" ? 3.0 : 1.0) * w;
            rate.rates.push_back(a);
        }
    rate.lag_ms = -4.5;
    rate.lag_interval_ms = {-4.7, -4.3, 0.95};
    if (lost)
        rate.tracking_loss_deg_s = 1.6;
    r.rate = rate;
    return r;
}

const ResultFigure *figure(const std::vector<ResultFigure> &figures, const std::string &quantity)
{
    const auto it = std::find_if(figures.begin(), figures.end(), [&](const ResultFigure &f) { return f.quantity == quantity; });
    return it == figures.end() ? nullptr : &*it;
}

TEST(RateLimits, eachRatesNoiseTheLagAndTheTrackingLossAreFiguresWithTheirTerms)
{
    const std::vector<ResultFigure> figures = resultFigures(resultWithRates(true));
    const ResultFigure *x = figure(figures, "rate.noise.x@1deg_s");
    ASSERT_NE(x, nullptr);
    EXPECT_DOUBLE_EQ(x->value_arcsec, 2.0);  // the noisier axis at 1 deg/s
    EXPECT_EQ(x->level, SigmaLevel::Three);
    const ResultFigure *y = figure(figures, "rate.noise.y@0.5deg_s");
    ASSERT_NE(y, nullptr);
    EXPECT_DOUBLE_EQ(y->value_arcsec, 1.5);
    const ResultFigure *lag = figure(figures, "rate.latency_ms");
    ASSERT_NE(lag, nullptr);
    EXPECT_DOUBLE_EQ(lag->value_arcsec, -4.5);
    EXPECT_STREQ(lag->unit, "ms");
    const ResultFigure *loss = figure(figures, "rate.tracking_loss_deg_s");
    ASSERT_NE(loss, nullptr);
    EXPECT_DOUBLE_EQ(loss->value_arcsec, 1.6);
    EXPECT_TRUE(loss->at_least);
    EXPECT_STREQ(loss->unit, "deg/s");
    // Never lost: the fastest rate tested, which tracking held.
    const std::vector<ResultFigure> never_lost = resultFigures(resultWithRates(false));
    const ResultFigure *held = figure(never_lost, "rate.tracking_loss_deg_s");
    ASSERT_NE(held, nullptr);
    EXPECT_DOUBLE_EQ(held->value_arcsec, 2.0);
    EXPECT_EQ(held->label, "tracking held up to, deg/s");
}

TEST(RateLimits, theLagIsBoundedInSizeTheTrackingLossFromBelowAndTheyKeepTheirUnitsStored)
{
    CampaignResult r = resultWithRates(true);
    const std::vector<SpecificationCheck> checks = checkSpecification(
        r, {{"rate.latency_ms", 5.0}, {"rate.tracking_loss_deg_s", 2.0}, {"rate.noise.x@2deg_s", 3.0}});
    ASSERT_EQ(checks.size(), 3u);
    for (const SpecificationCheck &c : checks) {
        if (c.quantity == "rate.latency_ms") {
            EXPECT_TRUE(c.pass);  // |-4.5| <= 5
            EXPECT_STREQ(c.unit, "ms");
        } else if (c.quantity == "rate.tracking_loss_deg_s") {
            EXPECT_FALSE(c.pass);  // lost at 1.6, below 2
            EXPECT_TRUE(c.at_least);
        } else {
            EXPECT_DOUBLE_EQ(c.value_arcsec, 4.0);
            EXPECT_FALSE(c.pass);
        }
    }
    r.checks = checks;
    const StoredResult stored = storedResultFromJson(campaignResultToJson(r, "1", "2026-01-01T00:00:00Z"));
    ASSERT_EQ(stored.checks.size(), 3u);
    for (const SpecificationCheck &c : stored.checks) {
        if (c.quantity == "rate.tracking_loss_deg_s") {
            EXPECT_STREQ(c.unit, "deg/s");
        } else if (c.quantity == "rate.latency_ms") {
            EXPECT_STREQ(c.unit, "ms");
        }
    }
    const ResultFigure *lag = figure(stored.figures, "rate.latency_ms");
    ASSERT_NE(lag, nullptr);
    EXPECT_STREQ(lag->unit, "ms");
}

TEST(RateLimits, aMisspelledRateQuantityIsRefusedByName)
{
    EXPECT_FALSE(limitRefusal("rate.noise.x@1deg_s"));
    EXPECT_FALSE(limitRefusal("rate.noise.y@0.05deg_s"));
    EXPECT_FALSE(limitRefusal("rate.latency_ms"));
    EXPECT_TRUE(limitRefusal("rate.noise.z@1deg_s"));
    EXPECT_TRUE(limitRefusal("rate.noise.x@1"));
    EXPECT_TRUE(limitRefusal("rate.latency"));
    EXPECT_EQ(quantityLevel("rate.noise.x@1deg_s", AnalysisOptions{}), SigmaLevel::Three);
    EXPECT_EQ(quantityLevel("rate.latency_ms", AnalysisOptions{}), SigmaLevel::Mean);
}

} // namespace
} // namespace starbench
