#include "ui/reviewer/reviewer_window.h"

#include "ui/layout/display_path.h"
#include "ui/layout/screen_fit.h"
#include "ui/report/report_naming.h"
#include "ui/reviewer/archive_dialog.h"
#include "ui/reviewer/archive_source.h"
#include "ui/reviewer/archive_trend_view.h"
#include "ui/reviewer/comparison_view.h"
#include "ui/reviewer/library_panel.h"
#include "ui/reviewer/library_trend_view.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/session_view.h"

#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDialog>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

namespace starbench::ui {

ReviewerWindow::ReviewerWindow(const QString &sessions_folder, QWidget *parent)
    : QMainWindow(parent), controller_(new ReviewerController(sessions_folder, this))
{
    setWindowTitle(tr("StarBench session reviewer"));
    auto *splitter = new QSplitter(Qt::Horizontal, this);
    library_ = new LibraryPanel(*controller_, splitter);
    tabs_ = new QTabWidget(splitter);
    session_view_ = new SessionView(*controller_, tabs_);
    comparison_view_ = new ComparisonView(*controller_, tabs_);
    tabs_->addTab(session_view_, tr("Session"));
    tabs_->addTab(comparison_view_, tr("Side by side"));
    splitter->setStretchFactor(1, 2);
    setCentralWidget(splitter);
    buildMenus();
    fitToScreen(*this, QSize(1400, 900));

    connect(library_, &LibraryPanel::openRequested, this, &ReviewerWindow::openSessionFile);
    connect(library_, &LibraryPanel::resumeRequested, this, &ReviewerWindow::resumeSession);
    connect(controller_, &ReviewerController::sessionOpened, this, [this] {
        tabs_->setCurrentWidget(session_view_);
        const auto s = controller_->current();
        if (s->trustworthy())
            showMessage(tr("Opened %1").arg(displayPath(s->path)));
        else if (!s->integrity.closed && s->integrity.problem.empty())
            showMessage(tr("Opened %1 — the session is open (no digest yet)").arg(displayPath(s->path)));
        else
            showMessage(tr("Opened %1 — integrity check FAILED").arg(displayPath(s->path)));
    });
    connect(controller_, &ReviewerController::openFailed, this,
            [this](const QString &message) { showMessage(tr("Cannot open the session: %1").arg(message)); });
    connect(controller_, &ReviewerController::comparisonReady, this, [this] {
        tabs_->setCurrentWidget(comparison_view_);
        showMessage(tr("Compared %1 with %2").arg(displayPath(controller_->comparedA()->path),
                                                  displayPath(controller_->comparedB()->path)));
    });
    connect(controller_, &ReviewerController::comparisonFailed, this,
            [this](const QString &message) { showMessage(tr("Cannot compare: %1").arg(message)); });
    connect(controller_, &ReviewerController::busyChanged, this, [](bool busy) {
        if (busy)
            QApplication::setOverrideCursor(Qt::BusyCursor);
        else
            QApplication::restoreOverrideCursor();
    });
    controller_->rescan();
}

ReviewerWindow::~ReviewerWindow()
{
    if (controller_->isBusy())
        QApplication::restoreOverrideCursor();
    // The views refer to the controller's models: they go first.
    delete takeCentralWidget();
}

void ReviewerWindow::buildMenus()
{
    QMenu *menu = menuBar()->addMenu(tr("&Session"));
    const auto add = [this, menu](const QString &text, const QKeySequence &shortcut, auto slot) {
        QAction *action = menu->addAction(text);
        action->setShortcut(shortcut);
        connect(action, &QAction::triggered, this, slot);
    };
    add(tr("&Open session file…"), QKeySequence::Open, [this] { chooseAndOpen(); });
    add(tr("Open from the &archive…"), {}, [this] { openArchiveDialog(); });
    add(tr("Archive &trends…"), {}, [this] { openArchiveTrends(); });
    add(tr("Trend across the &folder…"), {}, [this] { openLibraryTrend(); });
    add(tr("Choose sessions &folder…"), {}, [this] { chooseFolder(); });
    add(tr("&Rescan folder"), QKeySequence::Refresh, [this] { controller_->rescan(); });
    add(tr("&Compare selected sessions"), {}, [this] { compareSelected(); });
    add(tr("&Export report…"), {}, [this] { chooseAndExport(); });
    menu->addSeparator();
    add(tr("Close"), QKeySequence::Close, [this] { close(); });
}

void ReviewerWindow::openSessionFile(const QString &path)
{
    if (path.isEmpty())
        return;
    showMessage(tr("Opening %1…").arg(displayPath(path)));
    controller_->openSession(path);
}

void ReviewerWindow::compareSessionFiles(const QString &path_a, const QString &path_b)
{
    showMessage(tr("Comparing %1 with %2…").arg(displayPath(path_a), displayPath(path_b)));
    controller_->compareSessions(path_a, path_b);
}

bool ReviewerWindow::exportReport(const QString &path)
{
    try {
        controller_->exportReport(path);
    } catch (const std::exception &e) {
        showMessage(tr("Report not written: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    showMessage(tr("Report written to %1").arg(displayPath(path)));
    return true;
}

void ReviewerWindow::setResumeHandler(ResumeHandler handler)
{
    resume_ = std::move(handler);
    library_->setResumeAvailable(static_cast<bool>(resume_));
}

bool ReviewerWindow::resumeSession(const QString &path)
{
    const QString problem = resume_ ? resume_(path) : tr("this window cannot resume sessions");
    if (problem.isEmpty()) {
        showMessage(tr("Resumed %1 in its test").arg(displayPath(path)));
        return true;
    }
    showMessage(tr("The session cannot be resumed: %1").arg(problem));
    QMessageBox::warning(this, tr("Resume an open session"), tr("The session cannot be resumed: %1").arg(problem));
    return false;
}

void ReviewerWindow::showMessage(const QString &message)
{
    last_message_ = message;
    statusBar()->showMessage(message);
}

void ReviewerWindow::chooseAndOpen()
{
    openSessionFile(QFileDialog::getOpenFileName(this, tr("Open session"), controller_->sessionsFolder(),
                                                 tr("StarBench sessions (*.starbench);;All files (*)")));
}

ArchiveSource &ReviewerWindow::archiveSource()
{
    if (!archive_) {
        const QString cache = QDir(QStandardPaths::writableLocation(QStandardPaths::CacheLocation))
                                  .filePath(QStringLiteral("archive"));
        archive_ = new ArchiveSource(cache, archive::readTarget(), this);
    }
    return *archive_;
}

ArchiveTrendView *ReviewerWindow::openArchiveTrends()
{
    auto *window = new QDialog(this);
    window->setWindowTitle(tr("Archive trends"));
    window->setAttribute(Qt::WA_DeleteOnClose);
    auto *layout = new QVBoxLayout(window);
    auto *view = new ArchiveTrendView(archiveSource(), window);
    layout->addWidget(view);
    window->resize(1000, 760);
    window->show();
    return view;
}

LibraryTrendView *ReviewerWindow::openLibraryTrend()
{
    auto *window = new QDialog(this);
    window->setObjectName(QStringLiteral("libraryTrendWindow"));
    window->setWindowTitle(tr("Trend across the folder"));
    window->setAttribute(Qt::WA_DeleteOnClose);
    auto *layout = new QVBoxLayout(window);
    auto *view = new LibraryTrendView(*controller_, window);
    layout->addWidget(view);
    window->resize(900, 600);
    fitToScreen(*window, QSize(900, 600));
    window->show();
    return view;
}

ArchiveDialog *ReviewerWindow::openArchiveDialog()
{
    auto *dialog = new ArchiveDialog(archiveSource(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &ArchiveDialog::openRequested, this, &ReviewerWindow::openSessionFile);
    dialog->show();
    return dialog;
}

void ReviewerWindow::chooseFolder()
{
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Sessions folder"), controller_->sessionsFolder());
    if (!folder.isEmpty())
        controller_->setSessionsFolder(folder);
}

void ReviewerWindow::compareSelected()
{
    const QStringList paths = library_->selectedPaths();
    if (paths.size() != 2) {
        showMessage(tr("Select exactly two sessions in the library to compare them (%1 selected).").arg(paths.size()));
        return;
    }
    compareSessionFiles(paths[0], paths[1]);
}

void ReviewerWindow::chooseAndExport()
{
    // Proposed beside the session, under its name, as the wizard proposes it.
    QString proposed = controller_->sessionsFolder();
    if (const auto session = controller_->current()) {
        const SessionIdentity &id = session->header.identity;
        proposed = QDir(QFileInfo(session->path).absolutePath())
                       .filePath(reportFileName(QString::fromStdString(id.uut_model), QString::fromStdString(id.uut_serial),
                                                QString::fromStdString(session->header.procedure),
                                                QDateTime::fromString(QString::fromStdString(id.created_utc), Qt::ISODate)) +
                                 QStringLiteral(".html"));
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Export report"), proposed,
                                                      tr("HTML report (*.html);;PDF report (*.pdf)"));
    if (!path.isEmpty())
        exportReport(path);
}

} // namespace starbench::ui
