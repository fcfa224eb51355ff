#include "app/cli/plan_command.h"

#include "core/campaign/run_preparation.h"
#include "core/plan/procedure_names.h"
#include "hal/files/atomic_write.h"

#include "app/cli/bench_options.h"
#include "app/cli/progress_printer.h"
#include "app/cli/run_command.h"

#include <QCommandLineParser>
#include <QFile>
#include <algorithm>
#include <cmath>

namespace starbench::app {
namespace {

// The magnitude ladder of a plan with the sensitivity part: its rungs and, per field
// position, where the star is and how many captures each rung takes.
void printSensitivityLadder(const Plan &plan, QTextStream &out)
{
    const std::vector<Procedure> parts = partsOf(plan.parameters);
    if (std::find(parts.begin(), parts.end(), Procedure::Sensitivity) == parts.end())
        return;
    const SensitivityParameters &s = plan.parameters.sensitivity;
    const std::vector<double> magnitudes = sensitivityMagnitudes(s);
    out << "  magnitude ladder: " << magnitudes.size() << " magnitudes " << s.magnitude_min << " .. "
        << magnitudes.back() << " in " << s.magnitude_step << ", K = " << s.captures << " captures each\n";
    const PlanInstrument &in = plan.instrument;
    if (in.star_magnitude_min && in.star_magnitude_max)
        out << "  star simulator range: " << *in.star_magnitude_min << " .. " << *in.star_magnitude_max
            << " (stated by " << QString::fromStdString(in.star_magnitude_range_source) << ")\n";
    else
        out << "  star simulator range: not stated (the ladder is not checked against one)\n";
    int position = 0;
    double last_x = NAN, last_y = NAN;
    for (const PlanStep &step : plan.steps) {
        if (step.part != Procedure::Sensitivity || (step.expected_x_px == last_x && step.expected_y_px == last_y))
            continue;
        last_x = step.expected_x_px;
        last_y = step.expected_y_px;
        out << QStringLiteral("  position %1: pixel (%2, %3), table (%4, %5) deg\n")
                   .arg(position++)
                   .arg(step.expected_x_px, 0, 'f', 1)
                   .arg(step.expected_y_px, 0, 'f', 1)
                   .arg(step.target.rotation_deg, 0, 'f', 4)
                   .arg(step.target.tilt_deg, 0, 'f', 4);
    }
}

// The rate sweeps of a plan with the rate part: per axis and rate, the crossings, the
// samples and the sweep's extent.
void printRateSweeps(const Plan &plan, QTextStream &out)
{
    const std::vector<Procedure> parts = partsOf(plan.parameters);
    if (std::find(parts.begin(), parts.end(), Procedure::Rate) == parts.end())
        return;
    const RateParameters &r = plan.parameters.rate;
    out << "  rate sweeps: " << r.rates_deg_s.size() << " rates x " << r.axes.size() << " axes, " << r.samples
        << " samples each, within " << r.field_fraction << " of the field\n";
    for (std::size_t i = 0; i < plan.steps.size();) {
        const PlanStep &first = plan.steps[i];
        if (first.part != Procedure::Rate || !first.hasRate()) {
            ++i;
            continue;
        }
        int crossings = 0, samples = 0;
        std::size_t j = i;
        for (; j < plan.steps.size() && plan.steps[j].hasRate() && plan.steps[j].rate_axis == first.rate_axis
               && plan.steps[j].rate_deg_s == first.rate_deg_s;
             ++j) {
            ++crossings;
            samples += plan.steps[j].captures;
        }
        out << QStringLiteral("  %1 %2 deg/s: %3 crossing(s), %4 samples, table (%5, %6) -> (%7, %8) deg\n")
                   .arg(QString::fromStdString(rateAxisName(first.rate_axis)), -7)
                   .arg(first.rate_deg_s, 0, 'g', 4)
                   .arg(crossings)
                   .arg(samples)
                   .arg(first.target.rotation_deg, 0, 'f', 3)
                   .arg(first.target.tilt_deg, 0, 'f', 3)
                   .arg(first.sweep_end.rotation_deg, 0, 'f', 3)
                   .arg(first.sweep_end.tilt_deg, 0, 'f', 3);
        i = j;
    }
}

// The thermal profile of a plan with the thermal part: the plateaus with their estimated
// settling, the settle criterion, and the field positions measured at each.
void printThermalProfile(const Plan &plan, QTextStream &out)
{
    const std::vector<Procedure> parts = partsOf(plan.parameters);
    if (std::find(parts.begin(), parts.end(), Procedure::Thermal) == parts.end())
        return;
    const ThermalParameters &t = plan.parameters.thermal;
    out << "  thermal profile: " << t.setpoints_c.size() << " plateaus, settled when below " << t.settle_rate_c_per_min
        << " degC/min for " << t.settle_hold_s << " s (sampled every " << t.settle_interval_s << " s, timeout "
        << formatDuration(t.settle_timeout_s) << "), K = " << t.captures << " captures per position\n";
    double previous_c = NAN;
    for (std::size_t i = 0; i < t.setpoints_c.size(); ++i) {
        const double change_c = std::isnan(previous_c) ? 0.0 : t.setpoints_c[i] - previous_c;
        out << QStringLiteral("  plateau %1: %2 degC, settling about %3\n")
                   .arg(i)
                   .arg(t.setpoints_c[i], 0, 'f', 2)
                   .arg(formatDuration(thermalSettleEstimateS(change_c, t, plan.instrument)));
        previous_c = t.setpoints_c[i];
    }
    int position = 0;
    for (const PlanStep &step : plan.steps) {
        if (step.part != Procedure::Thermal || step.plateau != 0)
            continue;
        out << QStringLiteral("  position %1: pixel (%2, %3), table (%4, %5) deg\n")
                   .arg(position++)
                   .arg(step.expected_x_px, 0, 'f', 1)
                   .arg(step.expected_y_px, 0, 'f', 1)
                   .arg(step.target.rotation_deg, 0, 'f', 4)
                   .arg(step.target.tilt_deg, 0, 'f', 4);
    }
}

void printDryRun(const Plan &plan, const DryRunReport &report, QTextStream &out)
{
    out << "plan " << QString::fromStdString(procedureName(plan.parameters.procedure)) << ", seed "
        << plan.parameters.seed << ": " << plan.steps.size() << " steps, " << report.captures << " captures\n";
    for (const DryRunPartEstimate &part : report.parts)
        out << QStringLiteral("  %1 %2 steps %3 captures  %4  (%5)\n")
                   .arg(QString::fromStdString(procedureName(part.part)), -11)
                   .arg(part.steps, 6)
                   .arg(part.captures, 9)
                   .arg(formatDuration(part.duration_s), QString::fromStdString(part.source));
    for (const VisitOrderSummary &o : plan.ordering)
        out << "  visit order, " << QString::fromStdString(procedureName(o.part)) << ": travel "
            << QString::number(o.generated_travel_deg, 'f', 1) << " -> " << QString::number(o.ordered_travel_deg, 'f', 1)
            << " deg, moves " << formatDuration(o.generated_move_time_s) << " -> "
            << formatDuration(o.ordered_move_time_s) << "\n";
    printSensitivityLadder(plan, out);
    printRateSweeps(plan, out);
    printThermalProfile(plan, out);
    out << "estimated bench time " << formatDuration(report.estimated_duration_s) << ", travel "
        << QString::number(report.travel_deg, 'f', 1) << " deg\n";
    for (const std::string &w : report.warnings)
        out << "warning: " << QString::fromStdString(w) << "\n";
    for (const DryRunProblem &p : report.problems)
        out << "problem: " << QString::fromStdString(p.message) << "\n";
    out << (report.ok ? "dry run: OK, the plan may run\n" : "dry run: REJECTED, the plan cannot run\n");
}

} // namespace

int runPlanCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Builds the plan of a procedure for a bench and checks it without moving anything.\n"
        "Exit codes: 0 the plan may run, 2 bad input, 3 rejected by the dry run."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("procedure"), QStringLiteral("te-static, te-single, hsfe, lsfe, acceptance, sensitivity, rate, thermal"));
    BenchOptions bench_options;
    bench_options.addTo(parser);
    const QCommandLineOption dry_run(QStringLiteral("dry-run"), QStringLiteral("Check limits and estimate the duration (always done)."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the dry run as JSON."));
    const QCommandLineOption out_path(QStringLiteral("out"), QStringLiteral("Write the plan as JSON to FILE."),
                                      QStringLiteral("FILE"));
    const QCommandLineOption list_params(QStringLiteral("list-params"), QStringLiteral("List the plan parameters and their defaults."));
    parser.addOptions({dry_run, json, out_path, list_params});
    if (!parser.parse(arguments)) {
        err << "starbench plan: " << parser.errorText() << "\n";
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << parser.helpText();
        return kExitOk;
    }
    if (parser.isSet(list_params)) {
        for (const QString &line : describePlanParameters(PlanParameters{}))
            out << line << "\n";
        return kExitOk;
    }
    try {
        if (parser.positionalArguments().size() != 1)
            throw std::invalid_argument("give one procedure: " + kProcedureNames.known());
        const std::string name = parser.positionalArguments().front().toStdString();
        const std::optional<Procedure> procedure = kProcedureNames.parse(name, "procedure");
        const BenchChoice choice = bench_options.benchChoice(parser);
        std::optional<hal::Bench> bench = openBench(choice, BenchClock::Virtual, err);
        if (!bench)
            return kExitUsage;
        const PreparedRun prepared = prepareRun(bench_options.planParameters(parser, *procedure),
                                                planInstrumentOf(*bench), bench->measurement_problem);
        const Plan &plan = prepared.plan;
        const DryRunReport &report = prepared.dry_run;
        if (parser.isSet(json))
            out << QString::fromStdString(dryRunToJson(report)) << "\n";
        else
            printDryRun(plan, report, out);
        if (parser.isSet(out_path)) {
            try {
                files::writeFileAtomically(parser.value(out_path).toStdString(), planToJson(plan));
            } catch (const files::FileWriteError &e) {
                err << "starbench plan: " << e.what() << "\n";
                return kExitFailed;
            }
        }
        return report.ok ? kExitOk : kExitRejected;
    } catch (const std::exception &e) {
        err << "starbench plan: " << e.what() << "\n";
        return kExitUsage;
    }
}

} // namespace starbench::app
