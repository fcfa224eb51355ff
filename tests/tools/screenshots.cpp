// Grabs the images of docs/images from the running workstation, offscreen: the main
// window on the simulated bench (English and Simplified Chinese), the capture view, the
// acceptance wizard, the operator flow (a run held on its run page, its results with the
// unit's banner, the next unit), and the reviewer (results, timeline, two units' plots
// overlaid, a figure's trend across the folder). The operator signs in programmatically;
// the sessions are recorded here, in a lab folder under a home folder of the tool's own,
// so the window shows "~/lab", and a shot that shows any absolute path of the machine
// (machinePathsShownIn) fails the run.
//   starbench_screenshots OUT_DIR [SESSION_FILE]
// SESSION_FILE (copied into the lab folder) is the one reviewer.png shows; without it, the
// first unit of the operator flow. `starbench_screenshots OUT_DIR --sensitivity-plots` writes
// only sensitivity-plots.png: a short ladder run on the simulated bench, its detection and
// NEA plots side by side.
#include "app/cli/bench_options.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/run_preparation.h"
#include "core/run/runner.h"
#include "ui/plots/sensitivity_plots.h"
#include "ui/i18n/workstation_translator.h"
#include "ui/layout/display_path.h"
#include "ui/liveview/frame_canvas.h"
#include "ui/liveview/live_view_widget.h"
#include "ui/mainwindow/main_window.h"
#include "ui/reviewer/comparison_view.h"
#include "ui/reviewer/library_trend_view.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/reviewer/session_timeline_view.h"
#include "ui/reviewer/session_view.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/operator_session.h"
#include "ui/wizard/procedure_run_workflow.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_run.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLineEdit>
#include <QPushButton>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QHBoxLayout>
#include <qwt_plot.h>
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

// Saves the widget's image, unless it shows a path of this machine (then says which).
bool save(QWidget &widget, const QString &path)
{
    const QStringList machine_paths = ui::machinePathsShownIn(widget);
    for (const QString &text : machine_paths)
        std::fprintf(stderr, "%s shows a path of this machine: %s\n", qPrintable(path), qPrintable(text));
    const bool ok = machine_paths.isEmpty() && widget.grab().save(path);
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
        ui::WorkstationValues values = settings->values();
        values.sessions_folder = sessions;
        values.limits_arcsec[QStringLiteral("te_single.x")] = 3.0;
        values.limits_arcsec[QStringLiteral("te_single.y")] = 3.0;
        settings->setValues(values);
    }

    // The runs on a fresh virtual-clock bench whose sensor drops every 23rd frame (one failed
    // attempt, retried, for the timeline), described in the header as that bench.
    void runOnVirtualBench(std::uint64_t seed)
    {
        app::BenchChoice run_choice;
        run_choice.seed = seed;
        run_choice.clock = app::BenchClock::Virtual;
        run_choice.overrides = {"faults.sensor_drop_every=23"};
        wizards->bench_json = app::sessionBenchJson(run_choice, app::makeBench(run_choice).description);
        wizards->open_run_bench = [run_choice] { return app::makeBench(run_choice); };
    }
};

// As the sign-in dialog would: one of the settings' roles.
bool signIn(Workstation &station)
{
    ui::OperatorSession &session = *station.wizards->operator_session;
    session.setRoles(station.settings->values().operator_roles);
    const QString problem = session.signIn(QStringLiteral("L. Chen"), QStringLiteral("technician"));
    if (!problem.isEmpty())
        std::fprintf(stderr, "cannot sign in: %s\n", qPrintable(problem));
    return problem.isEmpty();
}

