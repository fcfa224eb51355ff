#include "app/cli/session_commands.h"

#include "app/cli/result_table.h"
#include "app/cli/run_command.h"
#include "app/cli/session_header.h"
#include "app/cli/spec_limits.h"
#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_json.h"
#include "core/units/utc_time.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>

namespace starbench::app {

std::optional<QString> parseFileCommand(QCommandLineParser &parser, const QStringList &arguments, const char *command,
                                        QTextStream &out, QTextStream &err, int &exit_code)
{
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A session file (.starbench)."));
    if (!parser.parse(arguments)) {
        err << "starbench " << command << ": " << parser.errorText() << "\n";
        exit_code = kExitUsage;
        return std::nullopt;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << parser.helpText();
        exit_code = kExitOk;
        return std::nullopt;
    }
    if (parser.positionalArguments().size() != 1) {
        err << "starbench " << command << ": give one session file\n";
        exit_code = kExitUsage;
        return std::nullopt;
    }
    return parser.positionalArguments().front();
}

int runAnalyzeCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Analyses a session's raw data (never changing it). Options by name, e.g. --set hsfe.trend_order=2;\n"
        "--list-options lists them. --save adds the result to the session's analyses.\n"
        "Exit codes: 0 done, 1 failed, 2 bad input, 4 beyond a specification limit, 6 incomplete: a part has\n"
        "too few valid steps or could not be analysed (the others keep their figures)."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the result as JSON."));
    const QCommandLineOption set(QStringLiteral("set"), QStringLiteral("An analysis option, name=value (repeatable)."),
                                 QStringLiteral("name=value"));
    const QCommandLineOption limit(QStringLiteral("limit"),
                                   QStringLiteral("Specification limit at 3 sigma, quantity=arcsec (repeatable), compared\n"
                                                  "with the figure's 3-sigma value."),
                                   QStringLiteral("quantity=arcsec"));
    const QCommandLineOption save(QStringLiteral("save"), QStringLiteral("Store the result in the session."));
    const QCommandLineOption reference(QStringLiteral("reference"),
                                       QStringLiteral("Reference column: \"paper\", each figure beside ours at its level; the\n"
                                                      "combination follows the paper's convention unless\n"
                                                      "--set combination.convention= says otherwise."),
                                       QStringLiteral("paper"));
    const QCommandLineOption list(QStringLiteral("list-options"), QStringLiteral("List the analysis options."));
    parser.addOptions({json, set, limit, save, reference, list});
    if (arguments.contains(QStringLiteral("--list-options"))) {
        for (const auto &[name, value] : describeAnalysisOptions(AnalysisOptions{}))
            out << QString::fromStdString(name) << " = " << QString::fromStdString(value) << "\n";
        return kExitOk;
    }
    int exit_code = kExitOk;
    const std::optional<QString> file = parseFileCommand(parser, arguments, "analyze", out, err, exit_code);
    if (!file)
        return exit_code;
    AnalysisOptions options;
    SpecificationLimits limits;
    std::unique_ptr<Session> session;
    try {
        bool convention_set = false;
        for (const QString &assignment : parser.values(set)) {
            applyAnalysisOption(options, assignment.toStdString());
            convention_set = convention_set || assignment.startsWith(QStringLiteral("combination.convention="));
        }
        if (parser.isSet(reference) && parser.value(reference) != QLatin1String("paper"))
            throw std::invalid_argument("--reference knows only \"paper\"");
        applyReferenceConvention(options, parser.isSet(reference), convention_set);
        limits = parseSpecificationLimits(parser.values(limit));
        validateSpecificationLimits(limits, options);
        session = makeSqliteSessionStorage()->open(file->toStdString(), SessionOpenMode::ReadOnly);
    } catch (const std::exception &e) {
        err << "starbench analyze: " << e.what() << "\n";
        return kExitUsage;
    }
    // The session's integrity is checked while it is analysed (Session::integrity waits).
    QElapsedTimer timer;
    timer.start();
    CampaignResult result;
    std::string analysis_error;
    try {
        result = analyseSession(*session, options, limits);
    } catch (const std::exception &e) {
        analysis_error = e.what();
    }
    const double analysis_s = static_cast<double>(timer.elapsed()) / 1000.0;
    const SessionIntegrity integrity = session->integrity();
    if (!integrity.problem.empty())
        err << "starbench analyze: warning: " << QString::fromStdString(integrity.problem) << "\n";
    if (!analysis_error.empty()) {
        err << "starbench analyze: " << QString::fromStdString(analysis_error) << "\n";
        return kExitFailed;
    }
    const std::string version = QCoreApplication::applicationVersion().toStdString();
    const std::string result_json = campaignResultToJson(result, version, utcNow());
    if (parser.isSet(json)) {
        out << QString::fromStdString(result_json);
    } else {
        out << QString::fromStdString(result.procedure) << ", IFOV " << QString::number(result.pixel_angle_arcsec, 'f', 4)
            << " arcsec/px, analysed in " << QString::number(analysis_s, 'f', 2) << " s\n";
        printResult(result, parser.isSet(reference) ? &paperFigures() : nullptr, out);
    }
    if (parser.isSet(save)) {
        try {
            QJsonObject option_json;
            for (const auto &[name, value] : describeAnalysisOptions(options))
                option_json.insert(QString::fromStdString(name), QString::fromStdString(value));
            AnalysisRecord record{0, result.procedure,
                                  QJsonDocument(option_json).toJson(QJsonDocument::Compact).toStdString(), result_json,
                                  version, utcNow()};
            const int id = session->addAnalysis(record);
            if (!parser.isSet(json))
                out << "saved as analysis " << id << "\n";
        } catch (const std::exception &e) {
            err << "starbench analyze: could not save the result: " << e.what() << "\n";
            return kExitFailed;
        }
    }
    return resultExitCode(result);
}

