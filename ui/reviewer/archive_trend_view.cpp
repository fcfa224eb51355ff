#include "ui/reviewer/archive_trend_view.h"

#include "ui/reviewer/archive_source.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qwt_plot.h>
#include <set>

namespace starbench::ui {
namespace {

QString number(double value) { return QString::number(value, 'g', 4); }

} // namespace

ArchiveTrendView::ArchiveTrendView(ArchiveSource &source, QWidget *parent) : QWidget(parent), source_(source)
{
    auto *layout = new QVBoxLayout(this);
    auto *query = new QHBoxLayout;
    const auto field = [this, query](const char *name, const QString &placeholder) {
        auto *edit = new QLineEdit(this);
        edit->setObjectName(QLatin1String(name));
        edit->setPlaceholderText(placeholder);
        query->addWidget(edit);
        return edit;
    };
    quantity_ = field("trendQuantity", tr("Figure, e.g. lsfe.x"));
    quantity_->setText(QStringLiteral("lsfe.x"));
    model_ = field("trendModel", tr("Model"));
    procedure_ = field("trendProcedure", tr("Procedure"));
    axis_ = new QComboBox(this);
    axis_->setObjectName(QStringLiteral("trendAxis"));
    axis_->addItem(tr("Against unit serial"));
    axis_->addItem(tr("Against date"));
    query->addWidget(axis_);
    auto *show = new QPushButton(tr("Show trend"), this);
    show->setObjectName(QStringLiteral("trendShow"));
    query->addWidget(show);
    layout->addLayout(query);
    trend_status_ = new QLabel(this);
    trend_status_->setObjectName(QStringLiteral("trendStatus"));
    trend_status_->setWordWrap(true);
    layout->addWidget(trend_status_);

    auto *splitter = new QSplitter(Qt::Vertical, this);
    plot_ = new QwtPlot(splitter);
    plot_->setObjectName(QStringLiteral("trendPlot"));
    plot_->setMinimumHeight(300);
    auto *history_box = new QWidget(splitter);
    auto *history_layout = new QVBoxLayout(history_box);
    history_layout->setContentsMargins(0, 0, 0, 0);
    auto *history_query = new QHBoxLayout;
    serial_ = new QLineEdit(history_box);
    serial_->setObjectName(QStringLiteral("historySerial"));
    serial_->setPlaceholderText(tr("Unit serial"));
    auto *show_history = new QPushButton(tr("Show the unit's history"), history_box);
    show_history->setObjectName(QStringLiteral("historyShow"));
    history_query->addWidget(serial_);
    history_query->addWidget(show_history);
    history_layout->addLayout(history_query);
    history_status_ = new QLabel(history_box);
    history_status_->setObjectName(QStringLiteral("historyStatus"));
    history_status_->setWordWrap(true);
    history_layout->addWidget(history_status_);
    history_ = new QTableWidget(0, 7, history_box);
    history_->setObjectName(QStringLiteral("historyTable"));
    history_->setHorizontalHeaderLabels({tr("Created (UTC)"), tr("Model"), tr("Firmware"), tr("Procedure"),
                                         tr("Operator"), tr("Bench"), tr("Result")});
    history_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    history_->horizontalHeader()->setStretchLastSection(true);
    history_layout->addWidget(history_);
    splitter->addWidget(plot_);
    splitter->addWidget(history_box);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    layout->addWidget(splitter);

    connect(show, &QPushButton::clicked, this, &ArchiveTrendView::showTrend);
    connect(quantity_, &QLineEdit::returnPressed, this, &ArchiveTrendView::showTrend);
    connect(axis_, &QComboBox::currentIndexChanged, this, [this] {
        if (trend_read_)
            drawTrend();
    });
    connect(show_history, &QPushButton::clicked, this, &ArchiveTrendView::showHistory);
    connect(serial_, &QLineEdit::returnPressed, this, &ArchiveTrendView::showHistory);
    connect(&source_, &ArchiveSource::trendRead, this, [this] {
        trend_read_ = true;
        drawTrend();
    });
    connect(&source_, &ArchiveSource::trendFailed, this, [this](const QString &message) {
        trend_status_->setText(tr("The trend cannot be read: %1").arg(message));
    });
    connect(&source_, &ArchiveSource::historyRead, this, &ArchiveTrendView::fillHistory);
    connect(&source_, &ArchiveSource::historyFailed, this, [this](const QString &serial, const QString &message) {
        history_status_->setText(tr("The history of %1 cannot be read: %2").arg(serial, message));
    });
}

void ArchiveTrendView::showTrend()
{
    if (quantity_->text().trimmed().isEmpty()) {
        trend_status_->setText(tr("Give the figure to trend, e.g. lsfe.x"));
        return;
    }
    archive::SessionFilter filter;
    if (!model_->text().trimmed().isEmpty())
        filter.model = model_->text().trimmed().toStdString();
    if (!procedure_->text().trimmed().isEmpty())
        filter.procedure = procedure_->text().trimmed().toStdString();
    trend_status_->setText(tr("Reading the trend of %1…").arg(quantity_->text().trimmed()));
    source_.readTrend(quantity_->text(), filter);
}

void ArchiveTrendView::drawTrend()
{
    const archive::Trend &trend = source_.lastTrend();
    const QString quantity = QString::fromStdString(trend.quantity);
    if (trend.points.empty()) {
        chart_.reset();
        plot_->detachItems();
        plot_->replot();
        trend_status_->setText(tr("No archived session has the figure %1").arg(quantity));
        return;
    }
    chart_ = trendChartData(trend, axis_->currentIndex() == 1 ? TrendAxis::Date : TrendAxis::UnitSerial);
    buildTrendPlot(*plot_, *chart_);
    trend_status_->setText(tr("%1 in %n sessions: mean %2, sample σ %3 arcsec; control limits %4 to %5 arcsec; "
                              "%6 out of control",
                              nullptr, static_cast<int>(trend.points.size()))
                               .arg(quantity, number(chart_->mean_arcsec), number(chart_->sigma_arcsec),
                                    number(chart_->lower_control_arcsec), number(chart_->upper_control_arcsec))
                               .arg(chart_->out_of_control.size()));
}

void ArchiveTrendView::showHistory()
{
    const QString serial = serial_->text().trimmed();
    if (serial.isEmpty()) {
        history_status_->setText(tr("Give the unit's serial"));
        return;
    }
    history_status_->setText(tr("Reading the history of %1…").arg(serial));
    source_.readHistory(serial);
}

void ArchiveTrendView::fillHistory(const QString &serial)
{
    const auto &sessions = source_.lastHistory();
    history_->setRowCount(static_cast<int>(sessions.size()));
    std::set<std::string> firmware;
    for (int row = 0; row < static_cast<int>(sessions.size()); ++row) {
        const archive::ArchivedSessionSummary &s = sessions[static_cast<std::size_t>(row)];
        firmware.insert(s.firmware);
        const QString result = !s.passed ? tr("no limits") : *s.passed ? tr("PASS") : tr("FAIL");
        const QStringList cells{QString::fromStdString(s.created_utc), QString::fromStdString(s.model),
                                QString::fromStdString(s.firmware),    QString::fromStdString(s.procedure),
                                QString::fromStdString(s.operator_name), QString::fromStdString(s.bench_role),
                                result};
        for (int column = 0; column < cells.size(); ++column) {
            auto *item = new QTableWidgetItem(cells[column]);
            item->setData(Qt::UserRole, QString::fromStdString(s.session_uuid));
            history_->setItem(row, column, item);
        }
    }
    history_->resizeColumnsToContents();
    QStringList versions;
    for (const std::string &f : firmware)
        versions.push_back(f.empty() ? tr("(none)") : QString::fromStdString(f));
    history_status_->setText(tr("%n sessions of %1, firmware %2", nullptr, static_cast<int>(sessions.size()))
                                 .arg(serial, versions.join(QStringLiteral(", "))));
}

} // namespace starbench::ui
