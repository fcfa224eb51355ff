#include "app/cli/run_command.h"

#include "app/cli/archive_command.h"
#include "app/cli/bench_options.h"
#include "app/cli/fault_clearance.h"
#include "app/cli/progress_printer.h"
#include "app/cli/recorded_run.h"
#include "app/cli/result_table.h"
#include "app/cli/session_header.h"
#include "app/cli/spec_limits.h"
#include "app/unit_specifications.h"
#include "app/profiles.h"
#include "core/campaign/campaign_analysis.h"
#include "core/campaign/campaign_json.h"
#include "core/campaign/run_preparation.h"
#include "core/run/background_run.h"
#include "core/session/equipment_trace.h"
#include "core/run/lab_conditions.h"
#include "core/plan/procedure_names.h"
#include "core/run/run_policy_names.h"
#include "core/units/utc_time.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QFileInfo>
#include <atomic>
#include <csignal>

namespace starbench::app {
namespace {

std::atomic<RunControl *> g_interruptible{nullptr};

extern "C" void onInterrupt(int)
{
    if (RunControl *control = g_interruptible.load())
        control->requestAbort();
}

// SIGINT and SIGTERM abort the run safely (the table stops, committed steps stay).
class InterruptGuard {
public:
    explicit InterruptGuard(RunControl &control)
    {
        g_interruptible = &control;
        previous_int_ = std::signal(SIGINT, onInterrupt);
        previous_term_ = std::signal(SIGTERM, onInterrupt);
    }
    ~InterruptGuard()
    {
        std::signal(SIGINT, previous_int_);
        std::signal(SIGTERM, previous_term_);
        g_interruptible = nullptr;
    }
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &operator=(const InterruptGuard &) = delete;

private:
    void (*previous_int_)(int) = SIG_DFL;
    void (*previous_term_)(int) = SIG_DFL;
};

struct RunSetup {
    std::unique_ptr<Session> session;
    Plan plan;
    BenchChoice choice;
    RunOptions run_options;
};

void printDryRunProblems(const DryRunReport &report, QTextStream &err)
{
    err << "starbench: the dry run rejected the plan; nothing moved:\n";
    for (std::size_t i = 0; i < report.problems.size() && i < 20; ++i)
        err << "  " << QString::fromStdString(report.problems[i].message) << "\n";
    if (report.problems.size() > 20)
        err << "  ... and " << (report.problems.size() - 20) << " more\n";
}

int analyseAndReport(Session &session, const AnalysisOptions &options, const SpecificationLimits &limits,
                     bool reference, QTextStream &out, QTextStream &err)
{
    QElapsedTimer timer;
    timer.start();
    CampaignResult result;
    try {
        result = analyseSession(session, options, limits);
    } catch (const std::exception &e) {
        err << "starbench: analysis failed: " << e.what() << "\n";
        return kExitFailed;
    }
    session.addAnalysis(
        makeAnalysisRecord(result, QCoreApplication::applicationVersion().toStdString(), utcNow()));
    out << "\nresults (" << QString::fromStdString(result.procedure) << ", IFOV "
        << QString::number(result.pixel_angle_arcsec, 'f', 4) << " arcsec/px, analysis "
        << QString::number(static_cast<double>(timer.elapsed()) / 1000.0, 'f', 2) << " s):\n";
    printResult(result, reference ? &paperFigures() : nullptr, out);
    return resultExitCode(result);
}

// A fault that only a person may clear, before anything moves: cleared on their word, or
// the run does not start. Returns false (and says why) when it may not start.
bool clearFaultsBeforeTheRun(hal::Bench &bench, bool clear_faults, std::optional<std::string> &cleared_event,
                             QTextStream &out, QTextStream &err)
{
    // A simulated bench is built afresh for each run and holds no fault; asking its table
    // would draw from its random stream and part the run from the wizard's of the same seed.
    if (bench.deterministic)
        return true;
    hal::Turntable &turntable = *bench.turntable;
    QTextStream in(stdin);
    const FaultClearance clearance = clearFaultsForAPerson(turntable, clear_faults, stdinIsTerminal(), in, out);
    if (!clearance.may_run) {
        err << "starbench run: " << QString::fromStdString(clearance.refusal) << "\n";
        return false;
    }
    cleared_event = clearance.cleared_event;
    if (cleared_event)
        out << QString::fromStdString(*cleared_event) << "\n";
    return true;
}

} // namespace

int runRunCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Runs a test procedure on a bench into a session file: te-static, te-single, hsfe, lsfe or acceptance.\n"
        "Exit codes: 0 done, 1 failed, 2 bad input, 3 rejected by the dry run, 4 beyond a specification limit,\n"
        "5 interrupted or held for a person (the session is kept; continue it with --resume),\n"
        "6 finished, but the result is incomplete: a part has too few valid steps or could not be analysed."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("procedure"), QStringLiteral("te-static, te-single, hsfe, lsfe, acceptance, sensitivity, rate, thermal"));
    BenchOptions bench_options;
    bench_options.addTo(parser);
    IdentityOptions identity_options;
    identity_options.addTo(parser);
    const QCommandLineOption out_path(QStringLiteral("out"), QStringLiteral("The session file to write (.starbench)."),
                                      QStringLiteral("FILE"));
    const QCommandLineOption resume(QStringLiteral("resume"), QStringLiteral("Continue the session FILE where it stopped."),
                                    QStringLiteral("FILE"));
    const QCommandLineOption on_failure(QStringLiteral("on-failure"),
                                        QStringLiteral("A step that fails after its retries: skip, pause or abort."),
                                        QStringLiteral("POLICY"), QStringLiteral("skip"));
    const QCommandLineOption lab_policy(QStringLiteral("lab-policy"),
                                        QStringLiteral("Lab conditions out of range: warn or pause."),
                                        QStringLiteral("POLICY"), QStringLiteral("warn"));
    const QCommandLineOption keep_images(QStringLiteral("keep-images"), QStringLiteral("Store every capture's window image."));
    const QCommandLineOption limit(QStringLiteral("limit"),
                                   QStringLiteral("Specification limit at 3 sigma, arcsec, e.g. te_single.x=1.0 (repeatable); it is\n"
                                                  "compared with the figure's 3-sigma value (3 x the 1-sigma LSFE)."),
                                   QStringLiteral("quantity=arcsec"));
    const QCommandLineOption spec(QStringLiteral("spec"),
                                  QStringLiteral("The unit specification whose limits judge the run (a starbench.unit_specification\n"
                                                 "file), or \"none\". Default: the unit model's own, from $STARBENCH_SPECS_DIR or the\n"
                                                 "shipped ones (resources/specs); a --limit replaces its limit for that quantity."),
                                  QStringLiteral("FILE|none"));
    const QCommandLineOption reference(QStringLiteral("reference"),
                                       QStringLiteral("Show a reference column: \"paper\" (the method paper's figures, each beside\n"
                                                      "ours at its level); the combination then follows the paper's convention."),
                                       QStringLiteral("paper"));
    const QCommandLineOption clear_faults(
        QStringLiteral("clear-faults"),
        QStringLiteral("Clear a turntable fault that only a person may clear (emergency stop, limit switch,\n"
                       "following error) before the run moves it: say so only once the bench is safe."));
    const QCommandLineOption acquisition_window(
        QStringLiteral("acquisition-window"),
        QStringLiteral("The square window, in px, about the plan's pixel in which a step first finds the star\n"
                       "(default 64). Widen it for a misaligned sensor or an offset principal point:\n"
                       "the star lies up to about half of it from where the plan expects it."),
        QStringLiteral("PX"));
    const QCommandLineOption position_tolerance(
        QStringLiteral("position-tolerance"),
        QStringLiteral("How far, in arcsec, the settled table may stand from its target on either axis\n"
                       "(default 5). The analysis takes the table's recorded readback, not the target:\n"
                       "widen it for a table whose held position wanders by a few arcseconds."),
        QStringLiteral("ARCSEC"));
    const QCommandLineOption settle_window(
        QStringLiteral("settle-window"),
        QStringLiteral("The settle test's window, in s, of filtered readbacks (default 0.2). Lengthen it for\n"
                       "a table with much jitter: its filtered readback then shows it at rest."),
        QStringLiteral("S"));
    const QCommandLineOption settle_poll(QStringLiteral("settle-poll"),
                                         QStringLiteral("How often, in Hz, the settle test reads the table back (default 50)."),
                                         QStringLiteral("HZ"));
    const QCommandLineOption allow_expired(
        QStringLiteral("allow-expired-equipment"),
        QStringLiteral("Run although an --equipment item is past its calibration due date; the session\n"
                       "records that it was allowed."));
    const QCommandLineOption registered_equipment(
        QStringLiteral("registered-equipment"),
        QStringLiteral("Bench equipment by its entry in the lab archive's registry, NAME:SERIAL (repeatable):\n"
                       "its calibration due date and certificate come from the registry (docs/ARCHIVE.md)."),
        QStringLiteral("N:S"));
    parser.addOptions({out_path, resume, on_failure, lab_policy, keep_images, limit, spec, reference, clear_faults,
                       acquisition_window, position_tolerance, settle_window, settle_poll, allow_expired,
                       registered_equipment});
    if (!parser.parse(arguments)) {
        err << "starbench run: " << parser.errorText() << "\n";
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << parser.helpText();
        return kExitOk;
    }
    if (parser.isSet(reference) && parser.value(reference) != QLatin1String("paper")) {
        err << "starbench run: --reference knows only \"paper\"\n";
        return kExitUsage;
    }

    std::unique_ptr<SessionStorage> storage = makeSqliteSessionStorage();
    RunSetup setup;
    SpecificationLimits limits;
    AnalysisOptions analysis_options;
    std::optional<hal::Bench> bench;
    std::optional<std::string> cleared_event;  // a person's clear of a fault, for the session
    std::optional<std::string> expired_event;  // expired equipment a person allowed, for the session
    std::vector<std::string> registry_events;  // the registry's certificate of each item named by its entry
    // The unit model's specification under the explicit --limit values, checked before anything moves.
    const auto judgeByTheSpecification = [&](const std::string &uut_model) {
        const std::optional<UnitSpecification> chosen = chosenSpecification(parser.isSet(spec), parser.value(spec), uut_model);
        if (!chosen)
            return;
        limits = limitsWithSpecification(chosen, limits);
        validateSpecificationLimits(limits, analysis_options);
        out << "limits: " << describeSpecification(*chosen);
        if (!parser.values(limit).isEmpty())
            out << ", " << parser.values(limit).size() << " set by --limit";
        out << "\n";
    };
    try {
        limits = parseSpecificationLimits(parser.values(limit));
        applyReferenceConvention(analysis_options, parser.isSet(reference), false);
        validateSpecificationLimits(limits, analysis_options);  // before anything moves
        setup.run_options.on_failure = kStepFailurePolicyNames.parse(parser.value(on_failure).toStdString(), "--on-failure");
        setup.run_options.out_of_range = kOutOfRangePolicyNames.parse(parser.value(lab_policy).toStdString(), "--lab-policy");
        setup.run_options.keep_window_images = parser.isSet(keep_images);
        if (parser.isSet(acquisition_window)) {
            bool is_number = false;
            const int px = parser.value(acquisition_window).toInt(&is_number);
            if (!is_number)
                throw std::invalid_argument("--acquisition-window: expected a whole number of pixels, got \""
                                            + parser.value(acquisition_window).toStdString() + "\"");
            setup.run_options.acquisition_window_px = px;
            validateRunOptions(setup.run_options);  // its range, before anything moves
        }
        // A number option of the run, checked with the run options' ranges before anything moves.
        const auto number_option = [&](const QCommandLineOption &option, const char *unit, double &field) {
            if (!parser.isSet(option))
                return;
            bool is_number = false;
            const double value = parser.value(option).toDouble(&is_number);
            if (!is_number)
                throw std::invalid_argument("--" + option.names().front().toStdString() + ": expected a number of "
                                            + unit + ", got \"" + parser.value(option).toStdString() + "\"");
            field = value;
            validateRunOptions(setup.run_options);
        };
        number_option(position_tolerance, "arcseconds", setup.run_options.position_tolerance_arcsec);
        number_option(settle_window, "seconds", setup.run_options.settle_window_s);
        number_option(settle_poll, "hertz", setup.run_options.settle_poll_hz);
        if (parser.isSet(resume)) {
            if (!parser.positionalArguments().isEmpty() || parser.isSet(out_path))
                throw std::invalid_argument("--resume takes the session file only, no procedure or --out");
            if (parser.isSet(acquisition_window))
                throw std::invalid_argument("--acquisition-window is the recorded run's: a resumed run keeps it");
            for (const QCommandLineOption *recorded : {&position_tolerance, &settle_window, &settle_poll})
                if (parser.isSet(*recorded))
                    throw std::invalid_argument("--" + recorded->names().front().toStdString()
                                                + " is the recorded run's: a resumed run keeps it");
            RecordedRun recorded = openRecordedRun(*storage, parser.value(resume).toStdString());
            judgeByTheSpecification(recorded.session->header().identity.uut_model);
            bench = openBench(recorded.choice, BenchClock::Virtual, err);
            if (!bench)
                return kExitUsage;
            if (!clearFaultsBeforeTheRun(*bench, parser.isSet(clear_faults), cleared_event, out, err))
                return kExitInterrupted;
            setup.run_options = resumedRunOptions(recorded, *bench);
            setup.session = std::move(recorded.session);
            setup.plan = std::move(recorded.plan);
            setup.choice = std::move(recorded.choice);
            out << "resuming " << parser.value(resume) << ": " << setup.session->committedStepIndices().size() << " of "
                << setup.plan.steps.size() << " steps already recorded\n";
        } else {
            if (parser.positionalArguments().size() != 1)
                throw std::invalid_argument("give one procedure: " + kProcedureNames.known());
            const std::string name = parser.positionalArguments().front().toStdString();
            const std::optional<Procedure> procedure = kProcedureNames.parse(name, "procedure");
            if (!parser.isSet(out_path))
                throw std::invalid_argument("--out FILE is required: the session file to write");
            SessionIdentity identity = identity_options.identity(parser);
            judgeByTheSpecification(identity.uut_model);
            for (CalibratedEquipment &item : registeredEquipment(parser.values(registered_equipment), registry_events))
                identity.equipment.push_back(std::move(item));
            // The bench check of the equipment's calibration, before anything opens or moves.
            const std::vector<CalibratedEquipment> expired =
                expiredEquipment(identity, QDateTime::currentDateTimeUtc().date());
            if (!expired.empty()) {
                std::string items;
                for (const CalibratedEquipment &e : expired)
                    items += (items.empty() ? "" : ", ") + expiredEquipmentItem(e);
                if (!parser.isSet(allow_expired)) {
                    err << "starbench run: refused at the bench check: equipment past its calibration due date: "
                        << QString::fromStdString(items)
                        << "; recalibrate it, or --allow-expired-equipment runs anyway and records that it was allowed\n";
                    return kExitRejected;
                }
                expired_event = expiredAllowedEvent(expired);
                out << "warning: " << QString::fromStdString(*expired_event) << "\n";
            }
            setup.choice = bench_options.benchChoice(parser);
            bench = openBench(setup.choice, BenchClock::Virtual, err);
            if (!bench)
                return kExitUsage;
            if (!clearFaultsBeforeTheRun(*bench, parser.isSet(clear_faults), cleared_event, out, err))
                return kExitInterrupted;
            PreparedRun prepared = prepareRun(bench_options.planParameters(parser, *procedure), planInstrumentOf(*bench),
                                              bench->measurement_problem);
            setup.plan = std::move(prepared.plan);
            const DryRunReport &dry = prepared.dry_run;
            if (!dry.ok) {
                printDryRunProblems(dry, err);
                return kExitRejected;
            }
            for (const std::string &warning : dry.warnings)
                out << "warning: " << QString::fromStdString(warning) << "\n";
            const SessionHeader header =
                makeRunHeader(identity, setup.plan,
                              sessionBenchJson(setup.choice, bench->description), setup.run_options);
            setup.session = storage->create(parser.value(out_path).toStdString(), header);
            out << "plan: " << QString::fromStdString(name) << ", " << setup.plan.steps.size() << " steps, "
                << dry.captures << " captures, estimated bench time " << formatDuration(dry.estimated_duration_s)
                << "\n";
            out << "measured from:";
            for (const DryRunPartEstimate &part : dry.parts)
                out << (&part == &dry.parts.front() ? " " : "; ") << QString::fromStdString(procedureName(part.part))
                    << ": " << QString::fromStdString(part.source);
            out << "\n";
        }
    } catch (const std::exception &e) {
        err << "starbench run: " << e.what() << "\n";
        return kExitUsage;
    }

    std::vector<std::pair<std::optional<std::string>, EventLevel>> run_events;
    for (const std::string &text : registry_events)
        run_events.emplace_back(text, EventLevel::Info);
    run_events.emplace_back(cleared_event, EventLevel::Warning);
    run_events.emplace_back(expired_event, EventLevel::Warning);
    for (const auto &[text, level] : run_events) {
        if (!text)
            continue;
        EventRecord event;
        event.timestamp_s = bench->clock->nowS();
        event.utc = utcNow(UtcPrecision::Milliseconds);
        event.level = level;
        event.text = *text;
        setup.session->appendEvents({event});
    }
    out << "bench: " << QString::fromStdString(bench->description) << "\n"
        << "session: " << QString::fromStdString(setup.session->path()) << "\n";
    out.flush();

    ProgressPrinter printer(out, stdoutIsTerminal(), bench->deterministic);
    RunObserver observer;
    observer.progress = [&](const RunProgress &p) { printer.update(p); };
    observer.event = [&](const RunEvent &e) {
        if (const std::optional<QString> line = runEventLine(e))
            printer.message(*line);
    };
    const RunDevices devices = prepareRunDevices(*bench, setup.plan);
    std::optional<Runner> runner;
    runner.emplace(setup.plan, devices, *setup.session, setup.run_options, observer);
    QElapsedTimer wall;
    wall.start();
    RunSummary summary;
    try {
        InterruptGuard guard(runner->control());
        BackgroundRun background(*runner);
        background.start();
        background.join();
        summary = background.summary();  // rethrows what the run threw (SessionError)
    } catch (const std::exception &e) {
        printer.finish();
        err << "starbench run: recording failed: " << e.what() << "\n"
            << "the steps committed so far are in " << QString::fromStdString(setup.session->path()) << "\n";
        return kExitFailed;
    }
    printer.finish();
    const std::string sensor_link = bench && bench->sensor_link_report ? bench->sensor_link_report() : std::string();
    // The analysis reads the plan from the session: the run's copies of it and the bench
    // (a simulator's fixed-pattern maps are tens of megabytes) go before it.
    runner.reset();
    bench.reset();
    setup.plan = Plan{};
    const double wall_s = static_cast<double>(wall.elapsed()) / 1000.0;
    out << "run " << (summary.state == RunState::Finished ? "finished" : "stopped") << ": " << summary.steps_done
        << " steps done, " << summary.steps_skipped << " skipped, " << summary.steps_failed << " failed; bench time "
        << formatDuration(summary.bench_duration_s) << ", wall time " << QString::number(wall_s, 'f', 1) << " s\n";
    if (!sensor_link.empty())
        out << "sensor link: " << QString::fromStdString(sensor_link) << "\n";
    if (summary.state == RunState::Held) {
        err << "starbench run: run held for a person: " << QString::fromStdString(summary.message) << "\n"
            << "the session is kept; once the cause is cleared, continue it with: starbench run --resume "
            << QString::fromStdString(setup.session->path()) << "\n";
        return kExitInterrupted;
    }
    if (summary.state != RunState::Finished) {
        err << "starbench run: " << QString::fromStdString(summary.message) << "\n"
            << "the session is kept; continue it with: starbench run --resume "
            << QString::fromStdString(setup.session->path()) << "\n";
        return kExitInterrupted;
    }
    try {
        setup.session->close();
    } catch (const std::exception &e) {
        err << "starbench run: could not close the session: " << e.what() << "\n";
        return kExitFailed;
    }
    const int code = analyseAndReport(*setup.session, analysis_options, limits, parser.isSet(reference), out, err);
    out << "session closed (SHA-256 " << QString::fromStdString(setup.session->integrity().stored_sha256.substr(0, 16))
        << "...): " << QString::fromStdString(setup.session->path()) << " ("
        << QString::number(static_cast<double>(QFileInfo(QString::fromStdString(setup.session->path())).size()) / 1e6, 'f', 1)
        << " MB)\n";
    // Queued with its closing analysis, so the archive receives both.
    queueClosedSession(QString::fromStdString(setup.session->path()), out, err);
    return code;
}

} // namespace starbench::app
