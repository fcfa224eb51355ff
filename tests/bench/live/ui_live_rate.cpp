// The live view at the sensor's frame rate, measured: runs the real LiveAcquisition and
// LiveViewWidget on the simulated bench (real-time clock) under the offscreen platform
// and prints the frames per second delivered and painted, what each frame's capture and
// processing took, and the UI event loop's latency (a 5 ms timer measuring its own
// lateness). With --lsfe N, a test wizard's LSFE run (N positions x 20 captures, recorded
// into a session by WizardRun on a simulated bench of its own on the virtual clock, its
// steps drawn live in a centroid plot) goes on meanwhile, as fast as the CPU allows.
// Not a test: bin/ui_live_rate [--seconds S] [--exposure-ms MS] [--stretch linear|log|false] [--lsfe N]
#include "app/cli/bench_options.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "hal/api/bench.h"
#include "ui/liveview/live_acquisition.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/plots/centroid_plot.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_run.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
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
    int lsfe_positions = 0;  // 0: no run alongside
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
        else if (a == QLatin1String("--lsfe") && has_value) {
            options.lsfe_positions = args[++i].toInt(&ok);
            ok = ok && options.lsfe_positions > 0;
        } else if (a == QLatin1String("--stretch") && has_value) {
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

    // The LSFE run alongside, on a bench of its own (as a wizard runs on the simulated bench).
    QTemporaryDir run_dir;
    app::BenchChoice run_choice = choice;
    run_choice.clock = app::BenchClock::Virtual;
    hal::Bench run_bench = app::makeBench(run_choice);
    ui::WizardContext run_context(run_bench);
    run_context.instrument = planInstrumentOf(run_bench);
    run_context.bench_json = app::sessionBenchJson(run_choice, run_bench.description);
    run_context.sessions_folder = run_dir.path();
    run_context.software_version = "ui_live_rate";
    ui::WizardRun run(run_context);
    ui::CentroidPlot run_plot;
    run_plot.resize(800, 400);
    if (options.lsfe_positions > 0)
        run_plot.show();
    std::uint64_t run_captures = 0;
    QObject::connect(&run, &ui::WizardRun::stepCommitted, &run_plot, [&](const StepRecords &step) {
        for (const CaptureRecord &c : step.captures)
            run_plot.addCentroid(c.timestamp_s, c.x_px, c.y_px);
        run_captures += step.captures.size();
    });
    auto startRun = [&] {
        PlanParameters parameters;
        parameters.procedure = Procedure::Lsfe;
        parameters.lsfe.positions = options.lsfe_positions;
        const PreparedRun prepared = prepareRun(parameters, run_context.instrument);
        SessionIdentity identity;
        identity.uut_serial = "BENCH-1";
        run.start(prepared.plan, identity, {}, run_dir.filePath(QStringLiteral("lsfe.starbench")));
    };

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
    std::uint64_t run_captures_at_start = 0;
    int run_step_at_start = 0;
    auto startMeasuring = [&] {
        measuring = true;
        run_captures_at_start = run_captures;
        run_step_at_start = run.progress().steps_done;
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
        const std::uint64_t run_captures_measured = run_captures - run_captures_at_start;
        const int run_steps_measured = run.progress().steps_done - run_step_at_start;
        const bool run_was_going = options.lsfe_positions > 0 && !run.hasEnded();
        if (options.lsfe_positions > 0)
            run.abortAndWait();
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
        if (options.lsfe_positions > 0) {
            out << "  LSFE run alongside  " << QString::number(run_steps_measured / elapsed_s, 'f', 1) << " steps/s, "
                << QString::number(static_cast<double>(run_captures_measured) / elapsed_s, 'f', 0)
                << " captures/s drawn live; " << (run_was_going ? "still running at the end" : "ENDED EARLY: use a larger N")
                << "\n";
        }
        out.flush();
        app.quit();
    });
    acquisition.start();
    probe.start(5);
    if (options.lsfe_positions > 0)
        startRun();
    return app.exec();
}
