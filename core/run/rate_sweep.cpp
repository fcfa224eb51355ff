#include "core/plan/plan_geometry.h"
#include "core/run/capture_measurement.h"
#include "core/run/lab_conditions.h"
#include "core/run/run_execution.h"
#include "hal/api/device_fault.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

// The rate procedure's step: one sweep of the table at a constant rate, its captures taken
// while the rate holds, each paired with the table's readback at the capture's time tag.
namespace starbench {
namespace {

// Puts the table's motion profile back to the plan's when the sweep ends, however it ends.
class ProfileRestore {
public:
    ProfileRestore(hal::Turntable &table, const PlanInstrument &instrument) : table_(table), instrument_(instrument) {}
    ~ProfileRestore()
    {
        try {
            table_.setMotionProfile(instrument_.max_speed_deg_s, instrument_.acceleration_deg_s2);
        } catch (const hal::DeviceFault &) {
            // A table that cannot answer now is found out by the next step's move.
        }
    }
    ProfileRestore(const ProfileRestore &) = delete;
    ProfileRestore &operator=(const ProfileRestore &) = delete;

private:
    hal::Turntable &table_;
    const PlanInstrument &instrument_;
};

struct Readback {
    double time_s;
    hal::TurntablePosition position;
};

// The table's position at `time_s` from the readbacks of the sweep (in time order): the
// line through the two either side, or through the nearest two when the time lies beyond
// them (the table holds its rate, so the line is its motion). NaN with fewer than two.
hal::TurntablePosition positionAt(double time_s, const std::vector<Readback> &readbacks)
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (readbacks.size() < 2 || !std::isfinite(time_s))
        return {nan, nan};
    auto after = std::upper_bound(readbacks.begin(), readbacks.end(), time_s,
                                  [](double t, const Readback &r) { return t < r.time_s; });
    if (after == readbacks.begin())
        ++after;
    if (after == readbacks.end())
        --after;
    const Readback &a = *(after - 1);
    const Readback &b = *after;
    if (!(b.time_s > a.time_s))
        return a.position;
    const double f = (time_s - a.time_s) / (b.time_s - a.time_s);
    return {a.position.rotation_deg + f * (b.position.rotation_deg - a.position.rotation_deg),
            a.position.tilt_deg + f * (b.position.tilt_deg - a.position.tilt_deg)};
}

} // namespace

