#include "ui/report/report_markup.h"

#include "hal/files/atomic_write.h"

#include <QApplication>
#include <QTextStream>

namespace starbench::ui {
namespace {

QString esc(const QString &s) { return s.toHtmlEscaped(); }

const char *toneClass(ReportTone tone)
{
    switch (tone) {
    case ReportTone::Good:
        return "good";
    case ReportTone::Bad:
        return "bad";
    case ReportTone::Caution:
        return "caution";
    case ReportTone::Normal:
        break;
    }
    return "";
}

QString classAttribute(ReportTone tone, bool banner)
{
    QString classes = QString::fromLatin1(toneClass(tone));
    if (banner)
        classes = (classes + QStringLiteral(" banner")).trimmed();
    return classes.isEmpty() ? QString() : QStringLiteral(" class=\"%1\"").arg(classes);
}

void writeTable(QTextStream &out, const ReportTable &table)
{
    if (!table.caption.isEmpty())
        out << "<p class=\"tablecaption\">" << esc(table.caption) << "</p>\n";
    out << "<table class=\"data\" border=\"1\" cellspacing=\"0\" cellpadding=\"3\">\n<tr>";
    for (const QString &h : table.header)
        out << "<th>" << esc(h) << "</th>";
    out << "</tr>\n";
    for (const auto &row : table.rows) {
        out << "<tr>";
        for (const ReportCell &cell : row)
            out << "<td" << classAttribute(cell.tone, false) << '>' << esc(cell.text) << "</td>";
        out << "</tr>\n";
    }
    out << "</table>\n";
}

} // namespace

QString reportBodyHtml(const ReportModel &model, const PlotMarkup &plot_markup)
{
    QString html;
    QTextStream out(&html);
    out << "<h1>" << esc(model.title) << "</h1>\n";
    out << "<p class=\"meta\">Generated " << esc(model.generated_utc) << " (UTC)</p>\n";
    int plot_index = 0;
    for (const ReportSection &section : model.sections) {
        out << "<h2>" << esc(section.title) << "</h2>\n";
        for (const ReportBlock &block : section.blocks) {
            if (const auto *p = std::get_if<ReportParagraph>(&block))
                out << "<p" << classAttribute(p->tone, p->banner) << '>' << esc(p->text) << "</p>\n";
            else if (const auto *t = std::get_if<ReportTable>(&block))
                writeTable(out, *t);
            else if (const auto *plot = std::get_if<ReportPlot>(&block)) {
                out << "<div class=\"figure\">" << plot_markup(plot_index, *plot) << "\n<p class=\"caption\">Figure "
                    << plot_index + 1 << ". " << esc(plot->title) << ": " << esc(plot->caption) << "</p></div>\n";
                ++plot_index;
            }
        }
    }
    out.flush();
    return html;
}

void writeReportFile(const QString &path, const QByteArray &bytes)
{
    try {
        files::writeFileAtomically(path.toStdString(), std::string_view(bytes.constData(), std::size_t(bytes.size())));
    } catch (const files::FileWriteError &e) {
        throw ReportError(e.what());
    }
}

void requireWidgetApplication(const char *writer)
{
    if (!qobject_cast<QApplication *>(QCoreApplication::instance()))
        throw ReportError(std::string(writer) + ": needs a QApplication (the plots are Qwt widgets); "
                          "the offscreen platform will do");
}

} // namespace starbench::ui
