#include "ui/reviewer/library_trend_view.h"

#include "ui/reviewer/reviewer_controller.h"

#include <QComboBox>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <qwt_plot.h>

namespace starbench::ui {
namespace {

// What the worker hands back: the trend, or why there is none.
struct TrendRead {
    std::optional<LibraryTrend> trend;
    QString error;
};

} // namespace

LibraryTrendView::LibraryTrendView(ReviewerController &controller, QWidget *parent)
    : QWidget(parent), controller_(controller)
{
    auto *layout = new QVBoxLayout(this);
    auto *query = new QHBoxLayout;
    quantity_ = new QLineEdit(QStringLiteral("te_single.x"), this);
    quantity_->setObjectName(QStringLiteral("libraryTrendQuantity"));
    quantity_->setPlaceholderText(tr("Figure, e.g. te_single.x"));
    model_ = new QLineEdit(this);
    model_->setObjectName(QStringLiteral("libraryTrendModel"));
    model_->setPlaceholderText(tr("Unit model (empty: every model)"));
    axis_ = new QComboBox(this);
    axis_->addItem(tr("Against unit serial"));
    axis_->addItem(tr("Against date"));
    auto *show = new QPushButton(tr("Show trend"), this);
    show->setObjectName(QStringLiteral("libraryTrendShow"));
    query->addWidget(quantity_);
    query->addWidget(model_);
    query->addWidget(axis_);
    query->addWidget(show);
    layout->addLayout(query);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("libraryTrendStatus"));
    status_->setWordWrap(true);
    layout->addWidget(status_);
    plot_ = new QwtPlot(this);
    plot_->setObjectName(QStringLiteral("libraryTrendPlot"));
    plot_->setMinimumHeight(300);
    layout->addWidget(plot_, 1);
    connect(show, &QPushButton::clicked, this, &LibraryTrendView::showTrend);
    connect(quantity_, &QLineEdit::returnPressed, this, &LibraryTrendView::showTrend);
    connect(axis_, &QComboBox::currentIndexChanged, this, [this] {
        if (trend_)
            draw();
    });
    if (const auto session = controller_.current())
        model_->setText(QString::fromStdString(session->header.identity.uut_model));
}

void LibraryTrendView::setQuery(const QString &quantity, const QString &uut_model)
{
    quantity_->setText(quantity);
    model_->setText(uut_model);
}

QString LibraryTrendView::statusText() const
{
    return status_->text();
}

void LibraryTrendView::showTrend()
{
    trend_.reset();
    chart_.reset();
    QStringList paths;
    const SessionLibraryModel &library = controller_.library();
    for (int row = 0; row < library.rowCount(); ++row)
        paths << library.summaryAt(row).path;
    const std::string quantity = quantity_->text().trimmed().toStdString();
    const QString model = model_->text().trimmed();
    const int generation = ++generation_;
    reading_ = true;
    status_->setText(tr("Reading %n session(s)…", nullptr, static_cast<int>(paths.size())));
    auto *watcher = new QFutureWatcher<TrendRead>(this);
    connect(watcher, &QFutureWatcher<TrendRead>::finished, this, [this, watcher, generation] {
        const TrendRead read = watcher->result();
        watcher->deleteLater();
        if (generation != generation_)
            return;  // superseded by a newer showTrend()
        reading_ = false;
        if (read.trend) {
            trend_ = read.trend;
            draw();
        } else {
            status_->setText(tr("No trend: %1").arg(read.error));
        }
        emit trendShown();
    });
    watcher->setFuture(QtConcurrent::run([paths, quantity, model] {
        TrendRead read;
        try {
            read.trend = libraryTrend(paths, quantity, model);
        } catch (const std::exception &e) {
            read.error = QString::fromUtf8(e.what());
        }
        return read;
    }));
}

void LibraryTrendView::draw()
{
    const QString quantity = QString::fromStdString(trend_->trend.quantity);
    QString skipped;
    if (!trend_->skipped.isEmpty())
        skipped = QLatin1Char(' ') + tr("Left out: %1.").arg(trend_->skipped.join(QStringLiteral("; ")));
    if (trend_->trend.points.empty()) {
        chart_.reset();
        status_->setText(tr("None of the %n session(s) read has the figure %1.", nullptr, trend_->sessions_read).arg(quantity) +
                         skipped);
        return;
    }
    try {
        chart_ = trendChartData(trend_->trend, axis_->currentIndex() == 1 ? TrendAxis::Date : TrendAxis::UnitSerial);
        chart_->sessions_name = QStringLiteral("the folder's sessions");
        buildTrendPlot(*plot_, *chart_);
    } catch (const std::exception &e) {
        chart_.reset();
        status_->setText(tr("No trend: %1").arg(QString::fromUtf8(e.what())));
        return;
    }
    status_->setText(tr("%1 across %n session(s): mean %2″, control limits %3″ to %4″.", nullptr,
                        static_cast<int>(trend_->trend.points.size()))
                         .arg(quantity, QString::number(trend_->trend.mean_arcsec, 'g', 4),
                              QString::number(trend_->trend.lower_control_arcsec, 'g', 4),
                              QString::number(trend_->trend.upper_control_arcsec, 'g', 4)) +
                     skipped);
}

} // namespace starbench::ui
