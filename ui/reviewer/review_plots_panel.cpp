#include "ui/reviewer/review_plots_panel.h"

#include "ui/plots/plot_interaction.h"

#include <QLabel>
#include <QVBoxLayout>
#include <qwt_plot.h>
#include <qwt_text.h>

namespace starbench::ui {

ReviewPlotsPanel::ReviewPlotsPanel(QWidget *parent) : QScrollArea(parent)
{
    setWidgetResizable(true);
    content_ = new QWidget(this);
    layout_ = new QVBoxLayout(content_);
    setWidget(content_);
}

void ReviewPlotsPanel::setSession(const std::shared_ptr<const ReviewedSession> &session)
{
    while (QLayoutItem *item = layout_->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    titles_.clear();
    failed_.clear();
    plots_.clear();
    for (const ReviewPlot &p : reviewPlots(session)) {
        auto *plot = new QwtPlot(content_);
        plot->setMinimumHeight(320);
        try {
            p.build(*plot);
            plot->replot();
            addPlotInteraction(*plot);
            // A heading of our own: the builder's title (e.g. the arrow scale) stays as it is.
            auto *heading = new QLabel(QStringLiteral("<b>%1</b>").arg(p.title.toHtmlEscaped()), content_);
            layout_->addWidget(heading);
            layout_->addWidget(plot);
            titles_.push_back(p.title);
            plots_.push_back(plot);
        } catch (const std::exception &e) {
            delete plot;
            const QString why = QString::fromUtf8(e.what());
            failed_.push_back(p.title + QStringLiteral(": ") + why);
            layout_->addWidget(new QLabel(tr("%1: cannot be drawn from this session (%2)").arg(p.title, why), content_));
        }
    }
    if (titles_.isEmpty() && failed_.isEmpty())
        layout_->addWidget(new QLabel(tr("This session has no data to plot."), content_));
    layout_->addStretch(1);
}

} // namespace starbench::ui
