#include "app/cli/result_table.h"

#include "app/cli/run_command.h"
#include "core/campaign/test_run.h"

#include <cmath>

namespace starbench::app {
namespace {

// The table's name for a part of the result.
QString partLabel(const std::string &part)
{
    if (part == "te-single")
        return QStringLiteral("TE single star");
    if (part == "te-static")
        return QStringLiteral("TE static pattern");
    if (part == "hsfe")
        return QStringLiteral("HSFE");
    if (part == "lsfe")
        return QStringLiteral("LSFE");
    return QString::fromStdString(part);
}

} // namespace

const std::map<std::string, double> &paperFigures()
{
    static const std::map<std::string, double> figures{
        {"te_single.x", 0.528},   {"te_single.y", 0.81},    {"te_equivalent.x", 0.1467}, {"te_equivalent.y", 0.2249},
        {"te_static.x", 0.14},    {"te_static.y", 0.22},    {"te_static.z", 0.85},       {"hsfe.x", 0.5984},
        {"hsfe.y", 0.6688},       {"lsfe.x", 2.23},         {"lsfe.y", 2.25},            {"combined.x", 2.37},
        {"combined.y", 2.48},     {"n_star.x", 0.79},       {"n_star.y", 0.83},
    };
    return figures;
}

void printResultTable(const std::vector<ResultFigure> &figures, const std::vector<SpecificationCheck> &checks,
                      const std::map<std::string, double> *reference, QTextStream &out,
                      const std::vector<PartFailure> &not_analysed)
{
    out << QStringLiteral("%1 %2  %3  %4").arg(QStringLiteral("quantity"), -24).arg(QStringLiteral("arcsec"), 9)
               .arg(QStringLiteral("95% interval"), -19).arg(QStringLiteral("ECSS term"), -25);
    if (reference)
        out << QStringLiteral(" %1 %2").arg(QStringLiteral("paper"), 7).arg(QStringLiteral("ratio"), 6);
    if (!checks.empty())
        out << QStringLiteral("  %1").arg(QStringLiteral("spec"));
    out << "\n";
    for (const ResultFigure &f : figures) {
        const QString interval =
            f.has_interval ? QStringLiteral("[%1, %2]").arg(f.interval_arcsec.lower, 0, 'f', 4).arg(f.interval_arcsec.upper, 0, 'f', 4)
                           : QString();
        out << QStringLiteral("%1 %2  %3  %4")
                   .arg(QString::fromStdString(f.label), -24)
                   .arg(f.value_arcsec, 9, 'f', 4)
                   .arg(interval, -19)
                   .arg(QString::fromStdString(f.ecss_term), -25);
        if (reference) {
            const auto it = reference->find(f.quantity);
            if (it != reference->end())
                out << QStringLiteral(" %1 %2").arg(it->second, 7, 'f', 4).arg(f.value_arcsec / it->second, 6, 'f', 3);
            else
                out << QString(15, QLatin1Char(' '));
        }
        for (const SpecificationCheck &c : checks)
            if (c.quantity == f.quantity)
                out << QStringLiteral("  %1 (limit %2)").arg(QLatin1String(c.pass ? "PASS" : "FAIL")).arg(c.limit_arcsec);
        out << "\n";
    }
    for (const PartFailure &f : not_analysed)
        out << QStringLiteral("%1 %2  NOT ANALYSED: %3\n")
                   .arg(partLabel(f.part), -24)
                   .arg(QStringLiteral("-"), 9)
                   .arg(QString::fromStdString(f.reason));
}

void printResult(const CampaignResult &result, const std::map<std::string, double> *reference, QTextStream &out)
{
    printResultTable(resultFigures(result), result.checks, reference, out, result.not_analysed);
    for (const std::string &note : result.notes)
        out << "note: " << QString::fromStdString(note) << "\n";
    for (const PartCompleteness &part : incompleteParts(result))
        out << "INCOMPLETE: " << QString::fromStdString(part.part) << ": " << part.done << " of " << part.planned
            << " steps done (" << QString::number(100.0 * part.share(), 'f', 1) << " %, a valid part needs "
            << QString::number(100.0 * result.options.min_valid_share, 'f', 0) << " %)\n";
    for (const PartFailure &f : result.not_analysed)
        out << "INCOMPLETE: " << QString::fromStdString(f.part) << ": not analysed, its figures are missing\n";
}

int resultExitCode(const CampaignResult &result)
{
    if (anySpecificationFails(result))
        return kExitSpecFailed;
    return resultIsIncomplete(result) ? kExitIncomplete : kExitOk;
}

} // namespace starbench::app
