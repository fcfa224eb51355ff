#include "core/run/capture_measurement.h"
#include "core/run/lab_conditions.h"
#include "core/run/run_execution.h"
#include "hal/api/device_fault.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

namespace starbench {
namespace {

constexpr double kArcsecPerDeg = 3600.0;
// waitUntilStopped is called in slices of this much, so an abort is seen during a long move.
constexpr double kStopWaitSliceS = 0.25;

// Built by appending: "(" + a temporary makes GCC 12 at -O3 warn of a memcpy overlap that
// cannot happen (-Wrestrict, a known false positive of its string insert).
std::string pairText(double a, double b, int decimals, const char *unit)
{
    std::string text = "(";
    text += fixedText(a, decimals);
    text += ", ";
    text += fixedText(b, decimals);
    text += ") ";
    text += unit;
    return text;
}

std::string positionText(const hal::TurntablePosition &p)
{
    return pairText(p.rotation_deg, p.tilt_deg, 5, "deg");
}

double offsetArcsec(const hal::TurntablePosition &a, const hal::TurntablePosition &b)
{
    return std::max(std::fabs(a.rotation_deg - b.rotation_deg), std::fabs(a.tilt_deg - b.tilt_deg)) * kArcsecPerDeg;
}

} // namespace

hal::TurntablePosition RunExecution::moveAndSettle(const hal::TurntablePosition &target)
{
    hal::Turntable &table = devices_.turntable;
    table.moveTo(target);
    const double deadline_s = benchNowS() + options_.move_timeout_s;
    FreezeWatch watch;
    for (;;) {
        if (control_.abortRequested())
            throw RunAborted{};
        const double remaining_s = deadline_s - benchNowS();
        if (remaining_s <= 0.0)
            throw StepFailure("turntable did not stop within " + fixedText(options_.move_timeout_s, 1)
                              + " s of the move to " + positionText(target));
        const double slice_s = std::min(remaining_s, kStopWaitSliceS);
        const auto slice = std::chrono::milliseconds(std::max<long long>(1, std::llround(slice_s * 1000.0)));
        if (table.waitUntilStopped(slice))
            break;
        checkNotFrozen(watch, "the move to " + positionText(target));
    }
    const hal::TurntableStatus stopped = table.status();
    if (stopped.faulted)
        throw hal::DeviceFault("turntable fault after the move to " + positionText(target) + ": " + stopped.fault_text);

    const SettleCriterion criterion{options_.settle_threshold_arcsec, options_.settle_window_s, options_.settle_poll_hz,
                                    options_.settle_timeout_s};
    const SettleResult settle =
        waitUntilSettled(table, devices_.clock, criterion, [this] { return control_.abortRequested(); });
    if (settle.stopped_early)
        throw RunAborted{};
    if (!settle.settled)
        throw StepFailure("not settled within " + fixedText(options_.settle_timeout_s, 1) + " s at "
                          + positionText(target) + ": over the last " + fixedText(options_.settle_window_s, 2)
                          + " s the fitted readback moved rotation " + fixedText(settle.rotation.motion_arcsec, 2)
                          + " +/- " + fixedText(settle.rotation.motion_standard_error_arcsec, 2) + " arcsec, tilt "
                          + fixedText(settle.tilt.motion_arcsec, 2) + " +/- "
                          + fixedText(settle.tilt.motion_standard_error_arcsec, 2)
                          + " arcsec, its scatter rotation " + fixedText(settle.rotation.first_half_rms_arcsec, 2)
                          + " then " + fixedText(settle.rotation.second_half_rms_arcsec, 2) + ", tilt "
                          + fixedText(settle.tilt.first_half_rms_arcsec, 2) + " then "
                          + fixedText(settle.tilt.second_half_rms_arcsec, 2) + " arcsec RMS; peak to peak rotation "
                          + fixedText(settle.rotation_spread_arcsec, 2) + ", tilt "
                          + fixedText(settle.tilt_spread_arcsec, 2) + " arcsec (threshold "
                          + fixedText(options_.settle_threshold_arcsec, 2) + " arcsec)");
    const double offset_arcsec = offsetArcsec(settle.mean, target);
    if (offset_arcsec > options_.position_tolerance_arcsec)
        throw StepFailure("table settled at " + positionText(settle.mean) + ", " + fixedText(offset_arcsec, 2)
                          + " arcsec from the target " + positionText(target) + " (tolerance "
                          + fixedText(options_.position_tolerance_arcsec, 2) + " arcsec)");
    return settle.mean;
}

void RunExecution::recoverBeforeRetry()
{
    try {
        const hal::TurntableStatus status = devices_.turntable.status();
        // Software clears only what the device marks Transient, and only with the table at rest;
        // an Operator fault (emergency stop, limit switch, following error) waits for a person.
        if (status.softwareMayClear() && !status.moving) {
            devices_.turntable.clearFault();
            event(RunEventKind::TurntableFaultCleared, EventLevel::Info, "turntable fault cleared before the retry: " + status.fault_text + " (transient)");
        }
    } catch (const hal::DeviceFault &e) {
        event(RunEventKind::TurntableNotAnswering, EventLevel::Warning, std::string("turntable not answering before the retry: ") + e.what());
    }
}

RunExecution::TimedReadback RunExecution::readbackNow()
{
    // A table that cannot answer leaves the readback NaN; the next move finds out what is
    // wrong with it.
    TimedReadback r;
    try {
        r.position = devices_.turntable.status().position;
        r.valid = std::isfinite(r.position.rotation_deg) && std::isfinite(r.position.tilt_deg);
    } catch (const hal::DeviceFault &) {
    }
    r.time_s = benchNowS();
    return r;
}

std::optional<hal::TurntablePosition> RunExecution::latchedAt(double exposure_mid_s)
{
    // A latch and the sensor's time tag are both on the bench clock; 1 ms allows for the
    // trigger's own delay and is far below any frame interval.
    constexpr double kLatchToleranceS = 1e-3;
    try {
        const std::optional<hal::TurntablePosition> latched =
            devices_.turntable.latchedPosition(exposure_mid_s, kLatchToleranceS);
        if (latched && std::isfinite(latched->rotation_deg) && std::isfinite(latched->tilt_deg))
            return latched;
    } catch (const hal::DeviceFault &) {
    }
    return std::nullopt;
}

hal::TurntablePosition RunExecution::readbackAt(double time_s, const std::vector<TimedReadback> &readbacks,
                                                std::size_t k)
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const TimedReadback &before = readbacks[k];
    const TimedReadback &after = readbacks[k + 1];
    if (!before.valid && !after.valid)
        return {nan, nan};
    if (!before.valid || !after.valid || !(after.time_s > before.time_s) || !std::isfinite(time_s))
        return after.valid ? after.position : before.position;
    const double t = std::clamp(time_s, before.time_s, after.time_s);
    // The cubic through the two readbacks either side of the exposure and their neighbours
    // (the line through the two where a neighbour is missing): the table's motion between
    // readbacks a frame apart is smooth, and a line through two of them misses its curve.
    std::vector<const TimedReadback *> points;
    if (k >= 1 && readbacks[k - 1].valid && readbacks[k - 1].time_s < before.time_s)
        points.push_back(&readbacks[k - 1]);
    points.push_back(&before);
    points.push_back(&after);
    if (k + 2 < readbacks.size() && readbacks[k + 2].valid && readbacks[k + 2].time_s > after.time_s)
        points.push_back(&readbacks[k + 2]);
    if (points.size() < 4)
        points = {&before, &after};
    hal::TurntablePosition p{0.0, 0.0};
    for (const TimedReadback *a : points) {
        double weight = 1.0;  // Lagrange
        for (const TimedReadback *b : points)
            if (a != b)
                weight *= (t - b->time_s) / (a->time_s - b->time_s);
        p.rotation_deg += weight * a->position.rotation_deg;
        p.tilt_deg += weight * a->position.tilt_deg;
    }
    return p;
}

