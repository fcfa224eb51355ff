#include "ui/report/pdf_plot_object.h"

#include "ui/plots/plot_export.h"

#include <QPainter>
#include <QTextImageFormat>
#include <qwt_plot.h>

namespace starbench::ui {

PdfPlotObject::PdfPlotObject(std::vector<std::unique_ptr<QwtPlot>> plots, QObject *parent)
    : QObject(parent), plots_(std::move(plots))
{
}

PdfPlotObject::~PdfPlotObject() = default;

QString PdfPlotObject::objectName(int plot_index) { return QStringLiteral("plot:%1").arg(plot_index); }

QwtPlot *PdfPlotObject::plotFor(const QTextFormat &format) const
{
    const QString name = format.toImageFormat().name();
    if (!name.startsWith(QLatin1String("plot:")))
        return nullptr;
    bool ok = false;
    const int index = name.mid(5).toInt(&ok);
    if (!ok || index < 0 || index >= static_cast<int>(plots_.size()))
        return nullptr;
    return plots_[static_cast<std::size_t>(index)].get();
}

QSizeF PdfPlotObject::intrinsicSize(QTextDocument *, int, const QTextFormat &format)
{
    const QTextImageFormat image = format.toImageFormat();
    return QSizeF(image.width(), image.height());
}

void PdfPlotObject::drawObject(QPainter *painter, const QRectF &rect, QTextDocument *, int, const QTextFormat &format)
{
    QwtPlot *plot = plotFor(format);
    if (!plot)
        return;
    // A page is the document drawn clipped to its band, but Qwt replaces the clip with
    // its canvas while it renders: so a plot is drawn only on the page that holds its
    // centre (the pagination never splits one), never spilling onto the page before.
    if (painter->hasClipping() && !painter->clipBoundingRect().contains(rect.center()))
        return;
    // The document is drawn scaled onto the page, and the plot renderer scales from the
    // plot's resolution to the device's on its own: hand it device coordinates.
    painter->save();
    const QRectF device_rect = painter->worldTransform().mapRect(rect);
    painter->resetTransform();
    renderPlot(*plot, *painter, device_rect);
    painter->restore();
}

} // namespace starbench::ui
