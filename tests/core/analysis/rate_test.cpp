#include "core/analysis/rate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace starbench {
namespace {

// A sweep of `n` captures whose errors are a static bias, the lag along the motion and
// Gaussian noise of `sigma_arcsec`; `valid_share` of them tracked.
RateSweepData sweep(double rate, const std::string &axis, double dx, double dy, double lag_s, double bias_x,
                    double bias_y, double sigma_arcsec, int n, double valid_share, std::mt19937_64 &engine)
{
    std::normal_distribution<double> noise(0.0, sigma_arcsec);
    RateSweepData s;
    s.rate_deg_s = rate;
    s.axis = axis;
    s.direction_x = dx;
    s.direction_y = dy;
    s.star_speed_arcsec_s = rate * 3600.0;
    const int valid = static_cast<int>(std::lround(valid_share * n));
    for (int k = 0; k < n; ++k) {
        RateCapture c;
        if (k < valid) {
            c.valid = true;
            c.along_deg = -1.0 + 2.0 * k / n;
            c.error_x_arcsec = bias_x - s.star_speed_arcsec_s * dx * lag_s + noise(engine);
            c.error_y_arcsec = bias_y - s.star_speed_arcsec_s * dy * lag_s + noise(engine);
        }
        s.captures.push_back(c);
    }
    return s;
}

TEST(RateAnalysis, theLagIsTheSlopeOfTheErrorAgainstRateBesideEachAxissBias)
{
    std::mt19937_64 engine(5);
    std::vector<RateSweepData> sweeps;
    const double lag_s = 0.012;
    for (double rate : {0.1, 0.5, 1.0, 2.0}) {
        sweeps.push_back(sweep(rate, "azimuth", 1.0, 0.0, lag_s, 3.0, -1.0, 0.5, 50, 1.0, engine));
        sweeps.push_back(sweep(rate, "tilt", 0.0, -1.0, lag_s, -2.0, 4.0, 0.5, 50, 1.0, engine));
    }
    const RateResult r = analyseRate(sweeps);
    // 400 captures, 800 rows, sigma 0.5": the slope is known to a few microseconds.
    EXPECT_NEAR(r.lag_ms, 12.0, 0.02);
    EXPECT_LT(r.lag_interval_ms.lower, 12.0);
    EXPECT_GT(r.lag_interval_ms.upper, 12.0);
    EXPECT_LT(r.lag_interval_ms.upper - r.lag_interval_ms.lower, 0.05);
    EXPECT_EQ(r.lag_degrees_of_freedom, 800 - 5);
    ASSERT_EQ(r.rates.size(), 8u);
    EXPECT_EQ(r.rates[0].axis, "azimuth");
    EXPECT_DOUBLE_EQ(r.rates[0].rate_deg_s, 0.1);
    EXPECT_EQ(r.rates[4].axis, "tilt");
    // The mean lag along the motion at 2 deg/s: 7200"/s x 12 ms = 86.4", less the bias along it.
    EXPECT_NEAR(r.rates[3].mean_lag_arcsec, 86.4 - 3.0, 0.3);
    EXPECT_NEAR(r.rates[7].mean_lag_arcsec, 86.4 + 4.0, 0.3);
    // 3 sigma of the noise about each sweep's line.
    for (const RateAtAxis &at : r.rates) {
        EXPECT_NEAR(at.noise_x_arcsec, 1.5, 0.35) << at.axis << at.rate_deg_s;
        EXPECT_NEAR(at.noise_y_arcsec, 1.5, 0.35) << at.axis << at.rate_deg_s;
        EXPECT_EQ(at.noise_degrees_of_freedom, 48);
    }
    EXPECT_FALSE(r.tracking_loss_deg_s);
    EXPECT_EQ(r.tracking[0].note, "not lost up to 2 deg/s");
}

TEST(RateAnalysis, aLagWithOneSpeedAndDirectionCannotBeToldFromTheBias)
{
    std::mt19937_64 engine(6);
    const RateResult r = analyseRate({sweep(1.0, "azimuth", 1.0, 0.0, 0.01, 0.0, 0.0, 0.5, 30, 1.0, engine)});
    EXPECT_TRUE(std::isnan(r.lag_ms));
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.front().find("cannot be told from the static error"), std::string::npos);
    // Two directions at one speed separate them.
    const RateResult both = analyseRate({sweep(1.0, "azimuth", 1.0, 0.0, 0.01, 2.0, 0.0, 0.5, 30, 1.0, engine),
                                         sweep(1.0, "azimuth", -1.0, 0.0, 0.01, 2.0, 0.0, 0.5, 30, 1.0, engine)});
    EXPECT_NEAR(both.lag_ms, 10.0, 0.1);
}

