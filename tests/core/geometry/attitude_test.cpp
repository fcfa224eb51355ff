#include "core/geometry/attitude.h"

#include <cmath>
#include <Eigen/Dense>
#include "support/expect_invalid.h"

#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench {
namespace {

Eigen::Quaterniond rotationAbout(const Eigen::Vector3d &axis, Angle angle)
{
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle.inRadians(), axis.normalized()));
}

// A rotation by the small-angle error (x, y, z) about the sensor axes.
Eigen::Quaterniond smallRotation(Angle x, Angle y, Angle z)
{
    const Eigen::Vector3d theta(x.inRadians(), y.inRadians(), z.inRadians());
    const double angle = theta.norm();
    return angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle))
                       : Eigen::Quaterniond::Identity();
}

// A unit vector perturbed by isotropic Gaussian noise in the plane perpendicular to it.
Eigen::Vector3d perturbed(const Eigen::Vector3d &v, double sigma_rad, std::mt19937_64 &rng)
{
    std::normal_distribution<double> noise(0.0, sigma_rad);
    const Eigen::Vector3d e1 = v.unitOrthogonal();
    const Eigen::Vector3d e2 = v.cross(e1);
    return (v + noise(rng) * e1 + noise(rng) * e2).normalized();
}

std::vector<Eigen::Vector3d> fieldStars(int count, std::mt19937_64 &rng)
{
    std::uniform_real_distribution<double> across(-0.17, 0.17); // +-10 deg
    std::vector<Eigen::Vector3d> stars;
    for (int i = 0; i < count; ++i) {
        const double x = across(rng);
        stars.push_back(Eigen::Vector3d(x, across(rng), 1.0).normalized());
    }
    return stars;
}

const Eigen::Quaterniond kSomeAttitude = rotationAbout({0.3, -0.5, 0.8}, Angle::degrees(37.0)) *
                                         rotationAbout({1.0, 0.0, 0.0}, Angle::degrees(-12.0));

