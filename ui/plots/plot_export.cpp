#include "ui/plots/plot_export.h"

#include <QBuffer>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgGenerator>
#include <QTextStream>
#include <qwt_matrix_raster_data.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_histogram.h>
#include <qwt_plot_renderer.h>
#include <qwt_plot_spectrocurve.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_plot_vectorfield.h>
#include <qwt_text.h>
#include <stdexcept>
#include <string>

namespace starbench::ui {
namespace {

void requireSize(QSize size_px, const char *what)
{
    if (size_px.width() <= 0 || size_px.height() <= 0)
        throw std::invalid_argument(std::string(what) + ": the size must be positive, got "
                                    + std::to_string(size_px.width()) + " x " + std::to_string(size_px.height()));
}

QString csvField(const QString &text)
{
    if (!text.contains(QLatin1Char(',')) && !text.contains(QLatin1Char('"')) && !text.contains(QLatin1Char('\n')))
        return text;
    QString quoted = text;
    quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + quoted + QLatin1Char('"');
}

QString number(double value) { return QString::number(value, 'g', 12); }

void writeMatrixCells(QTextStream &out, const QString &series, const QwtMatrixRasterData &data)
{
    const QwtInterval xs = data.interval(Qt::XAxis), ys = data.interval(Qt::YAxis);
    const int columns = data.numColumns(), rows = data.numRows();
    if (columns <= 0 || rows <= 0)
        return;
    const QVector<double> values = data.valueMatrix();
    const double dx = xs.width() / columns, dy = ys.width() / rows;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c)
            out << series << ',' << number(xs.minValue() + (c + 0.5) * dx) << ','
                << number(ys.minValue() + (r + 0.5) * dy) << ',' << number(values[r * columns + c]) << ",,\n";
}

// QSvgGenerator states the document size in mm at its resolution, which every reader
// turns back into pixels at a resolution of its own: state it in px.
QByteArray withPixelSize(QByteArray svg, QSize size_px)
{
    const qsizetype start = svg.indexOf("<svg");
    const qsizetype end = start < 0 ? -1 : svg.indexOf('>', start);
    if (end < 0)
        return svg;
    QString root = QString::fromUtf8(svg.mid(start, end - start));
    root.replace(QRegularExpression(QStringLiteral("\\swidth=\"[^\"]*\"")), QStringLiteral(" width=\"%1\"").arg(size_px.width()));
    root.replace(QRegularExpression(QStringLiteral("\\sheight=\"[^\"]*\"")), QStringLiteral(" height=\"%1\"").arg(size_px.height()));
    return svg.replace(start, end - start, root.toUtf8());
}

} // namespace

void renderPlot(QwtPlot &plot, QPainter &painter, const QRectF &rect)
{
    painter.save();
    painter.fillRect(rect, Qt::white);
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    renderer.render(&plot, &painter, rect);
    painter.restore();
}

QImage renderPlotToImage(QwtPlot &plot, QSize size_px, double dots_per_inch)
{
    requireSize(size_px, "plot image");
    if (!(dots_per_inch > 0.0))
        throw std::invalid_argument("plot image: the resolution must be positive");
    QImage image(size_px, QImage::Format_RGB32);
    const int dots_per_metre = static_cast<int>(dots_per_inch / 0.0254 + 0.5);
    image.setDotsPerMeterX(dots_per_metre);
    image.setDotsPerMeterY(dots_per_metre);
    image.fill(Qt::white);
    QPainter painter(&image);
    renderPlot(plot, painter, QRectF(QPointF(0.0, 0.0), QSizeF(size_px)));
    painter.end();
    return image;
}

QByteArray renderPlotToPng(QwtPlot &plot, QSize size_px, double dots_per_inch)
{
    const QImage image = renderPlotToImage(plot, size_px, dots_per_inch);
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG"))
        throw std::runtime_error("plot image: PNG encoding failed");
    return bytes;
}

QByteArray renderPlotToSvg(QwtPlot &plot, QSize size_px, const QString &title)
{
    requireSize(size_px, "plot SVG");
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(size_px);
    generator.setViewBox(QRect(QPoint(0, 0), size_px));
    generator.setResolution(plot.logicalDpiX());  // lays the plot out as on screen
    generator.setTitle(title.isEmpty() ? plot.title().text() : title);
    QPainter painter(&generator);
    renderPlot(plot, painter, QRectF(QPointF(0.0, 0.0), QSizeF(size_px)));
    painter.end();
    return withPixelSize(bytes, size_px);
}

QString plotDataToCsv(const QwtPlot &plot)
{
    QString csv;
    QTextStream out(&csv);
    out << "series,x,y,z,vx,vy\n";
    for (const QwtPlotItem *item : plot.itemList()) {
        const QString series = csvField(item->title().text());
        switch (item->rtti()) {
        case QwtPlotItem::Rtti_PlotCurve: {
            const auto *curve = static_cast<const QwtPlotCurve *>(item);
            for (size_t i = 0; i < curve->dataSize(); ++i) {
                const QPointF p = curve->sample(static_cast<int>(i));
                out << series << ',' << number(p.x()) << ',' << number(p.y()) << ",,,\n";
            }
            break;
        }
        case QwtPlotItem::Rtti_PlotSpectroCurve: {
            const auto *curve = static_cast<const QwtPlotSpectroCurve *>(item);
            for (size_t i = 0; i < curve->dataSize(); ++i) {
                const QwtPoint3D p = curve->sample(static_cast<int>(i));
                out << series << ',' << number(p.x()) << ',' << number(p.y()) << ',' << number(p.z()) << ",,\n";
            }
            break;
        }
        case QwtPlotItem::Rtti_PlotVectorField: {
            const auto *field = static_cast<const QwtPlotVectorField *>(item);
            for (size_t i = 0; i < field->dataSize(); ++i) {
                const QwtVectorFieldSample s = field->sample(static_cast<int>(i));
                out << series << ',' << number(s.x) << ',' << number(s.y) << ",," << number(s.vx) << ','
                    << number(s.vy) << '\n';
            }
            break;
        }
        case QwtPlotItem::Rtti_PlotHistogram: {  // x: the bin's centre, y: its count
            const auto *histogram = static_cast<const QwtPlotHistogram *>(item);
            for (size_t i = 0; i < histogram->dataSize(); ++i) {
                const QwtIntervalSample b = histogram->sample(static_cast<int>(i));
                out << series << ',' << number(0.5 * (b.interval.minValue() + b.interval.maxValue())) << ','
                    << number(b.value) << ",,,\n";
            }
            break;
        }
        case QwtPlotItem::Rtti_PlotSpectrogram: {
            const auto *data = dynamic_cast<const QwtMatrixRasterData *>(static_cast<const QwtPlotSpectrogram *>(item)->data());
            if (data)
                writeMatrixCells(out, series, *data);
            break;
        }
        default:
            break;
        }
    }
    out.flush();
    return csv;
}

} // namespace starbench::ui
