#include "ui/reviewer/comparison_view.h"

#include "ui/layout/screen_fit.h"
#include "ui/reviewer/integrity_banner.h"
#include "ui/plots/plot_interaction.h"
#include "ui/reviewer/reviewer_controller.h"
#include "ui/reviewer/session_overlay.h"

#include <QFileInfo>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <qwt_plot.h>

namespace starbench::ui {
namespace {

QString describe(const ReviewedSession &s)
{
    const SessionIdentity &id = s.header.identity;
    QString text = QObject::tr("%1\nunit %2 %3, %4, %5")
                       .arg(QFileInfo(s.path).fileName(), QString::fromStdString(id.uut_model),
                            QString::fromStdString(id.uut_serial), QString::fromStdString(s.header.procedure),
                            QString::fromStdString(id.created_utc));
    if (!s.result)
        text += QObject::tr("\nnot analysed: %1").arg(s.analysis_error);
    return text;
}

QString shortTitle(const ReviewedSession &s, const char *side)
{
    const QString serial = QString::fromStdString(s.header.identity.uut_serial);
    return serial.isEmpty() ? QString::fromLatin1(side) : QStringLiteral("%1: %2").arg(QLatin1String(side), serial);
}

} // namespace

ComparisonView::ComparisonView(ReviewerController &controller, QWidget *parent) : QWidget(parent), controller_(controller)
{
    auto *layout = new QVBoxLayout(this);
    auto *sides = new QGridLayout;
    for (int i = 0; i < 2; ++i) {
        side_[i] = new QLabel(this);
        side_[i]->setWordWrap(true);
        side_[i]->setTextInteractionFlags(Qt::TextSelectableByMouse);
        banner_[i] = new IntegrityBanner(this, true);
        sides->addWidget(side_[i], 0, i);
        sides->addWidget(banner_[i], 1, i);
    }
    layout->addLayout(sides);
    status_ = new QLabel(tr("Select two sessions in the library and choose Compare."), this);
    status_->setWordWrap(true);
    layout->addWidget(status_);
    // The figures and the overlaid plots on pages of their own: both fit a laptop's screen.
    pages_ = new QTabWidget(this);
    pages_->setObjectName(QStringLiteral("comparisonPages"));
    table_ = new QTableView(pages_);
    table_->setObjectName(QStringLiteral("comparisonTable"));
    table_->setModel(&comparison_);
    fitColumnsToContents(*table_);
    pages_->addTab(table_, tr("Figures"));
    auto *scroll = new QScrollArea(pages_);
    scroll->setObjectName(QStringLiteral("comparisonPlots"));
    scroll->setWidgetResizable(true);
    overlay_content_ = new QWidget(scroll);
    overlay_layout_ = new QVBoxLayout(overlay_content_);
    scroll->setWidget(overlay_content_);
    pages_->addTab(scroll, tr("Plots overlaid"));
    layout->addWidget(pages_, 1);
    connect(&controller_, &ReviewerController::comparisonReady, this, &ComparisonView::showComparison);
    connect(&controller_, &ReviewerController::comparisonFailed, this,
            [this](const QString &message) { status_->setText(tr("Cannot compare: %1").arg(message)); });
}

QString ComparisonView::sideText(int side) const
{
    return side_[side == 0 ? 0 : 1]->text();
}

QString ComparisonView::statusText() const
{
    return status_->text();
}

void ComparisonView::showComparison()
{
    const auto a = controller_.comparedA();
    const auto b = controller_.comparedB();
    if (!a || !b)
        return;
    side_[0]->setText(tr("A: %1").arg(describe(*a)));
    side_[1]->setText(tr("B: %1").arg(describe(*b)));
    banner_[0]->setIntegrity(a->integrity);
    banner_[1]->setIntegrity(b->integrity);
    comparison_.setComparison(controller_.comparison(), shortTitle(*a, "A"), shortTitle(*b, "B"));
    showOverlays();
    if (a->header.procedure != b->header.procedure)
        status_->setText(tr("Different procedures (%1, %2): only the figures both report are compared.")
                             .arg(QString::fromStdString(a->header.procedure), QString::fromStdString(b->header.procedure)));
    else
        status_->setText(tr("B − A and B / A for every figure of both."));
    if (!a->trustworthy() || !b->trustworthy())
        status_->setText(status_->text() + QLatin1Char(' ') + tr("At least one session is NOT VERIFIED."));
}

void ComparisonView::showOverlays()
{
    while (QLayoutItem *item = overlay_layout_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    overlay_plots_.clear();
    overlay_titles_.clear();
    const auto a = controller_.comparedA();
    const auto b = controller_.comparedB();
    for (const OverlayPlot &overlay : ::starbench::ui::overlayPlots(*a, *b)) {
        auto *plot = new QwtPlot(overlay_content_);
        plot->setMinimumHeight(300);
        try {
            buildOverlayPlot(*plot, overlay, shortTitle(*a, "A"), shortTitle(*b, "B"));
        } catch (const std::exception &e) {
            delete plot;
            overlay_layout_->addWidget(new QLabel(tr("%1: cannot be drawn (%2)").arg(overlay.title, QString::fromUtf8(e.what())),
                                                  overlay_content_));
            continue;
        }
        addPlotInteraction(*plot);
        overlay_layout_->addWidget(plot);
        overlay_plots_.push_back(plot);
        overlay_titles_.push_back(overlay.title);
    }
    if (overlay_plots_.empty())
        overlay_layout_->addWidget(new QLabel(tr("The two sessions have no plot in common."), overlay_content_));
    overlay_layout_->addStretch(1);
}

} // namespace starbench::ui
