#include "ui/report/pdf_report.h"

#include "ui/report/report_markup.h"
#include "ui/report/report_pages.h"

#include <QBuffer>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>

namespace starbench::ui {

void writePdfReport(const QString &path, const ReportInput &input, const ReportOptions &options)
{
    requireWidgetApplication("PDF report");
    // The PDF is made in memory and then written whole (writeReportFile), so a full disk
    // leaves no partial report.
    QByteArray pdf;
    QBuffer buffer(&pdf);
    buffer.open(QIODevice::WriteOnly);
    QPdfWriter writer(&buffer);
    writer.setResolution(options.pdf_resolution_dpi > 0 ? options.pdf_resolution_dpi : 300);
    writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(15, 15, 15, 12),
                                     QPageLayout::Millimeter));
    writer.setCreator(QStringLiteral("StarBench"));

    const double scale = writer.resolution() / ReportPages::kLayoutDpi;
    const ReportPages pages(input, QSizeF(writer.width() / scale, writer.height() / scale));
    writer.setTitle(pages.title());

    QPainter painter;
    if (!painter.begin(&writer))
        throw ReportError("report " + path.toStdString() + ": cannot start the PDF");
    for (int page = 0; page < pages.pageCount(); ++page) {
        if (page > 0)
            writer.newPage();
        pages.paintPage(painter, page, scale);
    }
    if (!painter.end())
        throw ReportError("report " + path.toStdString() + ": cannot finish the PDF");
    writeReportFile(path, pdf);
}

} // namespace starbench::ui
