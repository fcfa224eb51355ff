// Grabs the images of docs/images from the running workstation, offscreen: the main
// window on the simulated bench (English and Simplified Chinese), the acceptance wizard
// on its parameters page, and the reviewer with a session open.
//   starbench_screenshots OUT_DIR SESSIONS_DIR SESSION_FILE
#include "app/cli/bench_options.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "ui/i18n/workstation_translator.h"
#include "ui/liveview/frame_canvas.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/mainwindow/main_window.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/wizard_context.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <cstdio>
#include <functional>

using namespace starbench;

namespace {

// Runs the event loop until `done` or the timeout; returns whether `done` came true.
bool waitFor(const std::function<bool()> &done, int timeout_ms)
{
    QElapsedTimer timer;
    timer.start();
    while (!done() && timer.elapsed() < timeout_ms)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    return done();
}

void pause(int ms)
{
    waitFor([] { return false; }, ms);
}

bool save(QWidget &widget, const QString &path)
{
    const bool ok = widget.grab().save(path);
    std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(path));
    return ok;
}

struct Workstation {
    QTemporaryDir dir;
    app::BenchChoice choice;
    hal::Bench bench;
    std::unique_ptr<ui::WizardContext> wizards;
    std::unique_ptr<ui::WorkstationSettings> settings;

    explicit Workstation(const QString &sessions)
    {
        choice.seed = 3;
        choice.clock = app::BenchClock::RealTime;
        bench = app::makeBench(choice);
        wizards = std::make_unique<ui::WizardContext>(bench);
        wizards->instrument = planInstrumentOf(bench);
        wizards->bench_json = app::sessionBenchJson(choice, bench.description);
        wizards->sessions_folder = sessions;
        settings = std::make_unique<ui::WorkstationSettings>(dir.filePath(QStringLiteral("settings.ini")),
                                                             QSettings::IniFormat);
    }
};

bool mainWindowShot(const QString &sessions, const QString &path)
{
    Workstation station(sessions);
    ui::MainWindow window(station.bench, *station.wizards, *station.settings);
    window.resize(1600, 1000);
    window.show();
    station.bench.turntable->moveTo({0.35, -0.2});
    waitFor([&] { return window.liveView().framesShown() >= 8; }, 30000);
    return save(window, path);
}

// The live view as a capture tool: auto-stretch, zoomed to 8 screen pixels per detector
// pixel about the star, its histogram, profile figures and sensor controls.
bool captureViewShot(const QString &sessions, const QString &path)
{
    Workstation station(sessions);
    ui::MainWindow window(station.bench, *station.wizards, *station.settings);
    window.resize(1600, 1000);
    window.show();
    station.bench.turntable->moveTo({0.35, -0.2});
    waitFor([&] { return window.liveView().framesShown() >= 4; }, 30000);
    ui::LevelsChoice levels;
    levels.mode = ui::LevelsMode::Auto;
    levels.auto_k = 40.0;
    window.liveView().setLevelsChoice(levels);
    window.liveView().fullView().oneToOne();
    window.liveView().fullView().zoomAbout(8.0, window.liveView().fullView().rect().center());
    const std::uint64_t shown = window.liveView().framesShown();
    waitFor([&] { return window.liveView().framesShown() >= shown + 4; }, 30000);
    window.liveView().fullView().oneToOne();  // about the star where it settled
    window.liveView().fullView().zoomAbout(8.0, window.liveView().fullView().rect().center());
    pause(300);
    return save(window.liveView(), path);
}

bool wizardShot(const QString &sessions, const QString &path)
{
    Workstation station(sessions);
    ui::MainWindow window(station.bench, *station.wizards, *station.settings);
    window.show();
    ui::ProcedureWizard *wizard = window.openWizard(static_cast<int>(Procedure::Acceptance));
    wizard->resize(1200, 860);
    auto next = [&] {
        QAbstractButton *button = wizard->button(QWizard::NextButton);
        waitFor([&] { return button->isEnabled(); }, 20000);
        button->click();
        pause(300);
    };
    next();  // bench check
    wizard->findChild<QLineEdit *>(QStringLiteral("serialEdit"))->setText(QStringLiteral("SN-2026-0042"));
    wizard->findChild<QLineEdit *>(QStringLiteral("modelEdit"))->setText(QStringLiteral("VHP-ST 20"));
    wizard->findChild<QLineEdit *>(QStringLiteral("operatorEdit"))->setText(QStringLiteral("L. Chen"));
    next();  // lab conditions and identification
    pause(1500);
    next();  // alignment
    pause(1500);
    const bool ok = save(*wizard, path);
    wizard->close();
    return ok;
}

bool reviewerShot(const QString &sessions, const QString &session_file, const QString &path)
{
    ui::ReviewerWindow reviewer(sessions);
    reviewer.resize(1500, 950);
    reviewer.show();
    bool opened = false;
    QObject::connect(&reviewer.controller(), &ui::ReviewerController::sessionOpened, [&] { opened = true; });
    reviewer.openSessionFile(session_file);
    waitFor([&] { return opened; }, 60000);
    // The results of the session, rather than its overview.
    for (QTabWidget *tabs : reviewer.findChildren<QTabWidget *>())
        for (int i = 0; i < tabs->count(); ++i)
            if (tabs->tabText(i) == QObject::tr("Results"))
                tabs->setCurrentIndex(i);
    pause(1500);
    return opened && save(reviewer, path);
}

} // namespace

int main(int argc, char **argv)
{
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    if (argc != 4) {
        std::fprintf(stderr, "usage: starbench_screenshots OUT_DIR SESSIONS_DIR SESSION_FILE\n");
        return 2;
    }
    const QDir out(QString::fromLocal8Bit(argv[1]));
    const QString sessions = QString::fromLocal8Bit(argv[2]);
    const QString session_file = QString::fromLocal8Bit(argv[3]);
    bool ok = mainWindowShot(sessions, out.filePath(QStringLiteral("mainwindow.png")));
    ok = captureViewShot(sessions, out.filePath(QStringLiteral("liveview-zoom.png"))) && ok;
    ok = wizardShot(sessions, out.filePath(QStringLiteral("wizard.png"))) && ok;
    ok = reviewerShot(sessions, session_file, out.filePath(QStringLiteral("reviewer.png"))) && ok;
    ui::installWorkstationLanguage(application, QStringLiteral("zh_CN"));
    ok = mainWindowShot(sessions, out.filePath(QStringLiteral("mainwindow-zh_CN.png"))) && ok;
    return ok ? 0 : 1;
}
