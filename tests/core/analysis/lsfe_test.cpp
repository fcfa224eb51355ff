#include "core/analysis/lsfe.h"

#include "spatial_synthetic.h"

#include <cmath>
#include <cstdio>
#include <Eigen/QR>
#include <functional>
#include <gtest/gtest.h>
#include <limits>
#include <stdexcept>

namespace starbench {
namespace {

using synthetic::InjectedError;
using synthetic::injectedError;
using synthetic::kNominalCamera;
using synthetic::kScale;
using synthetic::makeGrid;
using synthetic::nominalPinhole;
using synthetic::sampleStd;

const LsfeInstrument kInstrument{kNominalCamera, kScale};
// 0.1 px of radial error at the half width (0.28 px in the corners) and a focal-plane
// tilt of 0.03 px: arcsecond-level angular errors.
const synthetic::SyntheticDistortion kDistortion{0.1, 0.03};
constexpr double kNoisePx = 0.02;

PinholeCamera misalignedTruth()
{
    PinholeCamera truth = nominalPinhole();
    truth.focal_length_px *= 1.002;
    truth.principal_point_px += Eigen::Vector2d(0.8, -0.6);
    truth.mounting_rotation_rad = Eigen::Vector3d::Constant(Angle::arcseconds(30.0).inRadians());
    return truth;
}

// The principal point estimated with the rotation: for the grids below, whose camera has a
// principal point off the centre and no distortion of the shape that could mimic it.
LsfeOptions estimatingThePrincipalPoint()
{
    LsfeOptions options;
    options.calibration.principal_point = PrincipalPointMode::Estimated;
    return options;
}

// What calibration cannot take out of the injected distortion, from the truth alone: the
// distortion's pixel displacements at every position, less their least-squares fit by the
// pinhole's six parameters linearised at the true camera (focal length, principal point,
// mounting rotation; finite differences of its projection), seen as angle errors through
// the true camera. Its spread per axis is the LSFE a calibrated analysis should find, and
// the fitted focal-length change is what the estimate should add to the true focal length.
struct Unabsorbed {
    InjectedError error;
    double focal_length_change_px = 0.0;
};

Unabsorbed unabsorbedDistortion(const synthetic::SyntheticGrid &grid, const PinholeCamera &truth)
{
    const auto n = static_cast<Eigen::Index>(grid.table_directions.size());
    const auto perturbed = [&](int parameter, double step) {
        PinholeCamera c = truth;
        if (parameter == 0)
            c.focal_length_px += step;
        else if (parameter <= 2)
            c.principal_point_px(parameter - 1) += step;
        else
            c.mounting_rotation_rad(parameter - 3) += step;
        return c;
    };
    const double steps[6] = {1e-2, 1e-2, 1e-2, 1e-7, 1e-7, 1e-7};
    Eigen::MatrixXd modes(2 * n, 6);
    Eigen::VectorXd displacement(2 * n);
    std::vector<Eigen::Vector2d> ideal(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector3d d = grid.table_directions[static_cast<std::size_t>(i)];
        ideal[static_cast<std::size_t>(i)] = truth.project(truth.toSensor(d));
        displacement.segment<2>(2 * i) = grid.distorted_px[static_cast<std::size_t>(i)] - ideal[static_cast<std::size_t>(i)];
        for (int k = 0; k < 6; ++k) {
            const PinholeCamera plus = perturbed(k, steps[k]);
            const PinholeCamera minus = perturbed(k, -steps[k]);
            modes.block<2, 1>(2 * i, k) =
                (plus.project(plus.toSensor(d)) - minus.project(minus.toSensor(d))) / (2.0 * steps[k]);
        }
    }
    const Eigen::VectorXd fit = modes.colPivHouseholderQr().solve(displacement);
    const Eigen::VectorXd rest = displacement - modes * fit;
    Unabsorbed out;
    out.focal_length_change_px = fit(0);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::Vector2d at = ideal[static_cast<std::size_t>(i)];
        const Eigen::Vector2d e =
            synthetic::tangentErrorArcsec(truth.unproject(at), truth.unproject(at + rest.segment<2>(2 * i)));
        out.error.x_arcsec.push_back(e.x());
        out.error.y_arcsec.push_back(e.y());
    }
    return out;
}

void expectThrowsMentioning(const std::function<void()> &call, const std::string &needle)
{
    try {
        call();
        FAIL() << "expected std::invalid_argument mentioning '" << needle << "'";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
}

void expectIntervalAround(const ConfidenceInterval &interval, Angle value)
{
    EXPECT_LT(interval.lower, value.inArcseconds());
    EXPECT_GT(interval.upper, value.inArcseconds());
    EXPECT_DOUBLE_EQ(interval.level, 0.95);
}

// Amplitude, calibration off: the std over the positions of the injected angle error
// (noise-free centroids against the true, nominal camera), per axis and for the total.
TEST(Lsfe, recoversInjectedDistortionWithCalibrationOff)
{
    const auto grid = makeGrid(5000, 20, nominalPinhole(), kDistortion, kNoisePx, 41);
    const auto truth = injectedError(grid, nominalPinhole());
    LsfeOptions options;
    options.estimate_camera = false;
    const LsfeResult lsfe = analyseLsfe(grid.positions, kInstrument, options);
    EXPECT_FALSE(lsfe.camera_estimated);
    EXPECT_FALSE(lsfe.calibration.has_value());
    const double amplitude_x = sampleStd(truth.x_arcsec);
    const double amplitude_y = sampleStd(truth.y_arcsec);
    const double amplitude_total = sampleStd(truth.total_arcsec);
    EXPECT_GT(amplitude_x, 1.0);  // arcsecond-level, well above the 0.16" noise
    EXPECT_NEAR(lsfe.x.lsfe.inArcseconds(), amplitude_x, 0.05 * amplitude_x);
    EXPECT_NEAR(lsfe.y.lsfe.inArcseconds(), amplitude_y, 0.05 * amplitude_y);
    EXPECT_NEAR(lsfe.total.lsfe.inArcseconds(), amplitude_total, 0.05 * amplitude_total);
    for (const LsfeComponent *c : {&lsfe.total, &lsfe.x, &lsfe.y}) {
        expectIntervalAround(c->lsfe_arcsec, c->lsfe);
        expectIntervalAround(c->sigma_arcsec, c->sigma);
        expectIntervalAround(c->t_arcsec, c->t);
    }
}

// Amplitude, calibration on: the std over the positions of the injected angle error that
// a pinhole camera cannot absorb (the misalignment, the focal-length error and the part
// of the distortion that looks like a change of the camera's parameters go into the
// estimate), computed from the true camera and the injected distortion.
TEST(Lsfe, recoversInjectedDistortionAfterCalibration)
{
    const PinholeCamera truth_camera = misalignedTruth();
    const auto grid = makeGrid(5000, 20, truth_camera, kDistortion, kNoisePx, 42);
    const Unabsorbed unabsorbed = unabsorbedDistortion(grid, truth_camera);
    const InjectedError &truth = unabsorbed.error;
    const LsfeResult lsfe = analyseLsfe(grid.positions, kInstrument, estimatingThePrincipalPoint());
    ASSERT_TRUE(lsfe.calibration.has_value());
    EXPECT_TRUE(lsfe.camera_estimated);
    const double amplitude_x = sampleStd(truth.x_arcsec);
    const double amplitude_y = sampleStd(truth.y_arcsec);
    EXPECT_GT(amplitude_x, 0.5);
    EXPECT_NEAR(lsfe.x.lsfe.inArcseconds(), amplitude_x, 0.05 * amplitude_x);
    EXPECT_NEAR(lsfe.y.lsfe.inArcseconds(), amplitude_y, 0.05 * amplitude_y);
    // The estimated focal length is the true one with the distortion's focal-length part.
    EXPECT_GT(std::fabs(unabsorbed.focal_length_change_px), 0.1);
    EXPECT_NEAR(lsfe.camera.focal_length_px, truth_camera.focal_length_px + unabsorbed.focal_length_change_px, 0.05);
}

// A mounting misalignment of 1 deg about X, Y or Z and a principal point 30 px off the
// centre put the stars up to 100 px from where the nominal camera says; the estimate
// takes them out and the LSFE is the distortion's, as on an aligned sensor.
TEST(Lsfe, recoversInjectedDistortionAtAOneDegreeMisalignmentAndA30PxOffset)
{
    for (int axis = 0; axis < 3; ++axis) {
        SCOPED_TRACE("1 deg about axis " + std::to_string(axis));
        PinholeCamera truth_camera = nominalPinhole();
        truth_camera.principal_point_px += Eigen::Vector2d(30.0, -20.0);
        truth_camera.mounting_rotation_rad(axis) = Angle::degrees(1.0).inRadians();
        const auto grid = makeGrid(2000, 5, truth_camera, kDistortion, kNoisePx, 45 + axis);
        const InjectedError truth = unabsorbedDistortion(grid, truth_camera).error;
        const LsfeResult lsfe = analyseLsfe(grid.positions, kInstrument, estimatingThePrincipalPoint());
        const double amplitude_x = sampleStd(truth.x_arcsec);
        const double amplitude_y = sampleStd(truth.y_arcsec);
        EXPECT_GT(amplitude_x, 0.5);
        EXPECT_NEAR(lsfe.x.lsfe.inArcseconds(), amplitude_x, 0.05 * amplitude_x);
        EXPECT_NEAR(lsfe.y.lsfe.inArcseconds(), amplitude_y, 0.05 * amplitude_y);
        EXPECT_LT(std::fabs(lsfe.x.bias.inArcseconds()), 0.05);
    }
}

TEST(Lsfe, isNearZeroWithoutDistortion)
{
    const auto grid = makeGrid(5000, 20, misalignedTruth(), {}, kNoisePx, 43);
    const LsfeResult lsfe = analyseLsfe(grid.positions, kInstrument, estimatingThePrincipalPoint());
    // The noise of a 20-centroid mean, per axis, as an angle: 0.0045 px = 0.157".
    const double noise_arcsec = kNoisePx / std::sqrt(20.0) * 35.156;
    EXPECT_LT(lsfe.x.lsfe.inArcseconds(), 0.1 * noise_arcsec);
    EXPECT_LT(lsfe.y.lsfe.inArcseconds(), 0.1 * noise_arcsec);
    EXPECT_LT(lsfe.total.lsfe.inArcseconds(), 0.1 * noise_arcsec);
    // Without a surface to find, T is the noise.
    EXPECT_NEAR(lsfe.x.t.inArcseconds(), noise_arcsec, 0.05 * noise_arcsec);
    EXPECT_NEAR(lsfe.y.t.inArcseconds(), noise_arcsec, 0.05 * noise_arcsec);
    EXPECT_NEAR(lsfe.x.bias.inArcseconds(), 0.0, 0.02);
}

TEST(Lsfe, withoutCalibrationTheMisalignmentShowsAsBiasAndLsfe)
{
    const auto grid = makeGrid(2000, 5, misalignedTruth(), {}, kNoisePx, 44);
    LsfeOptions options;
    options.estimate_camera = false;
    const LsfeResult nominal = analyseLsfe(grid.positions, kInstrument, options);
    const LsfeResult calibrated = analyseLsfe(grid.positions, kInstrument, estimatingThePrincipalPoint());
    // 30" about Y and 0.8 px of principal point move every star along X by ~58".
    EXPECT_GT(std::fabs(nominal.x.bias.inArcseconds()), 20.0);
    EXPECT_GT(nominal.x.lsfe.inArcseconds(), 1.0);  // the 0.2 % focal error, up to 2"
    EXPECT_LT(calibrated.x.lsfe.inArcseconds(), 0.1);
    EXPECT_LT(std::fabs(calibrated.x.bias.inArcseconds()), 0.05);
}

// By default (the principal point held: a +-9 deg grid cannot separate it from the
// rotation) a principal point truly c px off shows in the LSFE, as the quadratic
// c (x / f)^2 that the rotation cannot take: about 0.008 c px per axis.
TEST(Lsfe, aHeldPrincipalPointThatIsTrulyOffShowsInTheLsfe)
{
    PinholeCamera truth_camera = nominalPinhole();
    truth_camera.principal_point_px += Eigen::Vector2d(30.0, -20.0);
    const auto grid = makeGrid(2000, 5, truth_camera, {}, kNoisePx, 49);
    const LsfeResult held = analyseLsfe(grid.positions, kInstrument);
    ASSERT_TRUE(held.calibration.has_value());
    EXPECT_FALSE(held.calibration->principal_point_estimated);
    EXPECT_EQ(held.camera.principal_point_px, nominalPinhole().principal_point_px);
    // The rotation took the offset: 30 px / f about Y, 20 px / f about X.
    const double f = nominalPinhole().focal_length_px;
    EXPECT_NEAR(held.camera.mounting_rotation_rad.y(), 30.0 / f, 0.05 * 30.0 / f);
    EXPECT_NEAR(held.camera.mounting_rotation_rad.x(), 20.0 / f, 0.05 * 20.0 / f);
    const double expected_arcsec = 0.008 * 36.0 * 35.156;  // 0.008 c, c = |(30, -20)| px
    std::printf("held principal point 36 px off: LSFE X %.3f Y %.3f arcsec\n", held.x.lsfe.inArcseconds(),
                held.y.lsfe.inArcseconds());
    EXPECT_GT(held.x.lsfe.inArcseconds(), 0.5 * expected_arcsec);
    EXPECT_LT(held.x.lsfe.inArcseconds(), 2.0 * expected_arcsec);
    const LsfeResult estimated = analyseLsfe(grid.positions, kInstrument, estimatingThePrincipalPoint());
    EXPECT_LT(estimated.x.lsfe.inArcseconds(), 0.1);
}

TEST(Lsfe, followsTheMethodFormulas)
{
    const auto grid = makeGrid(600, 8, nominalPinhole(), kDistortion, kNoisePx, 45);
    const LsfeResult lsfe = analyseLsfe(grid.positions, kInstrument);
    ASSERT_EQ(lsfe.total.theta_arcsec.size(), 600u);
    // Step 1: delta = mean over positions of the centroid std, times IFOV. The mean of
    // sample stds of 8 values is c4 = 0.9650 of the true 0.02 px.
    EXPECT_NEAR(lsfe.delta_x.inArcseconds(), 0.9650 * kNoisePx * 35.15625, 0.03 * kNoisePx * 35.15625);
    EXPECT_NEAR(lsfe.delta_y.inArcseconds(), 0.9650 * kNoisePx * 35.15625, 0.03 * kNoisePx * 35.15625);
    // Formula 7: the measured vector is the mean of the M unit vectors.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto &c : grid.positions[5].centroids)
        sum += lsfe.camera.unproject(Eigen::Vector2d(c.x_px, c.y_px));
    EXPECT_NEAR((lsfe.measured_vectors[5] - sum / 8.0).norm(), 0.0, 1e-15);
    for (const LsfeComponent *c : {&lsfe.total, &lsfe.x, &lsfe.y}) {
        double mean = 0.0;
        for (double t : c->theta_arcsec)
            mean += t / 600.0;
        EXPECT_NEAR(c->bias.inArcseconds(), mean, 1e-12);                              // (10)
        EXPECT_NEAR(c->sigma.inArcseconds(), sampleStd(c->theta_arcsec), 1e-12);        // (8)
        EXPECT_NEAR(c->t.inArcseconds(), sampleStd(c->residual_arcsec), 1e-12);         // (11)
        EXPECT_NEAR(c->lsfe.inArcseconds() * c->lsfe.inArcseconds(),                    // (12)
                    c->sigma.inArcseconds() * c->sigma.inArcseconds() - c->t.inArcseconds() * c->t.inArcseconds(),
                    1e-9);
        EXPECT_NEAR(c->theta_arcsec[3] - c->fitted_arcsec[3], c->residual_arcsec[3], 1e-12);  // (9)
    }
    // The total angle is the length of its X and Y components.
    for (std::size_t i = 0; i < 600; i += 50)
        EXPECT_NEAR(lsfe.total.theta_arcsec[i], std::hypot(lsfe.x.theta_arcsec[i], lsfe.y.theta_arcsec[i]), 1e-6);
    EXPECT_EQ(lsfe.surface_coefficient_count, 10);
    EXPECT_GE(lsfe.surface_condition_number, 1.0);
    EXPECT_LT(lsfe.surface_condition_number, 50.0);
}

TEST(Lsfe, rejectsPositionsWithDifferentOrTooFewCentroids)
{
    auto grid = makeGrid(100, 5, nominalPinhole(), {}, kNoisePx, 46);
    grid.positions[37].centroids.pop_back();
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "position 37 has 4 centroids");
    grid = makeGrid(100, 1, nominalPinhole(), {}, kNoisePx, 47);
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "position 0 has 1 centroids");
    EXPECT_THROW(analyseLsfe(std::vector<LsfeGridPosition>{}, kInstrument), std::invalid_argument);
}

