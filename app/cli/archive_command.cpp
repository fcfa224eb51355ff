#include "app/cli/archive_command.h"

#include "app/cli/run_command.h"
#include "core/archive/archive_connection.h"
#include "core/archive/archive_digest.h"
#include "core/archive/archive_push.h"
#include "core/archive/archive_queue.h"
#include "core/archive/archive_read.h"
#include "core/archive/archive_registry.h"
#include "core/archive/archive_schema.h"
#include "core/session/equipment_trace.h"

#include <functional>
#include <map>
#include <QCommandLineParser>

namespace starbench::app {
namespace {

using namespace starbench::archive;

struct Common {
    QCommandLineOption service{QStringLiteral("service"),
                               QStringLiteral("libpq service or connection string to write to (default\n"
                                              "STARBENCH_ARCHIVE_SERVICE, else libpq's PG* environment)."),
                               QStringLiteral("name")};
    QCommandLineOption read_service{
        QStringLiteral("read-service"),
        QStringLiteral("Service to read from, e.g. a replica (default\n"
                       "STARBENCH_ARCHIVE_READ_SERVICE, else the write service)."),
        QStringLiteral("name")};
    QCommandLineOption queue{QStringLiteral("queue"),
                             QStringLiteral("Queue folder (default STARBENCH_ARCHIVE_QUEUE)."),
                             QStringLiteral("dir")};
};

std::string str(const QString &s)
{
    return s.toStdString();
}

QString q(const std::string &s)
{
    return QString::fromStdString(s);
}

ArchiveTarget writeOf(const QCommandLineParser &p, const Common &c)
{
    return writeTarget(str(p.value(c.service)));
}

ArchiveTarget readOf(const QCommandLineParser &p, const Common &c)
{
    return readTarget(str(p.value(c.read_service)), str(p.value(c.service)));
}

std::optional<std::string> queueFolderOf(const QCommandLineParser &p, const Common &c)
{
    if (p.isSet(c.queue))
        return str(p.value(c.queue));
    return ArchiveQueue::configuredFolder();
}

const char *outcomeText(PushOutcome o)
{
    switch (o) {
    case PushOutcome::Archived:
        return "archived";
    case PushOutcome::AlreadyArchived:
        return "already archived, nothing to do";
    case PushOutcome::AnalysesAppended:
        return "already archived; analyses appended";
    }
    return "";
}

struct FilterOptions {
    QCommandLineOption model{QStringLiteral("model"), QStringLiteral("Unit model."), QStringLiteral("text")};
    QCommandLineOption serial{QStringLiteral("serial"), QStringLiteral("Unit serial."),
                              QStringLiteral("text")};
    QCommandLineOption procedure{QStringLiteral("procedure"), QStringLiteral("Procedure."),
                                 QStringLiteral("name")};
    QCommandLineOption operator_name{QStringLiteral("operator"), QStringLiteral("Operator."),
                                     QStringLiteral("name")};
    QCommandLineOption bench{QStringLiteral("bench"), QStringLiteral("The bench's database role."),
                             QStringLiteral("role")};
    QCommandLineOption since{QStringLiteral("since"), QStringLiteral("Created at or after (ISO 8601)."),
                             QStringLiteral("utc")};
    QCommandLineOption until{QStringLiteral("until"), QStringLiteral("Created before (ISO 8601)."),
                             QStringLiteral("utc")};
    QCommandLineOption passed{QStringLiteral("passed"),
                              QStringLiteral("Only sessions whose checks all passed.")};
    QCommandLineOption failed{QStringLiteral("failed"), QStringLiteral("Only sessions with a failed check.")};
    void add(QCommandLineParser &p) const
    {
        p.addOptions({model, serial, procedure, operator_name, bench, since, until, passed, failed});
    }
    SessionFilter filter(const QCommandLineParser &p) const
    {
        SessionFilter f;
        const auto set = [&](const QCommandLineOption &o, std::optional<std::string> &v) {
            if (p.isSet(o))
                v = str(p.value(o));
        };
        set(model, f.model);
        set(serial, f.serial);
        set(procedure, f.procedure);
        set(operator_name, f.operator_name);
        set(bench, f.bench_role);
        set(since, f.since_utc);
        set(until, f.until_utc);
        if (p.isSet(passed))
            f.passed = true;
        if (p.isSet(failed))
            f.passed = false;
        return f;
    }
};

QString real(double v)
{
    return QString::number(v, 'g', 6);
}

int push(const QCommandLineParser &p, const Common &c, QTextStream &out, QTextStream &err)
{
    const QStringList files = p.positionalArguments();
    if (files.isEmpty()) {
        err << "starbench archive push: give one or more session files\n";
        return kExitUsage;
    }
    int failures = 0;
    std::unique_ptr<Connection> connection;
    for (const QString &file : files) {
        try {
            if (!connection)
                connection = std::make_unique<Connection>(writeOf(p, c));
            const PushResult r = pushSession(*connection, str(file));
            out << file << ": " << outcomeText(r.outcome) << ", session " << q(r.session_uuid) << ", SHA-256 "
                << q(r.sha256);
            if (r.analyses_added > 0)
                out << ", " << r.analyses_added << " analyses added";
            out << "\n";
        } catch (const std::exception &e) {
            err << "starbench archive push: " << file << ": " << e.what() << "\n";
            ++failures;
            const auto *a = dynamic_cast<const ArchiveError *>(&e);
            if (a == nullptr || a->sqlstate().empty())
                connection.reset();
        }
    }
    return failures == 0 ? kExitOk : kExitFailed;
}

int sync(const QCommandLineParser &p, const Common &c, bool now, QTextStream &out, QTextStream &err)
{
    const std::optional<std::string> folder = queueFolderOf(p, c);
    if (!folder) {
        err << "starbench archive sync: no queue (give --queue DIR or set STARBENCH_ARCHIVE_QUEUE)\n";
        return kExitUsage;
    }
    ArchiveQueue queue(*folder);
    SyncOptions options;
    options.ignore_backoff = now;
    const ArchiveTarget target = writeOf(p, c);
    const auto items = syncQueue(
        queue, [&] { return std::make_unique<Connection>(target); }, options);
    int left = 0;
    for (const SyncItem &i : items) {
        out << q(i.entry.session_path) << ": ";
        if (i.pushed) {
            out << outcomeText(i.result.outcome) << ", session " << q(i.result.session_uuid) << "\n";
            continue;
        }
        ++left;
        if (i.waiting)
            out << "waiting (" << i.entry.attempts << " failed attempts; next at unix time "
                << i.entry.next_attempt_unix << ", --now tries it at once)\n";
        else
            out << "FAILED, stays queued (attempt " << i.entry.attempts << ", next in "
                << backoffSeconds(i.entry.attempts) << " s): " << q(i.error) << "\n";
    }
    out << items.size() - static_cast<std::size_t>(left) << " uploaded, " << left << " still queued\n";
    return left == 0 ? kExitOk : kExitFailed;
}

int queueList(const QCommandLineParser &p, const Common &c, QTextStream &out, QTextStream &err)
{
    const std::optional<std::string> folder = queueFolderOf(p, c);
    if (!folder) {
        err << "starbench archive queue: no queue (give --queue DIR or set STARBENCH_ARCHIVE_QUEUE)\n";
        return kExitUsage;
    }
    ArchiveQueue queue(*folder);
    if (!p.positionalArguments().isEmpty()) {
        for (const QString &file : p.positionalArguments())
            out << "queued " << q(queue.enqueue(str(file)).session_path) << "\n";
        return kExitOk;
    }
    for (const QueueEntry &e : queue.entries())
        out << q(e.session_path) << "  attempts " << e.attempts
            << (e.last_error.empty() ? QString() : QStringLiteral("  last error: ") + q(e.last_error))
            << "\n";
    return kExitOk;
}

int list(const QCommandLineParser &p, const Common &c, const FilterOptions &f, QTextStream &out)
{
    Connection connection(readOf(p, c));
    const auto sessions = listSessions(connection, f.filter(p));
    out << "uuid                                  created_utc           procedure    model  serial  firmware "
           " operator  bench  result\n";
    for (const ArchivedSessionSummary &s : sessions)
        out << q(s.session_uuid) << "  " << q(s.created_utc) << "  " << q(s.procedure) << "  " << q(s.model)
            << "  " << q(s.serial) << "  " << q(s.firmware) << "  " << q(s.operator_name) << "  "
            << q(s.bench_role) << "  " << (s.passed ? (*s.passed ? "pass" : "FAIL") : "-") << "\n";
    out << sessions.size() << " sessions\n";
    return kExitOk;
}

int show(const QCommandLineParser &p, const Common &c, QTextStream &out, QTextStream &err)
{
    if (p.positionalArguments().size() != 1) {
        err << "starbench archive show: give one session UUID\n";
        return kExitUsage;
    }
    Connection connection(readOf(p, c));
    const std::string uuid = str(p.positionalArguments().front());
    const QueryResult s = connection.exec("SELECT s.id, s.sha256, s.bench_role, s.archived_at, "
                                          "h.created_utc, h.procedure, h.uut_model, h.uut_serial, "
                                          "h.uut_firmware, h.operator_name, h.software_version FROM sessions "
                                          "s JOIN header h ON h.session_id = s.id "
                                          "WHERE s.session_uuid = $1",
                                          "reading the session", {uuid});
    if (s.rows() != 1) {
        err << "starbench archive show: no session " << q(uuid) << " (or none this role may read)\n";
        return kExitFailed;
    }
    const std::string id = s.text(0, 0);
    out << "session " << q(uuid) << "\n  sha256 " << q(s.text(0, 1)) << "\n  bench " << q(s.text(0, 2))
        << ", archived " << q(s.text(0, 3)) << "\n  created " << q(s.text(0, 4)) << ", procedure "
        << q(s.text(0, 5)) << "\n  unit " << q(s.text(0, 6)) << " serial " << q(s.text(0, 7)) << " firmware "
        << q(s.text(0, 8)) << "\n  operator " << q(s.text(0, 9)) << ", StarBench " << q(s.text(0, 10))
        << "\n";
    const QueryResult counts = connection.exec("SELECT (SELECT count(*) FROM steps WHERE session_id = $1), "
                                               "(SELECT count(*) FROM captures WHERE session_id = $1), "
                                               "(SELECT count(*) FROM attitudes WHERE session_id = $1), "
                                               "(SELECT count(*) FROM events WHERE session_id = $1)",
                                               "counting rows", {id});
    out << "  " << q(counts.text(0, 0)) << " steps, " << q(counts.text(0, 1)) << " captures, "
        << q(counts.text(0, 2)) << " attitude samples, " << q(counts.text(0, 3)) << " events\n";
    const QueryResult equipment = connection.exec(
        "SELECT e.name, e.serial, e.calibration_due, r.certificate, r.calibration_due FROM equipment e "
        "LEFT JOIN equipment_registry r ON r.name = e.name AND r.serial = e.serial WHERE e.session_id = $1 "
        "ORDER BY e.position",
        "reading the equipment", {id});
    for (int i = 0; i < equipment.rows(); ++i)
        out << "  equipment " << q(equipment.text(i, 0)) << " " << q(equipment.text(i, 1)) << ", due "
            << q(equipment.text(i, 2))
            << (equipment.isNull(i, 3) ? QStringLiteral(", not in the registry")
                                       : QStringLiteral(", certificate ") + q(equipment.text(i, 3)))
            << "\n";
    const QueryResult analyses =
        connection.exec("SELECT a.id, a.procedure, a.created_utc, (SELECT bool_and(pass) FROM checks c WHERE "
                        "c.session_id = a.session_id "
                        "AND c.analysis_id = a.id) FROM analyses a WHERE a.session_id = $1 ORDER BY a.id",
                        "reading the analyses", {id});
    for (int i = 0; i < analyses.rows(); ++i)
        out << "  analysis " << q(analyses.text(i, 0)) << " " << q(analyses.text(i, 1)) << " "
            << q(analyses.text(i, 2))
            << (analyses.isNull(i, 3)        ? QString()
                : analyses.text(i, 3) == "t" ? QStringLiteral(" pass")
                                             : QStringLiteral(" FAIL"))
            << "\n";
    const QueryResult signoffs = connection.exec(
        "SELECT signed_by, signed_at, verdict, note FROM sign_offs WHERE session_id = $1 ORDER BY id",
        "reading the sign-offs", {id});
    for (int i = 0; i < signoffs.rows(); ++i)
        out << "  signed off " << q(signoffs.text(i, 2)) << " by " << q(signoffs.text(i, 0)) << " at "
            << q(signoffs.text(i, 1))
            << (signoffs.text(i, 3).empty() ? QString() : ": " + q(signoffs.text(i, 3))) << "\n";
    return kExitOk;
}

int trendCommand(const QCommandLineParser &p, const Common &c, const FilterOptions &f, QTextStream &out,
                 QTextStream &err)
{
    if (p.positionalArguments().size() != 1) {
        err << "starbench archive trend: give one quantity, e.g. lsfe.x\n";
        return kExitUsage;
    }
    Connection connection(readOf(p, c));
    const Trend t = trend(connection, str(p.positionalArguments().front()), f.filter(p));
    out << q(t.quantity) << " over " << t.points.size() << " sessions: mean " << real(t.mean_arcsec)
        << " arcsec, sigma " << real(t.sigma_arcsec) << ", control limits " << real(t.lower_control_arcsec)
        << " .. " << real(t.upper_control_arcsec) << "\n";
    int outside = 0;
    for (const TrendPoint &pt : t.points) {
        out << q(pt.created_utc) << "  " << q(pt.serial) << "  " << real(pt.value_arcsec);
        if (pt.lower_arcsec && pt.upper_arcsec)
            out << "  [" << real(*pt.lower_arcsec) << ", " << real(*pt.upper_arcsec) << "]";
        if (pt.limit_arcsec)
            out << "  limit " << real(*pt.limit_arcsec);
        if (pt.out_of_control) {
            out << "  OUT OF CONTROL";
            ++outside;
        }
        out << "  " << q(pt.session_uuid) << "\n";
    }
    out << outside << " points out of control\n";
    return kExitOk;
}

constexpr const char *kUsage =
    "usage: starbench archive COMMAND [options]\n"
    "  migrate              bring the archive's schema up to this StarBench's (the archive's owner)\n"
    "  push FILE...         upload closed sessions (one transaction each; again: a no-op)\n"
    "  sync [--now]         upload what the queue holds (--now: ignore the back-off)\n"
    "  queue [FILE...]      list the queue, or add files to it\n"
    "  pull UUID OUT        write an archived session as a .starbench file\n"
    "  verify UUID          recompute an archived session's digest from the archive's rows\n"
    "  list [filters]       archived sessions (--model --serial --procedure --operator --bench\n"
    "                       --since --until --passed --failed)\n"
    "  show UUID            one archived session\n"
    "  trend QUANTITY       a figure (e.g. lsfe.x) across sessions, mean +- 3 sigma control limits\n"
    "  sign-off UUID --verdict accepted|rejected [--note TEXT]\n"
    "                       verify an archived session and sign off what was verified (reviewers)\n"
    "  register-equipment NAME SERIAL CERTIFICATE YYYY-MM-DD\n"
    "                       add or update an equipment item's calibration (admins)\n"
    "  register-unit MODEL SERIAL [--firmware VERSION] [--installed YYYY-MM-DD]\n"
    "                       add a unit and a firmware it carries (admins)\n"
    "Connection: --service NAME (libpq service or connection string), --read-service NAME.\n"
    "No password goes into StarBench's files: libpq reads ~/.pgpass, the service file or a certificate.\n";

} // namespace

int runArchiveCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    if (arguments.size() < 2 || arguments[1] == QLatin1String("--help") ||
        arguments[1] == QLatin1String("-h")) {
        (arguments.size() < 2 ? err : out) << kUsage;
        return arguments.size() < 2 ? kExitUsage : kExitOk;
    }
    const QString command = arguments[1];
    QStringList own = arguments.mid(1);
    own[0] = arguments[0] + QLatin1Char(' ') + command;
    QCommandLineParser parser;
    parser.addHelpOption();
    const Common common;
    parser.addOptions({common.service, common.read_service, common.queue});
    const FilterOptions filter;
    const QCommandLineOption now(QStringLiteral("now"), QStringLiteral("Try every queued session at once."));
    const QCommandLineOption verdict(QStringLiteral("verdict"), QStringLiteral("accepted or rejected."),
                                     QStringLiteral("verdict"));
    const QCommandLineOption note(QStringLiteral("note"), QStringLiteral("What the reviewer says."),
                                  QStringLiteral("text"));
    const QCommandLineOption firmware(QStringLiteral("firmware"),
                                      QStringLiteral("A firmware the unit carries."),
                                      QStringLiteral("version"));
    const QCommandLineOption installed(QStringLiteral("installed"), QStringLiteral("When it was installed."),
                                       QStringLiteral("YYYY-MM-DD"));
    if (command == QLatin1String("sign-off"))
        parser.addOptions({verdict, note});
    if (command == QLatin1String("register-unit"))
        parser.addOptions({firmware, installed});
    if (command == QLatin1String("list") || command == QLatin1String("trend"))
        filter.add(parser);
    if (command == QLatin1String("sync"))
        parser.addOption(now);
    if (!parser.parse(own)) {
        err << "starbench archive " << command << ": " << parser.errorText() << "\n";
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << kUsage;
        return kExitOk;
    }
    const QStringList args = parser.positionalArguments();
    try {
        if (command == QLatin1String("migrate")) {
            Connection connection(writeOf(parser, common));
            const int ran = migrate(connection);
            out << "archive schema at version " << archiveSchemaVersion(connection) << " (" << ran
                << " migrations applied now)\n";
            return kExitOk;
        }
        if (command == QLatin1String("push"))
            return push(parser, common, out, err);
        if (command == QLatin1String("sync"))
            return sync(parser, common, parser.isSet(now), out, err);
        if (command == QLatin1String("queue"))
            return queueList(parser, common, out, err);
        if (command == QLatin1String("pull")) {
            if (args.size() != 2) {
                err << "starbench archive pull: give a session UUID and the file to write\n";
                return kExitUsage;
            }
            Connection connection(readOf(parser, common));
            pullSession(connection, str(args[0]), str(args[1]));
            out << "wrote " << args[1] << "\n";
            return kExitOk;
        }
        if (command == QLatin1String("verify")) {
            if (args.size() != 1) {
                err << "starbench archive verify: give one session UUID\n";
                return kExitUsage;
            }
            Connection connection(readOf(parser, common));
            const ArchiveVerification v = verifyArchived(connection, str(args[0]));
            if (!v.verified) {
                err << "starbench archive verify: " << args[0] << ": INTEGRITY FAILURE: " << q(v.problem)
                    << "\n";
                return kExitFailed;
            }
            out << args[0] << ": verified, SHA-256 " << q(v.computed_sha256)
                << " recomputed from the archive's rows equals the session's\n";
            return kExitOk;
        }
        if (command == QLatin1String("sign-off")) {
            if (args.size() != 1 || !parser.isSet(verdict)) {
                err << "starbench archive sign-off: give one session UUID and --verdict accepted|rejected\n";
                return kExitUsage;
            }
            Connection connection(writeOf(parser, common));
            const std::string sha =
                signOff(connection, str(args[0]), str(parser.value(verdict)), str(parser.value(note)));
            out << args[0] << ": verified and signed off " << parser.value(verdict) << " by "
                << q(connection.currentUser()) << " (SHA-256 " << q(sha) << ")\n";
            return kExitOk;
        }
        if (command == QLatin1String("register-equipment")) {
            if (args.size() != 4) {
                err << "starbench archive register-equipment: give NAME SERIAL CERTIFICATE YYYY-MM-DD\n";
                return kExitUsage;
            }
            Connection connection(writeOf(parser, common));
            registerEquipment(connection, {str(args[0]), str(args[1]), str(args[2]), str(args[3])});
            out << "registered " << args[0] << " " << args[1] << ", certificate " << args[2]
                << ", calibration due " << args[3] << "\n";
            return kExitOk;
        }
        if (command == QLatin1String("register-unit")) {
            if (args.size() != 2) {
                err << "starbench archive register-unit: give MODEL SERIAL\n";
                return kExitUsage;
            }
            Connection connection(writeOf(parser, common));
            registerUnit(connection, str(args[0]), str(args[1]), str(parser.value(firmware)),
                         str(parser.value(installed)));
            out << "registered unit " << args[0] << " " << args[1]
                << (parser.isSet(firmware) ? QStringLiteral(", firmware ") + parser.value(firmware)
                                           : QString())
                << "\n";
            return kExitOk;
        }
        if (command == QLatin1String("list"))
            return list(parser, common, filter, out);
        if (command == QLatin1String("show"))
            return show(parser, common, out, err);
        if (command == QLatin1String("trend"))
            return trendCommand(parser, common, filter, out, err);
    } catch (const std::exception &e) {
        err << "starbench archive " << command << ": " << e.what() << "\n";
        return kExitFailed;
    }
    err << "starbench archive: unknown command '" << command << "'\n" << kUsage;
    return kExitUsage;
}

