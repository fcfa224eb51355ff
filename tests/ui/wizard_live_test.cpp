// The wizard's run page while it records and just after: the closing analysis runs off
// the UI thread (and a wizard destroyed meanwhile still closes its session), the
// procedure's analysis plots follow the committed steps and end on the final result,
// every plot zooms and exports, and the parameters page draws the whole plan.
#include "wizard_test_support.h"

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_checks.h"
#include "ui/planner/detector_map_widget.h"
#include "ui/wizard/analysis_plots_view.h"

#include <QElapsedTimer>
#include <QMessageBox>
#include <QSignalSpy>
#include <qwt_plot.h>
#include <qwt_plot_spectrocurve.h>
#include <qwt_plot_vectorfield.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>

using namespace starbench;
using namespace wizard_test;

namespace {

const Params kLsfe{{QStringLiteral("lsfe.positions"), QStringLiteral("120")},
                   {QStringLiteral("lsfe.captures"), QStringLiteral("3")}};
const Params kHsfe{{QStringLiteral("hsfe.steps_per_route"), QStringLiteral("12")},
                   {QStringLiteral("hsfe.captures_per_step"), QStringLiteral("3")}};

// The points of the plot's first item of type Item (a scatter, a vector field).
template <typename Item>
int pointCount(const QwtPlot *plot)
{
    if (!plot)
        return -1;
    for (QwtPlotItem *item : plot->itemList())
        if (auto *series = dynamic_cast<Item *>(item))
            return static_cast<int>(series->dataSize());
    return -1;
}

bool hasZoomer(const QwtPlot *plot)
{
    return plot && plot->canvas()->findChild<QwtPlotZoomer *>(QStringLiteral("plotZoomer")) != nullptr;
}

// The recorded points: done steps, not counting the drift reference visits.
int donePoints(const SessionData &data)
{
    int done = 0;
    for (const auto &[index, outcome] : data.outcomes)
        done += outcome.status == StepStatus::Done
                        && !data.plan.steps.at(static_cast<std::size_t>(index)).drift_reference
                    ? 1
                    : 0;
    return done;
}

void requireSameFigures(const CampaignResult &a, const CampaignResult &b)
{
    const std::vector<ResultFigure> fa = resultFigures(a), fb = resultFigures(b);
    QCOMPARE(fa.size(), fb.size());
    QVERIFY(!fa.empty());
    for (std::size_t i = 0; i < fa.size(); ++i) {
        QVERIFY(fa[i].quantity == fb[i].quantity);
        QVERIFY2(fa[i].value_arcsec == fb[i].value_arcsec, fa[i].quantity.c_str());
    }
}

} // namespace

class WizardLiveTest : public QObject {
    Q_OBJECT

    // A wizard of `procedure` on the parameters page with `params`, started.
    static void startRun(ui::ProcedureWizard &wizard, const Params &params)
    {
        toParameters(wizard, QStringLiteral("SN-77"));
        if (QTest::currentTestFailed())
            return;
        setParameters(wizard, params);
        QAbstractButton *start = button(wizard, QWizard::CommitButton);
        QVERIFY2(start->isEnabled(), qPrintable(wizard.workflow().planProblem()));
        QTest::mouseClick(start, Qt::LeftButton);
        QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::RunPageId));
    }