TEST(Lsfe, rejectsNonFiniteSamplesNamingThePosition)
{
    auto grid = makeGrid(100, 5, nominalPinhole(), {}, kNoisePx, 48);
    grid.positions[12].centroids[3].x_px = std::numeric_limits<double>::quiet_NaN();
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "position 12, centroid 3");
    grid = makeGrid(100, 5, nominalPinhole(), {}, kNoisePx, 49);
    grid.positions[64].table.tilt = Angle::radians(std::numeric_limits<double>::infinity());
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "position 64");
}

TEST(Lsfe, rejectsAGridThatCannotSupportTheSurface)
{
    auto grid = makeGrid(9, 5, nominalPinhole(), {}, kNoisePx, 50);
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "10 coefficients");
    // All positions on one line through the field.
    grid = makeGrid(200, 5, nominalPinhole(), {}, kNoisePx, 51);
    std::vector<LsfeGridPosition> line;
    for (int i = 0; i < 200; ++i) {
        const Angle a = Angle::degrees(-8.0 + 0.08 * i);
        const TableAngles table{a, a * 0.5};
        const Eigen::Vector2d px = nominalPinhole().project(starDirectionInSensor(table));
        line.push_back({table, std::vector<CentroidSample>(5, CentroidSample{px.x(), px.y()})});
    }
    expectThrowsMentioning([&] { analyseLsfe(line, kInstrument); }, "line");
}

