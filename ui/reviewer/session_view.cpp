#include "ui/reviewer/session_view.h"

#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_json.h"
#include "ui/layout/screen_fit.h"
#include "ui/report/report_format.h"
#include "ui/reviewer/camera_estimate_view.h"
#include "ui/reviewer/integrity_banner.h"
#include "ui/reviewer/reanalysis_panel.h"
#include "ui/reviewer/review_plots_panel.h"
#include "ui/reviewer/review_table.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/session_overview.h"
#include "ui/reviewer/session_timeline_view.h"

#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace starbench::ui {

SessionView::SessionView(ReviewerController &controller, QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    banner_ = new IntegrityBanner(this);
    banner_->setObjectName(QStringLiteral("integrityBanner"));
    layout->addWidget(banner_);
    tabs_ = new QTabWidget(this);
    layout->addWidget(tabs_, 1);

    // The overview's tables scroll on a screen too short for them (a 1366 x 768 laptop).
    auto *overview_scroll = new QScrollArea(tabs_);
    overview_scroll->setObjectName(QStringLiteral("overviewScroll"));
    overview_scroll->setWidgetResizable(true);
    overview_scroll->setFrameShape(QFrame::NoFrame);
    overview_ = new SessionOverview(overview_scroll);
    overview_scroll->setWidget(overview_);
    tabs_->addTab(overview_scroll, tr("Overview"));

    auto *results_page = new QWidget(tabs_);
    auto *results_layout = new QVBoxLayout(results_page);
    results_note_ = new QLabel(results_page);
    results_note_->setWordWrap(true);
    results_layout->addWidget(results_note_);
    results_view_ = new QTableView(results_page);
    results_view_->setObjectName(QStringLiteral("resultsTable"));
    results_view_->setModel(&results_);
    fitColumnsToContents(*results_view_);
    results_layout->addWidget(results_view_, 3);
    results_layout->addWidget(new QLabel(tr("Analyses stored in the session"), results_page));
    analyses_ = makeReviewTable({tr("Id"), tr("Created (UTC)"), tr("Procedure"), tr("Checks"), tr("Options changed")}, results_page,
                          QStringLiteral("storedAnalyses"));
    results_layout->addWidget(analyses_, 1);
    notes_ = new QPlainTextEdit(results_page);
    notes_->setReadOnly(true);
    notes_->setMaximumHeight(90);
    results_layout->addWidget(notes_);
    tabs_->addTab(results_page, tr("Results"));

    camera_ = new CameraEstimateView(tabs_);
    camera_->setObjectName(QStringLiteral("cameraEstimate"));
    tabs_->addTab(camera_, tr("Camera"));
    plots_ = new ReviewPlotsPanel(tabs_);
    tabs_->addTab(plots_, tr("Plots"));
    timeline_ = new SessionTimelineView(tabs_);
    timeline_->setObjectName(QStringLiteral("sessionTimeline"));
    tabs_->addTab(timeline_, tr("Timeline"));
    events_ = makeReviewTable({tr("Bench time (s)"), tr("UTC"), tr("Level"), tr("Text")}, tabs_, QStringLiteral("eventsTable"));
    tabs_->addTab(events_, tr("Events"));
    environment_ = makeReviewTable({tr("Bench time (s)"), tr("Lab temperature (°C)"), tr("Humidity (%)"), tr("Pressure (hPa)"),
                              tr("Sensor temperature (°C)"), tr("In range")},
                             tabs_, QStringLiteral("environmentTable"));
    tabs_->addTab(environment_, tr("Environment"));
    reanalysis_ = new ReanalysisPanel(controller, tabs_);
    tabs_->addTab(reanalysis_, tr("Re-analysis"));

    connect(&controller, &ReviewerController::sessionOpened, this, [this, &controller] { showSession(controller.current()); });
    connect(&controller, &ReviewerController::reanalysisSaved, this, [this, &controller] { fillAnalyses(*controller.current()); });
}