private slots:
    // The session's close and analysis leave the UI thread free: a zero-interval timer
    // ticks between the run's end and the result, the page says "Analysing", and the
    // result is the one a read-only re-analysis of the closed file gives. The live plots
    // and the results page then show that result.
    void closingAnalysisKeepsTheEventLoopTurning()
    {
        Bench bench(21);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Lsfe, *bench.context));
        startRun(*wizard, kLsfe);
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        int ticks = 0, ticks_at_start = -1, ticks_at_end = -1;
        QString state_at_start;
        QTimer ticker;
        ticker.setInterval(0);
        connect(&ticker, &QTimer::timeout, this, [&ticks] { ++ticks; });
        ticker.start();
        connect(&run, &ui::WizardRun::analysisStarted, this, [&] {
            ticks_at_start = ticks;
            state_at_start = child<QLabel>(*wizard, QStringLiteral("runStateLabel"))->text();
        });
        connect(&run, &ui::WizardRun::ended, this, [&] { ticks_at_end = ticks; });
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 60000);
        QVERIFY(ticks_at_start >= 0);
        QVERIFY2(ticks_at_end > ticks_at_start, qPrintable(QStringLiteral("%1 ticks at the end, %2 at the start")
                                                                .arg(ticks_at_end).arg(ticks_at_start)));
        QVERIFY2(state_at_start.startsWith(QStringLiteral("Analysing")), qPrintable(state_at_start));
        QVERIFY2(run.problem().isEmpty(), qPrintable(run.problem()));
        QVERIFY(run.sessionClosed());
        QVERIFY(run.result().has_value());
        const auto session = makeSqliteSessionStorage()->open(run.sessionPath().toStdString(), SessionOpenMode::ReadOnly);
        QVERIFY(session->integrity().verified);
        requireSameFigures(*run.result(), analyseSession(*session, AnalysisOptions{}, bench.context->limits));

        // The live plots end on the final result, which the provisional analysis of every
        // recorded step equals to the last bit.
        auto *live = child<ui::AnalysisPlotsView>(*wizard, QStringLiteral("liveAnalysis"));
        QVERIFY(live);
        const int positions = run.result()->lsfe->position_count;
        QCOMPARE(positions, donePoints(run.provisional().recorded()));
        QCOMPARE(pointCount<QwtPlotSpectroCurve>(live->plot(QStringLiteral("lsfe-residual"))), positions);
        QVERIFY(live->caption().startsWith(QStringLiteral("Final result")));
        const ui::AnalysisSnapshot everything = ui::analyseRecordedSteps(run.provisional().recorded());
        QVERIFY(everything.part_problems.empty());
        QCOMPARE(everything.steps_recorded, 120 + 3);  // and the 3 drift reference visits
        requireSameFigures(everything.result, *run.result());

        // The results page draws the final plots, with the same interaction.
        QTest::mouseClick(button(*wizard, QWizard::NextButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ResultsPageId));
        auto *plots = child<ui::AnalysisPlotsView>(*wizard, QStringLiteral("resultPlots"));
        QVERIFY(plots);
        QVERIFY(plots->plotKeys().contains(QStringLiteral("lsfe-surface")));
        QCOMPARE(pointCount<QwtPlotSpectroCurve>(plots->plot(QStringLiteral("lsfe-residual"))), positions);
        for (const QString &key : plots->plotKeys())
            QVERIFY2(hasZoomer(plots->plot(key)), qPrintable(key));
    }

    // Destroyed while the worker closes the session: no crash, and the file is closed.
    void destroyingTheWizardDuringTheAnalysisKeepsTheSession()
    {
        Bench bench(22);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Lsfe, *bench.context));
        startRun(*wizard, {{QStringLiteral("lsfe.positions"), QStringLiteral("300")},
                           {QStringLiteral("lsfe.captures"), QStringLiteral("3")}});
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        bool analysing = false;
        connect(&run, &ui::WizardRun::analysisStarted, this, [&analysing] { analysing = true; });
        QElapsedTimer waited;
        waited.start();
        while (!analysing && !run.hasEnded() && waited.elapsed() < 60000)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QVERIFY(analysing);
        QVERIFY(run.isAnalysing());  // the worker has the session now
        const QString path = run.sessionPath();
        wizard.reset();
        const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
        QVERIFY(session->integrity().closed);
        QVERIFY(session->integrity().verified);
        QCOMPARE(session->committedStepIndices().size(), std::size_t{300 + 4});  // and its 4 drift visits
    }

    // Paused part way: the live LSFE plots hold one point per committed position, say how
    // far the run is, and zoom and export like every plot of the run page.
    void liveAnalysisFollowsTheCommittedSteps()
    {
        Bench bench(23);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Lsfe, *bench.context));
        // A hold point stops the run at a known step, however fast the virtual clock runs.
        constexpr int kPoints = 400;
        constexpr int kHold = 40;
        wizard->workflow().run().pauseAfterSteps(kHold);
        startRun(*wizard, {{QStringLiteral("lsfe.positions"), QString::number(kPoints)},
                           {QStringLiteral("lsfe.captures"), QStringLiteral("3")}});
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        ui::ProvisionalAnalysis &provisional = run.provisional();
        auto *resume = child<QPushButton>(*wizard, QStringLiteral("resumeButton"));
        QTRY_VERIFY_WITH_TIMEOUT(run.isPaused(), 10000);
        QTRY_COMPARE(provisional.stepsRecorded(), kHold);  // the queued steps are all in
        const int recorded = provisional.stepsRecorded();
        QVERIFY(recorded < kPoints);
        // At most one interval later the newest steps are in.
        QTRY_VERIFY_WITH_TIMEOUT(provisional.latest() && provisional.latest()->steps_recorded == recorded
                                     && !provisional.isAnalysing(), 10000);
        const ui::AnalysisSnapshot &snapshot = *provisional.latest();
        QVERIFY(!snapshot.final);
        QVERIFY2(snapshot.result.lsfe.has_value(), snapshot.part_problems.empty() ? "" : snapshot.part_problems[0].c_str());
        const int done = donePoints(provisional.recorded());
        QCOMPARE(snapshot.result.lsfe->position_count, done);
        auto *live = child<ui::AnalysisPlotsView>(*wizard, QStringLiteral("liveAnalysis"));
        QVERIFY(live);
        qInfo("provisional LSFE of %d positions: analysed in %.1f ms on the pool, plots rebuilt in %.1f ms on the UI thread",
              done, snapshot.compute_ms, live->lastRebuildMs());
        QCOMPARE(pointCount<QwtPlotSpectroCurve>(live->plot(QStringLiteral("lsfe-residual"))), done);
        QCOMPARE(pointCount<QwtPlotVectorField>(live->plot(QStringLiteral("lsfe-vectors"))), done);
        // The plan's steps: the points and their 5 drift reference visits.
        QVERIFY2(live->caption().contains(QStringLiteral("so far, %1 of %2 steps").arg(recorded).arg(kPoints + 5)),
                 qPrintable(live->caption()));
        // Every plot of the run page zooms, pans and exports.
        QVERIFY(hasZoomer(child<QwtPlot>(*wizard, QStringLiteral("centroidPlot"))));
        QVERIFY(hasZoomer(child<QwtPlot>(*wizard, QStringLiteral("environmentPlot"))));
        for (const QString &key : live->plotKeys())
            QVERIFY2(hasZoomer(live->plot(key)), qPrintable(key));

        // A zoom survives the next update; stepping back follows the data again.
        QwtPlot *residual = live->plot(QStringLiteral("lsfe-residual"));
        QwtPlotZoomer *zoomer = residual->canvas()->findChild<QwtPlotZoomer *>(QStringLiteral("plotZoomer"));
        const double full_width = residual->axisScaleDiv(QwtAxis::XBottom).range();
        zoomer->zoom(QRectF(QPointF(0.0, 0.0), QPointF(0.5, 0.5)));
        live->showSnapshot(snapshot);
        QCOMPARE(residual->axisScaleDiv(QwtAxis::XBottom).upperBound(), 0.5);
        zoomer->zoom(0);
        QCOMPARE(residual->axisScaleDiv(QwtAxis::XBottom).range(), full_width);

        // Aborted after a few more steps: there is no final result, the provisional plots stay.
        run.pauseAfterSteps(kHold + 15);
        QTest::mouseClick(resume, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.isPaused() && provisional.stepsRecorded() == kHold + 15, 10000);
        QTest::mouseClick(child<QPushButton>(*wizard, QStringLiteral("abortButton")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 20000);
        QVERIFY(!run.finalSnapshot());
        // One last provisional analysis takes in every step recorded before the abort.
        QTRY_VERIFY_WITH_TIMEOUT(!provisional.isAnalysing() && provisional.latest()->steps_recorded == provisional.stepsRecorded(),
                                 10000);
        QVERIFY(live->caption().contains(QStringLiteral("so far, %1 of %2 steps").arg(provisional.stepsRecorded()).arg(kPoints + 5)));
    }

    // An emergency stop during a wizard's run holds it for the operator: a dialog says why,
    // Clear turntable fault is offered only then and clears the fault (the run never does),
    // and after Resume the run completes into a closed session.
    void anEmergencyStopHoldsTheWizardsRunForTheOperator()
    {
        Bench bench(25);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Lsfe, *bench.context));
        ui::WizardRun &run = wizard->workflow().run();
        run.pauseAfterSteps(5);
        startRun(*wizard, {{QStringLiteral("lsfe.positions"), QStringLiteral("30")},
                           {QStringLiteral("lsfe.captures"), QStringLiteral("3")}});
        if (QTest::currentTestFailed())
            return;
        auto *clear = child<QPushButton>(*wizard, QStringLiteral("clearFaultButton"));
        auto *resume = child<QPushButton>(*wizard, QStringLiteral("resumeButton"));
        QVERIFY(clear && resume);
        QTRY_VERIFY_WITH_TIMEOUT(run.isPaused(), 10000);
        QVERIFY(!clear->isEnabled());  // an operator's pause is not a hold
        QVERIFY(run.runTurntable());
        run.runTurntable()->emergencyStop();
        QTest::mouseClick(resume, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.progress().held, 10000);
        QVERIFY2(run.progress().message.find("emergency stop") != std::string::npos, run.progress().message.c_str());
        QTRY_VERIFY(clear->isEnabled());
        auto *notice = wizard->findChild<QMessageBox *>(QStringLiteral("holdNotice"));
        QVERIFY(notice);
        QVERIFY2(notice->text().contains(QStringLiteral("emergency stop")), qPrintable(notice->text()));
        QVERIFY(run.runTurntable()->status().faulted);  // the run did not clear it
        notice->accept();
        QTest::mouseClick(clear, Qt::LeftButton);
        QVERIFY(!run.runTurntable()->status().faulted);
        QTest::mouseClick(resume, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 60000);
        QVERIFY(run.summary().has_value());
        QCOMPARE(run.summary()->state, RunState::Finished);
        QCOMPARE(run.summary()->steps_done, 30 + 2);  // and the drift visits before and after
        QVERIFY(run.sessionClosed());
    }

    // HSFE is analysed over complete routes only: with the first routes and part of the
    // next recorded, the provisional result has exactly the complete ones; with every
    // step, the final figures.
    void provisionalHsfeUsesCompleteRoutes()
    {
        Bench bench(24);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Hsfe, *bench.context));
        startRun(*wizard, kHsfe);
        if (QTest::currentTestFailed())
            return;
        ui::WizardRun &run = wizard->workflow().run();
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 60000);
        QVERIFY2(run.result().has_value(), qPrintable(run.problem()));
        const SessionData &all = run.provisional().recorded();
        // Four whole routes (X: 1-3, Y: 4-6) and half of the fifth.
        SessionData part;
        part.plan = all.plan;
        std::map<int, int> seen_per_route;
        for (const PlanStep &step : all.plan.steps) {
            if (step.part != Procedure::Hsfe || step.drift_reference || step.route_id > 5
                || (step.route_id == 5 && step.route_step >= 6))
                continue;
            part.outcomes[step.index] = all.outcomes.at(step.index);
            part.captures[step.index] = all.captures.at(step.index);
            ++seen_per_route[step.route_id];
        }
        QCOMPARE(seen_per_route.size(), std::size_t{5});
        const ui::AnalysisSnapshot partial = ui::analyseRecordedSteps(part);
        QVERIFY2(partial.result.hsfe.has_value(), partial.part_problems.empty() ? "" : partial.part_problems[0].c_str());
        QCOMPARE(partial.result.hsfe->routes.size(), std::size_t{4});
        QVERIFY(partial.result.hsfe->x && partial.result.hsfe->y);

        // The three X routes alone: the X axis is analysed, Y waits for its routes.
        SessionData x_only;
        x_only.plan = all.plan;
        for (const PlanStep &step : all.plan.steps)
            if (step.part == Procedure::Hsfe && !step.drift_reference && step.route_id <= 3) {
                x_only.outcomes[step.index] = all.outcomes.at(step.index);
                x_only.captures[step.index] = all.captures.at(step.index);
            }
        const ui::AnalysisSnapshot early = ui::analyseRecordedSteps(x_only);
        QVERIFY2(early.result.hsfe.has_value(), early.part_problems.empty() ? "" : early.part_problems[0].c_str());
        QCOMPARE(early.result.hsfe->routes.size(), std::size_t{3});
        QVERIFY(early.result.hsfe->x.has_value());
        QVERIFY(!early.result.hsfe->y.has_value());
        QVERIFY(early.result.options.hsfe.require_both_axes);  // the options shown are the run's

        const ui::AnalysisSnapshot everything = ui::analyseRecordedSteps(all);
        QCOMPARE(everything.result.hsfe->routes.size(), run.result()->hsfe->routes.size());
        requireSameFigures(everything.result, *run.result());
    }

    // The parameters page draws the plan itself, not a trail of its last 400 positions.
    void planMapShowsTheWholePlan()
    {
        Bench bench(25);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::Lsfe, *bench.context));
        setParameters(*wizard, {{QStringLiteral("lsfe.positions"), QStringLiteral("1000")}});
        auto *map = child<ui::DetectorMapWidget>(*wizard, QStringLiteral("planMap"));
        QVERIFY(map);
        QVERIFY(map->plan());
        int lsfe_points = 0;
        for (const PlanStep &step : map->plan()->steps)
            lsfe_points +=
                step.kind == StepKind::StarCaptures && step.part == Procedure::Lsfe && !step.drift_reference ? 1 : 0;
        QCOMPARE(lsfe_points, 1000);
        QVERIFY(!map->starPixel().has_value());  // no trail of table positions
        QCOMPARE(wizard->findChildren<ui::DetectorMapWidget *>(QStringLiteral("planMap")).size(), qsizetype{1});
        setParameters(*wizard, {{QStringLiteral("lsfe.positions"), QStringLiteral("50")}});
        QCOMPARE(wizard->findChild<ui::DetectorMapWidget *>(QStringLiteral("planMap"))->plan()->steps.size(),
                 wizard->workflow().preview()->plan.steps.size());
    }
};

QTEST_MAIN(WizardLiveTest)
#include "wizard_live_test.moc"