void RunExecution::rateSweep(const PlanStep &step, StepRecords &records)
{
    devices_.star_simulator.setMode(hal::StarSimulatorMode::SingleStar);
    setStarMagnitudeFor(step);
    devices_.star_simulator.setStarOn(true);
    hal::StarSensor &sensor = devices_.star_sensor;
    const hal::SensorInfo info = sensor.info();
    if (!info.sends_pixels)
        throw StepFailure("a rate sweep follows the star with windows of the sensor's pixels, and the star sensor "
                          "sends none");
    const hal::TurntablePosition readback = moveAndSettle(step.target);
    records.outcome.readback_rotation_deg = readback.rotation_deg;
    records.outcome.readback_tilt_deg = readback.tilt_deg;

    const PlanInstrument &instrument = plan_.instrument;
    const PlanGeometry geometry(instrument);
    const double exposure_s = sensor.exposureMs() / 1000.0;
    const double distance_deg = std::max(std::fabs(step.sweep_end.rotation_deg - step.target.rotation_deg),
                                         std::fabs(step.sweep_end.tilt_deg - step.target.tilt_deg));
    if (!(distance_deg > 0.0))
        throw StepFailure("the rate sweep starts where it ends");
    // Each turning axis at the rate, in the sweep's direction.
    const hal::TurntablePosition velocity_deg_s{
        step.rate_deg_s * (step.sweep_end.rotation_deg - step.target.rotation_deg) / distance_deg,
        step.rate_deg_s * (step.sweep_end.tilt_deg - step.target.tilt_deg) / distance_deg};
    // The window holds the smeared spot: the centroid window plus the path of one exposure.
    const double smear_px = step.rate_deg_s * exposure_s * 3600.0 / geometry.pixelAngleArcsec()
                            * std::hypot(velocity_deg_s.rotation_deg, velocity_deg_s.tilt_deg) / step.rate_deg_s;
    const int side_px = options_.window_px + static_cast<int>(std::ceil(smear_px));

    EstimatorOptions estimator;
    estimator.saturation_adu = info.saturation_adu;
    estimator.min_snr = options_.min_snr;
    estimator.gain_e_per_adu = sensor.gainEPerAdu();

    hal::Turntable &table = devices_.turntable;
    const ProfileRestore restore(table, instrument);
    table.setMotionProfile(step.rate_deg_s, instrument.acceleration_deg_s2);
    table.moveTo(step.sweep_end);
    // The ramp to the rate; the captures start when the table holds it.
    const double ramp_s = step.rate_deg_s / instrument.acceleration_deg_s2;
    for (const double until_s = benchNowS() + ramp_s; benchNowS() < until_s;) {
        if (control_.abortRequested())
            throw RunAborted{};
        devices_.clock.sleepFor(std::min(until_s - benchNowS(), 0.25));
    }

    std::vector<Readback> readbacks;
    readbacks.reserve(static_cast<std::size_t>(step.captures) + 1);
    const auto read = [&] {
        const TimedReadback r = readbackNow();
        if (r.valid)
            readbacks.push_back({r.time_s, r.position});
    };
    read();
    std::vector<std::optional<hal::TurntablePosition>> latched;
    for (int k = 0; k < step.captures; ++k) {
        checkpoint();
        // Where the star will be at mid-exposure: the last readback carried on at the rate.
        const Readback &last = readbacks.empty() ? Readback{benchNowS(), readback} : readbacks.back();
        const double ahead_s = benchNowS() - last.time_s + 0.5 * exposure_s;
        const hal::TurntablePosition predicted{last.position.rotation_deg + velocity_deg_s.rotation_deg * ahead_s,
                                               last.position.tilt_deg + velocity_deg_s.tilt_deg * ahead_s};
        const std::optional<SpotPixel> pixel = geometry.pixelForTarget(predicted);
        if (!pixel || !geometry.isOnDetector(*pixel))
            throw StepFailure("the sweep left the field after " + std::to_string(k) + " of "
                              + std::to_string(step.captures) + " captures (captures slower than one an exposure)");
        const hal::PixelWindow window = windowCentredOn(pixel->x_px, pixel->y_px, side_px);
        CaptureRecord capture =
            measureCapture(sensor.captureWindow(window), window, options_.estimator, estimator, options_.keep_window_images);
        latched.push_back(latchedAt(capture.timestamp_s));
        read();
        capture.step_index = step.index;
        capture.capture_index = k;
        records.captures.push_back(std::move(capture));
        captureTaken();
    }
    // The readback at each capture's time tag: a sensor whose tags run late is paired with
    // where the table was later, and the analysis sees that as a lag.
    for (std::size_t k = 0; k < records.captures.size(); ++k) {
        CaptureRecord &capture = records.captures[k];
        const hal::TurntablePosition at = latched[k] ? *latched[k] : positionAt(capture.timestamp_s, readbacks);
        capture.readback_rotation_deg = at.rotation_deg;
        capture.readback_tilt_deg = at.tilt_deg;
    }
    // The table runs on to the sweep's end and stops there before the next step.
    const double deadline_s = benchNowS() + options_.move_timeout_s;
    while (!table.waitUntilStopped(std::chrono::milliseconds(250))) {
        if (control_.abortRequested())
            throw RunAborted{};
        if (benchNowS() > deadline_s)
            throw StepFailure("turntable did not stop at the end of the rate sweep within "
                              + fixedText(options_.move_timeout_s, 1) + " s");
    }
}

} // namespace starbench
