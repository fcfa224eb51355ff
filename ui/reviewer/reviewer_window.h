#pragma once

#include <QMainWindow>
#include <QString>
#include <functional>

class QLabel;
class QTabWidget;

namespace starbench::ui {

class ArchiveDialog;
class ArchiveSource;
class ArchiveTrendView;
class ComparisonView;
class LibraryPanel;
class LibraryTrendView;
class ReviewerController;
class SessionView;

// The session reviewer: the library of a sessions folder on the left, the open session
// (or two sessions side by side) on the right. Read-only except for "Save as new
// result", which adds an analysis and never touches the raw data. Constructing it scans
// the folder in the background.
class ReviewerWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit ReviewerWindow(const QString &sessions_folder, QWidget *parent = nullptr);
    ~ReviewerWindow() override;

    // Opens one session file (it need not be in the folder); the view fills when it is
    // read and analysed, or the status bar says why it could not be opened.
    void openSessionFile(const QString &path);
    // Compares two session files side by side.
    void compareSessionFiles(const QString &path_a, const QString &path_b);
    // Writes the open session's report (HTML or PDF by extension); returns false and
    // shows the reason when it cannot.
    bool exportReport(const QString &path);

    // Session → Open from the archive: the archived sessions of the read service
    // (docs/ARCHIVE.md); the chosen one is fetched and opened as a file. Returns the dialog.
    ArchiveDialog *openArchiveDialog();
    // Session → Archive trends: a figure's control chart across the archived sessions and a
    // unit's history, in a window of their own. Returns the view.
    ArchiveTrendView *openArchiveTrends();
    // Session → Trend across the folder: one figure across the library's sessions of a
    // model, in a window of its own. Returns the view.
    LibraryTrendView *openLibraryTrend();

    // Continues an OPEN session's run in the workstation (File > Resume's checks, those of
    // `starbench run --resume`): returns why not, or an empty text when its test opened.
    using ResumeHandler = std::function<QString(const QString &session_path)>;
    // Offers Resume… in the library; a reviewer opened without a workstation has none.
    void setResumeHandler(ResumeHandler handler);
    // Resumes the session at `path`; false (the reason in a message box and the status bar)
    // when it cannot be.
    bool resumeSession(const QString &path);

    ReviewerController &controller() { return *controller_; }
    LibraryPanel &library() { return *library_; }
    SessionView &sessionView() { return *session_view_; }
    ComparisonView &comparisonView() { return *comparison_view_; }
    QString lastMessage() const { return last_message_; }

private:
    void buildMenus();
    ArchiveSource &archiveSource();
    void showMessage(const QString &message);
    void chooseAndOpen();
    void chooseFolder();
    void compareSelected();
    void chooseAndExport();

    ReviewerController *controller_;
    ArchiveSource *archive_ = nullptr;  // made when the archive is first opened
    LibraryPanel *library_;
    QTabWidget *tabs_;
    SessionView *session_view_;
    ComparisonView *comparison_view_;
    QString last_message_;
    ResumeHandler resume_;
};

} // namespace starbench::ui
