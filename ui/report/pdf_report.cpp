#include "ui/report/pdf_report.h"

#include "ui/report/report_markup.h"
#include "ui/report/report_pages.h"

#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>

namespace starbench::ui {

void writePdfReport(const QString &path, const ReportInput &input, const ReportOptions &options)
{
    requireWidgetApplication("PDF report");
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw ReportError("report " + path.toStdString() + ": cannot open for writing: " + file.errorString().toStdString());
    QPdfWriter writer(&file);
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
    painter.end();
    if (!file.commit())
        throw ReportError("report " + path.toStdString() + ": cannot write: " + file.errorString().toStdString());
}

} // namespace starbench::ui
