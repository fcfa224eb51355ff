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

BenchCheckResult BenchCheck::run(hal::Bench &bench)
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
