#include "ui/report/html_report.h"

#include "ui/plots/plot_export.h"
#include "ui/report/report_markup.h"
#include "ui/report/report_model.h"

#include <QRegularExpression>
#include <qwt_plot.h>

namespace starbench::ui {
namespace {

const char *kStyle = R"(
body { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 10pt; color: #202020; max-width: 60em; margin: 2em auto; }
h1 { font-size: 16pt; } h2 { font-size: 13pt; border-bottom: 1px solid #999; margin-top: 1.6em; }
p.meta { color: #555; } p.tablecaption { font-weight: bold; margin-bottom: 0.2em; }
table.data { border-collapse: collapse; margin-bottom: 0.8em; }
table.data th { background: #e8e8e8; text-align: left; }
table.data th, table.data td { border: 1px solid #999; padding: 2px 6px; }
.good { background: #d8f0d8; color: #145214; } .bad { background: #f8d0d0; color: #8a1010; font-weight: bold; }
.caution { background: #fcecc0; color: #6a4a00; }
p.banner { font-size: 12pt; font-weight: bold; padding: 0.5em; border: 2px solid #888; }
div.figure { margin: 1em 0; } p.caption { font-style: italic; color: #444; }
div.figure svg, div.figure img { max-width: 100%; height: auto; }
)";

// Ids of one inline SVG must not collide with another's (QSvgGenerator numbers its clip
// paths from 1 in every document): prefix them per plot.
QString inlineSvg(const QByteArray &svg_bytes, int plot_index)
{
    QString svg = QString::fromUtf8(svg_bytes);
    const qsizetype start = svg.indexOf(QLatin1String("<svg"));
    if (start > 0)
        svg.remove(0, start);
    const QString prefix = QStringLiteral("p%1_").arg(plot_index);
    svg.replace(QRegularExpression(QStringLiteral("id=\"([^\"]+)\"")), QStringLiteral("id=\"") + prefix + QStringLiteral("\\1\""));
    svg.replace(QRegularExpression(QStringLiteral("url\\(#([^)]+)\\)")), QStringLiteral("url(#") + prefix + QStringLiteral("\\1)"));
    svg.replace(QRegularExpression(QStringLiteral("href=\"#([^\"]+)\"")), QStringLiteral("href=\"#") + prefix + QStringLiteral("\\1\""));
    return svg;
}

} // namespace

QString renderHtmlReport(const ReportInput &input, const ReportOptions &options)
{
    requireWidgetApplication("HTML report");
    const ReportModel model = buildReportModel(input);
    QwtPlot plot;  // one widget, rebuilt for every figure
    const QSize size = options.html_plot_size_px;
    const PlotMarkup markup = [&](int index, const ReportPlot &report_plot) {
        report_plot.build(plot);
        if (options.html_plots != HtmlPlotFormat::PngDataUri) {
            const QByteArray svg = renderPlotToSvg(plot, size, report_plot.title);
            if (options.html_plots == HtmlPlotFormat::InlineSvg || svg.size() <= options.max_inline_svg_bytes)
                return inlineSvg(svg, index);
        }
        const QByteArray png = renderPlotToPng(plot, size);
        return QStringLiteral("<img alt=\"%1\" width=\"%2\" height=\"%3\" src=\"data:image/png;base64,%4\"/>")
            .arg(report_plot.title.toHtmlEscaped())
            .arg(size.width())
            .arg(size.height())
            .arg(QString::fromLatin1(png.toBase64()));
    };
    const QString body = reportBodyHtml(model, markup);
    return QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>%1</title>\n"
                          "<style>%2</style>\n</head>\n<body>\n%3</body>\n</html>\n")
        .arg(model.title.toHtmlEscaped(), QString::fromLatin1(kStyle), body);
}

void writeHtmlReport(const QString &path, const ReportInput &input, const ReportOptions &options)
{
    writeReportFile(path, renderHtmlReport(input, options).toUtf8());
}

} // namespace starbench::ui
