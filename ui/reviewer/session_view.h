#pragma once

#include "ui/reviewer/results_table_model.h"
#include "ui/reviewer/session_review.h"

#include <QWidget>
#include <memory>

class QLabel;
class QPlainTextEdit;
class QTabWidget;
class QTableView;
class QTableWidget;

namespace starbench::ui {

class CameraEstimateView;
class IntegrityBanner;
class ReanalysisPanel;
class ReviewPlotsPanel;
class ReviewerController;
class SessionOverview;
class SessionTimelineView;

// One open session, read-only: the integrity banner above tabs for the overview, the
// results (figures, ECSS terms, pass/fail; the stored analyses), the LSFE's camera
// estimate, the plots, the timeline, the event
// log, the environment readings and the re-analysis. Shows the controller's current
// session whenever it opens.
class SessionView : public QWidget {
    Q_OBJECT
public:
    explicit SessionView(ReviewerController &controller, QWidget *parent = nullptr);

    void showSession(const std::shared_ptr<const ReviewedSession> &session);

    QString integrityText() const;
    ResultsTableModel &results() { return results_; }
    SessionOverview &overview() { return *overview_; }
    ReviewPlotsPanel &plots() { return *plots_; }
    SessionTimelineView &timeline() { return *timeline_; }
    CameraEstimateView &camera() { return *camera_; }
    ReanalysisPanel &reanalysis() { return *reanalysis_; }
    QTableWidget &events() { return *events_; }
    QTableWidget &environment() { return *environment_; }
    QTableWidget &storedAnalyses() { return *analyses_; }
    QTabWidget &tabs() { return *tabs_; }

private:
    void fillAnalyses(const ReviewedSession &session);
    void fillEvents(const ReviewedSession &session);
    void fillEnvironment(const ReviewedSession &session);

    IntegrityBanner *banner_;
    QTabWidget *tabs_;
    SessionOverview *overview_;
    ResultsTableModel results_;
    QTableView *results_view_;
    QLabel *results_note_;
    QTableWidget *analyses_;
    QPlainTextEdit *notes_;
    CameraEstimateView *camera_;
    ReviewPlotsPanel *plots_;
    SessionTimelineView *timeline_;
    QTableWidget *events_;
    QTableWidget *environment_;
    ReanalysisPanel *reanalysis_;
};

} // namespace starbench::ui
