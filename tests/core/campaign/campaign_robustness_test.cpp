// A bench that is not ideal: whole acceptance runs on the paper's simulated bench with
// the sensor misaligned on the table, or its principal point off the detector centre.
// Every part must be analysed, and each figure must equal, within 5 %, the same figure
// computed from the sensor alone: its centroids against the simulator's truth of where
// the star was (for LSFE, the same estimation run on the true star positions).
#include "core/analysis/hsfe.h"
#include "core/analysis/lsfe.h"
#include "core/analysis/static_temporal_error.h"
#include "core/analysis/temporal_error.h"
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_parts.h"
#include "core/campaign/run_preparation.h"
#include "core/geometry/camera_model.h"
#include "core/plan/plan.h"
#include "core/run/runner.h"
#include "hal/sim/environment_drift.h"
#include "hal/sim/sim_bench.h"
#include "hal/sim/sim_profile.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

namespace starbench {
namespace {

namespace fs = std::filesystem;

struct BenchCase {
    const char *name;
    std::vector<std::string> overrides;  // on the paper profile
    int acquisition_window_px = 64;
    double position_tolerance_arcsec = 5.0;
    // The table's white jitter during an exposure, which no readback can see (the simulator
    // draws it anew for each exposure and each query): TE single is compared with the
    // sensor's own and that unseen motion together (see sensorTruth).
    bool unseen_exposure_jitter = false;
    // The case's disturbance must matter: with the drift left in (drift.remove_lsfe=false), the
    // LSFE misses the sensor's own by more than 20 %.
    bool drift_must_matter = false;
    int lsfe_reference_every = 100;  // the plan's default
    int lsfe_captures = 5;
    // The settle test's filter (RunOptions; `run --settle-window`, `--settle-poll`).
    double settle_window_s = 0.2;
    double settle_poll_hz = 50.0;
    // Analysis options (applyAnalysisOption), e.g. the sensor's calibrated principal point.
    std::vector<std::string> analysis_options = {};
    // When set, the LSFE must also come out within 5 % of this (arcsec, X and Y).
    double lsfe_expected_arcsec = 0.0;
};

// Where the thermal shift of the focal plane put the star at a time: the simulator's
// model (hal/sim/sim_world.cpp), so that the LSFE truth is the optics' alone.
CentroidSample thermalShiftPx(const hal::sim::SimConfig &config, double time_s)
{
    const hal::sim::EnvironmentConfig &e = config.environment;
    const double sensor_c = e.lab_temperature_c + e.sensor_above_lab_c
                            + hal::sim::laggedDrift(e.temperature_drift_c, e.drift_period_s, e.sensor_time_constant_s,
                                                    time_s);
    const double above_c = sensor_c - config.optics.thermal_reference_c;
    return {config.optics.thermal_shift_x_px_per_c * above_c, config.optics.thermal_shift_y_px_per_c * above_c};
}

// The figures of one session computed from the sensor alone (see the file comment).
struct SensorTruth {
    double te_x = 0, te_y = 0;
    // 3 sigma of the table's motion during the TE positions that the readback did not see:
    // the simulator's true table angles at each exposure minus the recorded readback, about
    // the position's mean, through the pixel angle (arcsec).
    double te_unseen_x = 0, te_unseen_y = 0;
    // The same for the static pattern: 3 sigma of the true attitudes with the table's motion
    // the readback saw taken out as the analysis does.
    double te_static_unseen_x = 0, te_static_unseen_y = 0, te_static_unseen_z = 0;
    // And for HSFE: 3 sigma over the steps of the mean unseen motion along each route.
    double hsfe_unseen_x = 0, hsfe_unseen_y = 0;
    double te_static_x = 0, te_static_y = 0, te_static_z = 0;
    double hsfe_x = 0, hsfe_y = 0;
    double lsfe_x = 0, lsfe_y = 0;
};

PlanParameters reducedAcceptance()
{
    PlanParameters p;
    p.procedure = Procedure::Acceptance;
    p.seed = 3;
    p.te_static.duration_s = 60.0;
    p.te_static.chunk_s = 30.0;
    p.te_single.positions = 20;
    p.te_single.captures = 100;
    p.hsfe.captures_per_step = 10;
    p.lsfe.positions = 800;
    p.lsfe.captures = 5;
    return p;
}

CentroidSample meanOf(const std::vector<CentroidSample> &samples)
{
    CentroidSample mean;
    for (const CentroidSample &s : samples) {
        mean.x_px += s.x_px / static_cast<double>(samples.size());
        mean.y_px += s.y_px / static_cast<double>(samples.size());
    }
    return mean;
}

SensorTruth sensorTruth(const Session &session, const Plan &plan, const AnalysisOptions &options,
                        const hal::sim::SimConfig &config)
{
    const PixelScale scale = pixelScaleOf(plan.instrument);
    std::vector<std::vector<CentroidSample>> te_errors, te_unseen;
    std::map<int, std::map<int, RouteStep>> routes;  // by route, then step along it
    std::map<int, std::map<int, CentroidSample>> route_unseen;  // mean unseen motion, px
    std::vector<LsfeGridPosition> grid;
    for (const StepOutcome &outcome : session.steps()) {
        const PlanStep &step = plan.steps.at(static_cast<std::size_t>(outcome.step_index));
        if (outcome.status != StepStatus::Done || step.kind != StepKind::StarCaptures || step.drift_reference)
            continue;
        std::vector<CentroidSample> measured, truth, error, unseen, optics_truth;
        std::vector<double> true_rotation_deg, true_tilt_deg;
        const double px_per_deg = 3600.0 / scale.pixelAngle().inArcseconds();
        for (const CaptureRecord &c : session.captures(step.index)) {
            if ((c.flags & kCaptureLost) != 0 || !c.truth)
                continue;
            measured.push_back({c.x_px, c.y_px});
            truth.push_back({c.truth->star_x_px, c.truth->star_y_px});
            error.push_back({c.x_px - c.truth->star_x_px, c.y_px - c.truth->star_y_px});
            true_rotation_deg.push_back(c.truth->table_rotation_deg);
            true_tilt_deg.push_back(c.truth->table_tilt_deg);
            // A rotation moves the star along x, a tilt along y (core/geometry).
            unseen.push_back({(c.truth->table_rotation_deg - c.readback_rotation_deg) * px_per_deg,
                              (c.truth->table_tilt_deg - c.readback_tilt_deg) * px_per_deg});
            const CentroidSample thermal = thermalShiftPx(config, c.timestamp_s);
            optics_truth.push_back({c.truth->star_x_px - thermal.x_px, c.truth->star_y_px - thermal.y_px});
        }
        if (step.part == Procedure::TeSingle) {
            te_errors.push_back(error);
            te_unseen.push_back(unseen);
        } else if (step.part == Procedure::Hsfe) {
            // The measured centroids against where the star truly was, along the route.
            routes[step.route_id][step.route_step] = RouteStep{meanOf(truth), measured, 1.0};
            route_unseen[step.route_id][step.route_step] = meanOf(unseen);
        } else if (step.part == Procedure::Lsfe) {
            // Where the table truly was: its mean true angles over the captures (the
            // commanded ones on a table that holds still).
            TableAngles angles{Angle::degrees(step.target.rotation_deg), Angle::degrees(step.target.tilt_deg)};
            if (!true_rotation_deg.empty()) {
                double r = 0.0, t = 0.0;
                for (std::size_t k = 0; k < true_rotation_deg.size(); ++k) {
                    r += true_rotation_deg[k] / static_cast<double>(true_rotation_deg.size());
                    t += true_tilt_deg[k] / static_cast<double>(true_tilt_deg.size());
                }
                angles = {Angle::degrees(r), Angle::degrees(t)};
            }
            grid.push_back({angles, optics_truth});
        }
    }
    SensorTruth out;
    const SingleStarTemporalError te = temporalErrorFromPositions(te_errors, scale, options.te_single);
    out.te_x = te.three_sigma.x.inArcseconds();
    out.te_y = te.three_sigma.y.inArcseconds();
    const SingleStarTemporalError unseen = temporalErrorFromPositions(te_unseen, scale, options.te_single);
    out.te_unseen_x = unseen.three_sigma.x.inArcseconds();
    out.te_unseen_y = unseen.three_sigma.y.inArcseconds();

    std::vector<HsfeRoute> hsfe_routes;
    for (const auto &[id, by_step] : routes) {
        std::vector<RouteStep> steps;
        for (const auto &[index, step] : by_step)
            steps.push_back(step);
        const double span_x = std::abs(steps.back().commanded_px.x_px - steps.front().commanded_px.x_px);
        const double span_y = std::abs(steps.back().commanded_px.y_px - steps.front().commanded_px.y_px);
        hsfe_routes.push_back({span_x >= span_y ? RouteAxis::X : RouteAxis::Y, std::move(steps)});
    }
    const HsfeResult hsfe = analyseHsfe(hsfe_routes, scale, options.hsfe);
    double sum_sq_x = 0.0, sum_sq_y = 0.0;
    int count_x = 0, count_y = 0;
    for (const auto &[id, by_step] : route_unseen) {
        const bool along_x = std::abs(routes[id].rbegin()->second.commanded_px.x_px - routes[id].begin()->second.commanded_px.x_px)
                             >= std::abs(routes[id].rbegin()->second.commanded_px.y_px - routes[id].begin()->second.commanded_px.y_px);
        for (const auto &[index, u] : by_step) {
            (along_x ? sum_sq_x : sum_sq_y) += along_x ? u.x_px * u.x_px : u.y_px * u.y_px;
            ++(along_x ? count_x : count_y);
        }
    }
    const double ifov = scale.pixelAngle().inArcseconds();
    out.hsfe_unseen_x = count_x > 0 ? 3.0 * ifov * std::sqrt(sum_sq_x / count_x) : 0.0;
    out.hsfe_unseen_y = count_y > 0 ? 3.0 * ifov * std::sqrt(sum_sq_y / count_y) : 0.0;
    out.hsfe_x = hsfe.x->three_sigma.inArcseconds();
    out.hsfe_y = hsfe.y->three_sigma.inArcseconds();

    const PlanInstrument &inst = plan.instrument;
    const LsfeInstrument instrument{
        CameraModel::fromFieldOfView(Angle::degrees(inst.field_of_view_deg), inst.width_px, inst.height_px), scale};
    const LsfeResult lsfe = analyseLsfe(grid, instrument, options.lsfe);
    out.lsfe_x = lsfe.x.lsfe.inArcseconds();
    out.lsfe_y = lsfe.y.lsfe.inArcseconds();

    // The static pattern: each attitude's error from the true attitude, as a series.
    std::vector<double> time_s;
    std::vector<Eigen::Quaterniond> errors, unseen_attitudes;
    const auto table = [](double rotation_deg, double tilt_deg) {  // Ry(rotation) Rx(-tilt)
        return Eigen::Quaterniond(Eigen::AngleAxisd(rotation_deg * M_PI / 180.0, Eigen::Vector3d::UnitY()))
               * Eigen::Quaterniond(Eigen::AngleAxisd(-tilt_deg * M_PI / 180.0, Eigen::Vector3d::UnitX()));
    };
    for (const AttitudeRecord &a : session.attitudes()) {
        if (!a.valid || !a.true_q_wxyz)
            continue;
        const Eigen::Quaterniond q(a.q_wxyz[0], a.q_wxyz[1], a.q_wxyz[2], a.q_wxyz[3]);
        const auto &t = *a.true_q_wxyz;
        time_s.push_back(a.timestamp_s);
        const Eigen::Quaterniond true_q(t[0], t[1], t[2], t[3]);
        errors.push_back(q * true_q.inverse());
        unseen_attitudes.push_back(true_q * table(a.readback_rotation_deg, a.readback_tilt_deg).conjugate());
    }
    StaticTemporalError unseen_static =
        staticTemporalErrorFromAttitudes(time_s, unseen_attitudes, options.te_static);
    toBoresightAxes(unseen_static);
    out.te_static_unseen_x = unseen_static.x.three_sigma.three_sigma.inArcseconds();
    out.te_static_unseen_y = unseen_static.y.three_sigma.three_sigma.inArcseconds();
    out.te_static_unseen_z = unseen_static.z.three_sigma.three_sigma.inArcseconds();
    StaticTemporalError te_static = staticTemporalErrorFromAttitudes(time_s, errors, options.te_static);
    toBoresightAxes(te_static);
    out.te_static_x = te_static.x.three_sigma.three_sigma.inArcseconds();
    out.te_static_y = te_static.y.three_sigma.three_sigma.inArcseconds();
    out.te_static_z = te_static.z.three_sigma.three_sigma.inArcseconds();
    return out;
}

class CampaignRobustness : public ::testing::TestWithParam<BenchCase> {
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("starbench-robust-" + std::to_string(std::random_device{}()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path dir_;
};

void expectWithin5Percent(const char *figure, double measured, double truth)
{
    EXPECT_GT(truth, 0.0) << figure;
    EXPECT_NEAR(measured / truth, 1.0, 0.05) << figure << ": " << measured << " arcsec against the sensor's own "
                                             << truth << " arcsec";
}

TEST_P(CampaignRobustness, everyPartIsAnalysedAndEachFigureIsTheSensorsOwn)
{
    const BenchCase &bench_case = GetParam();
    hal::sim::SimConfig config = hal::sim::readProfileFile(STARBENCH_PROFILES_DIR "/paper.json").config;
    for (const std::string &assignment : bench_case.overrides)
        hal::sim::applyOverride(config, assignment);
    hal::Bench bench = hal::sim::makeSimulatedBench(config);

    const PlanInstrument instrument = planInstrumentOf(bench);
    PlanParameters parameters = reducedAcceptance();
    parameters.lsfe.reference_every = bench_case.lsfe_reference_every;
    parameters.lsfe.captures = bench_case.lsfe_captures;
    const Plan plan = buildPlan(parameters, instrument);
    RunOptions run_options;
    run_options.acquisition_window_px = bench_case.acquisition_window_px;
    run_options.position_tolerance_arcsec = bench_case.position_tolerance_arcsec;
    run_options.settle_window_s = bench_case.settle_window_s;
    run_options.settle_poll_hz = bench_case.settle_poll_hz;
    SessionHeader header;
    header.procedure = "acceptance";
    header.plan_json = planToJson(plan);
    header.bench_json = "{}";
    header.run_options_json = runOptionsToJson(run_options);
    std::unique_ptr<Session> session =
        makeSqliteSessionStorage()->create((dir_ / "robust.starbench").string(), header);
    RunDevices devices{*bench.turntable, *bench.star_simulator, *bench.star_sensor, *bench.environment, *bench.clock};
    const RunSummary summary = Runner(plan, devices, *session, run_options).run();
    ASSERT_EQ(summary.state, RunState::Finished) << summary.message;
    EXPECT_EQ(summary.steps_skipped, 0);
    session->close();

    AnalysisOptions analysis_options;
    for (const std::string &assignment : bench_case.analysis_options)
        applyAnalysisOption(analysis_options, assignment);
    const CampaignResult result = analyseSession(*session, analysis_options);
    for (const PartFailure &f : result.not_analysed)
        ADD_FAILURE() << f.part << " not analysed: " << f.reason;
    EXPECT_TRUE(incompleteParts(result).empty());
    ASSERT_TRUE(result.te_single && result.te_static && result.hsfe && result.hsfe->x && result.hsfe->y
                && result.lsfe && result.budget);

    const SensorTruth truth = sensorTruth(*session, plan, result.options, config);
    const double te_x = result.te_single->three_sigma.x.inArcseconds();
    const double te_y = result.te_single->three_sigma.y.inArcseconds();
    const double hsfe_x = result.hsfe->x->three_sigma.inArcseconds();
    const double hsfe_y = result.hsfe->y->three_sigma.inArcseconds();
    const double lsfe_x = result.lsfe->x.lsfe.inArcseconds();
    const double lsfe_y = result.lsfe->y.lsfe.inArcseconds();
    const StaticTemporalError &te_static = *result.te_static;
    std::printf("%s: measured (sensor-only truth), arcsec: TE X %.4f (%.4f) Y %.4f (%.4f); TE static X %.4f (%.4f) "
                "Y %.4f (%.4f) Z %.4f (%.4f); HSFE X %.4f (%.4f) Y %.4f (%.4f); LSFE X %.4f (%.4f) Y %.4f (%.4f)\n",
                bench_case.name, te_x, truth.te_x, te_y, truth.te_y, te_static.x.three_sigma.three_sigma.inArcseconds(),
                truth.te_static_x, te_static.y.three_sigma.three_sigma.inArcseconds(), truth.te_static_y,
                te_static.z.three_sigma.three_sigma.inArcseconds(), truth.te_static_z, hsfe_x, truth.hsfe_x, hsfe_y,
                truth.hsfe_y, lsfe_x, truth.lsfe_x, lsfe_y, truth.lsfe_y);
    // Where the table's jitter is unseen, each figure is compared with the sensor's own and
    // that unseen motion together.
    const double unseen_share = bench_case.unseen_exposure_jitter ? 1.0 : 0.0;
    std::printf("%s: table motion the readback did not see during TE, 3 sigma arcsec: X %.4f Y %.4f\n",
                bench_case.name, truth.te_unseen_x, truth.te_unseen_y);
    if (bench_case.unseen_exposure_jitter) {
        expectWithin5Percent("TE single X", te_x, std::hypot(truth.te_x, truth.te_unseen_x));
        expectWithin5Percent("TE single Y", te_y, std::hypot(truth.te_y, truth.te_unseen_y));
    } else {
        expectWithin5Percent("TE single X", te_x, truth.te_x);
        expectWithin5Percent("TE single Y", te_y, truth.te_y);
    }
    std::printf("%s: attitude motion the readback did not see during TE static, 3 sigma arcsec: X %.4f Y %.4f "
                "Z %.4f\n",
                bench_case.name, truth.te_static_unseen_x, truth.te_static_unseen_y, truth.te_static_unseen_z);
    expectWithin5Percent("TE static X", te_static.x.three_sigma.three_sigma.inArcseconds(),
                         std::hypot(truth.te_static_x, unseen_share * truth.te_static_unseen_x));
    expectWithin5Percent("TE static Y", te_static.y.three_sigma.three_sigma.inArcseconds(),
                         std::hypot(truth.te_static_y, unseen_share * truth.te_static_unseen_y));
    expectWithin5Percent("TE static Z", te_static.z.three_sigma.three_sigma.inArcseconds(),
                         std::hypot(truth.te_static_z, unseen_share * truth.te_static_unseen_z));
    // Each part took the table's recorded readback at every step.
    for (const std::optional<ReferenceUse> *use : {&result.te_reference, &result.te_static_reference,
                                                   &result.hsfe_reference, &result.lsfe_reference}) {
        ASSERT_TRUE(use->has_value());
        EXPECT_EQ((*use)->option, TableReference::Readback);
        EXPECT_EQ((*use)->commanded_steps, 0);
        EXPECT_EQ((*use)->settled_readback_steps, 0);
        EXPECT_GT((*use)->capture_readback_steps, 0);
    }
    std::printf("%s: HSFE step motion the readback did not see, 3 sigma arcsec: X %.4f Y %.4f\n", bench_case.name,
                truth.hsfe_unseen_x, truth.hsfe_unseen_y);
    expectWithin5Percent("HSFE X", hsfe_x, std::hypot(truth.hsfe_x, unseen_share * truth.hsfe_unseen_x));
    expectWithin5Percent("HSFE Y", hsfe_y, std::hypot(truth.hsfe_y, unseen_share * truth.hsfe_unseen_y));
    expectWithin5Percent("LSFE X", lsfe_x, truth.lsfe_x);
    expectWithin5Percent("LSFE Y", lsfe_y, truth.lsfe_y);
    if (bench_case.lsfe_expected_arcsec > 0.0) {
        expectWithin5Percent("LSFE X against the aligned optics'", lsfe_x, bench_case.lsfe_expected_arcsec);
        expectWithin5Percent("LSFE Y against the aligned optics'", lsfe_y, bench_case.lsfe_expected_arcsec);
    }

    ASSERT_EQ(result.drift.size(), 2u);
    for (const PartDrift &drift : result.drift) {
        EXPECT_EQ(drift.removed, drift.part == "lsfe") << drift.part;
        ASSERT_TRUE(std::isfinite(drift.lab_temperature_range_c)) << drift.part;
        // A warning exactly when the lab's range during the part exceeds the limit.
        const bool lab_warning = std::any_of(drift.warnings.begin(), drift.warnings.end(), [](const std::string &w) {
            return w.find("the lab temperature ranged over") != std::string::npos;
        });
        EXPECT_EQ(lab_warning, drift.lab_temperature_range_c > result.options.drift.max_temperature_range_c)
            << drift.part << ": lab range " << drift.lab_temperature_range_c << " degC";
        if (!bench_case.drift_must_matter) {
            EXPECT_TRUE(drift.warnings.empty()) << drift.part << ": " << drift.warnings.front();
        }
    }
    if (bench_case.drift_must_matter) {
        AnalysisOptions left_in = analysis_options;
        left_in.drift.remove_lsfe = false;
        const CampaignResult with_drift = analyseSession(*session, left_in);
        ASSERT_TRUE(with_drift.lsfe);
        const double x = with_drift.lsfe->x.lsfe.inArcseconds();
        const double y = with_drift.lsfe->y.lsfe.inArcseconds();
        std::printf("%s: LSFE with the drift left in X %.4f Y %.4f arcsec\n", bench_case.name, x, y);
        EXPECT_GT(std::max(x / truth.lsfe_x, y / truth.lsfe_y), 1.2) << "the case does not exercise the drift";
    }
}

// A misalignment of 0.5 deg about X, 0.25 deg about Y and 1 deg about the boresight moves
// the star up to about 80 px from where the plan expects it: the acquisition window is
// widened to find it (the run's option, as on a real bench after the alignment).
// A principal point (20, -12) px off the centre stays within the default window. Held at
// the nominal centre (the grid cannot tell it from the rotation), it leaves a field-
// dependent residual in the LSFE (6.8" against the optics' 2.2"), measured and true alike;
// given to the analysis as the sensor's calibration, it does not.
// Radial and tangential distortion together leave the principal point held (the grid
// cannot tell it from the rotation) and the distortion in the LSFE, measured and true alike.
// The paper's table, whose controller latches its encoders on the exposures, is left as it
// is: its 0.02" of jitter and 0.005" of wander are in the readback at every exposure.
INSTANTIATE_TEST_SUITE_P(
    OffNominalBench, CampaignRobustness,
    ::testing::Values(BenchCase{"misaligned",
                                {"mounting.about_x_arcsec=1800", "mounting.about_y_arcsec=900",
                                 "mounting.about_z_arcsec=3600"},
                                256},
                      BenchCase{"principal_point_offset",
                                {"optics.principal_offset_x_px=20", "optics.principal_offset_y_px=-12"},
                                64},
                      // The same sensor with its calibrated principal point given to the
                      // analysis: the LSFE is then the optics' own radial distortion, as on an
                      // aligned sensor (2.20" X, 2.21" Y on this plan).
                      BenchCase{"principal_point_offset_calibrated",
                                {"optics.principal_offset_x_px=20", "optics.principal_offset_y_px=-12"},
                                64, 5.0, false, false, 100, 5, 0.2, 50.0,
                                {"lsfe.principal_point_offset_x_px=20", "lsfe.principal_point_offset_y_px=-12"}, 2.205},
                      // The lab swings +-1 degC over an hour, the sensor follows it within a
                      // minute, and its focal plane moves 0.2 px/degC in X and -0.15 px/degC
                      // in Y: about 14 and 10 arcsec of drift over the LSFE part (800 points
                      // of 20 centroids, 40 minutes here; a whole one takes hours). The
                      // reference is visited every 25 points, about every 70 s. Left in, the
                      // drift doubles the LSFE X (4.25 against 2.20 arcsec).
                      BenchCase{"lab_drift",
                                {"environment.temperature_drift_c=1", "environment.drift_period_s=3600",
                                 "environment.sensor_time_constant_s=60",
                                 "optics.thermal_shift_x_px_per_c=0.2",
                                 "optics.thermal_shift_y_px_per_c=-0.15"},
                                64, 5.0, false, true, 25, 20},
                      // The paper's radial term (k1 0.0121) with a decentring (tangential) one
                      // of the same order at the corners: what a principal point estimated
                      // with the rotation would take for an offset of many pixels.
                      BenchCase{"tangential_and_radial_distortion",
                                {"optics.distortion_k1=0.0121", "optics.distortion_k2=0.05",
                                 "optics.distortion_p1=0.0004", "optics.distortion_p2=-0.0003"},
                                64}),
    [](const ::testing::TestParamInfo<BenchCase> &param_info) { return std::string(param_info.param.name); });

// A table that does not hold still. HSFE and LSFE take the mean of each step's recorded
// readback as its position, TE single takes out, capture by capture, the table's motion
// the readback saw, and TE static takes it out of each attitude (docs/METHOD-NOTES.md,
// "The table readback is the reference").
//
// Held-position wander of 3" RMS (within 1-5") with a correlation time of 10 s: a TE
// position of 100 captures lasts 10 s, so the wander moves the star by about 1.5" RMS
// about the position's mean, nine times the sensor's own 0.17" noise, and an HSFE route's
// steps, 1.5 s apart, by about 1.6" RMS between them, eight times its 0.2" residual (on
// the full paper plan, with a 60 s correlation time, the commanded angles as the
// reference gave TE single 7.6x and HSFE 3.5-3.9x the still bench's figures,
// docs/METHOD-NOTES.md). The wander puts the table up to about 3 sigma, 10", from its
// target: the run's position tolerance is widened to 15" (`--position-tolerance`), the
// figures do not need it. Every figure is compared with the sensor's own.
//
// White jitter of 0.1" (within 0.1-1") on a controller that does not latch on the
// exposures: the simulator draws it anew for every exposure and every readback query, so
// no readback can see the jitter of an exposure, and the
// readback adds its own (about 0.8 of it through the interpolation at mid-exposure). TE
// single then measures the sensor's 0.17" with about 0.13" of table motion the readback
// cannot see, TE static the pattern's 0.05" with as much, and HSFE a step's mean with
// about 0.04": each is compared with the sensor's own and that unseen motion together,
// the unseen part taken from the simulator's truth of the table. LSFE (in whose formula 12
// the jitter is in sigma and T alike) is the sensor's own. The settle test judges the
// filtered readback: 0.1" of jitter fails no step (the peak-to-peak test held the paper
// acceptance run at 0.2" after 30 steps). Larger jitter makes the TE the table's, not the sensor's:
// at 0.3" it is about 2.5 times the sensor's own at 3 sigma.
//
// A controller that latches its encoders on each exposure (a trigger line from the sensor;
// turntable.exposure_latch) gives the table's position at the exposure itself, jitter
// included: every figure is then the sensor's own, at 0.1" and at 1" of jitter. At 1" the
// settle test's filter needs more readbacks to see the table at rest: a 1 s window at
// 500 Hz (the motion's standard error about 3.5 x 1" / sqrt(500) = 0.16").
INSTANTIATE_TEST_SUITE_P(
    MovingTable, CampaignRobustness,
    ::testing::Values(BenchCase{"held_position_wander",
                                {"turntable.jitter_rms_arcsec=0", "turntable.wander_rms_arcsec=3",
                                 "turntable.wander_correlation_time_s=10"},
                                64, 15.0, false},
                      BenchCase{"white_jitter",
                                {"turntable.jitter_rms_arcsec=0.1", "turntable.wander_rms_arcsec=0",
                                 "turntable.exposure_latch=false"},
                                64, 5.0, true},
                      BenchCase{"white_jitter_latched",
                                {"turntable.jitter_rms_arcsec=0.1", "turntable.wander_rms_arcsec=0",
                                 "turntable.exposure_latch=true"},
                                64, 5.0, false},
                      BenchCase{"white_jitter_1arcsec_latched",
                                {"turntable.jitter_rms_arcsec=1", "turntable.wander_rms_arcsec=0",
                                 "turntable.exposure_latch=true"},
                                64, 5.0, false, false, 100, 5, 1.0, 500.0}),
    [](const ::testing::TestParamInfo<BenchCase> &param_info) { return std::string(param_info.param.name); });

} // namespace
} // namespace starbench
