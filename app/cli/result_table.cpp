#include "app/cli/result_table.h"

#include "app/cli/run_command.h"
#include "core/campaign/part_drift.h"
#include "core/campaign/run_preparation.h"
#include "core/plan/procedure_names.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace starbench::app {
namespace {

constexpr int kValueWidth = 9;
constexpr int kLevelWidth = 5;
constexpr int kIntervalWidth = 19;
constexpr int kTermWidth = 30;

// The table's name for a part of the result (a procedure's name in the result's figures).
QString partLabel(const std::string &part)
{
    if (const std::optional<Procedure> procedure = kProcedureNames.find(part)) {
        switch (*procedure) {
        case Procedure::TeSingle: return QStringLiteral("TE single star");
        case Procedure::TeStatic: return QStringLiteral("TE static pattern");
        case Procedure::Hsfe: return QStringLiteral("HSFE");
        case Procedure::Lsfe: return QStringLiteral("LSFE");
        case Procedure::Sensitivity: return QStringLiteral("Sensitivity");
        case Procedure::Rate: return QStringLiteral("Angular rate");
        case Procedure::Thermal: return QStringLiteral("Thermal");
        case Procedure::Acceptance: break;
        }
    }
    return QString::fromStdString(part);
}

// The widths of the columns that follow their contents: the label column fits the longest
// label (a figure's or a part's row), the unit column the longest unit.
struct TableLayout {
    int label_width = 0;
    int unit_width = 0;
};

TableLayout layoutOf(const std::vector<ResultFigure> &figures, const std::vector<QString> &part_labels)
{
    const auto width = [](const QString &text) { return static_cast<int>(text.size()); };
    TableLayout layout{width(QStringLiteral("quantity")), width(QStringLiteral("unit"))};
    for (const ResultFigure &f : figures) {
        layout.label_width = std::max(layout.label_width, width(QString::fromStdString(f.label)));
        layout.unit_width = std::max(layout.unit_width, width(QString::fromLatin1(f.unit)));
    }
    for (const QString &label : part_labels)
        layout.label_width = std::max(layout.label_width, width(label));
    return layout;
}

std::vector<QString> notAnalysedLabels(const std::vector<PartFailure> &not_analysed)
{
    std::vector<QString> labels;
    for (const PartFailure &f : not_analysed)
        labels.push_back(partLabel(f.part));
    return labels;
}

void printFigureTable(const std::vector<ResultFigure> &figures, const std::vector<SpecificationCheck> &checks,
                      const ReferenceFigures *reference, QTextStream &out,
                      const std::vector<PartFailure> &not_analysed, const TableLayout &layout)
{
    const int label_width = layout.label_width;
    out << QStringLiteral("%1 %2 %3 %4  %5  %6")
               .arg(QStringLiteral("quantity"), -label_width)
               .arg(QStringLiteral("value"), kValueWidth)
               .arg(QStringLiteral("level"), -kLevelWidth)
               .arg(QStringLiteral("unit"), -layout.unit_width)
               .arg(QStringLiteral("95% interval"), -kIntervalWidth)
               .arg(QStringLiteral("ECSS term"), -kTermWidth);
    if (reference)
        out << QStringLiteral(" %1 %2").arg(QStringLiteral("paper"), 7).arg(QStringLiteral("ratio"), 6);
    if (!checks.empty())
        out << QStringLiteral("  %1").arg(QStringLiteral("spec"));
    out << "\n";
    for (const ResultFigure &f : figures) {
        const QString interval =
            f.has_interval ? QStringLiteral("[%1, %2]").arg(f.interval_arcsec.lower, 0, 'f', 4).arg(f.interval_arcsec.upper, 0, 'f', 4)
                           : QString();
        out << QStringLiteral("%1 %2 %3 %4  %5  %6")
                   .arg(QString::fromStdString(f.label), -label_width)
                   .arg(f.value_arcsec, kValueWidth, 'f', 4)
                   .arg(QString::fromUtf8(sigmaLevelSymbol(f.level)), -kLevelWidth)
                   .arg(QString::fromLatin1(f.unit), -layout.unit_width)
                   .arg(interval, -kIntervalWidth)
                   .arg(QString::fromStdString(f.ecss_term), -kTermWidth);
        if (reference) {
            // Like with like: the paper's figure only beside ours at its level.
            const auto it = reference->find(f.quantity);
            if (it != reference->end() && it->second.level == f.level)
                out << QStringLiteral(" %1 %2").arg(it->second.value_arcsec, 7, 'f', 4)
                           .arg(f.value_arcsec / it->second.value_arcsec, 6, 'f', 3);
            else
                out << QString(15, QLatin1Char(' '));
        }
        for (const SpecificationCheck &c : checks)
            if (c.quantity == f.quantity)
                out << (c.at_least ? QStringLiteral("  %1 (%2 %3 %5, at least %4 %5)")
                                          .arg(QLatin1String(c.pass ? "PASS" : "FAIL"), QStringLiteral("limit"))
                                          .arg(c.value_arcsec, 0, 'f', 3)
                                          .arg(c.limit_arcsec)
                                          .arg(QLatin1String(c.unit))
                                    : QStringLiteral("  %1 (%2 %3 against limit %4 %5)")
                                          .arg(QLatin1String(c.pass ? "PASS" : "FAIL"),
                                               QString::fromUtf8(sigmaLevelSymbol(c.level)))
                                          .arg(c.value_arcsec, 0, 'f', 4)
                                          .arg(c.limit_arcsec)
                                          .arg(QLatin1String(c.unit)));
        out << "\n";
    }
    for (const PartFailure &f : not_analysed)
        out << QStringLiteral("%1 %2  NOT ANALYSED: %3\n")
                   .arg(partLabel(f.part), -label_width)
                   .arg(QStringLiteral("-"), kValueWidth)
                   .arg(QString::fromStdString(f.reason));
    // A model-based figure says what it assumed; it was not measured.
    for (const ResultFigure &f : figures)
        if (f.model_based)
            out << "model: " << QString::fromStdString(f.label) << " is not measured: "
                << QString::fromStdString(f.model) << "\n";
}

} // namespace

