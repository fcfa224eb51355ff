#include "app/cli/report_command.h"

#include "app/cli/run_command.h"
#include "app/cli/session_header.h"
#include "app/cli/spec_limits.h"
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/units/utc_time.h"
#include "ui/report/html_report.h"
#include "ui/report/pdf_report.h"

#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFileInfo>

namespace starbench::app {

int runReportCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Writes a session's report (identification, lab conditions, results with intervals and\n"
        "pass/fail, plots) as PDF or HTML, chosen by the extension of --out."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A session file (.starbench)."));
    const QCommandLineOption out_path(QStringLiteral("out"), QStringLiteral("report.pdf or report.html"),
                                      QStringLiteral("FILE"));
    const QCommandLineOption set(QStringLiteral("set"), QStringLiteral("An analysis option, name=value (repeatable)."),
                                 QStringLiteral("name=value"));
    const QCommandLineOption limit(QStringLiteral("limit"), QStringLiteral("Specification limit quantity=arcsec (repeatable)."),
                                   QStringLiteral("quantity=arcsec"));
    const QCommandLineOption note(QStringLiteral("note"), QStringLiteral("A remark printed in the report (repeatable)."),
                                  QStringLiteral("TEXT"));
    parser.addOptions({out_path, set, limit, note});
    if (!parser.parse(arguments)) {
        err << "starbench report: " << parser.errorText() << "\n";
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << parser.helpText();
        return kExitOk;
    }
    if (parser.positionalArguments().size() != 1 || !parser.isSet(out_path)) {
        err << "starbench report: give one session file and --out report.pdf|report.html\n";
        return kExitUsage;
    }
    const QString target = parser.value(out_path);
    const QString suffix = QFileInfo(target).suffix().toLower();
    if (suffix != QLatin1String("pdf") && suffix != QLatin1String("html") && suffix != QLatin1String("htm")) {
        err << "starbench report: --out " << target << ": the extension must be .pdf or .html\n";
        return kExitUsage;
    }
    QElapsedTimer timer;
    timer.start();
    ui::ReportInput input;
    try {
        AnalysisOptions options;
        for (const QString &assignment : parser.values(set))
            applyAnalysisOption(options, assignment.toStdString());
        const SpecificationLimits limits = parseSpecificationLimits(parser.values(limit));
        const std::unique_ptr<Session> session =
            makeSqliteSessionStorage()->open(parser.positionalArguments().front().toStdString(), SessionOpenMode::ReadOnly);
        input.header = session->header();
        input.integrity = session->integrity();
        input.result = analyseSession(*session, options, limits);
        input.environment = session->environment();
        input.events = session->events();
        try {
            input.lab_limits = runOptionsFromJson(input.header.run_options_json).lab;
        } catch (const std::exception &) {
            // A session without readable run options still has a report, without limit lines.
        }
        for (const QString &n : parser.values(note))
            input.notes.push_back(n.toStdString());
        input.generated_utc = utcNow();
    } catch (const std::exception &e) {
        err << "starbench report: " << e.what() << "\n";
        return kExitUsage;
    }
    try {
        if (suffix == QLatin1String("pdf"))
            ui::writePdfReport(target, input);
        else
            ui::writeHtmlReport(target, input);
    } catch (const std::exception &e) {
        err << "starbench report: " << e.what() << "\n";
        return kExitFailed;
    }
    out << "report written to " << target << " (" << QString::number(static_cast<double>(QFileInfo(target).size()) / 1e6, 'f', 2)
        << " MB, " << QString::number(static_cast<double>(timer.elapsed()) / 1000.0, 'f', 2) << " s)\n";
    if (input.integrity.closed && !input.integrity.verified)
        err << "starbench report: warning: the session failed its integrity check; the report says so\n";
    return kExitOk;
}

} // namespace starbench::app
