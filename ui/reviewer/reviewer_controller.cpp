#include "ui/reviewer/reviewer_controller.h"

#include "core/campaign/campaign_checks.h"
#include "core/units/utc_time.h"
#include "ui/report/html_report.h"
#include "ui/report/pdf_report.h"

#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <stdexcept>

namespace starbench::ui {

ReviewerController::ReviewerController(const QString &sessions_folder, QObject *parent)
    : QObject(parent), folder_(sessions_folder), scanner_(library_)
{
    filter_.setSourceModel(&library_);
    connect(&load_watcher_, &LoadWatcher::finished, this, &ReviewerController::onLoaded);
    connect(&analysis_watcher_, &AnalysisWatcher::finished, this, &ReviewerController::onReanalysed);
    connect(&save_watcher_, &SaveWatcher::finished, this, &ReviewerController::onSaved);
    connect(&pair_watcher_, &PairWatcher::finished, this, &ReviewerController::onCompared);
    connect(&scanner_, &SessionLibraryScanner::finished, this, &ReviewerController::updateBusy);
}

ReviewerController::~ReviewerController()
{
    // The background work captures only values; wait so none outlives the application.
    load_watcher_.waitForFinished();
    analysis_watcher_.waitForFinished();
    save_watcher_.waitForFinished();
    pair_watcher_.waitForFinished();
}

void ReviewerController::setSessionsFolder(const QString &folder)
{
    folder_ = folder;
    rescan();
}

void ReviewerController::rescan()
{
    scanner_.start(folder_);
    updateBusy();
}

void ReviewerController::openSession(const QString &path)
{
    ++open_generation_;
    reanalysis_.reset();
    reanalysis_rows_.clear();
    load_watcher_.setFuture(QtConcurrent::run([path] { return loadSessionForReview(path); }));
    updateBusy();
}

void ReviewerController::onLoaded()
{
    ReviewOutcome<ReviewedSession> outcome = load_watcher_.result();
    updateBusy();
    if (!outcome.value) {
        emit openFailed(outcome.error);
        return;
    }
    current_ = std::move(outcome.value);
    emit sessionOpened();
}

bool ReviewerController::reanalyse(const std::vector<std::pair<std::string, std::string>> &assignments, QString *error)
{
    if (!current_) {
        if (error)
            *error = tr("Open a session first.");
        return false;
    }
    AnalysisOptions options;
    try {
        options = analysisOptionsFrom(assignments);
    } catch (const std::exception &e) {
        if (error)
            *error = QString::fromUtf8(e.what());
        return false;
    }
    const QString path = current_->path;
    const SpecificationLimits limits = current_->limits;
    reanalysis_generation_ = open_generation_;
    analysis_watcher_.setFuture(QtConcurrent::run([path, options, limits] { return reanalyseSession(path, options, limits); }));
    updateBusy();
    return true;
}

void ReviewerController::onReanalysed()
{
    ReviewOutcome<CampaignResult> outcome = analysis_watcher_.result();
    updateBusy();
    if (reanalysis_generation_ != open_generation_ || !current_)
        return;  // another session was opened meanwhile
    if (!outcome.value) {
        emit reanalysisFailed(outcome.error);
        return;
    }
    reanalysis_ = std::move(outcome.value);
    reanalysis_rows_.clear();
    if (current_->result)
        reanalysis_rows_ = compareFigures(resultFigures(*current_->result), current_->result->checks,
                                          resultFigures(*reanalysis_), reanalysis_->checks);
    else
        reanalysis_rows_ = compareFigures({}, {}, resultFigures(*reanalysis_), reanalysis_->checks);
    emit reanalysed();
}

bool ReviewerController::saveReanalysis(QString *error)
{
    if (!current_ || !reanalysis_) {
        if (error)
            *error = tr("There is no re-analysis to save.");
        return false;
    }
    const QString path = current_->path;
    const std::shared_ptr<const CampaignResult> result = reanalysis_;
    const AnalysisOptions options = current_->options;
    save_watcher_.setFuture(QtConcurrent::run([path, result, options] {
        SaveOutcome outcome;
        try {
            outcome.id = saveAnalysisToSession(path, *result);
        } catch (const std::exception &e) {
            outcome.error = QString::fromUtf8(e.what());
            return outcome;
        }
        outcome.reloaded = loadSessionForReview(path, options);
        return outcome;
    }));
    updateBusy();
    return true;
}

void ReviewerController::onSaved()
{
    SaveOutcome outcome = save_watcher_.result();
    updateBusy();
    if (!outcome.error.isEmpty()) {
        emit saveFailed(outcome.error);
        return;
    }
    if (outcome.reloaded.value && current_ && outcome.reloaded.value->path == current_->path) {
        // The reloaded session lists the new analysis; the re-analysis stays on show.
        current_ = std::move(outcome.reloaded.value);
        refreshLibraryRow(current_->path);
    }
    emit reanalysisSaved(outcome.id);
}

void ReviewerController::refreshLibraryRow(const QString &path)
{
    if (library_.rowOfPath(path) < 0)
        return;
    // A short read on the pool; the row is replaced when it is done.
    auto *watcher = new QFutureWatcher<SessionSummary>(this);
    connect(watcher, &QFutureWatcher<SessionSummary>::finished, this, [this, watcher] {
        library_.addOrReplace(watcher->result());
        watcher->deleteLater();
    });
    watcher->setFuture(QtConcurrent::run([path] { return summariseSessionFile(path); }));
}

void ReviewerController::compareSessions(const QString &path_a, const QString &path_b)
{
    pair_watcher_.setFuture(QtConcurrent::run([path_a, path_b] {
        return std::make_pair(loadSessionForReview(path_a), loadSessionForReview(path_b));
    }));
    updateBusy();
}

void ReviewerController::onCompared()
{
    auto [a, b] = pair_watcher_.result();
    updateBusy();
    if (!a.value || !b.value) {
        emit comparisonFailed(!a.value ? a.error : b.error);
        return;
    }
    compared_a_ = std::move(a.value);
    compared_b_ = std::move(b.value);
    const auto figuresOf = [](const ReviewedSession &s) {
        return s.result ? resultFigures(*s.result) : std::vector<ResultFigure>{};
    };
    const auto checksOf = [](const ReviewedSession &s) {
        return s.result ? s.result->checks : std::vector<SpecificationCheck>{};
    };
    comparison_rows_ = compareFigures(figuresOf(*compared_a_), checksOf(*compared_a_), figuresOf(*compared_b_),
                                      checksOf(*compared_b_));
    emit comparisonReady();
}

void ReviewerController::exportReport(const QString &path, bool use_reanalysis) const
{
    if (!current_ || !current_->result)
        throw std::logic_error(tr("No analysed session is open to report on.").toStdString());
    if (use_reanalysis && !reanalysis_)
        throw std::logic_error(tr("There is no re-analysis to report on.").toStdString());
    ReportInput input;
    input.header = current_->header;
    input.integrity = current_->integrity;
    input.result = use_reanalysis ? *reanalysis_ : *current_->result;
    input.environment = current_->environment;
    input.lab_limits = current_->lab_limits;
    input.events = current_->events;
    input.generated_utc = utcNow();
    if (QFileInfo(path).suffix().compare(QLatin1String("pdf"), Qt::CaseInsensitive) == 0)
        writePdfReport(path, input);
    else
        writeHtmlReport(path, input);
}

bool ReviewerController::isBusy() const
{
    return load_watcher_.isRunning() || analysis_watcher_.isRunning() || save_watcher_.isRunning()
        || pair_watcher_.isRunning() || scanner_.isRunning();
}

void ReviewerController::updateBusy()
{
    const bool busy = isBusy();
    if (busy != busy_) {
        busy_ = busy;
        emit busyChanged(busy);
    }
}

} // namespace starbench::ui
