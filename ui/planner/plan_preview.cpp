#include "ui/planner/plan_preview.h"

#include <QCoreApplication>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <exception>

namespace starbench::ui {
namespace {
constexpr std::size_t kProblemsShown = 5;

QString trPreview(const char *text, int n = -1)
{
    return QCoreApplication::translate("PlanPreview", text, nullptr, n);
}
} // namespace

PlanPreview computePlanPreview(const PlanParameters &parameters, const PlanInstrument &instrument)
{
    PlanPreview preview;
    try {
        auto plan = std::make_shared<Plan>(buildPlan(parameters, instrument));
        preview.report = dryRun(*plan);
        preview.coverage = lsfeCoverage(*plan, kCoverageCells, kCoverageCells);
        preview.plan = std::move(plan);
    } catch (const std::exception &e) {
        preview.error = QString::fromUtf8(e.what());
    }
    return preview;
}

long long plannedPositions(const PlanParameters &parameters)
{
    long long positions = 0;
    for (Procedure part : partsOf(parameters)) {
        if (part == Procedure::TeSingle)
            positions += parameters.te_single.positions;
        else if (part == Procedure::Hsfe)
            positions += 6LL * parameters.hsfe.steps_per_route;
        else if (part == Procedure::Lsfe)
            positions += parameters.lsfe.positions;
        else if (part == Procedure::Sensitivity)
            positions += parameters.sensitivity.positions;
        else if (part == Procedure::Rate)  // one sweep (or more) per rate and axis
            positions += static_cast<long long>(parameters.rate.rates_deg_s.size() * parameters.rate.axes.size());
        else if (part == Procedure::Thermal)
            positions += parameters.thermal.positions;
    }
    return positions;
}

QString durationText(double seconds)
{
    const long long total = std::llround(std::max(seconds, 0.0));
    const long long h = total / 3600;
    const long long min = (total % 3600) / 60;
    const long long s = total % 60;
    if (h > 0)
        return trPreview("%1 h %2 min %3 s").arg(h).arg(min).arg(s);
    if (min > 0)
        return trPreview("%1 min %2 s").arg(min).arg(s);
    return trPreview("%1 s").arg(s);
}

QString dryRunSummary(const PlanPreview &preview)
{
    if (!preview.error.isEmpty())
        return trPreview("rejected: %1").arg(preview.error);
    if (!preview.plan)
        return trPreview("no plan");
    const DryRunReport &r = preview.report;
    QStringList lines;
    lines << (r.ok ? trPreview("passes") : trPreview("rejected: %n problem(s)", static_cast<int>(r.problems.size())));
    for (std::size_t i = 0; i < r.problems.size() && i < kProblemsShown; ++i)
        lines << QStringLiteral("  • ") + QString::fromStdString(r.problems[i].message);
    if (r.problems.size() > kProblemsShown)
        lines << trPreview("  … and %1 more").arg(r.problems.size() - kProblemsShown);
    for (const std::string &warning : r.warnings)
        lines << trPreview("warning: %1").arg(QString::fromStdString(warning));
    lines << trPreview("duration %1, travel %2°, %3 steps, %4 captures")
                 .arg(durationText(r.estimated_duration_s))
                 .arg(r.travel_deg, 0, 'f', 1)
                 .arg(preview.plan->steps.size())
                 .arg(r.captures);
    return lines.join(QLatin1Char('\n'));
}

} // namespace starbench::ui