std::vector<CalibratedEquipment> registeredEquipment(const QStringList &entries, std::vector<std::string> &events)
{
    std::vector<CalibratedEquipment> items;
    if (entries.isEmpty())
        return items;
    std::unique_ptr<Connection> connection;
    try {
        connection = std::make_unique<Connection>(readTarget());
    } catch (const std::exception &e) {
        throw std::invalid_argument(std::string("--registered-equipment: ") + e.what());
    }
    for (const QString &entry : entries) {
        const QStringList parts = entry.split(QLatin1Char(':'));
        if (parts.size() != 2 || parts[0].isEmpty())
            throw std::invalid_argument("--registered-equipment \"" + str(entry) +
                                        "\": expected NAME:SERIAL");
        const std::optional<RegisteredEquipment> found =
            findEquipment(*connection, str(parts[0]), str(parts[1]));
        if (!found)
            throw std::invalid_argument("--registered-equipment \"" + str(entry) +
                                        "\": not in the archive's equipment registry");
        items.push_back({found->name, found->serial, found->calibration_due});
        events.push_back(registryEquipmentEvent(items.back(), found->certificate));
    }
    return items;
}

std::optional<QString> queueForArchive(const QString &session_path, QString *error)
{
    const std::optional<std::string> folder = ArchiveQueue::configuredFolder();
    if (!folder)
        return std::nullopt;
    try {
        ArchiveQueue queue(*folder);
        queue.enqueue(str(session_path));
        return q(*folder);
    } catch (const std::exception &e) {
        if (error != nullptr)
            *error = QString::fromUtf8(e.what());
        return std::nullopt;
    }
}

void queueClosedSession(const QString &session_path, QTextStream &out, QTextStream &err)
{
    QString error;
    if (const std::optional<QString> folder = queueForArchive(session_path, &error))
        out << "queued for the archive (" << *folder << "; starbench archive sync uploads it)\n";
    else if (!error.isEmpty())
        err << "starbench: warning: could not queue " << session_path << " for the archive: " << error
            << "\n";
}

} // namespace starbench::app
