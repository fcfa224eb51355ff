#pragma once

#include "ui/report/report_input.h"
#include "ui/report/report_model.h"

#include <QSizeF>
#include <QString>
#include <memory>

class QPainter;
class QTextDocument;

namespace starbench::ui {

// The report laid out on pages: the PDF writer draws it onto a QPdfWriter, and the same
// pages can be drawn onto any painter (a print preview, an image). Layout is in 96-dpi
// units; the plots are kept as QwtPlots and drawn as vector graphics on every page.
// Needs a QApplication; throws ReportError without one.
class ReportPages {
public:
    // `page_size` is the printable area of one page (inside the margins) in 96-dpi units;
    // its bottom kFooterHeight units carry the footer (title and page number).
    ReportPages(const ReportInput &input, QSizeF page_size);
    ~ReportPages();
    ReportPages(const ReportPages &) = delete;
    ReportPages &operator=(const ReportPages &) = delete;

    static constexpr double kLayoutDpi = 96.0;
    static constexpr double kFooterHeight = 28.0;
    static constexpr double kFooterGap = 6.0;        // from the body's end to the footer's rule
    static constexpr double kFooterTitleGap = 24.0;  // at least this between the title and the page number

    int pageCount() const;
    const QString &title() const { return model_.title; }

    // Draws page `index` (from 0) with the printable area's top left at the painter's
    // origin, `scale` device pixels per layout unit. The device's resolution should be
    // scale x 96 dpi, so the plots come out at the size of the text.
    void paintPage(QPainter &painter, int index, double scale) const;

private:
    ReportModel model_;
    QSizeF page_size_;
    double body_height_;
    std::unique_ptr<QTextDocument> document_;
};

} // namespace starbench::ui
