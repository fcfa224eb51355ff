#include "ui/report/report_model.h"

#include "core/campaign/analysis_options.h"
#include "core/plan/plan.h"
#include "core/session/equipment_trace.h"
#include "core/session/operator_sign_in.h"
#include "core/units/utc_time.h"
#include "ui/plots/environment_plot.h"
#include "ui/report/report_format.h"

#include <QDate>
#include <QDateTime>
#include <QStringList>
#include <algorithm>
#include <limits>

namespace starbench::ui {
namespace {

QString text(const std::string &s) { return QString::fromStdString(s); }
QString orUnknown(const std::string &s) { return s.empty() ? QStringLiteral("(not given)") : text(s); }

// "acceptance, including sensitivity": an acceptance run names the parts it included
// (acceptance.include) beyond the method's four, as the result's parts list them.
QString procedureText(const ReportInput &input)
{
    QString procedure = orUnknown(input.header.procedure);
    if (input.header.procedure != procedureName(Procedure::Acceptance))
        return procedure;
    const std::vector<Procedure> method = partsOf(Procedure::Acceptance);
    QStringList included;
    for (const PartCompleteness &part : input.result.completeness) {
        const std::optional<Procedure> p = procedureFromName(part.part);
        if (p && std::find(method.begin(), method.end(), *p) == method.end())
            included << text(part.part);
    }
    return included.isEmpty() ? procedure : procedure + QStringLiteral(", including ") + included.join(QStringLiteral(", "));
}

ReportParagraph integrityBanner(const SessionIntegrity &integrity)
{
    if (!integrity.closed && !integrity.problem.empty())
        return {QStringLiteral("Session OPEN and NOT VERIFIED: %1. Results come from data that may have been changed "
                               "or lost.")
                    .arg(text(integrity.problem)),
                ReportTone::Bad, true};
    if (!integrity.closed)
        return {QStringLiteral("Session OPEN: the run was not closed, so its raw data carries no digest and may "
                               "still change. Results are provisional."),
                ReportTone::Caution, true};
    if (integrity.verified)
        return {QStringLiteral("Raw data VERIFIED: the stored SHA-256 digest matches the raw data (%1).")
                    .arg(text(integrity.stored_sha256)),
                ReportTone::Good, true};
    QString problem = integrity.problem.empty() ? QStringLiteral("the digest does not match") : text(integrity.problem);
    return {QStringLiteral("Raw data NOT VERIFIED: %1. Stored digest %2, computed %3.")
                .arg(problem, orUnknown(integrity.stored_sha256), orUnknown(integrity.computed_sha256)),
            ReportTone::Bad, true};
}

// The parts that could not be analysed, prominently: their figures are missing from the
// sections below, and the result is incomplete.
void addNotAnalysed(const CampaignResult &result, ReportSection &section)
{
    if (result.not_analysed.empty())
        return;
    section.addParagraph(ReportParagraph{
        QStringLiteral("INCOMPLETE: %1 of the result could not be analysed; the other parts keep their figures.")
            .arg(result.not_analysed.size() == 1 ? QStringLiteral("1 part")
                                                 : QStringLiteral("%1 parts").arg(result.not_analysed.size())),
        ReportTone::Bad, true});
    ReportTable table{QStringLiteral("Parts not analysed"), {QStringLiteral("Part"), QStringLiteral("Reason")}, {}};
    for (const PartFailure &f : result.not_analysed)
        table.rows.push_back({{text(f.part), ReportTone::Bad}, {text(f.reason)}});
    section.addTable(std::move(table));
}

// The parts whose share of valid steps is below parts.min_valid_share, prominently: their
// figures stand on too few steps, and the result is incomplete.
void addInvalidParts(const CampaignResult &result, ReportSection &section)
{
    const std::vector<PartCompleteness> invalid = incompleteParts(result);
    if (invalid.empty())
        return;
    section.addParagraph(ReportParagraph{
        QStringLiteral("INVALID: too few valid steps in %1 of the result (a valid part needs %2 % of its "
                       "planned steps); its figures are not a measurement of the unit.")
            .arg(invalid.size() == 1 ? QStringLiteral("1 part") : QStringLiteral("%1 parts").arg(invalid.size()))
            .arg(100.0 * result.options.min_valid_share, 0, 'f', 0),
        ReportTone::Bad, true});
    ReportTable table{QStringLiteral("Parts invalid"),
                      {QStringLiteral("Part"), QStringLiteral("Valid steps"), QStringLiteral("Planned steps"),
                       QStringLiteral("Share")},
                      {}};
    for (const PartCompleteness &p : invalid)
        table.rows.push_back({{text(p.part), ReportTone::Bad},
                              {QString::number(p.done)},
                              {QString::number(p.planned)},
                              {QStringLiteral("%1 %").arg(100.0 * p.share(), 0, 'f', 1), ReportTone::Bad}});
    section.addTable(std::move(table));
}

// The unit's overall verdict, first on the first page: what a reader of the report looks
// for before any figure.
ReportParagraph unitVerdictBanner(const ReportInput &input)
{
    const UnitVerdict verdict = unitVerdictOf(input.result);
    const QString unit = QStringLiteral("%1 %2").arg(text(input.header.identity.uut_model), text(input.header.identity.uut_serial)).trimmed();
    const QString prefix = unit.isEmpty() ? QStringLiteral("Unit verdict") : QStringLiteral("Unit %1 verdict").arg(unit);
    switch (verdict) {
    case UnitVerdict::Pass:
        return {QStringLiteral("%1: PASS.").arg(prefix), ReportTone::Good, true};
    case UnitVerdict::Fail:
        return {QStringLiteral("%1: FAIL.").arg(prefix), ReportTone::Bad, true};
    case UnitVerdict::Incomplete:
        return {QStringLiteral("%1: INCOMPLETE. A part the plan asked for is missing, so the unit has not passed.").arg(prefix),
                ReportTone::Bad, true};
    case UnitVerdict::NoLimits:
        break;
    }
    return {QStringLiteral("%1: NO VERDICT. No specification limits were given.").arg(prefix),
            ReportTone::Normal, true};
}

ReportSection summarySection(const ReportInput &input)
{
    ReportSection section{QStringLiteral("Summary"), {}};
    section.addParagraph(unitVerdictBanner(input));
    section.addParagraph(integrityBanner(input.integrity));
    const auto &checks = input.result.checks;
    if (!checks.empty()) {  // without checks the verdict above says that none was asked for
        const auto failed = std::count_if(checks.begin(), checks.end(), [](const auto &c) { return !c.pass; });
        section.addParagraph(
            failed == 0 ? ReportParagraph{QStringLiteral("All %1 specification checks PASS.").arg(checks.size()),
                                          ReportTone::Good, true}
                        : ReportParagraph{QStringLiteral("%1 of %2 specification checks FAIL.").arg(failed).arg(checks.size()),
                                          ReportTone::Bad, true});
        ReportTable table{QStringLiteral("Specification checks (3σ limits, each compared with the figure's 3σ value; "
                                         "a bias's size with its limit)"),
                          {QStringLiteral("Quantity"), QStringLiteral("ECSS term"), QStringLiteral("Value compared (arcsec)"),
                           QStringLiteral("Level"), QStringLiteral("Limit (arcsec)"), QStringLiteral("Result")},
                          {}};
        for (const SpecificationCheck &c : checks)
            table.rows.push_back({{text(c.quantity)}, {text(c.ecss_term)}, {formatArcsec(c.value_arcsec)},
                                  {sigmaLevelLabel(c.level)}, {formatArcsec(c.limit_arcsec)},
                                  {checkVerdict(c), c.pass ? ReportTone::Good : ReportTone::Bad}});
        section.addTable(std::move(table));
    }
    addNotAnalysed(input.result, section);
    addInvalidParts(input.result, section);
    return section;
}

ReportSection identificationSection(const ReportInput &input, const QDate &report_date)
{
    const SessionIdentity &id = input.header.identity;
    ReportSection section{QStringLiteral("Identification"), {}};
    section.addTable(ReportTable{
        QString(),
        {QStringLiteral("Item"), QStringLiteral("Value")},
        {{{QStringLiteral("Procedure")}, {procedureText(input)}},
         {{QStringLiteral("Operator")}, {orUnknown(id.operator_name)}},
         {{QStringLiteral("UUT model")}, {orUnknown(id.uut_model)}},
         {{QStringLiteral("UUT serial")}, {orUnknown(id.uut_serial)}},
         {{QStringLiteral("UUT firmware")}, {orUnknown(id.uut_firmware)}},
         {{QStringLiteral("StarBench version")}, {orUnknown(id.software_version)}},
         {{QStringLiteral("Session created (UTC)")}, {orUnknown(id.created_utc)}}}});
    // Each item with what the run recorded of it: the registry's certificate of an item named
    // by its entry, and an expiry that --allow-expired-equipment allowed.
    ReportTable equipment{QStringLiteral("Equipment"),
                          {QStringLiteral("Equipment"), QStringLiteral("Serial"), QStringLiteral("Certificate"),
                           QStringLiteral("Calibration due"), QStringLiteral("Calibration status")},
                          {}};
    bool any_allowed = false;
    for (const EquipmentTrace &t : traceEquipment(id.equipment, input.events)) {
        const CalibratedEquipment &e = t.item;
        const QDate due = QDate::fromString(text(e.calibration_due), Qt::ISODate);
        ReportCell status{QStringLiteral("valid"), ReportTone::Good};
        if (t.expired_allowed)
            status = {QStringLiteral("EXPIRED at the run, allowed (--allow-expired-equipment)"), ReportTone::Bad};
        else if (!due.isValid())
            status = {QStringLiteral("due date not readable"), ReportTone::Caution};
        else if (due < report_date)
            status = {QStringLiteral("OVERDUE"), ReportTone::Bad};
        any_allowed = any_allowed || t.expired_allowed;
        const ReportCell certificate = t.certificate.empty()
                                           ? ReportCell{QStringLiteral("(not from the registry)")}
                                           : ReportCell{text(t.certificate)};
        equipment.rows.push_back(
            {{orUnknown(e.name)}, {orUnknown(e.serial)}, certificate, {orUnknown(e.calibration_due)}, status});
    }
    if (equipment.rows.empty())
        section.addParagraph(ReportParagraph{QStringLiteral("No calibrated equipment is recorded."), ReportTone::Caution});
    else
        section.addTable(std::move(equipment));
    if (any_allowed)
        section.addParagraph(ReportParagraph{
            QStringLiteral("Equipment past its calibration due date was used: the bench check refused it and "
                           "the run was allowed with --allow-expired-equipment."),
            ReportTone::Bad});
    return section;
}

struct Stats {
    double min = std::numeric_limits<double>::infinity();
    double max = -std::numeric_limits<double>::infinity();
    double sum = 0.0;
    void add(double v)
    {
        min = std::min(min, v);
        max = std::max(max, v);
        sum += v;
    }
};

ReportSection environmentSection(const ReportInput &input)
{
    ReportSection section{QStringLiteral("Lab conditions"), {}};
    const auto &readings = input.environment;
    if (readings.empty()) {
        section.addParagraph(ReportParagraph{QStringLiteral("No environment readings were recorded."), ReportTone::Caution});
        return section;
    }
    Stats lab, humidity, pressure, sensor;
    int out_of_range = 0;
    for (const EnvironmentRecord &r : readings) {
        lab.add(r.temperature_c);
        humidity.add(r.relative_humidity_pct);
        pressure.add(r.pressure_hpa);
        sensor.add(r.sensor_temperature_c);
        out_of_range += r.in_range ? 0 : 1;
    }
    const double n = static_cast<double>(readings.size());
    auto row = [n](const QString &name, const Stats &s, const QString &unit) {
        return std::vector<ReportCell>{{name}, {formatNumber(s.min, 2)}, {formatNumber(s.sum / n, 2)},
                                       {formatNumber(s.max, 2)}, {unit}};
    };
    section.addTable(ReportTable{
        QString(),
        {QStringLiteral("Quantity"), QStringLiteral("min"), QStringLiteral("mean"), QStringLiteral("max"), QStringLiteral("unit")},
        {row(QStringLiteral("lab temperature"), lab, QStringLiteral("°C")),
         row(QStringLiteral("relative humidity"), humidity, QStringLiteral("%")),
         row(QStringLiteral("pressure"), pressure, QStringLiteral("hPa")),
         row(QStringLiteral("sensor temperature"), sensor, QStringLiteral("°C"))}});
    QString summary = QStringLiteral("%1 readings over %2 s of bench time; %3 outside the run's limits")
                          .arg(readings.size())
                          .arg(formatNumber(readings.back().timestamp_s - readings.front().timestamp_s, 1))
                          .arg(out_of_range);
    if (input.lab_limits)
        summary += QStringLiteral(" (%1 to %2 °C, %3 to %4 % relative humidity)")
                       .arg(input.lab_limits->temperature_min_c)
                       .arg(input.lab_limits->temperature_max_c)
                       .arg(input.lab_limits->humidity_min_pct)
                       .arg(input.lab_limits->humidity_max_pct);
    section.addParagraph(ReportParagraph{summary + QLatin1Char('.'), out_of_range > 0 ? ReportTone::Bad : ReportTone::Normal});
    if (input.result.thermal)
        section.addParagraph(ReportParagraph{
            QStringLiteral("During the thermal part the chamber sets the temperature: its readings are judged on the "
                           "humidity alone, those of the other parts on both."),
            ReportTone::Normal});
    const ReportInput *data = &input;
    section.addPlot(ReportPlot{QStringLiteral("Lab conditions"),
                                        QStringLiteral("Temperature and humidity over the run, with the run's limits."),
                                        [data](QwtPlot &plot) { buildEnvironmentPlot(plot, data->environment, data->lab_limits); }});
    return section;
}

ReportSection eventsSection(const ReportInput &input)
{
    ReportSection section{QStringLiteral("Events"), {}};
    ReportTable table{QString(),
                      {QStringLiteral("Bench time (s)"), QStringLiteral("UTC"), QStringLiteral("Level"), QStringLiteral("Event")},
                      {}};
    int info = 0;
    for (const EventRecord &e : input.events) {
        if (e.level == EventLevel::Info) {
            ++info;
            continue;
        }
        const bool error = e.level == EventLevel::Error;
        table.rows.push_back({{formatNumber(e.timestamp_s, 3)}, {text(e.utc)},
                              {error ? QStringLiteral("error") : QStringLiteral("warning"),
                               error ? ReportTone::Bad : ReportTone::Caution},
                              {text(e.text)}});
    }
    const QString counts = QStringLiteral("%1 warnings and errors; %2 information events are not listed.")
                               .arg(table.rows.size())
                               .arg(info);
    section.addParagraph(ReportParagraph{counts});
    if (!table.rows.empty())
        section.addTable(std::move(table));
    return section;
}

ReportSection notesSection(const ReportInput &input)
{
    ReportSection section{QStringLiteral("Notes"), {}};
    for (const std::string &note : input.result.notes)
        section.addParagraph(ReportParagraph{QStringLiteral("Analysis: ") + text(note), ReportTone::Caution});
    for (const std::string &note : input.notes)
        section.addParagraph(ReportParagraph{text(note)});
    if (section.blocks.empty())
        section.addParagraph(ReportParagraph{QStringLiteral("None.")});
    return section;
}

// Who ran the test and who reviews it: the operator's line filled from the session (the
// header's name, the role and time of the sign-in event), the reviewer's left to sign.
ReportSection signatureSection(const ReportInput &input, const QString &report_date)
{
    const QString blank = QStringLiteral("________________");
    const std::optional<OperatorSignInRecord> sign_in = operatorSignInOf(input.events);
    ReportSection section{QStringLiteral("Signatures"), {}};
    ReportTable table{QString(),
                      {QStringLiteral("Signed by"), QStringLiteral("Name"), QStringLiteral("Role"), QStringLiteral("Date"),
                       QStringLiteral("Signature")},
                      {}};
    table.rows.push_back({{QStringLiteral("Operator")},
                          {orUnknown(input.header.identity.operator_name)},
                          {sign_in ? text(sign_in->role) : QStringLiteral("(not recorded)")},
                          {report_date},
                          {sign_in ? QStringLiteral("signed in %1").arg(text(sign_in->signed_in_utc)) : blank}});
    table.rows.push_back({{QStringLiteral("Reviewer")}, {blank}, {QStringLiteral("reviewer")}, {blank}, {blank}});
    section.addTable(std::move(table));
    return section;
}

ReportSection optionsSection(const CampaignResult &result)
{
    ReportSection section{QStringLiteral("Analysis options"), {}};
    // Two options per row: the list grows with every option, and a minimal report stays
    // on one page.
    ReportTable table{QString(),
                      {QStringLiteral("Option"), QStringLiteral("Value"), QStringLiteral("Option"), QStringLiteral("Value")},
                      {}};
    const auto options = describeAnalysisOptions(result.options);
    const std::size_t half = (options.size() + 1) / 2;
    for (std::size_t i = 0; i < half; ++i) {
        std::vector<ReportCell> row{{text(options[i].first)}, {text(options[i].second)}};
        if (half + i < options.size()) {
            row.push_back({text(options[half + i].first)});
            row.push_back({text(options[half + i].second)});
        } else {
            row.push_back({QString()});
            row.push_back({QString()});
        }
        table.rows.push_back(std::move(row));
    }
    section.addTable(std::move(table));
    return section;
}

} // namespace

ReportModel buildReportModel(const ReportInput &input)
{
    ReportModel model;
    const SessionIdentity &id = input.header.identity;
    model.title = QStringLiteral("StarBench test report: %1 %2, serial %3")
                      .arg(orUnknown(input.header.procedure), orUnknown(id.uut_model), orUnknown(id.uut_serial));
    model.generated_utc = input.generated_utc.empty()
                              ? QString::fromStdString(utcNow())
                              : text(input.generated_utc);
    QDate report_date = QDateTime::fromString(model.generated_utc, Qt::ISODate).date();
    if (!report_date.isValid())
        report_date = QDate::currentDate();
    model.sections.push_back(summarySection(input));
    model.sections.push_back(identificationSection(input, report_date));
    appendResultSections(input.result, model.sections);
    model.sections.push_back(environmentSection(input));
    model.sections.push_back(eventsSection(input));
    model.sections.push_back(notesSection(input));
    model.sections.push_back(optionsSection(input.result));
    model.sections.push_back(signatureSection(input, report_date.toString(Qt::ISODate)));
    return model;
}

int reportPlotCount(const ReportModel &model)
{
    int count = 0;
    for (const ReportSection &section : model.sections)
        for (const ReportBlock &block : section.blocks)
            count += std::holds_alternative<ReportPlot>(block) ? 1 : 0;
    return count;
}

} // namespace starbench::ui