TEST(Lsfe, rejectsMismatchedUnits)
{
    // Table angles in arcminutes passed as degrees: the star lands off the detector.
    auto grid = makeGrid(100, 5, nominalPinhole(), {}, kNoisePx, 52);
    for (auto &p : grid.positions)
        p.table = {p.table.rotation * 60.0, p.table.tilt * 60.0};
    EXPECT_THROW(analyseLsfe(grid.positions, kInstrument), std::invalid_argument);
    // Centroids in a unit other than pixels (here 10x the pixel): far from the star.
    grid = makeGrid(100, 5, nominalPinhole(), {}, kNoisePx, 53);
    for (auto &c : grid.positions[8].centroids)
        c = {c.x_px * 0.1, c.y_px * 0.1};
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "position 8: the mean centroid");
    // Centroids with x and y swapped, or in 2 x 2 binned pixels: the grid's own motion is
    // not the one the table angles command.
    for (const double binning : {1.0, 2.0}) {
        grid = makeGrid(300, 5, nominalPinhole(), {}, kNoisePx, 54);
        for (auto &p : grid.positions)
            for (auto &c : p.centroids)
                c = binning > 1.0 ? CentroidSample{c.x_px / binning, c.y_px / binning} : CentroidSample{c.y_px, c.x_px};
        expectThrowsMentioning([&] { analyseLsfe(grid.positions, kInstrument); }, "do not follow the star's motion");
    }
    // A pixel angle in arcminutes where arcseconds were meant.
    const LsfeInstrument wrong{kNominalCamera, PixelScale::fromPixelAngle(Angle::arcseconds(35.156 * 60.0))};
    expectThrowsMentioning([&] { analyseLsfe(grid.positions, wrong); }, "mismatched units");
}

} // namespace
} // namespace starbench
