// Grabs docs/images/liveview-genicam.png: the main window on the shipped genicam bench
// (resources/benches/genicam-fake.json), its camera an in-process Aravis GigE Vision fake
// on 127.0.0.1 whose frames show a star rendered by hal/sim's spot renderer. Offscreen.
//   starbench_genicam_screenshot OUT_PNG
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "genicam_fake.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/mainwindow/main_window.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <cstdio>

using namespace starbench;

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: starbench_genicam_screenshot OUT_PNG\n");
        return 2;
    }
    test::StarFakeCamera camera(test::fakeSerial("P"), test::FakeStar{301.4, 188.7, 4.0e6});
    // The shipped bench, its camera this program's fake.
    QFile shipped(QStringLiteral(STARBENCH_BENCHES_DIR "/genicam-fake.json"));
    if (!shipped.open(QIODevice::ReadOnly)) {
        std::fprintf(stderr, "cannot read %s\n", qPrintable(shipped.fileName()));
        return 1;
    }
    QByteArray bench_json = shipped.readAll();
    bench_json.replace("\"device\": \"GV01\"", "\"device\": \"" + QByteArray::fromStdString(camera.serial()) + "\"");
    QTemporaryDir dir;
    const QString bench_path = dir.filePath(QStringLiteral("genicam.json"));
    QFile bench_file(bench_path);
    if (!bench_file.open(QIODevice::WriteOnly) || bench_file.write(bench_json) != bench_json.size())
        return 1;
    bench_file.close();

    app::BenchChoice choice;
    choice.configuration = bench_path.toStdString();
    choice.clock = app::BenchClock::RealTime;
    hal::Bench bench = app::makeBench(choice);
    ui::WizardContext wizards(bench);
    wizards.instrument = planInstrumentOf(bench);
    wizards.bench_json = app::sessionBenchJson(choice, bench.description);
    wizards.sessions_folder = dir.path();
    ui::WorkstationSettings settings(dir.filePath(QStringLiteral("settings.ini")), QSettings::IniFormat);
    ui::MainWindow window(bench, wizards, settings);
    window.resize(1600, 1000);
    window.show();
    QElapsedTimer timer;
    timer.start();
    while (window.liveView().framesShown() < 12 && timer.elapsed() < 30000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    if (window.liveView().framesShown() < 12) {
        std::fprintf(stderr, "the live view showed %llu frames in 30 s\n",
                     static_cast<unsigned long long>(window.liveView().framesShown()));
        return 1;
    }
    const bool ok = window.grab().save(QString::fromLocal8Bit(argv[1]));
    std::printf("%s %s (%llu frames shown)\n", ok ? "wrote" : "FAILED", argv[1],
                static_cast<unsigned long long>(window.liveView().framesShown()));
    return ok ? 0 : 1;
}