TEST(RateAnalysis, trackingIsLostWhereTheValidShareFallsBelowTheThresholdInterpolated)
{
    std::mt19937_64 engine(7);
    std::vector<RateSweepData> sweeps;
    const std::vector<std::pair<double, double>> shares{{0.5, 1.0}, {1.0, 0.9}, {2.0, 0.7}, {4.0, 0.1}, {8.0, 0.6}};
    for (const auto &[rate, share] : shares)
        sweeps.push_back(sweep(rate, "both", std::sqrt(0.5), std::sqrt(0.5), 0.0, 0.0, 0.0, 0.5, 20, share, engine));
    sweeps.push_back(sweep(0.5, "tilt", 0.0, 1.0, 0.0, 0.0, 0.0, 0.5, 20, 0.4, engine));
    RateOptions options;
    options.tracking_threshold = 0.5;
    const RateResult r = analyseRate(sweeps, options);
    ASSERT_EQ(r.tracking.size(), 2u);
    // Between 2 (0.7) and 4 deg/s (0.1): 2 + (0.7 - 0.5) / 0.6 x 2; the later recovery does not count.
    ASSERT_TRUE(r.tracking[0].rate_deg_s);
    EXPECT_NEAR(*r.tracking[0].rate_deg_s, 2.0 + 2.0 / 3.0, 1e-12);
    EXPECT_EQ(r.tracking[0].note, "lost between 2 and 4 deg/s");
    ASSERT_TRUE(r.tracking[1].rate_deg_s);
    EXPECT_EQ(*r.tracking[1].rate_deg_s, 0.5);
    EXPECT_EQ(r.tracking[1].note, "lost at the slowest rate, 0.5 deg/s");
    ASSERT_TRUE(r.tracking_loss_deg_s);
    EXPECT_EQ(*r.tracking_loss_deg_s, 0.5);
    EXPECT_EQ(r.rates[3].valid, 2);
    EXPECT_DOUBLE_EQ(r.rates[3].valid_share, 0.1);
}

TEST(RateAnalysis, badInputIsRefusedNamingWhatIsWrong)
{
    std::mt19937_64 engine(8);
    const auto refused = [](const std::vector<RateSweepData> &sweeps, const std::string &what, RateOptions o = {}) {
        try {
            analyseRate(sweeps, o);
            ADD_FAILURE() << "accepted: " << what;
        } catch (const std::invalid_argument &e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    refused({}, "no sweeps");
    RateSweepData s = sweep(1.0, "azimuth", 1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 5, 1.0, engine);
    RateSweepData bad = s;
    bad.rate_deg_s = 0.0;
    refused({bad}, "sweep 0: rate must be a positive number, got 0");
    bad = s;
    bad.direction_x = 0.5;
    refused({bad}, "the direction must be a unit vector");
    bad = s;
    bad.captures.clear();
    refused({bad}, "sweep 0 has no captures");
    bad = s;
    bad.captures[2].error_x_arcsec = NAN;
    refused({bad}, "a valid capture has a non-finite error");
    RateOptions o;
    o.tracking_threshold = 1.0;
    refused({s}, "a threshold or level must be in (0, 1), got 1", o);
}

} // namespace
} // namespace starbench
