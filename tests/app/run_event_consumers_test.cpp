#include "app/cli/progress_printer.h"
#include "ui/wizard/wizard_run.h"

#include <QtTest>

using namespace starbench;

namespace {

// An event whose text says nothing of its kind: the consumers must go by the kind.
RunEvent eventOf(RunEventKind kind, EventLevel level, const std::string &text = "an unrelated text")
{
    RunEvent event;
    event.kind = kind;
    event.record.level = level;
    event.record.text = text;
    return event;
}

} // namespace

// What `starbench run` prints and the wizard's run page lists of a runner's events,
// decided by the event's kind and level, whatever its text.
class RunEventConsumersTest : public QObject {
    Q_OBJECT

private slots:
    void theCommandLinePrintsTheReplayCheckAndEveryWarningOrErrorByKind()
    {
        const std::optional<QString> replay =
            app::runEventLine(eventOf(RunEventKind::ReplayChecked, EventLevel::Info, "7 steps driven again"));
        QVERIFY(replay);
        QCOMPARE(*replay, QStringLiteral("7 steps driven again"));
        // A text that looks like the replay check is not one.
        QVERIFY(!app::runEventLine(eventOf(RunEventKind::StepDone, EventLevel::Info, "replayed 3 committed steps")));
        QVERIFY(!app::runEventLine(eventOf(RunEventKind::RunStarted, EventLevel::Info)));
        QCOMPARE(app::runEventLine(eventOf(RunEventKind::StepSkipped, EventLevel::Warning)).value_or(QString()),
                 QStringLiteral("warning: an unrelated text"));
        QCOMPARE(app::runEventLine(eventOf(RunEventKind::Held, EventLevel::Error)).value_or(QString()),
                 QStringLiteral("error: an unrelated text"));
    }

    void theRunPageListsTheRunsOwnEventsAndWarningsNotStepProgress()
    {
        for (RunEventKind kind : {RunEventKind::RunStarted, RunEventKind::RunResumed, RunEventKind::ReplayChecked,
                                  RunEventKind::Paused, RunEventKind::Continued, RunEventKind::ResumedAfterHold,
                                  RunEventKind::Finished})
            QVERIFY2(ui::runPageListsEvent(eventOf(kind, EventLevel::Info)), QByteArray::number(int(kind)));
        // Step progress is in the bar, whatever its text says.
        for (RunEventKind kind : {RunEventKind::StepStarted, RunEventKind::StepRetry, RunEventKind::StepDone,
                                  RunEventKind::TurntableFaultCleared})
            QVERIFY2(!ui::runPageListsEvent(eventOf(kind, EventLevel::Info, "run started: looks like a run event")),
                     QByteArray::number(int(kind)));
        QVERIFY(ui::runPageListsEvent(eventOf(RunEventKind::AttemptFailed, EventLevel::Warning)));
        QVERIFY(ui::runPageListsEvent(eventOf(RunEventKind::LabOutOfRange, EventLevel::Warning)));
    }
};

QTEST_GUILESS_MAIN(RunEventConsumersTest)
#include "run_event_consumers_test.moc"