void RunExecution::setStarMagnitudeFor(const PlanStep &step)
{
    hal::StarSimulator &simulator = devices_.star_simulator;
    if (step.hasStarMagnitude()) {
        if (!magnitude_before_ladder_)
            magnitude_before_ladder_ = simulator.magnitude();
        simulator.setMagnitude(step.star_magnitude);
    } else if (magnitude_before_ladder_ && simulator.magnitude() != *magnitude_before_ladder_) {
        simulator.setMagnitude(*magnitude_before_ladder_);
    }
}

void RunExecution::starCaptures(const PlanStep &step, StepRecords &records)
{
    if (step.hasRate()) {
        rateSweep(step, records);
        return;
    }
    devices_.star_simulator.setMode(hal::StarSimulatorMode::SingleStar);
    // A sensitivity step: the star at its magnitude, and a star too faint to see is what the
    // step measures (a non-detection, recorded lost), not a failure; a saturated bright
    // star is recorded flagged, and the analysis leaves it out of the centroid noise.
    const bool detection_trial = step.hasStarMagnitude();
    setStarMagnitudeFor(step);
    if (step.hasChamberSetpoint())
        bringChamberTo(step);
    devices_.star_simulator.setStarOn(true);
    const hal::TurntablePosition readback = moveAndSettle(step.target);
    records.outcome.readback_rotation_deg = readback.rotation_deg;
    records.outcome.readback_tilt_deg = readback.tilt_deg;

    hal::StarSensor &sensor = devices_.star_sensor;
    const hal::SensorInfo info = sensor.info();
    const std::string expected = pairText(step.expected_x_px, step.expected_y_px, 1, "px");
    EstimatorOptions estimator;
    estimator.saturation_adu = info.saturation_adu;
    estimator.min_snr = options_.min_snr;
    // The captures: windows of the sensor's pixels centroided here, or, for a sensor that
    // sends no pixels, the centroids it reports itself, taken in the same window.
    std::function<CaptureRecord()> capture_one;
    hal::PixelWindow window;
    double acquired_x_px = 0.0, acquired_y_px = 0.0;
    if (info.sends_pixels) {
        estimator.gain_e_per_adu = sensor.gainEPerAdu();
        const hal::Frame acquisition = sensor.captureWindow(
            windowCentredOn(step.expected_x_px, step.expected_y_px, options_.acquisition_window_px));
        const std::optional<SpotMeasurement> star = findStarInFrame(acquisition, estimator);
        if (!star && !detection_trial)
            throw StepFailure("star not found in the " + std::to_string(options_.acquisition_window_px)
                              + " px acquisition window around " + expected);
        if (star && star->saturated && !detection_trial)
            throw StepFailure("spot saturated in the acquisition window around " + expected + " (a pixel at "
                              + std::to_string(estimator.saturation_adu) + " ADU)");
        // One window for the whole series, centred where the star was found (a detection
        // trial that did not find it: where the plan expects it).
        window = star ? windowCentredOn(star->x_px, star->y_px, options_.window_px)
                      : windowCentredOn(step.expected_x_px, step.expected_y_px, options_.window_px);
        capture_one = [&] {
            return measureCapture(sensor.captureWindow(window), window, options_.estimator, estimator,
                                  options_.keep_window_images);
        };
    } else {
        if (!info.reports_centroids)
            throw StepFailure("the star sensor sends no pixels and reports no star centroids: a star step needs one "
                              "or the other");
        const hal::ReportedStars acquisition = sensor.nextReportedStars();
        const std::optional<hal::ReportedStar> star = reportedStarIn(
            acquisition, step.expected_x_px, step.expected_y_px, options_.acquisition_window_px);
        if (!star && !detection_trial)
            throw StepFailure("star not found in the " + std::to_string(options_.acquisition_window_px)
                              + " px acquisition window around " + expected + ": the sensor reported "
                              + std::to_string(acquisition.stars.size()) + " stars, none in it");
        acquired_x_px = star ? star->x_px : step.expected_x_px;
        acquired_y_px = star ? star->y_px : step.expected_y_px;
        capture_one = [&] {
            return reportedCapture(sensor.nextReportedStars(), acquired_x_px, acquired_y_px, options_.window_px,
                                   info.width_px, info.height_px);
        };
    }

    if (step.hasChamberSetpoint())
        readEnvironment();
    int lost = 0;
    // The table's readback is taken between the captures, and each capture gets it at the
    // middle of its exposure: the analysis takes the table's motion out with it.
    std::vector<TimedReadback> readbacks{readbackNow()};
    readbacks.reserve(static_cast<std::size_t>(step.captures) + 1);
    std::vector<std::optional<hal::TurntablePosition>> latched;
    latched.reserve(static_cast<std::size_t>(step.captures));
    for (int k = 0; k < step.captures; ++k) {
        checkpoint();
        CaptureRecord capture = capture_one();
        latched.push_back(latchedAt(capture.timestamp_s));
        readbacks.push_back(readbackNow());
        capture.step_index = step.index;
        capture.capture_index = k;
        if ((capture.flags & kCaptureSaturated) && !detection_trial)
            throw StepFailure("spot saturated at capture " + std::to_string(k) + " (a pixel at "
                              + std::to_string(estimator.saturation_adu) + " ADU)");
        lost += (capture.flags & kCaptureLost) ? 1 : 0;
        records.captures.push_back(std::move(capture));
        captureTaken();
    }
    if (step.hasChamberSetpoint())
        readEnvironment();
    if (2 * lost > step.captures && !detection_trial)
        throw StepFailure(std::to_string(lost) + " of " + std::to_string(step.captures) + " captures lost ("
                          + (info.sends_pixels ? "no spot with SNR >= " + fixedText(options_.min_snr, 1)
                                               : std::string("no star reported"))
                          + " in the window)");
    for (std::size_t k = 0; k < records.captures.size(); ++k) {
        CaptureRecord &capture = records.captures[k];
        const hal::TurntablePosition at_exposure =
            latched[k] ? *latched[k] : readbackAt(capture.timestamp_s, readbacks, k);
        capture.readback_rotation_deg = at_exposure.rotation_deg;
        capture.readback_tilt_deg = at_exposure.tilt_deg;
    }
}

