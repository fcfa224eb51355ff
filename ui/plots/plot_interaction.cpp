#include "ui/plots/plot_interaction.h"

#include "hal/files/atomic_write.h"

#include "ui/plots/plot_export.h"

#include <QContextMenuEvent>
#include <QFileDialog>
#include <QMenu>
#include <QMessageBox>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_panner.h>
#include <qwt_scale_div.h>
#include <qwt_text.h>
#include <qwt_plot_zoomer.h>

namespace starbench::ui {
namespace {

void exportPlot(QwtPlot &plot, const QString &format)
{
    const QString filter = format == QLatin1String("csv") ? QObject::tr("CSV data (*.csv)")
                           : format == QLatin1String("svg") ? QObject::tr("SVG drawing (*.svg)")
                                                            : QObject::tr("PNG image (*.png)");
    QString path = QFileDialog::getSaveFileName(&plot, QObject::tr("Export plot"), {}, filter);
    if (path.isEmpty())
        return;
    if (!path.endsWith(QLatin1Char('.') + format, Qt::CaseInsensitive))
        path += QLatin1Char('.') + format;
    const QSize size(1600, 1000);
    const QByteArray bytes = format == QLatin1String("csv")   ? plotDataToCsv(plot).toUtf8()
                             : format == QLatin1String("svg") ? renderPlotToSvg(plot, size, plot.title().text())
                                                              : renderPlotToPng(plot, size);
    try {
        files::writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size())));
    } catch (const files::FileWriteError &e) {
        QMessageBox::warning(&plot, QObject::tr("Export plot"),
                             QObject::tr("Could not write %1: %2").arg(path, QString::fromStdString(e.reason())));
    }
}

// The export menu on a plain right click (a right click with Shift or Ctrl is the zoomer's).
class ExportMenu : public QObject {
public:
    ExportMenu(QwtPlot &plot, QwtPlotZoomer &zoomer) : QObject(&plot), plot_(plot), zoomer_(zoomer) {}

protected:
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() != QEvent::ContextMenu)
            return QObject::eventFilter(watched, event);
        auto *menu_event = static_cast<QContextMenuEvent *>(event);
        if (menu_event->modifiers() != Qt::NoModifier)
            return true;
        QMenu menu;
        QAction *reset = menu.addAction(QObject::tr("Reset zoom"), [this] { zoomer_.zoom(0); });
        reset->setEnabled(zoomer_.zoomRectIndex() > 0);
        menu.addSeparator();
        menu.addAction(QObject::tr("Export PNG…"), [this] { exportPlot(plot_, QStringLiteral("png")); });
        menu.addAction(QObject::tr("Export SVG…"), [this] { exportPlot(plot_, QStringLiteral("svg")); });
        menu.addAction(QObject::tr("Export CSV…"), [this] { exportPlot(plot_, QStringLiteral("csv")); });
        menu.exec(menu_event->globalPos());
        return true;
    }

private:
    QwtPlot &plot_;
    QwtPlotZoomer &zoomer_;
};

// The rectangle the axes show, as the zoomer keeps its stack.
QRectF shownRect(const QwtPlot &plot)
{
    const QwtScaleDiv &x = plot.axisScaleDiv(QwtAxis::XBottom);
    const QwtScaleDiv &y = plot.axisScaleDiv(QwtAxis::YLeft);
    const double width = x.upperBound() - x.lowerBound();
    const double height = y.upperBound() - y.lowerBound();
    return QRectF(x.lowerBound(), y.lowerBound(), width, height).normalized();
}

} // namespace

QwtPlotZoomer *addPlotInteraction(QwtPlot &plot)
{
    auto *canvas = qobject_cast<QwtPlotCanvas *>(plot.canvas());
    QWidget *target = canvas ? static_cast<QWidget *>(canvas) : plot.canvas();
    auto *zoomer = new QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YLeft, target);
    zoomer->setObjectName(QStringLiteral("plotZoomer"));
    zoomer->setTrackerMode(QwtPicker::AlwaysOn);  // the coordinates under the mouse
    zoomer->setMousePattern(QwtEventPattern::MouseSelect2, Qt::RightButton, Qt::ControlModifier);
    zoomer->setMousePattern(QwtEventPattern::MouseSelect3, Qt::RightButton, Qt::ShiftModifier);
    auto *panner = new QwtPlotPanner(target);
    panner->setObjectName(QStringLiteral("plotPanner"));
    panner->setMouseButton(Qt::MiddleButton);
    target->setContextMenuPolicy(Qt::DefaultContextMenu);
    target->installEventFilter(new ExportMenu(plot, *zoomer));
    return zoomer;
}

LivePlotView::LivePlotView(QwtPlot &plot) : QObject(&plot), plot_(plot), zoomer_(addPlotInteraction(plot))
{
    connect(zoomer_, &QwtPlotZoomer::zoomed, this, [this] {
        if (zoomer_->zoomRectIndex() == 0)
            reset();  // the zoomer put back a base it took before the latest points
    });
    if (auto *panner = plot.canvas()->findChild<QwtPlotPanner *>(QStringLiteral("plotPanner")))
        connect(panner, &QwtPlotPanner::panned, this, &LivePlotView::holdPannedView);
}

bool LivePlotView::isHeld() const
{
    return zoomer_->zoomRectIndex() > 0;
}

void LivePlotView::update()
{
    if (!isHeld()) {
        zoomer_->setZoomBase(true);  // replots (autoscaled or as built), then takes those axes as the base
        return;
    }
    // A builder may have reset the axes to the data: the operator's view goes back on.
    const QRectF held = zoomer_->zoomRect();
    plot_.setAxisScale(zoomer_->xAxis(), held.left(), held.right());
    plot_.setAxisScale(zoomer_->yAxis(), held.top(), held.bottom());
    plot_.replot();
}

void LivePlotView::reset()
{
    plot_.setAxisAutoScale(QwtAxis::XBottom, true);
    plot_.setAxisAutoScale(QwtAxis::YLeft, true);
    zoomer_->setZoomBase(true);
}

void LivePlotView::holdPannedView()
{
    // The panner has set the axes; keeping that view on the zoom stack holds it.
    zoomer_->zoom(shownRect(plot_));
}

} // namespace starbench::ui
