#pragma once

#include <QByteArray>
#include <QImage>
#include <QRectF>
#include <QSize>
#include <QString>

class QPainter;
class QwtPlot;

namespace starbench::ui {

// Offscreen rendering of a filled QwtPlot (the plot need not be shown). Everything here
// needs a QApplication, since a QwtPlot is a widget; the offscreen platform will do.

// Draws the plot into `rect` of a painter (a PDF page, an image, an SVG generator), on
// a white background, without the widget frame.
void renderPlot(QwtPlot &plot, QPainter &painter, const QRectF &rect);

// The plot as an image of exactly `size_px`, at `dots_per_inch` (which sets how large
// fonts and lines come out). Throws std::invalid_argument for an empty size or a
// non-positive resolution.
QImage renderPlotToImage(QwtPlot &plot, QSize size_px, double dots_per_inch = 96.0);
// The same image as PNG bytes.
QByteArray renderPlotToPng(QwtPlot &plot, QSize size_px, double dots_per_inch = 96.0);
// The plot as an SVG document of `size_px` (width, height and viewBox in px).
QByteArray renderPlotToSvg(QwtPlot &plot, QSize size_px, const QString &title = {});

// The data of every series of the plot as CSV, one row per point, columns
// series,x,y,z,vx,vy: curves fill x,y; coloured scatters x,y,z; spectrograms of matrix
// data one row per cell centre with x,y,z; vector fields x,y,vx,vy. Other items (grid,
// markers) are left out.
QString plotDataToCsv(const QwtPlot &plot);

} // namespace starbench::ui