// A ladder of 6 .. 11 mag at three positions, 40 captures a rung, on the default simulated
// bench (virtual clock) with the Gaussian-fit centroid, analysed with the profile's PSF
// (sigma 0.8 px) and pixel noise (sqrt(20 + 0.5 + 5^2) = 6.75 e-) for the bound.
bool sensitivityPlotsShot(const QString &sessions, const QString &path)
{
    app::BenchChoice choice;
    choice.seed = 4;
    choice.clock = app::BenchClock::Virtual;
    hal::Bench bench = app::makeBench(choice);
    PlanParameters parameters;
    parameters.procedure = Procedure::Sensitivity;
    parameters.sensitivity = {6.0, 11.0, 0.25, 3, 0.6, 40};
    const Plan plan = buildPlan(parameters, planInstrumentOf(bench));
    SessionHeader header;
    header.procedure = "sensitivity";
    header.plan_json = planToJson(plan);
    header.bench_json = app::sessionBenchJson(choice, bench.description);
    RunOptions run_options;
    run_options.estimator = CentroidEstimator::GaussianFit;
    header.run_options_json = runOptionsToJson(run_options);
    const std::string file = QDir(sessions).filePath(QStringLiteral("sensitivity.starbench")).toStdString();
    std::unique_ptr<Session> session = makeSqliteSessionStorage()->create(file, header);
    Runner runner(plan, prepareRunDevices(bench, plan), *session, run_options);
    if (const RunSummary summary = runner.run(); summary.state != RunState::Finished) {
        std::fprintf(stderr, "the sensitivity run did not finish: %s\n", summary.message.c_str());
        return false;
    }
    session->close();
    AnalysisOptions options;
    applyAnalysisOption(options, "sensitivity.psf_sigma_px=0.8");
    applyAnalysisOption(options, "sensitivity.pixel_noise_e=6.75");
    const CampaignResult result = analyseSession(*session, options);
    if (!result.sensitivity) {
        std::fprintf(stderr, "the sensitivity run was not analysed\n");
        return false;
    }
    QWidget window;
    auto *layout = new QHBoxLayout(&window);
    auto *detection = new QwtPlot(&window);
    auto *nea = new QwtPlot(&window);
    layout->addWidget(detection);
    layout->addWidget(nea);
    ui::buildSensitivityDetectionPlot(*detection, *result.sensitivity);
    ui::buildSensitivityNeaPlot(*nea, *result.sensitivity, ui::NeaUnit::Arcsec);
    window.resize(1400, 560);
    window.show();
    pause(300);
    return save(window, path);
}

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
    signIn(station);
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
    next();  // lab conditions and identification
    pause(1500);
    next();  // alignment
    pause(1500);
    const bool ok = save(*wizard, path);
    wizard->close();
    return ok;
}

// Two units of one model, te-single, with the operator signed in: the first run held after two
// steps (its run page and step list shot while it waits) and resumed, its results with the
// unit's banner; Next unit for the second. Returns the two sessions' paths.
QStringList operatorFlowShots(const QString &sessions, const QDir &out, bool &ok)
{
    Workstation station(sessions);
    station.runOnVirtualBench(51);
    ui::MainWindow window(station.bench, *station.wizards, *station.settings);
    window.show();
    signIn(station);
    ui::ProcedureWizard *wizard = window.openWizard(static_cast<int>(Procedure::TeSingle));
    wizard->resize(1200, 860);
    QAbstractButton *next = wizard->button(QWizard::NextButton);
    const auto click = [&](QAbstractButton *button) {
        waitFor([&] { return button->isEnabled(); }, 60000);
        button->click();
        pause(200);
    };
    click(next);  // bench check
    wizard->findChild<QLineEdit *>(QStringLiteral("serialEdit"))->setText(QStringLiteral("SN-2026-0041"));
    wizard->findChild<QLineEdit *>(QStringLiteral("modelEdit"))->setText(QStringLiteral("VHP-ST 20"));
    click(next);  // lab conditions and identification
    click(next);  // alignment
    wizard->findChild<QLineEdit *>(QStringLiteral("param:te_single.positions"))->setText(QStringLiteral("6"));
    wizard->findChild<QLineEdit *>(QStringLiteral("param:te_single.captures"))->setText(QStringLiteral("20"));
    ui::WizardRun &run = wizard->workflow().run();
    run.pauseAfterSteps(2);
    click(wizard->button(QWizard::CommitButton));
    waitFor([&] { return run.isPaused(); }, 60000);
    pause(300);
    ok = save(*wizard, out.filePath(QStringLiteral("wizard-run.png"))) && ok;
    run.resume();
    click(next);  // the results
    pause(500);
    ok = save(*wizard, out.filePath(QStringLiteral("wizard-results.png"))) && ok;
    QStringList paths{run.sessionPath()};
    wizard->findChild<QPushButton *>(QStringLiteral("saveResultButton"))->click();
    // Next unit (another sensor: another seed): only the new serial.
    station.runOnVirtualBench(52);
    wizard->findChild<QLineEdit *>(QStringLiteral("nextSerialEdit"))->setText(QStringLiteral("SN-2026-0042"));
    wizard->findChild<QPushButton *>(QStringLiteral("nextUnitButton"))->click();
    click(next);
    pause(300);
    paths << wizard->workflow().run().sessionPath();
    wizard->findChild<QPushButton *>(QStringLiteral("saveResultButton"))->click();
    wizard->close();
    return paths;
}

void showTab(QTabWidget &tabs, QWidget *page)
{
    tabs.setCurrentWidget(page);
    pause(300);
}