namespace {

// What `verify` checked, one line per check, each with what it found.
void printChecks(const Session &session, const SessionIntegrity &integrity, QTextStream &out)
{
    const auto yesNo = [](bool ok) { return ok ? QStringLiteral("ok") : QStringLiteral("FAILED"); };
    if (integrity.closed) {
        const bool digest_ok = integrity.stored_sha256 == integrity.computed_sha256;
        out << "  digest:  " << yesNo(digest_ok) << ", SHA-256 over the raw data "
            << (digest_ok ? QStringLiteral("matches the one stored at closing")
                          : QStringLiteral("differs from the one stored at closing"))
            << "\n";
    } else {
        out << "  digest:  none yet (the session is open)\n";
    }
    if (integrity.chain_present) {
        out << "  chain:   " << yesNo(integrity.chain_problem.empty()) << ", " << integrity.chain_links
            << " links match their rows (" << integrity.chain_steps << " steps)";
        if (!integrity.chain_problem.empty())
            out << "; " << QString::fromStdString(integrity.chain_problem);
        out << "\n";
        // The record is compared only with an intact chain, so a chain problem after the
        // comparison is the record's: the file lacks commits that were made.
        if (!integrity.closed)
            out << "  commits: "
                << (integrity.commit_record_checked
                        ? (integrity.chain_problem.empty()
                               ? QStringLiteral("ok, the commit record beside the file matches the last link")
                               : QStringLiteral("FAILED, the commit record beside the file names commits the file "
                                                "does not hold"))
                    : !integrity.chain_problem.empty()
                        ? QStringLiteral("not compared (the chain itself fails)")
                        : QStringLiteral("no commit record beside the file: lost commits cannot be ruled out"))
                << "\n";
    } else {
        out << "  chain:   none (schema version " << session.schemaVersion() << " predates the commit chain)\n";
    }
    const bool closure_problem = integrity.problem.find("closure") != std::string::npos;
    out << "  closure: "
        << (closure_problem ? QStringLiteral("FAILED, does not match the chain")
                            : integrity.closed ? QStringLiteral("ok, present") : QStringLiteral("none (open)"))
        << "\n";
    const std::size_t present = integrity.guards_expected - integrity.missing_guards.size();
    out << "  guards:  " << yesNo(integrity.missing_guards.empty()) << ", " << present << " of "
        << integrity.guards_expected << " present";
    if (!integrity.missing_guards.empty()) {
        QStringList names;
        for (const std::string &name : integrity.missing_guards)
            names << QString::fromStdString(name);
        out << "; missing: " << names.join(QStringLiteral(", "));
    }
    out << "\n";
}

} // namespace

int runVerifyCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Checks a session's integrity: the stored SHA-256 against its raw data, the commit chain of every\n"
        "step, the closure and the read-only guards, and says what it checked.\n"
        "Exit codes: 0 closed and intact, 1 open or tampered, 2 not a readable session."));
    int exit_code = kExitOk;
    const std::optional<QString> file = parseFileCommand(parser, arguments, "verify", out, err, exit_code);
    if (!file)
        return exit_code;
    std::unique_ptr<Session> session;
    try {
        session = makeSqliteSessionStorage()->open(file->toStdString(), SessionOpenMode::Verify);
    } catch (const std::exception &e) {
        err << "starbench verify: " << e.what() << "\n";
        return kExitUsage;
    }
    const SessionIntegrity integrity = session->integrity();
    if (!integrity.problem.empty()) {
        err << "starbench verify: " << *file << ": INTEGRITY FAILURE: " << QString::fromStdString(integrity.problem)
            << "\n";
        out << *file << ": not verified; checked:\n";
        printChecks(*session, integrity, out);
        return kExitFailed;
    }
    if (!integrity.closed) {
        err << "starbench verify: " << *file << " is still open (the run did not finish); its "
            << session->committedStepIndices().size()
            << " committed steps carry no digest yet; continue it with starbench run --resume\n";
        out << *file << ": open; checked:\n";
        printChecks(*session, integrity, out);
        return kExitFailed;
    }
    out << *file << ": verified, SHA-256 " << QString::fromStdString(integrity.stored_sha256) << "; checked:\n";
    printChecks(*session, integrity, out);
    return kExitOk;
}

} // namespace starbench::app
