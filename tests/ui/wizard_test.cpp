// Each test wizard clicked through on a simulated bench with a virtual clock, to a saved
// session whose figures equal those of `starbench run` with the same seed and parameters;
// and the guards: a plan the dry run rejects cannot start, an invalid serial blocks Next,
// an aborted run keeps a resumable session, closing during a run asks first, and so does
// finishing with a result that is not saved.
#include "wizard_test_support.h"

#include "core/geometry/camera_model.h"
#include "core/plan/acceptance_include.h"
#include "ui/jog/jog_controller.h"

#include <cmath>
#include <algorithm>
#include <QCheckBox>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTableWidget>

using namespace starbench;
using namespace wizard_test;

namespace {

const Params kTeStatic{{QStringLiteral("te_static.duration_s"), QStringLiteral("20")},
                       {QStringLiteral("te_static.chunk_s"), QStringLiteral("10")}};
const Params kTeSingle{{QStringLiteral("te_single.positions"), QStringLiteral("4")},
                       {QStringLiteral("te_single.captures"), QStringLiteral("20")}};
const Params kHsfe{{QStringLiteral("hsfe.steps_per_route"), QStringLiteral("12")},
                   {QStringLiteral("hsfe.captures_per_step"), QStringLiteral("3")}};
const Params kLsfe{{QStringLiteral("lsfe.positions"), QStringLiteral("120")},
                   {QStringLiteral("lsfe.captures"), QStringLiteral("3")}};

} // namespace

class WizardTest : public QObject {
    Q_OBJECT

