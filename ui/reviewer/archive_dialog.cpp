#include "ui/reviewer/archive_dialog.h"

#include "ui/reviewer/archive_search.h"
#include "ui/reviewer/archive_source.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <string>

namespace starbench::ui {

ArchiveDialog::ArchiveDialog(ArchiveSource &source, QWidget *parent) : QDialog(parent), source_(source)
{
    setWindowTitle(tr("Open from the archive"));
    auto *layout = new QVBoxLayout(this);
    auto *filters = new QHBoxLayout;
    auto *more_filters = new QHBoxLayout;
    const auto field = [this](QHBoxLayout *row, const char *name, const QString &placeholder) {
        auto *edit = new QLineEdit(this);
        edit->setObjectName(QLatin1String(name));
        edit->setPlaceholderText(placeholder);
        row->addWidget(edit);
        return edit;
    };
    serial_ = field(filters, "archiveSerial", tr("Serial"));
    model_ = field(filters, "archiveModel", tr("Model"));
    procedure_ = field(filters, "archiveProcedure", tr("Procedure"));
    operator_ = field(filters, "archiveOperator", tr("Operator"));
    bench_ = field(filters, "archiveBench", tr("Bench"));
    from_ = field(more_filters, "archiveFrom", tr("From (YYYY-MM-DD)"));
    to_ = field(more_filters, "archiveTo", tr("To (YYYY-MM-DD)"));
    verdict_ = new QComboBox(this);
    verdict_->setObjectName(QStringLiteral("archiveVerdict"));
    verdict_->addItem(tr("Any result"));
    verdict_->addItem(tr("PASS"));
    verdict_->addItem(tr("FAIL"));
    more_filters->addWidget(verdict_);
    auto *search = new QPushButton(tr("Search"), this);
    search->setObjectName(QStringLiteral("archiveSearch"));
    more_filters->addWidget(search);
    layout->addLayout(filters);
    layout->addLayout(more_filters);
    table_ = new QTableWidget(0, 7, this);
    table_->setObjectName(QStringLiteral("archiveTable"));
    table_->setHorizontalHeaderLabels({tr("Serial"), tr("Model"), tr("Procedure"), tr("Created (UTC)"),
                                       tr("Operator"), tr("Bench"), tr("Result")});
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setStretchLastSection(true);
    layout->addWidget(table_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("archiveStatus"));
    status_->setWordWrap(true);
    layout->addWidget(status_);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    open_ = buttons->addButton(tr("Open"), QDialogButtonBox::AcceptRole);
    open_->setObjectName(QStringLiteral("archiveOpen"));
    open_->setEnabled(false);
    layout->addWidget(buttons);
    resize(900, 480);

    connect(search, &QPushButton::clicked, this, &ArchiveDialog::refresh);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(open_, &QPushButton::clicked, this, &ArchiveDialog::openSelected);
    connect(table_, &QTableWidget::itemSelectionChanged, this,
            [this] { open_->setEnabled(!table_->selectedItems().isEmpty()); });
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this] { openSelected(); });
    connect(&source_, &ArchiveSource::listed, this, &ArchiveDialog::fill);
    connect(&source_, &ArchiveSource::listFailed, this, [this](const QString &message) {
        status_->setText(tr("The archive cannot be read: %1").arg(message));
    });
    connect(&source_, &ArchiveSource::fetched, this, [this](const QString &, const QString &path) {
        status_->setText(tr("Fetched %1").arg(path));
        emit openRequested(path);
        accept();
    });
    connect(&source_, &ArchiveSource::fetchFailed, this, [this](const QString &uuid, const QString &message) {
        status_->setText(tr("Session %1 could not be fetched: %2").arg(uuid, message));
    });
    refresh();
}

void ArchiveDialog::refresh()
{
    ArchiveSearchFields fields{serial_->text(), model_->text(), procedure_->text(), operator_->text(),
                               bench_->text(),  from_->text(),  to_->text(),        std::nullopt};
    if (verdict_->currentIndex() > 0)
        fields.passed = verdict_->currentIndex() == 1;
    const ArchiveSearch search = archiveSearchOf(fields);
    if (!search.error.isEmpty()) {
        status_->setText(search.error);
        return;
    }
    status_->setText(tr("Reading the archive…"));
    source_.refresh(search.filter);
}

void ArchiveDialog::fill()
{
    const auto &sessions = source_.sessions();
    table_->setRowCount(static_cast<int>(sessions.size()));
    for (int row = 0; row < static_cast<int>(sessions.size()); ++row) {
        const archive::ArchivedSessionSummary &s = sessions[static_cast<std::size_t>(row)];
        const QString result = !s.passed ? tr("no limits") : *s.passed ? tr("PASS") : tr("FAIL");
        const QStringList cells{QString::fromStdString(s.serial),
                                QString::fromStdString(s.model),
                                QString::fromStdString(s.procedure),
                                QString::fromStdString(s.created_utc),
                                QString::fromStdString(s.operator_name),
                                QString::fromStdString(s.bench_role),
                                result};
        for (int column = 0; column < cells.size(); ++column) {
            auto *item = new QTableWidgetItem(cells[column]);
            item->setData(Qt::UserRole, QString::fromStdString(s.session_uuid));
            table_->setItem(row, column, item);
        }
    }
    table_->resizeColumnsToContents();
    status_->setText(tr("%n archived sessions", nullptr, static_cast<int>(sessions.size())));
}

void ArchiveDialog::openSelected()
{
    const QList<QTableWidgetItem *> selected = table_->selectedItems();
    if (selected.isEmpty())
        return;
    const QString uuid = selected.front()->data(Qt::UserRole).toString();
    status_->setText(tr("Fetching session %1…").arg(uuid));
    source_.fetch(uuid);
}

} // namespace starbench::ui
