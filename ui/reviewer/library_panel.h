#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;

namespace starbench::ui {

class ReviewerController;

// The session library: the folder's sessions in a sortable table, a search box and
// filters (serial, procedure, date range, pass/fail), the scan's progress with a cancel
// button. Double-clicking (or Enter on) a row asks to open it; Resume… asks to continue the
// selected OPEN session's run (when the workstation can resume runs).
class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    explicit LibraryPanel(ReviewerController &controller, QWidget *parent = nullptr);

    QTableView &table() { return *table_; }
    QLineEdit &searchBox() { return *search_; }
    QStringList selectedPaths() const;  // in the order shown
    // Offers Resume… for an OPEN session (a workstation that records runs); off by default.
    void setResumeAvailable(bool available);
    QPushButton &resumeButton() { return *resume_; }

signals:
    void openRequested(const QString &path);
    void resumeRequested(const QString &path);

private:
    void applyFilter();
    void updateResume();

    ReviewerController &controller_;
    QLabel *folder_;
    QLineEdit *search_;
    QLineEdit *serial_;
    QComboBox *procedure_;
    QCheckBox *use_dates_;
    QDateEdit *from_;
    QDateEdit *to_;
    QComboBox *outcome_;
    QProgressBar *progress_;
    QPushButton *cancel_;
    QLabel *count_;
    QTableView *table_;
    QPushButton *resume_;
    bool resume_available_ = false;
};

} // namespace starbench::ui
