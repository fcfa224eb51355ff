#include "ui/reviewer/library_panel.h"

#include "core/plan/procedure_names.h"
#include "ui/layout/display_path.h"
#include "ui/wizard/procedure_title.h"
#include "ui/reviewer/reviewer_controller.h"

#include <QCheckBox>
#include <algorithm>
#include <QComboBox>
#include <QDateEdit>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace starbench::ui {

LibraryPanel::LibraryPanel(ReviewerController &controller, QWidget *parent) : QWidget(parent), controller_(controller)
{
    auto *layout = new QVBoxLayout(this);
    auto *top = new QHBoxLayout;
    folder_ = new QLabel(this);
    folder_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *rescan = new QPushButton(tr("Rescan"), this);
    resume_ = new QPushButton(tr("Resume…"), this);
    resume_->setObjectName(QStringLiteral("libraryResume"));
    top->addWidget(folder_, 1);
    top->addWidget(resume_);
    top->addWidget(rescan);
    layout->addLayout(top);

    auto *filters = new QGridLayout;
    search_ = new QLineEdit(this);
    search_->setPlaceholderText(tr("Search file, serial, model, procedure, operator"));
    search_->setClearButtonEnabled(true);
    serial_ = new QLineEdit(this);
    serial_->setPlaceholderText(tr("Unit serial"));
    procedure_ = new QComboBox(this);
    procedure_->addItem(tr("Any procedure"), QString());
    // The translated title, the session's procedure name as the filter's value.
    procedure_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    procedure_->setMinimumContentsLength(16);
    for (Procedure p : kProcedureNames.values())
        procedure_->addItem(procedureTitle(p), QString::fromStdString(procedureName(p)));
    outcome_ = new QComboBox(this);
    outcome_->addItem(tr("Pass or fail"), static_cast<int>(LibraryFilterCriteria::Outcome::Any));
    outcome_->addItem(tr("PASS only"), static_cast<int>(LibraryFilterCriteria::Outcome::Pass));
    outcome_->addItem(tr("FAIL only"), static_cast<int>(LibraryFilterCriteria::Outcome::Fail));
    use_dates_ = new QCheckBox(tr("From"), this);
    from_ = new QDateEdit(QDate::currentDate().addMonths(-1), this);
    to_ = new QDateEdit(QDate::currentDate(), this);
    for (QDateEdit *d : {from_, to_}) {
        d->setCalendarPopup(true);
        d->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
    }
    filters->addWidget(search_, 0, 0, 1, 4);
    filters->addWidget(serial_, 1, 0);
    filters->addWidget(procedure_, 1, 1);
    filters->addWidget(outcome_, 1, 2, 1, 2);
    filters->addWidget(use_dates_, 2, 0);
    filters->addWidget(from_, 2, 1);
    filters->addWidget(new QLabel(tr("to"), this), 2, 2);
    filters->addWidget(to_, 2, 3);
    layout->addLayout(filters);

    auto *scan = new QHBoxLayout;
    progress_ = new QProgressBar(this);
    cancel_ = new QPushButton(tr("Cancel"), this);
    count_ = new QLabel(this);
    scan->addWidget(progress_, 1);
    scan->addWidget(cancel_);
    scan->addWidget(count_);
    layout->addLayout(scan);

    table_ = new QTableView(this);
    table_->setObjectName(QStringLiteral("libraryTable"));
    table_->setModel(&controller_.filter());
    table_->setSortingEnabled(true);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->setVisible(false);
    layout->addWidget(table_, 1);

    // The folder as "~/..." under the home folder: the machine's own paths stay out of view.
    folder_->setText(displayPath(controller_.sessionsFolder()));
    folder_->setToolTip(tr("The sessions folder"));
    connect(rescan, &QPushButton::clicked, this, [this] {
        folder_->setText(displayPath(controller_.sessionsFolder()));
        controller_.rescan();
    });
    connect(cancel_, &QPushButton::clicked, &controller_.scanner(), &SessionLibraryScanner::cancel);
    connect(&controller_.scanner(), &SessionLibraryScanner::progress, this, [this](int done, int total) {
        progress_->setRange(0, std::max(total, 1));
        progress_->setValue(done);
        cancel_->setEnabled(true);
    });
    connect(&controller_.scanner(), &SessionLibraryScanner::finished, this, [this] {
        cancel_->setEnabled(false);
        count_->setText(controller_.scanner().wasCancelled() ? tr("%1 sessions (scan cancelled)").arg(controller_.library().rowCount())
                                                             : tr("%1 sessions").arg(controller_.library().rowCount()));
    });
    connect(&controller_.scanner(), &SessionLibraryScanner::scanFailed, count_, &QLabel::setText);
    connect(search_, &QLineEdit::textChanged, this, &LibraryPanel::applyFilter);
    connect(serial_, &QLineEdit::textChanged, this, &LibraryPanel::applyFilter);
    connect(procedure_, &QComboBox::currentIndexChanged, this, &LibraryPanel::applyFilter);
    connect(outcome_, &QComboBox::currentIndexChanged, this, &LibraryPanel::applyFilter);
    connect(use_dates_, &QCheckBox::toggled, this, &LibraryPanel::applyFilter);
    connect(from_, &QDateEdit::dateChanged, this, &LibraryPanel::applyFilter);
    connect(to_, &QDateEdit::dateChanged, this, &LibraryPanel::applyFilter);
    connect(table_, &QTableView::activated, this, [this](const QModelIndex &index) {
        emit openRequested(index.data(SessionLibraryModel::kPathRole).toString());
    });
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &LibraryPanel::updateResume);
    connect(&controller_.library(), &QAbstractItemModel::dataChanged, this, &LibraryPanel::updateResume);
    connect(resume_, &QPushButton::clicked, this, [this] {
        const QStringList paths = selectedPaths();
        if (paths.size() == 1)
            emit resumeRequested(paths.front());
    });
    cancel_->setEnabled(false);
    updateResume();
}

void LibraryPanel::setResumeAvailable(bool available)
{
    resume_available_ = available;
    updateResume();
}

void LibraryPanel::updateResume()
{
    resume_->setVisible(resume_available_);
    const QStringList paths = selectedPaths();
    const int row = paths.size() == 1 ? controller_.library().rowOfPath(paths.front()) : -1;
    const bool open = row >= 0 && controller_.library().summaryAt(row).integrity == SessionIntegrityState::Open;
    resume_->setEnabled(resume_available_ && open);
    resume_->setToolTip(open ? tr("Continue the selected session's run where it stopped")
                             : tr("Select one OPEN (unfinished) session to resume its run"));
}

QStringList LibraryPanel::selectedPaths() const
{
    QStringList paths;
    for (const QModelIndex &index : table_->selectionModel()->selectedRows())
        paths.push_back(index.data(SessionLibraryModel::kPathRole).toString());
    return paths;
}

void LibraryPanel::applyFilter()
{
    LibraryFilterCriteria c;
    c.search = search_->text();
    c.uut_serial = serial_->text();
    c.procedure = procedure_->currentData().toString();
    c.outcome = static_cast<LibraryFilterCriteria::Outcome>(outcome_->currentData().toInt());
    if (use_dates_->isChecked()) {
        c.from = from_->date();
        c.to = to_->date();
    }
    controller_.filter().setCriteria(c);
}

} // namespace starbench::ui
