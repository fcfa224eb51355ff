#include "ui/wizard/wizard_run.h"

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/run_preparation.h"
#include "core/run/lab_conditions.h"
#include "core/units/utc_time.h"
#include "hal/api/device_fault.h"
#include "ui/report/html_report.h"
#include "ui/report/pdf_report.h"

#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>

namespace starbench::ui {

bool runPageListsEvent(const RunEvent &event)
{
    return isRunLevelEvent(event.kind) || event.record.level != EventLevel::Info;
}

WizardRun::WizardRun(WizardContext &context, QObject *parent) : QObject(parent), context_(context)
{
    poll_.setInterval(20);
    connect(&poll_, &QTimer::timeout, this, &WizardRun::collect);
    connect(&closing_, &QFutureWatcher<ClosingAnalysis>::finished, this, &WizardRun::analysed);
}

WizardRun::~WizardRun()
{
    // The thread goes first (it uses the runner, the session and the devices). Once the
    // run has ended its thread is joined, and the runner of an unclosed session is
    // already released: nothing is left to abort.
    if (background_ && !run_over_)
        background_->control().requestAbort();
    background_.reset();
    // The worker closes the session: it finishes before the session goes.
    closing_.waitForFinished();
}

void WizardRun::start(const Plan &plan, const SessionIdentity &identity, const QString &notes, const QString &path,
                      const std::vector<EventRecord> &run_events)
{
    if (background_)
        throw std::logic_error("this wizard has already started its run");
    hal::Bench *bench = &context_.bench;
    if (context_.open_run_bench) {
        own_bench_.emplace(context_.open_run_bench());
        bench = &*own_bench_;
    }
    // The unit's specification under the Settings' limits, before anything is created.
    const std::optional<UnitSpecification> specification = judgeBySpecification(identity.uut_model);
    const SessionHeader header = makeRunHeader(identity, plan, context_.bench_json, context_.run_options);
    session_ = makeSqliteSessionStorage()->create(path.toStdString(), header);
    session_path_ = QString::fromStdString(session_->path());
    notes_ = notes.trimmed();
    for (EventRecord event : run_events) {
        event.timestamp_s = bench->clock->nowS();
        event.utc = utcNow(UtcPrecision::Milliseconds);
        session_->appendEvents({event});
    }
    if (specification)
        session_->appendEvents({EventRecord{bench->clock->nowS(), utcNow(UtcPrecision::Milliseconds), EventLevel::Info,
                                            "specification limits: " + specification->title + " (" + specification->source +
                                                ")"}});
    if (!notes_.isEmpty())
        session_->appendEvents({EventRecord{bench->clock->nowS(), utcNow(UtcPrecision::Milliseconds), EventLevel::Info,
                                            "operator notes: " + notes_.toStdString()}});
    run_bench_ = bench;
    RunOptions options = context_.run_options;
    launch(plan, options);
}

std::optional<UnitSpecification> WizardRun::judgeBySpecification(const std::string &uut_model)
{
    const std::optional<UnitSpecification> specification =
        context_.specification_for_model ? context_.specification_for_model(uut_model) : std::nullopt;
    limits_ = limitsWithSpecification(specification, context_.limits);
    QStringList sources;
    if (specification)
        sources << tr("%1 (%2)").arg(QString::fromStdString(specification->title),
                                     QFileInfo(QString::fromStdString(specification->source)).fileName());
    if (!context_.limits.empty())
        sources << tr("%n set in Settings", nullptr, static_cast<int>(context_.limits.size()));
    limits_source_ = sources.join(QStringLiteral(", "));
    return specification;
}

void WizardRun::resume(ResumableRun recorded)
{
    if (background_)
        throw std::logic_error("this wizard has already started its run");
    if (!recorded.session || !recorded.bench)
        throw std::invalid_argument("nothing to resume: no session or no bench");
    judgeBySpecification(recorded.session->header().identity.uut_model);  // a broken file refuses here
    own_bench_.emplace(std::move(*recorded.bench));
    run_bench_ = &*own_bench_;
    session_ = std::move(recorded.session);
    session_path_ = QString::fromStdString(session_->path());
    resumed_ = session_->steps();
    launch(recorded.plan, recorded.run_options);
}

void WizardRun::launch(const Plan &plan, RunOptions options)
{
    hal::Bench *bench = run_bench_;
    const RunDevices devices = prepareRunDevices(*bench, plan);

    RunObserver observer;
    observer.progress = [this](const RunProgress &p) {
        QMetaObject::invokeMethod(this, [this, p] {
            progress_ = p;
            parts_.progressed(p);
            emit progressChanged(p);
            emit partsChanged();
        }, Qt::QueuedConnection);
    };
    steps_committed_ = 0;
    observer.step_committed = [this](const StepRecords &step) {
        if (++steps_committed_ == pause_after_steps_.load())
            background_->control().requestPause();  // before the next step's checkpoint
        QMetaObject::invokeMethod(this, [this, step] {
            environment_.insert(environment_.end(), step.environment.begin(), step.environment.end());
            provisional_.addStep(step);
            parts_.stepCommitted(step.outcome);
            emit stepCommitted(step);
            emit partsChanged();
        }, Qt::QueuedConnection);
    };
    observer.event = [this](const RunEvent &event) {
        QMetaObject::invokeMethod(this, [this, event] { emit eventLogged(event); }, Qt::QueuedConnection);
    };
    options.on_hold = HoldAction::Pause;  // a held run waits for the operator, with a dialog
    runner_ = std::make_unique<Runner>(plan, devices, *session_, options, observer);
    provisional_.begin(plan);
    parts_.begin(plan, resumed_);
    progress_.steps_total = static_cast<int>(plan.steps.size());
    progress_.steps_done = static_cast<int>(resumed_.size());
    background_ = std::make_unique<BackgroundRun>(*runner_);
    background_->start();
    poll_.start();
    emit started();
}

void WizardRun::pause()
{
    if (isRunning())
        background_->control().requestPause();
}

void WizardRun::resume()
{
    if (isRunning())
        background_->control().resume();
}

void WizardRun::abort()
{
    if (isRunning())
        background_->control().requestAbort();
}

QString WizardRun::clearTurntableFault()
{
    if (!run_bench_)
        return tr("no run has started");
    try {
        run_bench_->turntable->clearFault();
    } catch (const hal::DeviceFault &e) {
        return tr("clearing the turntable fault failed: %1").arg(QString::fromUtf8(e.what()));
    }
    if (const std::optional<std::string> fault = faultForAPerson(*run_bench_->turntable))
        return tr("%1 after the clear: clear it at the controller").arg(QString::fromStdString(*fault));
    return {};
}

void WizardRun::abortAndWait()
{
    if (!isRunning())
        return;
    background_->control().requestAbort();
    background_->join();
    collect();
}

void WizardRun::collect()
{
    if (!background_ || run_over_ || !background_->isFinished())
        return;
    poll_.stop();
    background_->join();
    run_over_ = true;
    try {
        summary_ = background_->summary();
    } catch (const std::exception &e) {
        problem_ = tr("Recording failed: %1. The steps committed so far are in %2.")
                       .arg(QString::fromUtf8(e.what()), session_path_);
    }
    if (!summary_ || summary_->state != RunState::Finished) {
        parts_.runEnded(summary_ ? summary_->state : RunState::Failed,
                        summary_ ? QString::fromStdString(summary_->message) : problem_);
        emit partsChanged();
        provisional_.catchUp();  // no final result: the plots show every step recorded
        finishEnd();
        return;
    }
    // The run's thread is done with the session: the worker has it until it reports.
    provisional_.stop();
    analysing_ = true;
    Session *session = session_.get();
    const SpecificationLimits limits = limits_;
    closing_.setFuture(QtConcurrent::run([session, limits] {
        ClosingAnalysis out;
        try {
            session->close();
            out.closed = true;
            AnalysisSnapshot snapshot;
            snapshot.result = analyseSession(*session, AnalysisOptions{}, limits);
            snapshot.final = true;
            out.snapshot = std::move(snapshot);
        } catch (const std::exception &e) {
            out.problem = (out.closed ? tr("Analysis failed: %1") : tr("Could not close the session: %1"))
                              .arg(QString::fromUtf8(e.what()));
        }
        return out;
    }));
    parts_.analysisStarted();
    emit partsChanged();
    emit analysisStarted();
}

void WizardRun::analysed()
{
    ClosingAnalysis out = closing_.result();
    analysing_ = false;
    closed_ = out.closed;
    problem_ = out.problem;
    if (closed_ && context_.queue_for_archive)
        context_.queue_for_archive(session_path_);
    if (out.snapshot) {
        AnalysisSnapshot &snapshot = *out.snapshot;
        snapshot.te_centroids = teCentroidsOf(snapshot.result, provisional_.recorded().captures);
        snapshot.steps_recorded = provisional_.stepsRecorded();
        snapshot.steps_total = progress_.steps_total;
        result_ = snapshot.result;
        final_snapshot_ = std::make_shared<const AnalysisSnapshot>(std::move(snapshot));
    }
    parts_.analysisEnded(result_, problem_);
    emit partsChanged();
    finishEnd();
}

void WizardRun::finishEnd()
{
    if (!closed_) {
        // Released at once, so that `starbench run --resume` may continue it meanwhile.
        runner_.reset();
        session_.reset();
    }
    if (summary_ && summary_->state != RunState::Finished) {
        progress_.state = summary_->state;
        problem_ = tr("The run stopped: %1. The session is kept; continue it with: starbench run --resume %2")
                       .arg(QString::fromStdString(summary_->message), session_path_);
    }
    ended_ = true;
    emit ended();
}

void WizardRun::saveResult()
{
    if (!result_)
        throw std::logic_error("there is no result to save");
    session_->addAnalysis(makeAnalysisRecord(*result_, context_.software_version,
                                             utcNow()));
    saved_ = true;
    if (context_.queue_for_archive)  // again: an upload made meanwhile then adds the result
        context_.queue_for_archive(session_path_);
    emit resultStored();
}

void WizardRun::writeReport(const QString &path, const QStringList &notes)
{
    if (!result_ || !session_)
        throw std::invalid_argument("the run has no result to report");
    ReportInput input;
    input.header = session_->header();
    input.integrity = session_->integrity();
    input.result = *result_;
    input.environment = session_->environment();
    input.events = session_->events();
    input.lab_limits = context_.run_options.lab;
    if (!notes_.isEmpty())
        input.notes.push_back(notes_.toStdString());
    for (const QString &n : notes)
        input.notes.push_back(n.toStdString());
    input.generated_utc = utcNow();
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("pdf"))
        writePdfReport(path, input);
    else if (suffix == QLatin1String("html") || suffix == QLatin1String("htm"))
        writeHtmlReport(path, input);
    else
        throw std::invalid_argument(tr("%1: a report is .pdf or .html").arg(path).toStdString());
    emit reportWritten(path);
}

} // namespace starbench::ui
