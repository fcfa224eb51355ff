// The reviewer's timeline of a session recorded by the wizard on the virtual clock: a run
// whose sensor drops a frame (a failed attempt, retried), paused by the operator after two
// steps and resumed, with the lab read throughout. The model's lanes and times against the
// session's own records; the Timeline tab shows them and a click selects an item.
#include "wizard_test_support.h"

#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/reviewer_window.h"
#include "ui/reviewer/session_timeline_view.h"
#include "ui/reviewer/session_view.h"

#include <QTabWidget>
#include <algorithm>

using namespace starbench;
using namespace wizard_test;

namespace {

const EventRecord *firstEvent(const std::vector<EventRecord> &events, const std::string &prefix)
{
    for (const EventRecord &e : events)
        if (e.text.compare(0, prefix.size(), prefix) == 0)
            return &e;
    return nullptr;
}

} // namespace

class SessionTimelineTest : public QObject {
    Q_OBJECT
private:
    std::unique_ptr<Bench> bench_;  // its folder holds the session
    QString path_;

private slots:
    void initTestCase()
    {
        bench_ = std::make_unique<Bench>(61);
        Bench &bench = *bench_;
        // The run's own bench drops every 23rd frame; the bench check and alignment see a clean one.
        app::BenchChoice faulty = bench.choice;
        faulty.overrides.push_back("faults.sensor_drop_every=23");
        bench.context->open_run_bench = [faulty] { return app::makeBench(faulty); };
        bench.context->run_options.environment_period_s = 2.0;
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-61"));
        if (QTest::currentTestFailed())
            return;
        setParameters(*wizard, {{QStringLiteral("te_single.positions"), QStringLiteral("5")},
                                {QStringLiteral("te_single.captures"), QStringLiteral("10")}});
        ui::WizardRun &run = wizard->workflow().run();
        run.pauseAfterSteps(2);
        QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(run.isPaused(), 20000);
        run.resume();
        QTRY_VERIFY_WITH_TIMEOUT(run.hasEnded(), 60000);
        QVERIFY(run.sessionClosed());
        path_ = run.sessionPath();
        answerNextMessageBox(QMessageBox::Discard);
        wizard->accept();
    }

    void theLanesHoldTheSessionsRecordsAtTheirBenchTimes()
    {
        const ui::ReviewOutcome<ui::ReviewedSession> loaded = ui::loadSessionForReview(path_);
        QVERIFY2(loaded.value, qPrintable(loaded.error));
        const ui::ReviewedSession &s = *loaded.value;
        const ui::SessionTimeline &timeline = s.timeline;

        // One step item per committed step, at its start and end.
        const auto steps = timeline.itemsIn(ui::TimelineLane::Steps);
        QCOMPARE(steps.size(), s.steps.size());
        QCOMPARE(steps.size(), std::size_t{5});
        bool retried = false;
        for (const StepOutcome &o : s.steps) {
            const auto it = std::find_if(steps.begin(), steps.end(),
                                         [&](const ui::TimelineItem &i) { return i.label == QString::number(o.step_index); });
            QVERIFY(it != steps.end());
            QCOMPARE(it->start_s, o.started_s);
            QCOMPARE(it->end_s, o.finished_s);
            QVERIFY(it->end_s > it->start_s);
            retried = retried || o.attempts > 1;
        }
        QVERIFY(retried);  // the dropped frame cost an attempt

        // One part, te-single, from the first step's start to the last one's end.
        const auto parts = timeline.itemsIn(ui::TimelineLane::Parts);
        QCOMPARE(parts.size(), std::size_t{1});
        QCOMPARE(parts[0].label, QStringLiteral("te-single"));
        const auto [first, last] = std::minmax_element(s.steps.begin(), s.steps.end(), [](const StepOutcome &a, const StepOutcome &b) {
            return a.started_s < b.started_s;
        });
        QCOMPARE(parts[0].start_s, first->started_s);
        QCOMPARE(parts[0].end_s, last->finished_s);

        // The operator's pause: from "run paused" to "run resumed", between steps 2 and 3.
        const EventRecord *paused = firstEvent(s.events, "run paused");
        QVERIFY(paused);
        const auto pauses = timeline.itemsIn(ui::TimelineLane::Pauses);
        QCOMPARE(pauses.size(), std::size_t{1});
        QCOMPARE(pauses[0].start_s, paused->timestamp_s);
        const EventRecord *resumed = nullptr;
        for (const EventRecord &e : s.events)
            if (e.text == "run resumed")
                resumed = &e;
        QVERIFY(resumed);
        QCOMPARE(pauses[0].end_s, resumed->timestamp_s);
        QVERIFY(pauses[0].end_s >= pauses[0].start_s);

        // The failed attempt is a fault, a warning, at its event's time; info events are not faults.
        const auto faults = timeline.itemsIn(ui::TimelineLane::Faults);
        QVERIFY(!faults.empty());
        const EventRecord *failed = nullptr;
        for (const EventRecord &e : s.events)
            if (e.level == EventLevel::Warning && e.text.find("failed") != std::string::npos && !failed)
                failed = &e;
        QVERIFY(failed);
        QVERIFY(std::any_of(faults.begin(), faults.end(), [&](const ui::TimelineItem &i) {
            return i.start_s == failed->timestamp_s && i.tone == ui::TimelineTone::Warning &&
                   i.label == QString::fromStdString(failed->text);
        }));
        std::size_t info_events = 0;
        for (const EventRecord &e : s.events)
            info_events += e.level == EventLevel::Info ? 1 : 0;
        QCOMPARE(timeline.itemsIn(ui::TimelineLane::Events).size(), info_events);
        QCOMPARE(faults.size(), s.events.size() - info_events);

        // Every lab reading, as an instant at its time.
        const auto lab = timeline.itemsIn(ui::TimelineLane::Lab);
        QVERIFY(s.environment.size() >= 2);
        QCOMPARE(lab.size(), s.environment.size());
        for (std::size_t i = 0; i < lab.size(); ++i) {
            QVERIFY(lab[i].isInstant());
            QCOMPARE(lab[i].start_s, s.environment[i].timestamp_s);
        }
        QCOMPARE(timeline.startS(), std::min(s.environment.front().timestamp_s, s.events.front().timestamp_s));

        // Hit tests: inside a span, near an instant, and nothing far from any.
        const int inside = timeline.itemAt(ui::TimelineLane::Steps, 0.5 * (first->started_s + first->finished_s), 0.0);
        QVERIFY(inside >= 0);
        QCOMPARE(timeline.items()[std::size_t(inside)].label, QString::number(first->step_index));
        QCOMPARE(timeline.itemAt(ui::TimelineLane::Pauses, timeline.endS() + 1000.0, 1.0), -1);
    }

