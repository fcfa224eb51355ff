#pragma once

#include <QDialog>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace starbench::ui {

class ArchiveSource;

// Chooses a session of the lab archive: the archived sessions (serial, model, procedure,
// date, operator, bench, verdict), narrowed by serial, model, procedure, operator, bench,
// a range of creation days and the verdict (archiveSearchOf); Open fetches the chosen one
// and emits openRequested with the file to review. Shows and forwards only.
class ArchiveDialog : public QDialog {
    Q_OBJECT
public:
    ArchiveDialog(ArchiveSource &source, QWidget *parent = nullptr);

    void refresh();
    void openSelected();

signals:
    void openRequested(const QString &path);

private:
    void fill();

    ArchiveSource &source_;
    QLineEdit *serial_;
    QLineEdit *model_;
    QLineEdit *procedure_;
    QLineEdit *operator_;
    QLineEdit *bench_;
    QLineEdit *from_;
    QLineEdit *to_;
    QComboBox *verdict_;
    QTableWidget *table_;
    QPushButton *open_;
    QLabel *status_;
};

} // namespace starbench::ui
