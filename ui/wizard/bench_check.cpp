#include "ui/wizard/bench_check.h"

#include <algorithm>
#include <exception>
#include <functional>

namespace starbench::ui {

bool BenchCheckResult::allPass() const
{
    return !items.empty() && std::all_of(items.begin(), items.end(), [](const BenchCheckItem &i) { return i.pass; });
}

namespace {

// Runs one check; a device that throws fails it with its message.
BenchCheckItem checked(const QString &device, const std::function<BenchCheckItem()> &check)
{
    try {
        BenchCheckItem item = check();
        item.device = device;
        return item;
    } catch (const std::exception &e) {
        return {device, false, QString::fromUtf8(e.what())};
    }
}

} // namespace

BenchCheckResult BenchCheck::run(hal::Bench &bench, const BenchCheckOptions &options)
{
    BenchCheckResult result;
    result.items.push_back(checked(tr("Turntable"), [&] {
        const hal::TurntableStatus status = bench.turntable->status();
        if (status.faulted)
            return BenchCheckItem{{}, false, tr("faulted: %1").arg(QString::fromStdString(status.fault_text))};
        return BenchCheckItem{{}, true,
                              tr("at rotation %1°, tilt %2°")
                                  .arg(status.position.rotation_deg, 0, 'f', 4)
                                  .arg(status.position.tilt_deg, 0, 'f', 4)};
    }));
    result.items.push_back(checked(tr("Star simulator"), [&] {
        bench.star_simulator->setMode(hal::StarSimulatorMode::SingleStar);
        bench.star_simulator->setStarOn(true);
        if (!bench.star_simulator->isStarOn())
            return BenchCheckItem{{}, false, tr("the lamp did not light")};
        return BenchCheckItem{{}, true, tr("single star on, magnitude %1").arg(bench.star_simulator->magnitude(), 0, 'f', 1)};
    }));
    result.items.push_back(checked(tr("Star sensor"), [&] {
        const hal::SensorInfo info = bench.star_sensor->info();
        if (!info.sends_pixels) {  // heard through its attitude telemetry: one attitude is its self-test
            const hal::AttitudeSample a = bench.star_sensor->nextAttitude();
            if (!a.valid)
                return BenchCheckItem{{}, false, tr("the attitude from its stream is not valid (%1 stars used)").arg(a.star_count)};
            return BenchCheckItem{{}, true, tr("attitude received, %1 stars used, q = (%2, %3, %4, %5), sensor %6 °C")
                                                .arg(a.star_count)
                                                .arg(a.q_w, 0, 'f', 5)
                                                .arg(a.q_x, 0, 'f', 5)
                                                .arg(a.q_y, 0, 'f', 5)
                                                .arg(a.q_z, 0, 'f', 5)
                                                .arg(bench.star_sensor->temperatureC(), 0, 'f', 1)};
        }
        const hal::Frame frame = bench.star_sensor->captureFull();
        const auto expected = static_cast<std::size_t>(info.width_px) * static_cast<std::size_t>(info.height_px);
        if (frame.pixels.size() != expected)
            return BenchCheckItem{{}, false, tr("the frame has %1 pixels, the detector %2").arg(frame.pixels.size()).arg(expected)};
        const std::uint16_t peak = *std::max_element(frame.pixels.begin(), frame.pixels.end());
        return BenchCheckItem{{}, true, tr("frame %1 captured, %2 x %3 px, peak %4 ADU, sensor %5 °C")
                                            .arg(frame.sequence)
                                            .arg(info.width_px)
                                            .arg(info.height_px)
                                            .arg(peak)
                                            .arg(bench.star_sensor->temperatureC(), 0, 'f', 1)};
    }));
    // A sensor that sends no pixels: where te-single, HSFE and LSFE get their centroids.
    if (const hal::SensorInfo info = bench.star_sensor->info(); !info.sends_pixels)
        result.items.push_back(BenchCheckItem{
            tr("Star centroids"), true,
            info.reports_centroids ? tr("reported by the sensor with each output: te-single, HSFE and LSFE use them")
                                   : tr("none: the sensor sends no pixels and reports no centroids, so only "
                                        "te-static can run")});
    if (const hal::SensorLinkStatus link = bench.star_sensor->linkStatus(); link.has_link)
        result.items.push_back(checked(tr("Sensor link"), [&] {
            const double limit_pct = options.max_link_loss_share * 100.0;
            if (!link.connected)
                return BenchCheckItem{{}, false, tr("the link is down: %1").arg(QString::fromStdString(link.fault))};
            if (link.badShare() > options.max_link_loss_share)
                return BenchCheckItem{{}, false, tr("bad frames are %1 % of the link's frames (%2 of %3), above the limit of %4 %")
                                                     .arg(link.badShare() * 100.0, 0, 'f', 2)
                                                     .arg(link.frames_bad)
                                                     .arg(link.frames_good + link.frames_bad)
                                                     .arg(limit_pct, 0, 'f', 2)};
            if (link.droppedShare() > options.max_link_loss_share)
                return BenchCheckItem{{}, false, tr("dropped frames are %1 % of the link's frames (%2 of %3), above the limit of %4 %")
                                                     .arg(link.droppedShare() * 100.0, 0, 'f', 2)
                                                     .arg(link.frames_dropped)
                                                     .arg(link.frames_good + link.frames_dropped)
                                                     .arg(limit_pct, 0, 'f', 2)};
            return BenchCheckItem{{}, true, tr("%1: %2 good frames, bad %3 %, dropped %4 % (limit %5 %), %6 Hz")
                                                .arg(QString::fromStdString(link.link))
                                                .arg(link.frames_good)
                                                .arg(link.badShare() * 100.0, 0, 'f', 2)
                                                .arg(link.droppedShare() * 100.0, 0, 'f', 2)
                                                .arg(limit_pct, 0, 'f', 2)
                                                .arg(link.frame_rate_hz, 0, 'f', 2)};
        }));
    result.items.push_back(checked(tr("Environment monitor"), [&] {
        const hal::EnvironmentReading r = bench.environment->read();
        return BenchCheckItem{{}, true, tr("%1 °C, %2 %RH, %3 hPa")
                                            .arg(r.temperature_c, 0, 'f', 2)
                                            .arg(r.relative_humidity_pct, 0, 'f', 1)
                                            .arg(r.pressure_hpa, 0, 'f', 1)};
    }));
    return result;
}

} // namespace starbench::ui