    void theTimelineTabShowsTheSessionAndAClickSelectsAnItem()
    {
        ui::ReviewerWindow reviewer(QFileInfo(path_).absolutePath());
        reviewer.resize(1300, 800);
        reviewer.show();
        QSignalSpy opened(&reviewer.controller(), &ui::ReviewerController::sessionOpened);
        reviewer.openSessionFile(path_);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 60000);
        ui::SessionView &view = reviewer.sessionView();
        ui::SessionTimelineView &page = view.timeline();
        view.tabs().setCurrentWidget(&page);
        QVERIFY(page.isVisible());
        QCOMPARE(view.tabs().tabText(view.tabs().currentIndex()), QStringLiteral("Timeline"));
        ui::TimelineCanvas &canvas = page.canvas();
        QTRY_VERIFY(canvas.isVisible() && canvas.width() > 300 && canvas.height() > 150);
        QCOMPARE(canvas.timeline().items().size(), reviewer.controller().current()->timeline.items().size());
        QVERIFY(canvas.viewStartS() <= canvas.timeline().startS() && canvas.viewEndS() >= canvas.timeline().endS());

        // Click on the middle of the first step: it is selected and its detail shown.
        int step = -1;
        for (std::size_t i = 0; i < canvas.timeline().items().size() && step < 0; ++i)
            if (canvas.timeline().items()[i].lane == ui::TimelineLane::Steps)
                step = int(i);
        QVERIFY(step >= 0);
        const QRect r = canvas.itemRect(step);
        QVERIFY(canvas.plotArea().contains(r.center()));
        QTest::mouseClick(&canvas, Qt::LeftButton, {}, r.center());
        QCOMPARE(canvas.selectedIndex(), step);
        QVERIFY2(page.detailText().startsWith(QStringLiteral("Step ")), qPrintable(page.detailText()));

        // Zoom in about the step: half the span, the step still under the pointer.
        const double span_s = canvas.viewEndS() - canvas.viewStartS();
        const double at_s = canvas.timeAt(r.center().x());
        canvas.zoomBy(2.0, at_s);
        QVERIFY(std::abs(canvas.viewEndS() - canvas.viewStartS() - span_s / 2.0) < 1e-9 * span_s);
        QVERIFY(std::abs(canvas.timeAt(r.center().x()) - at_s) < span_s / canvas.plotArea().width());

        // A click on an empty lane far from everything selects nothing.
        canvas.showRange(canvas.timeline().endS() + 1000.0, canvas.timeline().endS() + 1010.0);
        QTest::mouseClick(&canvas, Qt::LeftButton, {}, canvas.plotArea().center());
        QCOMPARE(canvas.selectedIndex(), -1);
        QCOMPARE(page.detailText(), QStringLiteral("Nothing selected."));
    }
};

QTEST_MAIN(SessionTimelineTest)
#include "session_timeline_test.moc"