bool reviewerShots(const QString &sessions, const QString &shown, const QStringList &units, const QDir &out)
{
    ui::ReviewerWindow reviewer(sessions);
    reviewer.resize(1500, 950);
    reviewer.show();
    waitFor([&] { return !reviewer.controller().scanner().isRunning(); }, 60000);
    bool opened = false;
    QObject::connect(&reviewer.controller(), &ui::ReviewerController::sessionOpened, [&] { opened = true; });
    const auto open = [&](const QString &file) {
        opened = false;
        reviewer.openSessionFile(file);
        return waitFor([&] { return opened; }, 120000);
    };
    if (!open(shown))
        return false;
    ui::SessionView &view = reviewer.sessionView();
    for (int i = 0; i < view.tabs().count(); ++i)
        if (view.tabs().tabText(i) == QObject::tr("Results"))
            view.tabs().setCurrentIndex(i);
    pause(1000);
    bool ok = save(reviewer, out.filePath(QStringLiteral("reviewer.png")));

    // The timeline of the first unit (held, resumed, a dropped frame), its fault selected.
    if (shown != units.value(0) && !open(units.value(0)))
        return false;
    showTab(view.tabs(), &view.timeline());
    ui::TimelineCanvas &canvas = view.timeline().canvas();
    for (std::size_t i = 0; i < canvas.timeline().items().size(); ++i)
        if (canvas.timeline().items()[i].lane == ui::TimelineLane::Faults) {
            canvas.select(static_cast<int>(i));
            break;
        }
    pause(300);
    ok = save(reviewer, out.filePath(QStringLiteral("reviewer-timeline.png"))) && ok;

    // The two units side by side, their plots overlaid.
    bool compared = false;
    QObject::connect(&reviewer.controller(), &ui::ReviewerController::comparisonReady, [&] { compared = true; });
    reviewer.compareSessionFiles(units.value(0), units.value(1));
    waitFor([&] { return compared; }, 60000);
    reviewer.comparisonView().pages().setCurrentIndex(1);
    pause(1000);
    ok = compared && save(reviewer, out.filePath(QStringLiteral("reviewer-overlay.png"))) && ok;

    // te_single.x across the folder's units of the model.
    ui::LibraryTrendView *trend = reviewer.openLibraryTrend();
    trend->setQuery(QStringLiteral("te_single.x"), QStringLiteral("VHP-ST 20"));
    trend->showTrend();
    waitFor([&] { return !trend->isReading(); }, 60000);
    pause(300);
    ok = trend->chartData().has_value() && save(*trend->window(), out.filePath(QStringLiteral("reviewer-trend.png"))) && ok;
    trend->window()->close();
    return ok;
}

} // namespace

int main(int argc, char **argv)
{
    // A home folder of the tool's own: the lab folder in it shows as "~/lab".
    QTemporaryDir home;
    if (!home.isValid()) {
        std::fprintf(stderr, "cannot make a temporary home folder\n");
        return 1;
    }
    qputenv("HOME", QFile::encodeName(home.path()));
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    if (argc == 3 && QString::fromLocal8Bit(argv[2]) == QLatin1String("--sensitivity-plots")) {
        const QDir out(QDir::current().absoluteFilePath(QString::fromLocal8Bit(argv[1])));
        const QString lab = QDir(home.path()).filePath(QStringLiteral("lab"));
        QDir().mkpath(lab);
        return sensitivityPlotsShot(lab, out.filePath(QStringLiteral("sensitivity-plots.png"))) ? 0 : 1;
    }
    if (argc != 2 && argc != 3) {
        std::fprintf(stderr, "usage: starbench_screenshots OUT_DIR [SESSION_FILE | --sensitivity-plots]\n");
        return 2;
    }
    const QDir out(QDir::current().absoluteFilePath(QString::fromLocal8Bit(argv[1])));
    const QString sessions = QDir(home.path()).filePath(QStringLiteral("lab"));
    QDir().mkpath(sessions);
    QString shown;
    if (argc == 3) {
        const QString given = QDir::current().absoluteFilePath(QString::fromLocal8Bit(argv[2]));
        shown = QDir(sessions).filePath(QFileInfo(given).fileName());
        if (!QFile::copy(given, shown)) {
            std::fprintf(stderr, "cannot copy %s into the lab folder\n", qPrintable(given));
            return 1;
        }
    }
    QDir::setCurrent(home.path());  // the working folder is no path of the machine's to show either
    bool ok = mainWindowShot(sessions, out.filePath(QStringLiteral("mainwindow.png")));
    ok = captureViewShot(sessions, out.filePath(QStringLiteral("liveview-zoom.png"))) && ok;
    ok = wizardShot(sessions, out.filePath(QStringLiteral("wizard.png"))) && ok;
    const QStringList units = operatorFlowShots(sessions, out, ok);
    ok = units.size() == 2 && reviewerShots(sessions, shown.isEmpty() ? units.value(0) : shown, units, out) && ok;
    ui::installWorkstationLanguage(application, QStringLiteral("zh_CN"));
    ok = mainWindowShot(sessions, out.filePath(QStringLiteral("mainwindow-zh_CN.png"))) && ok;
    return ok ? 0 : 1;
}