    // Start -> run to the end -> results; `path` is the session's.
    void runToResults(ui::ProcedureWizard &wizard, QString &path)
    {
        QAbstractButton *start = button(wizard, QWizard::CommitButton);
        QVERIFY2(start->isEnabled(), qPrintable(wizard.workflow().planProblem()));
        QSignalSpy started(&wizard, &ui::ProcedureWizard::runStarted);
        QSignalSpy finished(&wizard, &ui::ProcedureWizard::runFinished);
        QTest::mouseClick(start, Qt::LeftButton);
        if (wizard.currentId() != int(ui::ProcedureWizard::RunPageId))
            qWarning("%s", qPrintable(wizard.workflow().runProblem()));
        QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::RunPageId));
        QCOMPARE(started.count(), 1);
        QAbstractButton *next = button(wizard, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 60000);
        QCOMPARE(finished.count(), 1);
        QVERIFY2(wizard.workflow().run().problem().isEmpty(), qPrintable(wizard.workflow().run().problem()));
        QVERIFY(child<QLabel>(wizard, QStringLiteral("stepLabel"))->text().startsWith(QStringLiteral("step ")));
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::ResultsPageId));
        QVERIFY(child<QTableWidget>(wizard, QStringLiteral("figuresTable"))->rowCount() > 0);
        path = wizard.workflow().run().sessionPath();
        QVERIFY(child<QLabel>(wizard, QStringLiteral("sessionPathLabel"))->text().contains(path));
    }

    // Start -> run to the end -> results -> Save result; `path` is the session's.
    void runToSavedResult(ui::ProcedureWizard &wizard, QString &path)
    {
        runToResults(wizard, path);
        if (QTest::currentTestFailed())
            return;
        auto *save = child<QPushButton>(wizard, QStringLiteral("saveResultButton"));
        QVERIFY(save->isEnabled());
        QTest::mouseClick(save, Qt::LeftButton);
        QVERIFY(!save->isEnabled());
    }

    // The command line's run of the same procedure, seed and parameters, and its figures
    // against the wizard's: equal to the last bit.
    void compareWithCommandLine(const QString &procedure, std::uint64_t seed, const Params &params,
                                const QString &wizard_session, QTemporaryDir &dir, const QStringList &run_args = {})
    {
        QStringList args{QStringLiteral("run"), procedure, QStringLiteral("--seed"), QString::number(seed)};
        args << run_args;
        for (const auto &[name, value] : params)
            args << QStringLiteral("--param") << QStringLiteral("%1=%2").arg(name, value);
        const QString cli_session = dir.filePath(QStringLiteral("cli-%1.starbench").arg(procedure));
        args << QStringLiteral("--out") << cli_session;
        const Outcome cli = runStarbench(args);
        QVERIFY2(cli.exit_code == 0, qPrintable(cli.err));
        const StoredResult expected = savedResult(cli_session);
        const StoredResult actual = savedResult(wizard_session);
        QVERIFY(actual.procedure == expected.procedure);
        QCOMPARE(actual.figures.size(), expected.figures.size());
        QVERIFY(!actual.figures.empty());
        for (std::size_t i = 0; i < expected.figures.size(); ++i) {
            const ResultFigure &a = actual.figures[i];
            const ResultFigure &e = expected.figures[i];
            QVERIFY(a.quantity == e.quantity);
            QVERIFY2(a.value_arcsec == e.value_arcsec,
                     qPrintable(QStringLiteral("%1: wizard %2, command line %3")
                                    .arg(QString::fromStdString(a.quantity))
                                    .arg(a.value_arcsec, 0, 'g', 17)
                                    .arg(e.value_arcsec, 0, 'g', 17)));
            QVERIFY(a.interval_arcsec.lower == e.interval_arcsec.lower);
            QVERIFY(a.interval_arcsec.upper == e.interval_arcsec.upper);
        }
        const auto wizard_file = makeSqliteSessionStorage()->open(wizard_session.toStdString(), SessionOpenMode::ReadOnly);
        const auto cli_file = makeSqliteSessionStorage()->open(cli_session.toStdString(), SessionOpenMode::ReadOnly);
        QVERIFY(wizard_file->integrity().verified);
        QVERIFY(wizard_file->planJson() == cli_file->planJson());
        QVERIFY2(wizard_file->header().bench_json == cli_file->header().bench_json, wizard_file->header().bench_json.c_str());
        QVERIFY(wizard_file->header().run_options_json == cli_file->header().run_options_json);
        QVERIFY(wizard_file->header().identity.uut_serial == "SN-1001");
    }

    // `acquisition_px`, when given, is typed into the page's acquisition window and passed
    // to the command line as --acquisition-window. `ticks` are check boxes set on the page
    // (object name, checked) before the fields are typed, `ticked_params` the --param
    // assignments they stand for.
    void wizardMatchesCommandLine(Procedure procedure, std::uint64_t seed, const Params &params,
                                  const QString &acquisition_px = {}, const QList<QPair<QString, bool>> &ticks = {},
                                  const QStringList &ticked_params = {})
    {
        Bench bench(seed);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(procedure, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-1001"));
        if (QTest::currentTestFailed())
            return;
        for (const auto &[name, checked] : ticks) {
            auto *box = child<QCheckBox>(*wizard, name);
            QVERIFY2(box && box->isVisible(), qPrintable(name));
            box->setChecked(checked);
        }
        setParameters(*wizard, params);
        QStringList run_args;
        for (const QString &assignment : ticked_params)
            run_args << QStringLiteral("--param") << assignment;
        if (!acquisition_px.isEmpty()) {
            auto *edit = child<QLineEdit>(*wizard, QStringLiteral("run:acquisition_window_px"));
            QCOMPARE(edit->text(), QStringLiteral("64"));
            edit->setText(QStringLiteral("2"));  // narrower than the capture window: refused, kept
            QCOMPARE(wizard->workflow().acquisitionWindowPx(), 64);
            QVERIFY(!edit->styleSheet().isEmpty());
            edit->setText(acquisition_px);
            QCOMPARE(wizard->workflow().acquisitionWindowPx(), acquisition_px.toInt());
            run_args << QStringLiteral("--acquisition-window") << acquisition_px;
        }
        QStringList queued;  // what the application would queue for the archive
        bench.context->queue_for_archive = [&queued](const QString &path) { queued << path; };
        QString session;
        runToSavedResult(*wizard, session);
        if (QTest::currentTestFailed())
            return;
        QCOMPARE(queued, QStringList({session, session}));  // closed, then its result saved
        compareWithCommandLine(QString::fromStdString(procedureName(procedure)), seed, params, session, bench.dir,
                               run_args);
    }

    // The keys of a wizard's parameter fields, each checked to be the planner's and to
    // read its shown text back to the same value.
    static void fieldKeys(Bench &bench, Procedure procedure, QStringList &out)
    {
        ui::ProcedureRunWorkflow flow(procedure, *bench.context);
        for (const ui::PlannerField *field : flow.parameterFields()) {
            QVERIFY2(ui::findPlannerField(field->key) == field, qPrintable(field->key));
            PlanParameters read;
            if (ui::isTypedAsAngle(field->key)) {
                // Shown as an angle (the micro-step's 10.04″), its plan value the default's exactly.
                QVERIFY2(!flow.parameterEquivalent(field->key).isEmpty(), qPrintable(field->key));
                QVERIFY2(field->format(read) == field->format(flow.parameters()), qPrintable(field->key));
                out << field->key;
                continue;
            }
            QVERIFY(field->parse(read, flow.parameterText(field->key)).isEmpty());
            QVERIFY2(field->format(read) == field->format(flow.parameters()), qPrintable(field->key));
            out << field->key;
        }
        if (procedure == Procedure::Hsfe) {
            PlanParameters read;
            ui::findPlannerField(QStringLiteral("hsfe.step_pixel_fraction"))
                ->parse(read, flow.parameterText(QStringLiteral("hsfe.step_pixel_fraction")));
            QVERIFY(read.hsfe.step_pixel_fraction == PlanParameters{}.hsfe.step_pixel_fraction);
        }
    }

    // A te-single run of 40 x 40 started and paused with the Pause button. The run also
    // holds at step 5 at the latest, so that an optimised build on the virtual clock
    // cannot finish it before the click arrives.
    static void startPausedTeSingleRun(ui::ProcedureWizard &wizard, const QString &serial)
    {
        toParameters(wizard, serial);
        if (QTest::currentTestFailed())
            return;
        setParameters(wizard, {{QStringLiteral("te_single.positions"), QStringLiteral("40")},
                               {QStringLiteral("te_single.captures"), QStringLiteral("40")}});
        ui::WizardRun &run = wizard.workflow().run();
        run.pauseAfterSteps(5);
        QTest::mouseClick(button(wizard, QWizard::CommitButton), Qt::LeftButton);
        QVERIFY(run.isStarted());
        auto *pause = child<QPushButton>(wizard, QStringLiteral("pauseButton"));
        QVERIFY(pause->isEnabled());
        QTest::mouseClick(pause, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.isPaused(), 10000);
        QVERIFY(!run.hasEnded());
    }

private slots:
    void teStaticWizardMatchesCommandLine() { wizardMatchesCommandLine(Procedure::TeStatic, 11, kTeStatic); }
    void hsfeWizardMatchesCommandLine() { wizardMatchesCommandLine(Procedure::Hsfe, 12, kHsfe); }
    void lsfeWizardMatchesCommandLine() { wizardMatchesCommandLine(Procedure::Lsfe, 13, kLsfe); }
    // Offered by the Test menu like the method's procedures: a short magnitude ladder.
    void sensitivityWizardMatchesCommandLine()
    {
        wizardMatchesCommandLine(Procedure::Sensitivity, 17,
                                 {{QStringLiteral("sensitivity.magnitude_min"), QStringLiteral("6")},
                                  {QStringLiteral("sensitivity.magnitude_max"), QStringLiteral("7")},
                                  {QStringLiteral("sensitivity.positions"), QStringLiteral("2")},
                                  {QStringLiteral("sensitivity.captures"), QStringLiteral("5")}});
    }
    // Offered by the Test menu too: the default rate sweeps, few samples each.
    void rateWizardMatchesCommandLine()
    {
        wizardMatchesCommandLine(Procedure::Rate, 19,
                                 {{QStringLiteral("rate.samples"), QStringLiteral("3")},
                                  {QStringLiteral("rate.field_fraction"), QStringLiteral("0.7")}});
    }
    // The rate list typed and the axes ticked on the page are the command line's lists.
    void rateWizardListsMatchCommandLine()
    {
        wizardMatchesCommandLine(Procedure::Rate, 21,
                                 {{QStringLiteral("rate.rates_deg_s"), QStringLiteral("0.5, 2")},
                                  {QStringLiteral("rate.samples"), QStringLiteral("3")}},
                                 {},
                                 {{QStringLiteral("paramChoice:rate.axes:azimuth"), false},
                                  {QStringLiteral("paramChoice:rate.axes:both"), false}},
                                 {QStringLiteral("rate.axes=tilt")});
    }

    // A bad rate entry and no axis each block Start with the reason; a fixed one releases it.
    void rateWizardRefusesABadEntryAndNoAxis()
    {
        Bench bench(22);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Rate, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-1001"));
        if (QTest::currentTestFailed())
            return;
        ui::ProcedureRunWorkflow &flow = wizard->workflow();
        QAbstractButton *start = button(*wizard, QWizard::CommitButton);
        QVERIFY(start->isEnabled());
        auto *rates = child<QLineEdit>(*wizard, QStringLiteral("param:rate.rates_deg_s"));
        rates->setText(QStringLiteral("0.5, fast"));
        QCOMPARE(flow.parameterProblem(QStringLiteral("rate.rates_deg_s")),
                 QStringLiteral("rate.rates_deg_s: entry 2 of 2, \"fast\", is not a number"));
        QVERIFY(!start->isEnabled());
        rates->setText(QStringLiteral("0.5, 1"));
        QVERIFY2(start->isEnabled(), qPrintable(flow.planProblem()));
        QCOMPARE(flow.parameters().rate.rates_deg_s, (std::vector<double>{0.5, 1.0}));
        for (const char *axis : {"azimuth", "tilt", "both"})
            child<QCheckBox>(*wizard, QStringLiteral("paramChoice:rate.axes:") + QLatin1String(axis))->setChecked(false);
        QCOMPARE(flow.planProblem(), QStringLiteral("rate.axes: choose at least one axis"));
        QVERIFY(!start->isEnabled());
        child<QCheckBox>(*wizard, QStringLiteral("paramChoice:rate.axes:both"))->setChecked(true);
        QVERIFY2(start->isEnabled(), qPrintable(flow.planProblem()));
        QCOMPARE(flow.parameters().rate.axes, std::vector<RateAxis>{RateAxis::Both});
    }

    // Offered by the Test menu too: a short profile up and down again at one position, on
    // the simulated chamber and the virtual clock.
    void thermalWizardMatchesCommandLine()
    {
        wizardMatchesCommandLine(Procedure::Thermal, 18,
                                 {{QStringLiteral("thermal.setpoints_c"), QStringLiteral("20,30,20")},
                                  {QStringLiteral("thermal.settle_hold_s"), QStringLiteral("60")},
                                  {QStringLiteral("thermal.positions"), QStringLiteral("1")},
                                  {QStringLiteral("thermal.captures"), QStringLiteral("5")}});
    }
    // The run's acquisition window, widened on the page, is the command line's (the
    // sessions' run options are compared whole).
    void wizardAcquisitionWindowMatchesCommandLine()
    {
        wizardMatchesCommandLine(Procedure::Hsfe, 16, kHsfe, QStringLiteral("160"));
    }
    void acceptanceWizardMatchesCommandLine()
    {
        wizardMatchesCommandLine(Procedure::Acceptance, 14, kLsfe + kTeStatic + kTeSingle + kHsfe);
    }
    // Acceptance with the sensitivity ladder ticked runs it as --param acceptance.include does.
    void acceptanceWizardIncludeMatchesCommandLine()
    {
        const Params ladder{{QStringLiteral("sensitivity.magnitude_min"), QStringLiteral("6")},
                            {QStringLiteral("sensitivity.magnitude_max"), QStringLiteral("8")},
                            {QStringLiteral("sensitivity.magnitude_step"), QStringLiteral("1")},
                            {QStringLiteral("sensitivity.positions"), QStringLiteral("2")},
                            {QStringLiteral("sensitivity.captures"), QStringLiteral("5")}};
        wizardMatchesCommandLine(Procedure::Acceptance, 23, kLsfe + kTeStatic + kTeSingle + kHsfe + ladder, {},
                                 {{QStringLiteral("include:sensitivity"), true}},
                                 {QStringLiteral("acceptance.include=sensitivity")});
    }

    // One include box per procedure acceptance can include, from its table; a part's fields
    // are shown, and counted, while it is included.
    void acceptanceIncludeBoxesShowTheirPartsFields()
    {
        Bench bench(24);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Acceptance, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-1001"));
        if (QTest::currentTestFailed())
            return;
        ui::ProcedureRunWorkflow &flow = wizard->workflow();
        const auto boxes = wizard->findChildren<QCheckBox *>(QRegularExpression(QStringLiteral("^include:")));
        QCOMPARE(boxes.size(), qsizetype(kAcceptanceIncludable.size()));
        for (Procedure part : kAcceptanceIncludable) {
            auto *box = child<QCheckBox>(*wizard, QStringLiteral("include:") + QString::fromStdString(procedureName(part)));
            QVERIFY(box && !box->isChecked());
        }
        auto *captures = child<QLineEdit>(*wizard, QStringLiteral("param:sensitivity.captures"));
        auto *axes = child<QWidget>(*wizard, QStringLiteral("param:rate.axes"));
        QVERIFY(captures && axes);
        QVERIFY(!captures->isVisible() && !axes->isVisible());
        QVERIFY(!flow.isParameterUsed(QStringLiteral("sensitivity.captures")));
        const std::size_t method_fields = flow.parameterFields().size();

        // An unused part's bad field does not block the plan.
        captures->setText(QStringLiteral("1"));
        QVERIFY2(flow.planAccepted(), qPrintable(flow.planProblem()));
        child<QCheckBox>(*wizard, QStringLiteral("include:sensitivity"))->setChecked(true);
        QVERIFY(captures->isVisible() && !axes->isVisible());
        QVERIFY(flow.isParameterUsed(QStringLiteral("sensitivity.captures")));
        QVERIFY(flow.parameterFields().size() > method_fields);
        QVERIFY2(flow.planProblem().contains(QStringLiteral("sensitivity.captures")), qPrintable(flow.planProblem()));
        captures->setText(QStringLiteral("5"));
        QVERIFY2(flow.planAccepted(), qPrintable(flow.planProblem()));
        QCOMPARE(flow.parameters().acceptance_include, std::vector<Procedure>{Procedure::Sensitivity});

        child<QCheckBox>(*wizard, QStringLiteral("include:rate"))->setChecked(true);
        QCOMPARE(flow.parameters().acceptance_include, (std::vector<Procedure>{Procedure::Sensitivity, Procedure::Rate}));
        QVERIFY(axes->isVisible());
        child<QCheckBox>(*wizard, QStringLiteral("include:sensitivity"))->setChecked(false);
        QCOMPARE(flow.parameters().acceptance_include, std::vector<Procedure>{Procedure::Rate});
        QVERIFY(!captures->isVisible());
    }

    // te-single, with the alignment done on the page: jog off, centre, then run; the
    // report is written from the result.
    void teSingleWizardAlignsAndMatchesCommandLine()
    {
        const std::uint64_t seed = 15;
        Bench bench(seed);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        wizard->show();
        QAbstractButton *next = button(*wizard, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 20000);
        QTest::mouseClick(next, Qt::LeftButton);
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("serialEdit")), QStringLiteral("SN-1001"));
        QTest::keyClicks(child<QPlainTextEdit>(*wizard, QStringLiteral("notesEdit")), QStringLiteral("first article"));
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::AlignmentPageId));
        ui::ProcedureRunWorkflow &flow = wizard->workflow();
        // At home the star sits on the principal point; one 0.1 deg jog moves it about 10 px.
        QTRY_VERIFY_WITH_TIMEOUT(flow.starOffset().has_value(), 20000);
        QVERIFY(flow.starOffset()->lengthPx() < 0.5);
        const double home_dx_px = flow.starOffset()->dx_px;
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("jogPlusRotation")), Qt::LeftButton);
        // Centred once a frame shows where the jog ended, as an operator would: a frame taken
        // mid-move, or still on its way to the view, does not show where the table stands.
        // 0.1 deg of rotation moves the star f * tan(0.1 deg) = 10.135 px along +x.
        QTRY_VERIFY_WITH_TIMEOUT(!bench.bench.turntable->status().moving, 20000);
        QTRY_VERIFY_WITH_TIMEOUT(flow.starOffset() && std::abs(flow.starOffset()->dx_px - home_dx_px - 10.135) < 0.2,
                                 20000);
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("centreStarButton")), Qt::LeftButton);
        QVERIFY2(flow.alignmentProblem().isEmpty(), qPrintable(flow.alignmentProblem()));
        QTRY_VERIFY_WITH_TIMEOUT(flow.starOffset() && flow.starOffset()->lengthPx() < 0.3, 20000);
        QVERIFY(child<QLabel>(*wizard, QStringLiteral("starOffsetLabel"))->text().contains(QStringLiteral("px")));
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ParametersPageId));
        setParameters(*wizard, kTeSingle);
        QSignalSpy logged(wizard.get(), &ui::ProcedureWizard::logEntry);
        QString session;
        runToSavedResult(*wizard, session);
        if (QTest::currentTestFailed())
            return;
        const QString report = bench.dir.filePath(QStringLiteral("report.html"));
        wizard->workflow().run().writeReport(report, {});
        // What the window's log is told: start, end, save and report, in that order.
        QStringList milestones;
        for (const QList<QVariant> &entry : logged)
            milestones << entry.at(1).toString();
        QCOMPARE(milestones.size(), 4);
        QVERIFY2(milestones[0].contains(QStringLiteral("run started, session ")) && milestones[0].contains(session),
                 qPrintable(milestones[0]));
        QVERIFY2(milestones[1].contains(QStringLiteral("run ended: ")), qPrintable(milestones[1]));
        QCOMPARE(logged.at(1).at(0).value<ui::EventLog::Level>(), ui::EventLog::Level::Info);
        QVERIFY2(milestones[2].contains(QStringLiteral("result saved in ")), qPrintable(milestones[2]));
        QVERIFY2(milestones[3].contains(QStringLiteral("report written: ")) && milestones[3].contains(report),
                 qPrintable(milestones[3]));
        QFile html(report);
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(html.readAll());
        QVERIFY(text.contains(QStringLiteral("SN-1001")));
        QVERIFY(text.contains(QStringLiteral("first article")));
        compareWithCommandLine(QStringLiteral("te-single"), seed, kTeSingle, session, bench.dir);
    }

    void planTheDryRunRejectsCannotStart()
    {
        Bench bench(16, {"turntable.limits.rotation_min_deg=-1", "turntable.limits.rotation_max_deg=1",
                         "turntable.limits.tilt_min_deg=-1", "turntable.limits.tilt_max_deg=1"});
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-2"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, kTeSingle);
        QAbstractButton *start = button(*wizard, QWizard::CommitButton);
        QVERIFY(!start->isEnabled());
        const QString status = child<QLabel>(*wizard, QStringLiteral("dryRunStatus"))->text();
        QVERIFY2(status.contains(QStringLiteral("beyond the limit 1 deg")), qPrintable(status));
        // Within +-1 deg (a twentieth of the 20 deg field) the same bench accepts it.
        child<QLineEdit>(*wizard, QStringLiteral("param:te_single.field_fraction"))->setText(QStringLiteral("0.05"));
        QVERIFY2(start->isEnabled(), qPrintable(wizard->workflow().planProblem()));
        // A field that is not a number blocks Start and names the field.
        child<QLineEdit>(*wizard, QStringLiteral("param:te_single.positions"))->setText(QStringLiteral("four"));
        QVERIFY(!start->isEnabled());
        QVERIFY(wizard->workflow().parameterProblem(QStringLiteral("te_single.positions")).contains(QStringLiteral("te_single.positions")));
    }

    // The parameters page edits the planner's fields: the ones of the procedure's parts,
    // the short-travel order only where positions are random, and each default shown as a
    // text that reads back to the same value (a micro-step of 1/3.5 px to the last bit).
    void parameterFieldsAreThePlannersAndReadBack()
    {
        Bench bench(20);
        QStringList te_static, lsfe, hsfe, acceptance;
        fieldKeys(bench, Procedure::TeStatic, te_static);
        fieldKeys(bench, Procedure::Lsfe, lsfe);
        fieldKeys(bench, Procedure::Hsfe, hsfe);
        fieldKeys(bench, Procedure::Acceptance, acceptance);
        if (QTest::currentTestFailed())
            return;
        QVERIFY(te_static.contains(QStringLiteral("te_static.duration_s")));
        QVERIFY(!te_static.contains(QStringLiteral("optimise_order")));
        QVERIFY(!te_static.contains(QStringLiteral("lsfe.positions")));
        QVERIFY(lsfe.contains(QStringLiteral("optimise_order")));
        QVERIFY(hsfe.contains(QStringLiteral("hsfe.step_pixel_fraction")));
        // Every field but the sensitivity ladder's the rate sweeps' and the thermal profile's, which acceptance does not run.
        const auto of_acceptance = std::count_if(ui::plannerFields().begin(), ui::plannerFields().end(), [](const ui::PlannerField &f) {
            return f.part != Procedure::Sensitivity && f.part != Procedure::Rate
                   && f.part != Procedure::Thermal;
        });
        QCOMPARE(acceptance.size(), qsizetype(of_acceptance));
        QVERIFY(!acceptance.contains(QStringLiteral("sensitivity.captures")));
        QVERIFY(!acceptance.contains(QStringLiteral("rate.samples")));
    }

    void invalidSerialBlocksNext()
    {
        Bench bench(17);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Hsfe, *bench.context));
        wizard->show();
        QAbstractButton *next = button(*wizard, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 20000);
        QTest::mouseClick(next, Qt::LeftButton);
        auto *serial = child<QLineEdit>(*wizard, QStringLiteral("serialEdit"));
        auto *problem = child<QLabel>(*wizard, QStringLiteral("serialProblem"));
        QVERIFY(!next->isEnabled());
        QVERIFY(problem->text().contains(QStringLiteral("required")));
        QTest::keyClicks(serial, QStringLiteral("SN 12!"));
        QVERIFY(!next->isEnabled());
        QVERIFY2(problem->text().contains(ui::IdentityRules::serialPattern()), qPrintable(problem->text()));
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ConditionsPageId));
        serial->clear();
        QTest::keyClicks(serial, QStringLiteral("SN-12"));
        QVERIFY(next->isEnabled());
        QVERIFY(problem->text().isEmpty());
    }

    // Started, paused, resumed, then aborted mid-run: the session keeps the committed
    // steps, stays open, and `starbench run --resume` completes it.
    void abortMidRunKeepsAResumableSession()
    {
        Bench bench(18);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        startPausedTeSingleRun(*wizard, QStringLiteral("SN-3"));
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        auto *resume = child<QPushButton>(*wizard, QStringLiteral("resumeButton"));
        QVERIFY(resume->isEnabled());
        // Resumed and aborted in one turn of the event loop: on the virtual clock an
        // optimised build would otherwise finish the run before the abort arrives.
        auto *abort = child<QPushButton>(*wizard, QStringLiteral("abortButton"));
        QVERIFY(abort->isEnabled());
        QTest::mouseClick(resume, Qt::LeftButton);
        QTest::mouseClick(abort, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 20000);
        QVERIFY(run.summary().has_value());
        QVERIFY(run.summary()->state == RunState::Aborted);
        QVERIFY(!run.sessionClosed());
        QVERIFY(run.problem().contains(QStringLiteral("--resume")));
        const QString path = run.sessionPath();
        std::size_t committed = 0;
        {
            const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            QVERIFY(!session->integrity().closed);
            committed = session->committedStepIndices().size();
        }
        QVERIFY(committed < 40);
        wizard.reset();
        const Outcome resumed = runStarbench({QStringLiteral("run"), QStringLiteral("--resume"), path});
        QVERIFY2(resumed.exit_code == 0, qPrintable(resumed.err));
        const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
        QVERIFY(session->integrity().verified);
        QCOMPARE(session->committedStepIndices().size(), std::size_t{40});
    }

    // Finish with the result not saved asks: Cancel keeps the wizard open; Save stores the
    // result and closes; in a second wizard, Discard closes and stores nothing.
    void finishingWithAnUnsavedResultAsks()
    {
        Bench bench(21);
        for (const QMessageBox::StandardButton answer : {QMessageBox::Save, QMessageBox::Discard}) {
            std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
            toParameters(*wizard, QStringLiteral("SN-5"));
            if (QTest::currentTestFailed())
                return;
            setParameters(*wizard, kTeSingle);
            QString path;
            runToResults(*wizard, path);
            if (QTest::currentTestFailed())
                return;
            QAbstractButton *finish = button(*wizard, QWizard::FinishButton);
            QVERIFY(finish->isVisible());
            answerNextMessageBox(QMessageBox::Cancel);
            QTest::mouseClick(finish, Qt::LeftButton);
            QVERIFY(wizard->isVisible());
            QVERIFY(!wizard->workflow().run().resultSaved());
            answerNextMessageBox(answer);
            QTest::mouseClick(finish, Qt::LeftButton);
            QVERIFY(!wizard->isVisible());
            const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            QCOMPARE(session->analyses().size(), std::size_t(answer == QMessageBox::Save ? 1 : 0));
        }
    }

    // HSFE routes of 2 steps cannot be analysed: the results page says so in a row of its
    // own, with the reason, and the status calls the result incomplete.
    void aPartNotAnalysedIsShownWithItsReason()
    {
        Bench bench(22);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Hsfe, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-6"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, {{QStringLiteral("hsfe.steps_per_route"), QStringLiteral("2")},
                                {QStringLiteral("hsfe.captures_per_step"), QStringLiteral("3")}});
        QString path;
        runToResults(*wizard, path);
        if (QTest::currentTestFailed())
            return;
        auto *table = child<QTableWidget>(*wizard, QStringLiteral("figuresTable"));
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("hsfe"));
        QVERIFY2(table->item(0, 1)->text().contains(QStringLiteral("needs at least 3")), qPrintable(table->item(0, 1)->text()));
        QCOMPARE(table->item(0, 6)->text(), QStringLiteral("NOT ANALYSED"));
        QVERIFY(child<QLabel>(*wizard, QStringLiteral("resultStatus"))->text().startsWith(QStringLiteral("Incomplete result")));
        // The unit has not passed: the banner above the figures says so, naming it.
        const QString verdict = child<QLabel>(*wizard, QStringLiteral("unitVerdictBanner"))->text();
        QVERIFY2(verdict.contains(QStringLiteral("SN-6")) && verdict.contains(QStringLiteral("INCOMPLETE")), qPrintable(verdict));
    }

    void closingDuringARunAsksFirst()
    {
        Bench bench(19);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        startPausedTeSingleRun(*wizard, QStringLiteral("SN-4"));
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        answerNextMessageBox(QMessageBox::No);
        wizard->close();
        QVERIFY(wizard->isVisible());
        QVERIFY(run.isRunning());
        answerNextMessageBox(QMessageBox::Yes);
        wizard->close();
        QVERIFY(!wizard->isVisible());
        QVERIFY(run.hasEnded());
        QVERIFY(run.summary()->state == RunState::Aborted);
        const auto session = makeSqliteSessionStorage()->open(run.sessionPath().toStdString(), SessionOpenMode::ReadOnly);
        QVERIFY(!session->integrity().closed);
        QVERIFY(session->committedStepIndices().size() < 40);
    }
};

QTEST_MAIN(WizardTest)
#include "wizard_test.moc"
