// The live view at the sensor's frame rate, measured: runs the real LiveAcquisition and
// LiveViewWidget on the simulated bench (real-time clock) under the offscreen platform
// and prints the frames per second delivered and painted, what each frame's capture and
// processing took, and the UI event loop's latency (a 5 ms timer measuring its own
// lateness). Not a test: bin/ui_live_rate [--seconds S] [--exposure-ms MS] [--stretch linear|log|false]
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/liveview/live_view_widget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTextStream>
#include <QTimer>
#include <algorithm>
#include <cstdio>
#include <vector>

using namespace starbench;

namespace {

double quantile(std::vector<double> values, double q)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const auto index = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5);
    return values[std::min(index, values.size() - 1)];
}

struct Options {
    double seconds = 5.0;
    double exposure_ms = 40.0;
    ui::Stretch stretch = ui::Stretch::Log;
};

bool parse(const QStringList &args, Options &options, QString &error)
{
    for (int i = 1; i < args.size(); ++i) {
        const QString &a = args[i];
        const bool has_value = i + 1 < args.size();
        bool ok = true;
        if (a == QLatin1String("--seconds") && has_value)
            options.seconds = args[++i].toDouble(&ok);
        else if (a == QLatin1String("--exposure-ms") && has_value)
            options.exposure_ms = args[++i].toDouble(&ok);
        else if (a == QLatin1String("--stretch") && has_value) {
            const QString s = args[++i];
            if (s == QLatin1String("linear"))
                options.stretch = ui::Stretch::Linear;
            else if (s == QLatin1String("log"))
                options.stretch = ui::Stretch::Log;
            else if (s == QLatin1String("false"))
                options.stretch = ui::Stretch::FalseColour;
            else
                ok = false;
        } else {
            error = QStringLiteral("unknown option or missing value: %1").arg(a);
            return false;
        }
        if (!ok || !(options.seconds > 0.0) || !(options.exposure_ms > 0.0)) {
            error = QStringLiteral("bad value for %1").arg(a);
            return false;
        }
    }
    return true;
}

} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QTextStream out(stdout);
    Options options;
    QString error;
    if (!parse(app.arguments(), options, error)) {
        QTextStream(stderr) << "ui_live_rate: " << error << "\n";
        return 2;
    }

    app::BenchChoice choice;
    choice.seed = 1;
    choice.clock = app::BenchClock::RealTime;
    hal::Bench bench = app::makeBench(choice);
    bench.star_sensor->setExposure(options.exposure_ms);

    ui::LiveAcquisition acquisition(*bench.star_sensor);
    acquisition.setStretch(options.stretch);
    ui::LiveViewWidget view;
    view.setStretch(options.stretch);
    view.resize(1400, 900);
    view.show();

    // Only what happens from one second after the first frame counts: the first capture
    // builds the simulator's noise tables for the new exposure.
    constexpr double kWarmUpS = 1.0;
    QElapsedTimer clock;
    clock.start();
    bool measuring = false;
    std::uint64_t delivered_at_start = 0;
    std::uint64_t painted_at_start = 0;
    std::vector<double> capture_ms;
    std::vector<double> process_ms;
    std::vector<double> lateness_ms;
    qint64 last_ns = 0;
    QTimer report_timer;
    report_timer.setSingleShot(true);
    bool started = false;
    auto startMeasuring = [&] {
        measuring = true;
        delivered_at_start = acquisition.framesDelivered();
        painted_at_start = view.framesPainted();
        clock.restart();
        last_ns = 0;
        report_timer.start(static_cast<int>(options.seconds * 1000));
    };
    QObject::connect(&acquisition, &ui::LiveAcquisition::frameReady, &view, [&](const ui::LiveFrame &frame) {
        view.showFrame(frame);
        if (!started) {
            started = true;
            QTimer::singleShot(static_cast<int>(kWarmUpS * 1000), startMeasuring);
        }
        if (measuring) {
            capture_ms.push_back(frame.capture_ms);
            process_ms.push_back(frame.process_ms);
        }
    });

    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now_ns = clock.nsecsElapsed();
        if (measuring && last_ns > 0)
            lateness_ms.push_back(std::max(0.0, static_cast<double>(now_ns - last_ns) / 1e6 - 5.0));
        last_ns = now_ns;
    });
    QObject::connect(&report_timer, &QTimer::timeout, &app, [&] {
        const double elapsed_s = static_cast<double>(clock.nsecsElapsed()) / 1e9;
        acquisition.stop();
        const double delivered = static_cast<double>(acquisition.framesDelivered() - delivered_at_start);
        const double painted = static_cast<double>(view.framesPainted() - painted_at_start);
        out << "live view, 2048 x 2048 simulated frames, exposure " << options.exposure_ms << " ms (sensor at most "
            << QString::number(1000.0 / options.exposure_ms, 'f', 1) << " frames/s), stretch "
            << ui::stretchName(options.stretch) << ", " << QString::number(elapsed_s, 'f', 2) << " s measured\n";
        out << "  frames/s delivered  " << QString::number(delivered / elapsed_s, 'f', 2) << "\n";
        out << "  frames/s painted    " << QString::number(painted / elapsed_s, 'f', 2) << "\n";
        out << "  frames dropped      " << acquisition.framesDropped()
            << " (captured while the previous one was still processed, then replaced)\n";
        out << "  capture ms   p50 " << QString::number(quantile(capture_ms, 0.5), 'f', 1) << "  p99 "
            << QString::number(quantile(capture_ms, 0.99), 'f', 1) << "\n";
        out << "  process ms   p50 " << QString::number(quantile(process_ms, 0.5), 'f', 1) << "  p99 "
            << QString::number(quantile(process_ms, 0.99), 'f', 1) << "\n";
        out << "  UI latency ms (5 ms timer lateness, " << lateness_ms.size() << " ticks)  p50 "
            << QString::number(quantile(lateness_ms, 0.5), 'f', 2) << "  p99 "
            << QString::number(quantile(lateness_ms, 0.99), 'f', 2) << "  max "
            << QString::number(quantile(lateness_ms, 1.0), 'f', 2) << "\n";
        out.flush();
        app.quit();
    });
    acquisition.start();
    probe.start(5);
    return app.exec();
}