const ReferenceFigures &paperFigures()
{
    constexpr SigmaLevel k3 = SigmaLevel::Three;
    constexpr SigmaLevel k1 = SigmaLevel::One;
    constexpr SigmaLevel kMixed = SigmaLevel::Mixed;
    static const ReferenceFigures figures{
        {"te_single.x", {0.528, k3}},      {"te_single.y", {0.81, k3}},      {"te_equivalent.x", {0.1467, k3}},
        {"te_equivalent.y", {0.2249, k3}}, {"te_static.x", {0.14, k3}},      {"te_static.y", {0.22, k3}},
        {"te_static.z", {0.85, k3}},       {"hsfe.x", {0.5984, k3}},         {"hsfe.y", {0.6688, k3}},
        {"lsfe.x", {2.23, k1}},            {"lsfe.y", {2.25, k1}},           {"combined.x", {2.37, kMixed}},
        {"combined.y", {2.48, kMixed}},    {"n_star.x", {0.79, kMixed}},     {"n_star.y", {0.83, kMixed}},
    };
    return figures;
}

void applyReferenceConvention(AnalysisOptions &options, bool reference_paper, bool convention_set)
{
    if (reference_paper && !convention_set)
        options.combination_convention = CombinationConvention::Paper;
}

void printResultTable(const std::vector<ResultFigure> &figures, const std::vector<SpecificationCheck> &checks,
                      const ReferenceFigures *reference, QTextStream &out,
                      const std::vector<PartFailure> &not_analysed)
{
    const TableLayout layout = layoutOf(figures, notAnalysedLabels(not_analysed));
    printFigureTable(figures, checks, reference, out, not_analysed, layout);
}

void printSensitivityTable(const SensitivityResult &s, QTextStream &out)
{
    const auto cell = [](double v, int decimals) {
        return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
    };
    out << QStringLiteral("sensitivity: %1 positions; detection probability with its %2 % Wilson interval, NEA "
                          "(1σ) beside the Cramér-Rao bound\n")
               .arg(s.positions)
               .arg(s.magnitudes.empty() ? 95.0 : 100.0 * s.magnitudes.front().interval.level, 0, 'f', 0);
    out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9\n")
               .arg(QStringLiteral("mag"), 6).arg(QStringLiteral("found"), 9).arg(QStringLiteral("P"), 6)
               .arg(QStringLiteral("interval"), 15).arg(QStringLiteral("NEA x px"), 9).arg(QStringLiteral("NEA y px"), 9)
               .arg(QStringLiteral("bound x"), 9).arg(QStringLiteral("bound y"), 9).arg(QStringLiteral("NEA x \""), 9);
    for (const SensitivityAtMagnitude &m : s.magnitudes)
        out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8 %9\n")
                   .arg(m.magnitude, 6, 'f', 2)
                   .arg(QStringLiteral("%1/%2").arg(m.detected).arg(m.trials), 9)
                   .arg(m.detection_probability, 6, 'f', 3)
                   .arg(QStringLiteral("[%1, %2]").arg(m.interval.lower, 0, 'f', 3).arg(m.interval.upper, 0, 'f', 3), 15)
                   .arg(cell(m.nea_x_px, 4), 9).arg(cell(m.nea_y_px, 4), 9)
                   .arg(cell(m.bound_x_px, 4), 9).arg(cell(m.bound_y_px, 4), 9)
                   .arg(cell(m.nea_x_arcsec, 3), 9);
    out << "limiting magnitude at detection " << s.detection_probability << ": "
        << (s.limiting_magnitude ? QString::number(*s.limiting_magnitude, 'f', 3) : QStringLiteral("not within the ladder"))
        << " (" << QString::fromStdString(s.limiting_note) << ")\n";
}

