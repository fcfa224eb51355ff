#include "ui/report/report_pages.h"

#include "ui/report/pdf_plot_object.h"
#include "ui/report/report_markup.h"

#include <QAbstractTextDocumentLayout>
#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QTextDocument>
#include <qwt_plot.h>

namespace starbench::ui {
namespace {

// The subset of CSS that QTextDocument renders.
const char *kPageStyle = R"(
h1 { font-size: 15pt; } h2 { font-size: 12pt; margin-top: 14px; }
p.meta { color: #555555; } p.tablecaption { font-weight: bold; margin-bottom: 2px; }
table.data { border-collapse: collapse; border-color: #999999; margin-bottom: 8px; }
th { background-color: #e8e8e8; text-align: left; }
.good { background-color: #d8f0d8; color: #145214; } .bad { background-color: #f8d0d0; color: #8a1010; font-weight: bold; }
.caution { background-color: #fcecc0; color: #6a4a00; }
p.banner { font-size: 11pt; font-weight: bold; }
p.caption { font-style: italic; color: #444444; }
)";

constexpr double kPlotAspect = 0.54;

std::vector<std::unique_ptr<QwtPlot>> buildPlots(const ReportModel &model)
{
    std::vector<std::unique_ptr<QwtPlot>> plots;
    for (const ReportSection &section : model.sections)
        for (const ReportBlock &block : section.blocks)
            if (const auto *plot = std::get_if<ReportPlot>(&block)) {
                plots.push_back(std::make_unique<QwtPlot>());
                plot->build(*plots.back());
            }
    return plots;
}

QFont reportFont(double point_size)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(point_size);
    return font;
}

// A font of `point_size` as the document's text has it, for a painter already scaled from
// layout units to its device: the painter resolves a point size at the device's own
// resolution (300 dpi for the PDF), and the scale would then enlarge it a second time.
QFont scaledPainterFont(const QPainter &painter, double point_size)
{
    const int device_dpi = painter.device() ? painter.device()->logicalDpiY() : 0;
    return reportFont(device_dpi > 0 ? point_size * ReportPages::kLayoutDpi / device_dpi : point_size);
}

} // namespace

ReportPages::ReportPages(const ReportInput &input, QSizeF page_size)
    : model_((requireWidgetApplication("report pages"), buildReportModel(input))),
      page_size_(page_size),
      body_height_(page_size.height() - kFooterHeight),
      document_(std::make_unique<QTextDocument>())
{
    if (!(page_size.width() > 100.0 && body_height_ > 100.0))
        throw ReportError("report pages: the page is too small");
    document_->setDefaultFont(reportFont(8.5));
    document_->setDefaultStyleSheet(QString::fromLatin1(kPageStyle));
    document_->setDocumentMargin(0.0);
    // Every image of the document is a plot: the handler draws it from its QwtPlot.
    auto *plot_object = new PdfPlotObject(buildPlots(model_), document_.get());
    document_->documentLayout()->registerHandler(QTextFormat::ImageObject, plot_object);
    document_->setPageSize(QSizeF(page_size.width(), body_height_));
    const double plot_width = page_size.width() - 4.0;
    const double plot_height = plot_width * kPlotAspect;
    document_->setHtml(reportBodyHtml(model_, [&](int index, const ReportPlot &) {
        return QStringLiteral("<img src=\"%1\" width=\"%2\" height=\"%3\">")
            .arg(PdfPlotObject::objectName(index))
            .arg(plot_width, 0, 'f', 1)
            .arg(plot_height, 0, 'f', 1);
    }));
}

ReportPages::~ReportPages() = default;

int ReportPages::pageCount() const { return document_->pageCount(); }

void ReportPages::paintPage(QPainter &painter, int index, double scale) const
{
    painter.save();
    painter.scale(scale, scale);
    painter.save();
    painter.translate(0.0, -index * body_height_);
    document_->drawContents(&painter, QRectF(0.0, index * body_height_, page_size_.width(), body_height_));
    painter.restore();

    // The footer: a rule, the title on the left (elided so that it never reaches the page
    // number) and "page i of n" on the right, in 7 pt as the document's text would be.
    const QRectF footer(0.0, body_height_ + kFooterGap, page_size_.width(), kFooterHeight - kFooterGap);
    painter.setFont(scaledPainterFont(painter, 7.0));
    painter.setPen(QColor(90, 90, 90));
    painter.drawLine(footer.topLeft(), footer.topRight());
    const QRectF text = footer.adjusted(0.0, 4.0, 0.0, 0.0);
    const QString page_text = QStringLiteral("page %1 of %2").arg(index + 1).arg(pageCount());
    const QFontMetricsF metrics(painter.font(), painter.device());
    const double title_width = text.width() - metrics.horizontalAdvance(page_text) - kFooterTitleGap;
    painter.drawText(text, Qt::AlignLeft | Qt::AlignTop, metrics.elidedText(model_.title, Qt::ElideRight, title_width));
    painter.drawText(text, Qt::AlignRight | Qt::AlignTop, page_text);
    painter.restore();
}

} // namespace starbench::ui
