#pragma once

#include <QObject>
#include <QTextObjectInterface>
#include <memory>
#include <vector>

class QwtPlot;

namespace starbench::ui {

// Draws the report's plots inside a QTextDocument: it handles the document's image
// objects, whose name "plot:N" picks the N-th plot, and renders that QwtPlot as vector
// graphics into the object's rectangle (so a PDF keeps the plots sharp at any zoom).
// The plot is laid out at the size of the rectangle in 96-dpi units and drawn scaled by
// the painter device's resolution.
class PdfPlotObject : public QObject, public QTextObjectInterface {
    Q_OBJECT
    Q_INTERFACES(QTextObjectInterface)
public:
    explicit PdfPlotObject(std::vector<std::unique_ptr<QwtPlot>> plots, QObject *parent = nullptr);
    ~PdfPlotObject() override;

    static QString objectName(int plot_index);  // "plot:N"

    QSizeF intrinsicSize(QTextDocument *document, int position, const QTextFormat &format) override;
    void drawObject(QPainter *painter, const QRectF &rect, QTextDocument *document, int position,
                    const QTextFormat &format) override;

private:
    QwtPlot *plotFor(const QTextFormat &format) const;

    std::vector<std::unique_ptr<QwtPlot>> plots_;
};

} // namespace starbench::ui
