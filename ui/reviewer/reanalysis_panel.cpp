#include "ui/reviewer/reanalysis_panel.h"

#include "core/campaign/analysis_options.h"
#include "ui/layout/screen_fit.h"
#include "ui/reviewer/reviewer_controller.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace starbench::ui {

ReanalysisPanel::ReanalysisPanel(ReviewerController &controller, QWidget *parent) : QWidget(parent), controller_(controller)
{
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Analyse the raw data again with other options (the raw data is never changed). "
                                    "Double-click a value to edit it."),
                                 this));
    auto *splitter = new QSplitter(Qt::Horizontal, this);
    options_ = new QTableWidget(0, 2, splitter);
    options_->setObjectName(QStringLiteral("reanalysisOptions"));
    options_->setHorizontalHeaderLabels({tr("Option"), tr("Value")});
    options_->horizontalHeader()->setStretchLastSection(true);
    options_->verticalHeader()->setVisible(false);
    table_ = new QTableView(splitter);
    table_->setObjectName(QStringLiteral("reanalysisComparison"));
    table_->setModel(&comparison_);
    fitColumnsToContents(*table_);
    splitter->setStretchFactor(1, 2);
    layout->addWidget(splitter, 1);
    auto *buttons = new QHBoxLayout;
    analyse_ = new QPushButton(tr("Re-analyse"), this);
    save_ = new QPushButton(tr("Save as new result"), this);
    save_->setEnabled(false);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    buttons->addWidget(analyse_);
    buttons->addWidget(save_);
    buttons->addWidget(status_, 1);
    layout->addLayout(buttons);

    connect(analyse_, &QPushButton::clicked, this, &ReanalysisPanel::startReanalysis);
    connect(save_, &QPushButton::clicked, this, &ReanalysisPanel::saveResult);
    connect(&controller_, &ReviewerController::reanalysed, this, &ReanalysisPanel::showComparison);
    connect(&controller_, &ReviewerController::reanalysisFailed, this,
            [this](const QString &message) { status_->setText(tr("Re-analysis failed: %1").arg(message)); });
    connect(&controller_, &ReviewerController::reanalysisSaved, this, [this](int id) {
        status_->setText(tr("Saved as analysis %1 of the session.").arg(id));
        save_->setEnabled(false);
    });
    connect(&controller_, &ReviewerController::saveFailed, this,
            [this](const QString &message) { status_->setText(tr("Not saved: %1").arg(message)); });
    connect(&controller_, &ReviewerController::sessionOpened, this, [this] {
        if (!controller_.reanalysis())
            resetOptions();
    });
}

void ReanalysisPanel::resetOptions()
{
    const auto session = controller_.current();
    const AnalysisOptions options = session ? session->options : AnalysisOptions{};
    options_->setRowCount(0);
    for (const auto &[name, value] : describeAnalysisOptions(options)) {
        const int row = options_->rowCount();
        options_->insertRow(row);
        auto *name_item = new QTableWidgetItem(QString::fromStdString(name));
        name_item->setFlags(name_item->flags() & ~Qt::ItemIsEditable);
        options_->setItem(row, 0, name_item);
        options_->setItem(row, 1, new QTableWidgetItem(QString::fromStdString(value)));
    }
    comparison_.setComparison({}, tr("Original"), tr("Re-analysis"));
    save_->setEnabled(false);
    status_->clear();
}

bool ReanalysisPanel::setOption(const QString &name, const QString &value)
{
    for (int row = 0; row < options_->rowCount(); ++row) {
        if (options_->item(row, 0)->text() == name) {
            options_->item(row, 1)->setText(value);
            return true;
        }
    }
    return false;
}

std::vector<std::pair<std::string, std::string>> ReanalysisPanel::options() const
{
    std::vector<std::pair<std::string, std::string>> assignments;
    for (int row = 0; row < options_->rowCount(); ++row)
        assignments.emplace_back(options_->item(row, 0)->text().toStdString(), options_->item(row, 1)->text().trimmed().toStdString());
    return assignments;
}

QString ReanalysisPanel::statusText() const
{
    return status_->text();
}

void ReanalysisPanel::startReanalysis()
{
    QString error;
    if (!controller_.reanalyse(options(), &error)) {
        status_->setText(error);
        return;
    }
    save_->setEnabled(false);
    status_->setText(tr("Analysing…"));
}

void ReanalysisPanel::saveResult()
{
    QString error;
    if (!controller_.saveReanalysis(&error)) {
        status_->setText(error);
        return;
    }
    save_->setEnabled(false);
    status_->setText(tr("Saving…"));
}

void ReanalysisPanel::showComparison()
{
    comparison_.setComparison(controller_.reanalysisComparison(), tr("Original"), tr("Re-analysis"));
    const auto differing = differingQuantities(controller_.reanalysisComparison());
    status_->setText(differing.empty() ? tr("The new options change no figure.")
                                       : tr("%n figure(s) differ from the original.", nullptr, static_cast<int>(differing.size())));
    const auto session = controller_.current();
    save_->setEnabled(session && !(session->integrity.closed && !session->integrity.verified));
}

} // namespace starbench::ui
