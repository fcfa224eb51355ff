#include "app/headless_run.h"

#include "app/cli/run_command.h"
#include "app/cli/subcommands.h"
#include "app/wizard_setup.h"
#include "core/units/utc_time.h"
#include "ui/settings/workstation_settings.h"

#include <QDir>
#include <QFileInfo>

namespace starbench::app {

namespace {

// The short acceptance test's plan parameters, as `--param` assignments: a few minutes of
// bench time, a second or two on the simulated bench's virtual clock.
const char *const kHeadlessShortPlan[] = {"te_static.duration_s=60", "te_static.chunk_s=30",
                                          "te_single.positions=10",  "te_single.captures=50",
                                          "hsfe.captures_per_step=3", "lsfe.positions=200",
                                          "lsfe.captures=5"};

QString defaultSessionPath()
{
    const QDir folder(sessionsFolder(ui::WorkstationSettings().values()));
    const QString utc = QString::fromStdString(utcFileStamp());
    return folder.filePath(QStringLiteral("headless-%1.starbench").arg(utc));
}

} // namespace

int runHeadless(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QStringList rest = arguments.mid(1);
    rest.removeAll(QStringLiteral("--headless"));
    QStringList run{arguments.value(0, QStringLiteral("starbench")), QStringLiteral("run")};
    // A first word that is not an option is the procedure (run names the unknown ones).
    if (!rest.isEmpty() && !rest.front().startsWith(QLatin1Char('-'))) {
        run << rest.takeFirst();
    } else {
        run << QStringLiteral("acceptance");
        for (const char *param : kHeadlessShortPlan)
            run << QStringLiteral("--param") << QString::fromLatin1(param);  // the caller's --param come later and win
    }
    run << rest;
    QString session;
    const qsizetype out_at = rest.indexOf(QStringLiteral("--out"));
    if (out_at >= 0 && out_at + 1 < rest.size()) {
        session = rest.at(out_at + 1);
    } else if (!rest.contains(QStringLiteral("--help")) && !rest.contains(QStringLiteral("-h"))) {
        session = defaultSessionPath();
        if (!QDir().mkpath(QFileInfo(session).absolutePath())) {
            err << "starbench: cannot create the sessions folder " << QFileInfo(session).absolutePath() << "\n";
            return kExitUsage;
        }
        run << QStringLiteral("--out") << session;
    }
    QStringList shown;  // quoted where a word has a space, as a shell takes it
    for (const QString &word : run.mid(1))
        shown << (word.contains(QLatin1Char(' ')) ? QLatin1Char('"') + word + QLatin1Char('"') : word);
    out << "starbench --headless: " << shown.join(QLatin1Char(' ')) << "\n";
    out.flush();
    const int run_exit = runSubcommand(run, out, err).value_or(kExitUsage);
    // A report for a run that finished and was analysed (passed, failed a limit, or
    // incomplete); not for one refused, held or failed, nor for a file it did not write.
    if (session.isEmpty() || !QFileInfo::exists(session)
        || (run_exit != kExitOk && run_exit != kExitSpecFailed && run_exit != kExitIncomplete))
        return run_exit;

    const QString report = QFileInfo(session).path() + QLatin1Char('/') + QFileInfo(session).completeBaseName()
                           + QStringLiteral(".html");
    QString report_text;
    QTextStream report_out(&report_text);
    const int report_exit = runSubcommand({run.front(), QStringLiteral("report"), session, QStringLiteral("--out"), report},
                                          report_out, err)
                                .value_or(kExitUsage);
    out << "session: " << QFileInfo(session).absoluteFilePath() << "\n";
    if (report_exit == 0)
        out << "report: " << QFileInfo(report).absoluteFilePath() << "\n";
    return run_exit != 0 ? run_exit : report_exit;
}

} // namespace starbench::app
