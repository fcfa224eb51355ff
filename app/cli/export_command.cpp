#include "app/cli/export_command.h"

#include "app/cli/run_command.h"
#include "app/cli/session_commands.h"
#include "app/cli/session_export.h"

#include <QCommandLineParser>
#include <memory>

namespace starbench::app {
namespace {

// Why the session's data cannot be vouched for; empty when it is closed and intact.
std::string unverifiedReason(const SessionIntegrity &integrity)
{
    if (!integrity.closed)
        return "the session is still open (the run did not finish), so no digest covers its data";
    if (!integrity.verified)
        return "the session failed its integrity check: " + integrity.problem;
    return {};
}

} // namespace

int runSessionExportCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Exports a session's samples and results as CSV and JSON. Each file is written whole or not at all.\n"
        "A session that is not verified (closed, its SHA-256 matching its raw data) is exported only with\n"
        "--force, and then every output says \"unverified\" (a first '#' line, a \"verification\" field).\n"
        "Exit codes: 0 written, 1 a file could not be written or the session is not verified, 2 bad input."));
    const QCommandLineOption samples(QStringLiteral("samples"), QStringLiteral("Every capture as CSV."), QStringLiteral("FILE.csv"));
    const QCommandLineOption steps(QStringLiteral("steps"),
                                   QStringLiteral("Every planned step with its commanded angles, route, part, status and "
                                                  "readback, as CSV."),
                                   QStringLiteral("FILE.csv"));
    const QCommandLineOption attitudes(QStringLiteral("attitudes"), QStringLiteral("The attitude series as CSV."),
                                       QStringLiteral("FILE.csv"));
    const QCommandLineOption environment(QStringLiteral("environment"), QStringLiteral("The environment log as CSV."),
                                         QStringLiteral("FILE.csv"));
    const QCommandLineOption results(QStringLiteral("results"), QStringLiteral("The latest analysis as JSON."),
                                     QStringLiteral("FILE.json"));
    const QCommandLineOption force(QStringLiteral("force"),
                                   QStringLiteral("Export a session that is not verified, marking every output."));
    parser.addOptions({samples, steps, attitudes, environment, results, force});
    int exit_code = kExitOk;
    const std::optional<QString> parsed = parseFileCommand(parser, arguments, "export", out, err, exit_code);
    if (!parsed)
        return exit_code;
    if (!parser.isSet(samples) && !parser.isSet(steps) && !parser.isSet(attitudes) && !parser.isSet(environment)
        && !parser.isSet(results)) {
        err << "starbench export: say what to export: --samples, --steps, --attitudes, --environment or --results\n";
        return kExitUsage;
    }
    const QString file = *parsed;
    std::unique_ptr<Session> session;
    try {
        session = makeSqliteSessionStorage()->open(file.toStdString(), SessionOpenMode::ReadOnly);
    } catch (const std::exception &e) {
        err << "starbench export: " << e.what() << "\n";
        return kExitUsage;
    }
    ExportMark mark;
    const std::string reason = unverifiedReason(session->integrity());
    if (!reason.empty()) {
        if (!parser.isSet(force)) {
            err << "starbench export: " << file << ": " << QString::fromStdString(reason)
                << "; nothing exported (--force exports it, every output marked unverified)\n";
            return kExitFailed;
        }
        mark.unverified_reason = reason;
        err << "starbench export: warning: " << file << ": " << QString::fromStdString(reason)
            << "; every output is marked unverified\n";
    }
    try {
        if (parser.isSet(samples))
            out << "samples: " << exportCaptures(*session, parser.value(samples), mark) << " rows -> "
                << parser.value(samples) << "\n";
        if (parser.isSet(steps))
            out << "steps: " << exportSteps(*session, parser.value(steps), mark) << " rows -> " << parser.value(steps)
                << "\n";
        if (parser.isSet(attitudes))
            out << "attitudes: " << exportAttitudes(*session, parser.value(attitudes), mark) << " rows -> "
                << parser.value(attitudes) << "\n";
        if (parser.isSet(environment))
            out << "environment: " << exportEnvironment(*session, parser.value(environment), mark) << " rows -> "
                << parser.value(environment) << "\n";
        if (parser.isSet(results)) {
            exportLatestResult(*session, parser.value(results), mark);
            out << "results -> " << parser.value(results) << "\n";
        }
    } catch (const std::exception &e) {
        err << "starbench export: " << e.what() << "\n";
        return kExitFailed;
    }
    return kExitOk;
}

} // namespace starbench::app