void RunExecution::attitudeSeries(const PlanStep &step, StepRecords &records)
{
    devices_.star_simulator.setMode(hal::StarSimulatorMode::StaticPattern);
    devices_.star_simulator.setStarOn(true);
    const hal::TurntableStatus status = devices_.turntable.status();
    if (status.faulted)
        throw hal::DeviceFault("turntable fault: " + status.fault_text);
    hal::TurntablePosition readback = status.position;
    if (status.moving || offsetArcsec(status.position, step.target) > options_.position_tolerance_arcsec)
        readback = moveAndSettle(step.target);
    records.outcome.readback_rotation_deg = readback.rotation_deg;
    records.outcome.readback_tilt_deg = readback.tilt_deg;

    hal::StarSensor &sensor = devices_.star_sensor;
    sensor.setAttitudeRate(plan_.parameters.te_static.rate_hz);
    int invalid = 0;
    std::vector<TimedReadback> readbacks{readbackNow()};
    readbacks.reserve(static_cast<std::size_t>(step.captures) + 1);
    std::vector<std::optional<hal::TurntablePosition>> latched;
    latched.reserve(static_cast<std::size_t>(step.captures));
    for (int i = 0; i < step.captures; ++i) {
        checkpoint();
        const hal::AttitudeSample sample = sensor.nextAttitude();
        latched.push_back(latchedAt(sample.timestamp_s));
        readbacks.push_back(readbackNow());
        AttitudeRecord record;
        record.step_index = step.index;
        record.sample_index = i;
        record.timestamp_s = sample.timestamp_s;
        record.q_wxyz = {sample.q_w, sample.q_x, sample.q_y, sample.q_z};
        record.star_count = sample.star_count;
        record.valid = sample.valid;
        record.true_q_wxyz = sample.true_q_wxyz;
        invalid += sample.valid ? 0 : 1;
        records.attitudes.push_back(record);
        captureTaken();
    }
    if (2 * invalid > step.captures)
        throw StepFailure(std::to_string(invalid) + " of " + std::to_string(step.captures)
                          + " attitude samples invalid (fewer than two stars used)");
    for (std::size_t k = 0; k < records.attitudes.size(); ++k) {
        AttitudeRecord &record = records.attitudes[k];
        const hal::TurntablePosition at_exposure =
            latched[k] ? *latched[k] : readbackAt(record.timestamp_s, readbacks, k);
        record.readback_rotation_deg = at_exposure.rotation_deg;
        record.readback_tilt_deg = at_exposure.tilt_deg;
    }
}

} // namespace starbench