TEST(Attitude, mapsReferenceDirectionsIntoTheSensorFrame)
{
    // A +90 deg rotation about Z takes the reference X axis onto the sensor's Y axis.
    const Eigen::Quaterniond q = rotationAbout(Eigen::Vector3d::UnitZ(), Angle::degrees(90.0));
    EXPECT_LT((q * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
}

TEST(Attitude, writesScalarFirstWithNonNegativeScalar)
{
    const Eigen::Quaterniond q(-0.5, 0.5, -0.5, 0.5); // w is negative
    const auto wxyz = toScalarFirst(q);
    EXPECT_DOUBLE_EQ(wxyz[0], 0.5);
    EXPECT_DOUBLE_EQ(wxyz[1], -0.5);
    EXPECT_DOUBLE_EQ(wxyz[3], -0.5);
    const Eigen::Quaterniond back =
        fromScalarFirst({2.0 * wxyz[0], 2.0 * wxyz[1], 2.0 * wxyz[2], 2.0 * wxyz[3]});
    EXPECT_NEAR(back.angularDistance(q), 0.0, 1e-12);
    EXPECT_THROW(fromScalarFirst({0.0, 0.0, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(fromScalarFirst({std::nan(""), 0.0, 0.0, 1.0}), std::invalid_argument);
}

TEST(Attitude, errorIsTheRotationAboutTheSensorAxes)
{
    const Eigen::Quaterniond disturbed =
        smallRotation(Angle::arcseconds(3.0), Angle::arcseconds(-7.0), Angle::arcseconds(20.0)) *
        kSomeAttitude;
    const AttitudeError e = attitudeError(disturbed, kSomeAttitude);
    EXPECT_NEAR(e.x.inArcseconds(), 3.0, 1e-6);
    EXPECT_NEAR(e.y.inArcseconds(), -7.0, 1e-6);
    EXPECT_NEAR(e.z.inArcseconds(), 20.0, 1e-6);
    // -q is the same attitude: the error must not jump by a full turn.
    Eigen::Quaterniond flipped = disturbed;
    flipped.coeffs() = -flipped.coeffs();
    EXPECT_NEAR(attitudeError(flipped, kSomeAttitude).z.inArcseconds(), 20.0, 1e-6);
}

TEST(Attitude, meanAttitudeIgnoresQuaternionSignAndRecoversTheCentre)
{
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise_arcsec(0.0, 5.0);
    std::vector<Eigen::Quaterniond> series;
    for (int i = 0; i < 2000; ++i) {
        Eigen::Quaterniond q =
            smallRotation(Angle::arcseconds(noise_arcsec(rng)), Angle::arcseconds(noise_arcsec(rng)),
                          Angle::arcseconds(noise_arcsec(rng))) *
            kSomeAttitude;
        if (i % 2 == 1)
            q.coeffs() = -q.coeffs();
        series.push_back(q);
    }
    const AttitudeErrorSeries about_mean = attitudeErrorsAboutMean(series);
    // The mean of 2000 samples of 5" noise lies within ~0.11" (1 sigma) of the centre.
    EXPECT_LT(Angle::radians(about_mean.mean.angularDistance(kSomeAttitude)).inArcseconds(), 0.6);
    double mean_x_arcsec = 0.0;
    for (const auto &e : about_mean.errors)
        mean_x_arcsec += e.x.inArcseconds() / 2000.0;
    EXPECT_NEAR(mean_x_arcsec, 0.0, 1e-3); // errors about the mean average to zero
    EXPECT_EQ(about_mean.errors.size(), 2000u);
    EXPECT_THROW(meanAttitude({}), std::invalid_argument);
}

TEST(QMethod, recoversAKnownRotationExactlyWithoutNoise)
{
    std::mt19937_64 rng(5);
    const std::vector<Eigen::Vector3d> sensor = fieldStars(6, rng);
    std::vector<StarObservation> stars;
    for (const auto &b : sensor)
        stars.push_back({b, kSomeAttitude.conjugate() * b, 1.0 + static_cast<double>(stars.size())});
    const QMethodSolution solution = solveQMethod(stars);
    EXPECT_LT(Angle::radians(solution.attitude.angularDistance(kSomeAttitude)).inArcseconds(), 1e-6);
    EXPECT_LT(solution.loss, 1e-20);
    EXPECT_GE(solution.attitude.w(), 0.0);
}

TEST(QMethod, errorsFollowThePredictedCovarianceWithNoise)
{
    std::mt19937_64 rng(17);
    const std::vector<Eigen::Vector3d> sensor = fieldStars(10, rng);
    const Angle sigma = Angle::arcseconds(5.0);
    const Eigen::Matrix3d predicted = attitudeErrorCovarianceRad2(sensor, sigma);
    constexpr int kTrials = 2000;
    Eigen::Matrix3d sample = Eigen::Matrix3d::Zero();
    double mean_mahalanobis = 0.0;
    for (int t = 0; t < kTrials; ++t) {
        std::vector<StarObservation> stars;
        for (const auto &b : sensor)
            stars.push_back({perturbed(b, sigma.inRadians(), rng), kSomeAttitude.conjugate() * b, 1.0});
        const AttitudeError e = attitudeError(solveQMethod(stars).attitude, kSomeAttitude);
        const Eigen::Vector3d theta(e.x.inRadians(), e.y.inRadians(), e.z.inRadians());
        sample += theta * theta.transpose() / kTrials;
        mean_mahalanobis += theta.dot(predicted.inverse() * theta) / kTrials;
    }
    // Each diagonal variance from 2000 trials has a relative standard error of ~3 %.
    for (int k = 0; k < 3; ++k)
        EXPECT_NEAR(sample(k, k) / predicted(k, k), 1.0, 0.1) << "axis " << k;
    // theta^T P^-1 theta is chi-square with 3 dof: mean 3, standard error 0.055.
    EXPECT_NEAR(mean_mahalanobis, 3.0, 0.2);
    // Roll about the boresight is far weaker than the cross-axis terms for a 20 deg field.
    EXPECT_GT(predicted(2, 2), 10.0 * predicted(0, 0));
}

using testing_support::expectInvalid;

TEST(QMethod, rejectsBadInputNamingTheProblem)
{
    const Eigen::Vector3d a = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d b = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
    const std::vector<StarObservation> one{{a, a, 1.0}};
    expectInvalid([&] { solveQMethod(one); }, "at least 2 stars");
    const std::vector<StarObservation> collinear{{a, a, 1.0}, {-a, -a, 1.0}, {2.0 * a, a, 1.0}};
    expectInvalid([&] { solveQMethod(collinear); }, "collinear");
    const std::vector<StarObservation> zero_weight{{a, a, 1.0}, {b, b, 0.0}};
    expectInvalid([&] { solveQMethod(zero_weight); }, "star 1 weight");
    const std::vector<StarObservation> nan_vector{{a, a, 1.0},
                                                  {Eigen::Vector3d(std::nan(""), 0.0, 1.0), b, 1.0}};
    expectInvalid([&] { solveQMethod(nan_vector); }, "star 1 sensor direction");
    const std::vector<StarObservation> zero_reference{{a, Eigen::Vector3d::Zero(), 1.0}, {b, b, 1.0}};
    expectInvalid([&] { solveQMethod(zero_reference); }, "star 0 reference direction");
}

TEST(AttitudeCovariance, rejectsBadInputNamingTheProblem)
{
    const std::vector<Eigen::Vector3d> two{Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0.1, 0.0, 1.0)};
    const std::vector<Eigen::Vector3d> collinear{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    expectInvalid([&] { attitudeErrorCovarianceRad2(two, Angle::arcseconds(0.0)); }, "sigma");
    expectInvalid([&] { attitudeErrorCovarianceRad2(two, Angle::arcseconds(std::nan(""))); }, "sigma");
    expectInvalid([&] { attitudeErrorCovarianceRad2(collinear, Angle::arcseconds(1.0)); }, "collinear");
    expectInvalid(
        [&] {
            attitudeErrorCovarianceRad2({two.data(), 1}, Angle::arcseconds(1.0));
        },
        "at least 2");
}

TEST(AttitudeCovariance, isSigmaSquaredOverNAcrossTheAxesForAStarOnTheBoresightPlusRing)
{
    // Stars symmetric about the boresight: the cross-axis variance is sigma^2 / sum(1 - vx^2).
    std::vector<Eigen::Vector3d> stars{Eigen::Vector3d::UnitZ()};
    for (int k = 0; k < 4; ++k) {
        const double phi = k * std::numbers::pi / 2.0;
        stars.push_back(Eigen::Vector3d(0.1 * std::cos(phi), 0.1 * std::sin(phi), 1.0).normalized());
    }
    const Eigen::Matrix3d p = attitudeErrorCovarianceRad2(stars, Angle::radians(1.0));
    double sum_x = 0.0;
    double sum_z = 0.0;
    for (const auto &v : stars) {
        sum_x += 1.0 - v.x() * v.x();
        sum_z += 1.0 - v.z() * v.z();
    }
    EXPECT_NEAR(p(0, 0), 1.0 / sum_x, 1e-12);
    EXPECT_NEAR(p(2, 2), 1.0 / sum_z, 1e-9);
    EXPECT_NEAR(p(0, 1), 0.0, 1e-12);
}

} // namespace
} // namespace starbench