void printRateTable(const RateResult &r, QTextStream &out)
{
    const auto cell = [](double v, int decimals) {
        return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
    };
    out << QStringLiteral("rate: error against the table's readback at each time tag, arcsec; noise 3σ about the "
                          "fitted motion\n");
    out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
               .arg(QStringLiteral("axis"), -8).arg(QStringLiteral("deg/s"), 7).arg(QStringLiteral("tracked"), 9)
               .arg(QStringLiteral("mean x"), 9).arg(QStringLiteral("mean y"), 9).arg(QStringLiteral("lag"), 9)
               .arg(QStringLiteral("noise x"), 9).arg(QStringLiteral("noise y"), 9);
    for (const RateAtAxis &a : r.rates)
        out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
                   .arg(QString::fromStdString(a.axis), -8)
                   .arg(a.rate_deg_s, 7, 'g', 4)
                   .arg(QStringLiteral("%1/%2").arg(a.valid).arg(a.samples), 9)
                   .arg(cell(a.mean_x_arcsec, 3), 9).arg(cell(a.mean_y_arcsec, 3), 9)
                   .arg(cell(a.mean_lag_arcsec, 3), 9)
                   .arg(cell(a.noise_x_arcsec, 3), 9).arg(cell(a.noise_y_arcsec, 3), 9);
    if (std::isfinite(r.lag_ms))
        out << QStringLiteral("lag (time-tag offset and latency): %1 ms, %2 % interval [%3, %4] ms\n")
                   .arg(r.lag_ms, 0, 'f', 3)
                   .arg(100.0 * r.lag_interval_ms.level, 0, 'f', 0)
                   .arg(r.lag_interval_ms.lower, 0, 'f', 3)
                   .arg(r.lag_interval_ms.upper, 0, 'f', 3);
    else
        out << "lag: not estimated\n";
    for (const RateTrackingLoss &t : r.tracking)
        out << QStringLiteral("tracking (valid share below %1) about %2: %3\n")
                   .arg(r.tracking_threshold)
                   .arg(QString::fromStdString(t.axis), QString::fromStdString(t.note));
}

void printThermalTable(const ThermalResult &t, QTextStream &out)
{
    const auto cell = [](double v, int decimals) {
        return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
    };
    out << QStringLiteral("thermal: %1 plateaus, %2 positions; bias against the sensor's temperature "
                          "(thermo-elastic error), T0 = %3 °C\n")
               .arg(t.plateaus.size())
               .arg(t.positions)
               .arg(t.reference_temperature_c, 0, 'f', 2);
    out << QStringLiteral("%1 %2 %3 %4 %5 %6\n")
               .arg(QStringLiteral("plateau"), 7).arg(QStringLiteral("set °C"), 8).arg(QStringLiteral("sensor °C"), 10)
               .arg(QStringLiteral("leg"), 5).arg(QStringLiteral("bias x \""), 9).arg(QStringLiteral("bias y \""), 9);
    for (const ThermalPlateau &p : t.plateaus)
        out << QStringLiteral("%1 %2 %3 %4 %5 %6\n")
                   .arg(p.plateau, 7)
                   .arg(p.setpoint_c, 8, 'f', 2)
                   .arg(p.sensor_temperature_c, 10, 'f', 3)
                   .arg(QLatin1String(p.down_leg ? "down" : "up"), 5)
                   .arg(p.bias_x_arcsec, 9, 'f', 3)
                   .arg(p.bias_y_arcsec, 9, 'f', 3);
    for (const auto &[name, a] : {std::pair<const char *, const ThermalAxis *>{"x", &t.x}, {"y", &t.y}})
        out << QStringLiteral("%1: coefficient %2 arcsec/°C [%3, %4] (linear, rms %5\"); quadratic slope %6 "
                              "arcsec/°C, curvature %7 arcsec/°C² (rms %8\"); hysteresis %9 arcsec [%10, %11]\n")
                   .arg(QLatin1String(name))
                   .arg(cell(a->coefficient_arcsec_per_c, 4), cell(a->coefficient_interval.lower, 4),
                        cell(a->coefficient_interval.upper, 4), cell(a->linear_rms_arcsec, 3),
                        cell(a->quadratic_slope_arcsec_per_c, 4), cell(a->quadratic_arcsec_per_c2, 5),
                        cell(a->quadratic_rms_arcsec, 3), cell(a->hysteresis_arcsec, 3))
                   .arg(cell(a->hysteresis_interval.lower, 3), cell(a->hysteresis_interval.upper, 3));
}