void SessionView::showSession(const std::shared_ptr<const ReviewedSession> &session)
{
    overview_->setSession(session);
    plots_->setSession(session);
    timeline_->setTimeline(session ? session->timeline : SessionTimeline{});
    if (!session) {
        banner_->clearIntegrity();
        results_.setResult({}, {}, true);
        camera_->setLsfe(nullptr);
        return;
    }
    banner_->setIntegrity(session->integrity);
    if (session->result) {
        results_.setResult(resultFigures(*session->result), session->result->checks, session->trustworthy());
        results_note_->setText(session->trustworthy()
                                   ? tr("Analysis of the raw data with the options below; IFOV %1 arcsec/px.")
                                         .arg(formatNumber(session->result->pixel_angle_arcsec, 4))
                                   : tr("These figures come from raw data that did NOT pass its integrity check; "
                                        "they are not a trustworthy result."));
        QString notes;
        for (const std::string &note : session->result->notes)
            notes += QString::fromStdString(note) + QLatin1Char('\n');
        notes_->setPlainText(notes);
        camera_->setLsfe(session->result->lsfe ? &*session->result->lsfe : nullptr);
    } else {
        camera_->setLsfe(nullptr);
        results_.setResult({}, {}, session->trustworthy());
        results_note_->setText(tr("The raw data could not be analysed: %1").arg(session->analysis_error));
        notes_->clear();
    }
    fillAnalyses(*session);
    fillEvents(*session);
    fillEnvironment(*session);
}

QString SessionView::integrityText() const
{
    return banner_->text();
}

void SessionView::fillAnalyses(const ReviewedSession &session)
{
    analyses_->setRowCount(static_cast<int>(session.analyses.size()));
    int row = 0;
    for (const AnalysisRecord &a : session.analyses) {
        QString checks = tr("unreadable");
        QString changed;
        try {
            const StoredResult stored = storedResultFromJson(a.result_json);
            int failed = 0;
            for (const SpecificationCheck &c : stored.checks)
                failed += c.pass ? 0 : 1;
            if (stored.checks.empty())
                checks = tr("no limits");
            else if (failed == 0)
                checks = tr("all %1 PASS").arg(stored.checks.size());
            else
                checks = tr("%1 of %2 FAIL").arg(failed).arg(stored.checks.size());
            const auto defaults = describeAnalysisOptions(AnalysisOptions{});
            for (const auto &[name, value] : stored.options)
                for (const auto &[default_name, default_value] : defaults)
                    if (name == default_name && value != default_value)
                        changed += QStringLiteral("%1=%2 ").arg(QString::fromStdString(name), QString::fromStdString(value));
        } catch (const std::exception &) {
            // listed as unreadable
        }
        setReviewTableRow(analyses_, row++, {QString::number(a.id), QString::fromStdString(a.created_utc), QString::fromStdString(a.procedure),
                                  checks, changed.trimmed()});
    }
}

void SessionView::fillEvents(const ReviewedSession &session)
{
    events_->setRowCount(static_cast<int>(session.events.size()));
    int row = 0;
    for (const EventRecord &e : session.events) {
        setReviewTableRow(events_, row, {formatNumber(e.timestamp_s, 3), QString::fromStdString(e.utc),
                              QString::fromStdString(eventLevelName(e.level)), QString::fromStdString(e.text)});
        if (e.level != EventLevel::Info)
            events_->item(row, 2)->setForeground(e.level == EventLevel::Error ? QColor(0xc0, 0, 0) : QColor(0xb0, 0x70, 0));
        ++row;
    }
}

void SessionView::fillEnvironment(const ReviewedSession &session)
{
    environment_->setRowCount(static_cast<int>(session.environment.size()));
    int row = 0;
    for (const EnvironmentRecord &r : session.environment)
        setReviewTableRow(environment_, row++, {formatNumber(r.timestamp_s, 1), formatNumber(r.temperature_c, 2),
                                     formatNumber(r.relative_humidity_pct, 1), formatNumber(r.pressure_hpa, 1),
                                     formatNumber(r.sensor_temperature_c, 2), r.in_range ? tr("yes") : tr("NO")});
}

} // namespace starbench::ui
