#pragma once

#include "ui/reviewer/figure_comparison.h"
#include "ui/reviewer/session_library_filter.h"
#include "ui/reviewer/session_library_model.h"
#include "ui/reviewer/session_library_scanner.h"
#include "ui/reviewer/session_review.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <memory>

namespace starbench::ui {

// The reviewer's workflow, without widgets. Lives on the UI thread; every file access
// and analysis runs on the thread pool and comes back as a signal:
//   rescan()               -> the library model fills (scanner progress / finished)
//   openSession(path)      -> sessionOpened() (current() is set) or openFailed(message)
//   reanalyse(options)     -> reanalysed() (reanalysis() and reanalysisComparison()) or reanalysisFailed
//   saveReanalysis()       -> reanalysisSaved(id) (the session reloaded, its library row
//                             refreshed) or saveFailed(message)
//   compareSessions(a, b)  -> comparisonReady() (comparison()) or comparisonFailed
//   exportReport(path)     -> synchronous (the plots are widgets), on the UI thread
// A newer request of the same kind supersedes an older one still running: its answer is
// dropped, so a late result never lands on another session.
class ReviewerController : public QObject {
    Q_OBJECT
public:
    explicit ReviewerController(const QString &sessions_folder, QObject *parent = nullptr);
    ~ReviewerController() override;

    QString sessionsFolder() const { return folder_; }
    void setSessionsFolder(const QString &folder);
    SessionLibraryModel &library() { return library_; }
    SessionLibraryFilter &filter() { return filter_; }
    SessionLibraryScanner &scanner() { return scanner_; }

    void rescan();
    void openSession(const QString &path);
    std::shared_ptr<const ReviewedSession> current() const { return current_; }

    // Starts a re-analysis of the current session with "name=value" options. Returns
    // false (and sets `error`) at once when an option is wrong or no session is open.
    bool reanalyse(const std::vector<std::pair<std::string, std::string>> &assignments, QString *error = nullptr);
    std::shared_ptr<const CampaignResult> reanalysis() const { return reanalysis_; }
    const std::vector<FigureComparisonRow> &reanalysisComparison() const { return reanalysis_rows_; }
    // Adds the re-analysis to the session's analyses; false (with `error`) when there is none.
    bool saveReanalysis(QString *error = nullptr);

    void compareSessions(const QString &path_a, const QString &path_b);
    std::shared_ptr<const ReviewedSession> comparedA() const { return compared_a_; }
    std::shared_ptr<const ReviewedSession> comparedB() const { return compared_b_; }
    const std::vector<FigureComparisonRow> &comparison() const { return comparison_rows_; }

    // Writes the current session's report, HTML or PDF by the extension; with
    // `use_reanalysis`, of the re-analysis instead of the original analysis. Throws
    // ReportError / std::invalid_argument naming what was wrong, or std::logic_error
    // when no analysed session is open.
    void exportReport(const QString &path, bool use_reanalysis = false) const;

    bool isBusy() const;

signals:
    void sessionOpened();
    void openFailed(const QString &message);
    void reanalysed();
    void reanalysisFailed(const QString &message);
    void reanalysisSaved(int analysis_id);
    void saveFailed(const QString &message);
    void comparisonReady();
    void comparisonFailed(const QString &message);
    void busyChanged(bool busy);

private:
    using LoadWatcher = QFutureWatcher<ReviewOutcome<ReviewedSession>>;
    using AnalysisWatcher = QFutureWatcher<ReviewOutcome<CampaignResult>>;
    using PairWatcher = QFutureWatcher<std::pair<ReviewOutcome<ReviewedSession>, ReviewOutcome<ReviewedSession>>>;
    struct SaveOutcome {
        int id = 0;
        QString error;
        ReviewOutcome<ReviewedSession> reloaded;
    };
    using SaveWatcher = QFutureWatcher<SaveOutcome>;

    void onLoaded();
    void onReanalysed();
    void onSaved();
    void onCompared();
    void refreshLibraryRow(const QString &path);
    void updateBusy();

    QString folder_;
    SessionLibraryModel library_;
    SessionLibraryFilter filter_;
    SessionLibraryScanner scanner_;

    std::shared_ptr<const ReviewedSession> current_;
    std::shared_ptr<const CampaignResult> reanalysis_;
    std::vector<FigureComparisonRow> reanalysis_rows_;
    std::shared_ptr<const ReviewedSession> compared_a_, compared_b_;
    std::vector<FigureComparisonRow> comparison_rows_;

    LoadWatcher load_watcher_;
    AnalysisWatcher analysis_watcher_;
    SaveWatcher save_watcher_;
    PairWatcher pair_watcher_;
    bool busy_ = false;
    int open_generation_ = 0;      // counts openSession calls: a late re-analysis of an earlier one is dropped
    int reanalysis_generation_ = 0;
};

} // namespace starbench::ui