void printResult(const CampaignResult &result, const ReferenceFigures *reference, QTextStream &out)
{
    if (result.budget)
        out << (result.options.combination_convention == CombinationConvention::Paper
                    ? QStringLiteral("combination: the paper's convention (combination.convention=paper): 3σ TE and "
                                     "HSFE with the 1σ LSFE of formula 12; its figures are of a mixed level\n")
                    : QStringLiteral("combination: every term at 3σ (combination.convention=3sigma; the LSFE as "
                                     "3 × formula 12)\n"));
    const std::vector<ResultFigure> figures = resultFigures(result);
    const std::vector<PartCompleteness> incomplete = incompleteParts(result);
    // The rows of the invalid parts below the table line up with it.
    std::vector<QString> part_labels = notAnalysedLabels(result.not_analysed);
    for (const PartCompleteness &part : incomplete)
        part_labels.push_back(partLabel(part.part));
    const TableLayout layout = layoutOf(figures, part_labels);
    printFigureTable(figures, result.checks, reference, out, result.not_analysed, layout);
    if (result.sensitivity)
        printSensitivityTable(*result.sensitivity, out);
    if (result.rate)
        printRateTable(*result.rate, out);
    if (result.thermal)
        printThermalTable(*result.thermal, out);
    // A part with too few valid steps: a row of the table, beside its figures, not only a note.
    for (const PartCompleteness &part : incomplete)
        out << QStringLiteral("%1 %2  INVALID: %3 of %4 steps valid (%5 %, below the %6 % a valid part needs)\n")
                   .arg(partLabel(part.part), -layout.label_width)
                   .arg(QStringLiteral("-"), kValueWidth)
                   .arg(part.done)
                   .arg(part.planned)
                   .arg(100.0 * part.share(), 0, 'f', 1)
                   .arg(100.0 * result.options.min_valid_share, 0, 'f', 0);
    for (const auto &[part, use] :
         {std::pair{"TE single star", &result.te_reference}, std::pair{"TE static pattern", &result.te_static_reference},
          std::pair{"HSFE", &result.hsfe_reference}, std::pair{"LSFE", &result.lsfe_reference}})
        if (*use)
            out << "table reference: " << part << ": " << QString::fromStdString((*use)->describe()) << "\n";
    for (const PartDrift &drift : result.drift)
        out << "drift: " << QString::fromStdString(driftSummary(drift, result.pixel_angle_arcsec)) << "\n";
    // A warning is a note that asks to be read: it is not prefixed as one.
    for (const std::string &note : result.notes)
        out << (note.rfind("warning: ", 0) == 0 ? "" : "note: ") << QString::fromStdString(note) << "\n";
    for (const PartCompleteness &part : incomplete)
        out << "INCOMPLETE: " << QString::fromStdString(part.part) << ": " << part.done << " of " << part.planned
            << " steps done (" << QString::number(100.0 * part.share(), 'f', 1) << " %, a valid part needs "
            << QString::number(100.0 * result.options.min_valid_share, 'f', 0) << " %)\n";
    for (const PartFailure &f : result.not_analysed)
        out << "INCOMPLETE: " << QString::fromStdString(f.part) << ": not analysed, its figures are missing\n";
    const UnitVerdict verdict = unitVerdictOf(result);
    out << "unit verdict: " << QString::fromStdString(unitVerdictName(verdict))
        << (verdict == UnitVerdict::NoLimits ? " (no specification limits were given)" : "") << "\n";
}

int resultExitCode(const CampaignResult &result)
{
    switch (unitVerdictOf(result)) {
    case UnitVerdict::Fail:
        return kExitSpecFailed;
    case UnitVerdict::Incomplete:
        return kExitIncomplete;
    case UnitVerdict::Pass:
    case UnitVerdict::NoLimits:
        break;
    }
    return kExitOk;
}

} // namespace starbench::app
