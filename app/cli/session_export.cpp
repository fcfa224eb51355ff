#include "app/cli/session_export.h"

#include "core/plan/plan.h"
#include "core/session/capture_columns.h"
#include "hal/files/atomic_write.h"

#include <QIODevice>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <exception>
#include <functional>
#include <cmath>
#include <map>
#include <stdexcept>
#include <type_traits>
#include <variant>

namespace starbench::app {
namespace {

// A QTextStream's bytes, passed on to an AtomicFileWriter as the stream flushes them, so
// that an export of millions of rows is never held whole. A failure to write is kept
// (never thrown through Qt) and rethrown by rethrowFailure().
class AtomicWriterDevice final : public QIODevice {
public:
    explicit AtomicWriterDevice(files::AtomicFileWriter &writer) : writer_(writer) { open(QIODevice::WriteOnly); }
    void rethrowFailure() const
    {
        if (failure_)
            std::rethrow_exception(failure_);
    }

protected:
    qint64 readData(char *, qint64) override { return -1; }
    qint64 writeData(const char *data, qint64 size) override
    {
        if (failure_)
            return -1;
        try {
            writer_.write(std::string_view(data, static_cast<std::size_t>(size)));
            return size;
        } catch (...) {
            failure_ = std::current_exception();
            return -1;
        }
    }

private:
    files::AtomicFileWriter &writer_;
    std::exception_ptr failure_;
};

// The text `write` produces, written whole or not at all, a block at a time.
void writeCsv(const QString &path, const ExportMark &mark, const std::function<void(QTextStream &)> &write)
{
    files::AtomicFileWriter writer(path.toStdString());
    AtomicWriterDevice device(writer);
    {
        QTextStream stream(&device);
        stream.setRealNumberPrecision(17);
        if (!mark.unverified_reason.empty())
            stream << "# unverified: " << QString::fromStdString(mark.unverified_reason) << '\n';
        write(stream);
        stream.flush();
        device.rethrowFailure();
        if (stream.status() != QTextStream::Ok)
            throw files::FileWriteError(path.toStdString(), "the text could not be written");
    }
    writer.commit();
}

// The session's plan, whose steps say what each capture was commanded to measure.
Plan planOf(const Session &session)
{
    try {
        return planFromJson(session.planJson());
    } catch (const std::exception &e) {
        throw std::runtime_error(session.path() + ": its plan cannot be read: " + e.what());
    }
}

// What the session recorded of each step, by step index.
std::map<int, StepOutcome> outcomesByStep(const Session &session)
{
    std::map<int, StepOutcome> outcomes;
    for (const StepOutcome &o : session.steps())
        outcomes.emplace(o.step_index, o);
    return outcomes;
}

// A CSV field: quoted, with its quotes doubled, when it holds a comma, a quote or a line break.
QString csvField(const std::string &text)
{
    QString field = QString::fromStdString(text);
    if (!field.contains(QLatin1Char(',')) && !field.contains(QLatin1Char('"')) && !field.contains(QLatin1Char('\n'))
        && !field.contains(QLatin1Char('\r')))
        return field;
    field.replace(QStringLiteral("\""), QStringLiteral("\"\""));
    return QLatin1Char('"') + field + QLatin1Char('"');
}

// What the plan commanded for a step: part, route, table target, expected pixel.
constexpr const char *kStepPlanColumns =
    "part,route,route_step,commanded_rotation_deg,commanded_tilt_deg,expected_x_px,expected_y_px,drift_reference";

void writeStepPlan(QTextStream &s, const PlanStep *step)
{
    if (!step) {
        s << ",,,,,,,";
        return;
    }
    s << QString::fromStdString(procedureName(step->part)) << ',' << step->route_id << ',' << step->route_step << ','
      << step->target.rotation_deg << ',' << step->target.tilt_deg << ',' << step->expected_x_px << ','
      << step->expected_y_px << ',' << (step->drift_reference ? 1 : 0);
}

// What the session recorded of a step: status and the settled readback of the table.
void writeStepOutcome(QTextStream &s, const StepOutcome *outcome)
{
    if (!outcome) {
        s << ",,";
        return;
    }
    s << QString::fromStdString(stepStatusName(outcome->status)) << ',' << outcome->readback_rotation_deg << ','
      << outcome->readback_tilt_deg;
}

// The header names of the capture's own columns the export puts at `place`.
QString captureCsvNames(session_schema::CsvPlace place)
{
    QString names;
    for (const session_schema::CaptureColumn &column : session_schema::captureTable()) {
        if (column.csv_place == place)
            names += (names.isEmpty() ? "" : ",") + QString::fromLatin1(column.csv_name);
    }
    return names;
}

// The capture's own fields at `place`, comma-separated (an empty cell: nothing between commas).
void writeCaptureCells(QTextStream &s, const CaptureRecord &c, session_schema::CsvPlace place)
{
    bool first = true;
    for (const session_schema::CaptureColumn &column : session_schema::captureTable()) {
        if (column.csv_place != place)
            continue;
        if (!first)
            s << ',';
        first = false;
        std::visit(
            [&s](const auto &value) {
                if constexpr (!std::is_same_v<std::decay_t<decltype(value)>, std::monostate>)
                    s << value;
            },
            column.csv(c));
    }
}

} // namespace

long long exportCaptures(const Session &session, const QString &path, const ExportMark &mark)
{
    using session_schema::CsvPlace;
    long long rows = 0;
    const Plan plan = planOf(session);
    const std::map<int, StepOutcome> outcomes = outcomesByStep(session);
    writeCsv(path, mark, [&](QTextStream &s) {
        s << captureCsvNames(CsvPlace::BeforeStep) << ',' << kStepPlanColumns
          << ",step_status,readback_rotation_deg,readback_tilt_deg," << captureCsvNames(CsvPlace::AfterStep)
          << ",step_finished_s\n";
        // Read and written one capture at a time: memory grows with the steps, not the captures.
        session.forEachCapture([&](const CaptureRecord &c) {
            writeCaptureCells(s, c, CsvPlace::BeforeStep);
            const bool planned = c.step_index >= 0 && c.step_index < static_cast<int>(plan.steps.size());
            s << ',';
            writeStepPlan(s, planned ? &plan.steps[static_cast<std::size_t>(c.step_index)] : nullptr);
            const auto outcome = outcomes.find(c.step_index);
            s << ',';
            writeStepOutcome(s, outcome != outcomes.end() ? &outcome->second : nullptr);
            s << ',';
            writeCaptureCells(s, c, CsvPlace::AfterStep);
            // The time the part's drift is interpolated at (docs/METHOD-NOTES.md, "Drift").
            s << ',';
            if (outcome != outcomes.end())
                s << outcome->second.finished_s;
            s << '\n';
            ++rows;
        });
    });
    return rows;
}

long long exportSteps(const Session &session, const QString &path, const ExportMark &mark)
{
    long long rows = 0;
    const Plan plan = planOf(session);
    const std::map<int, StepOutcome> outcomes = outcomesByStep(session);
    writeCsv(path, mark, [&](QTextStream &s) {
        s << "step,kind," << kStepPlanColumns
          << ",planned_captures,step_status,readback_rotation_deg,readback_tilt_deg,attempts,started_s,finished_s,"
             "reason\n";
        for (const PlanStep &step : plan.steps) {
            s << step.index << ',' << QString::fromStdString(stepKindName(step.kind)) << ',';
            writeStepPlan(s, &step);
            s << ',' << step.captures << ',';
            const auto it = outcomes.find(step.index);
            writeStepOutcome(s, it != outcomes.end() ? &it->second : nullptr);
            if (it != outcomes.end())
                s << ',' << it->second.attempts << ',' << it->second.started_s << ',' << it->second.finished_s << ','
                  << csvField(it->second.reason);
            else
                s << ",,,,";
            s << '\n';
            ++rows;
        }
    });
    return rows;
}

long long exportAttitudes(const Session &session, const QString &path, const ExportMark &mark)
{
    long long rows = 0;
    const std::vector<AttitudeRecord> attitudes = session.attitudes();
    writeCsv(path, mark, [&](QTextStream &s) {
        s << "step,sample,timestamp_s,q_w,q_x,q_y,q_z,star_count,valid,true_q_w,true_q_x,true_q_y,true_q_z,"
             "readback_rotation_deg,readback_tilt_deg\n";
        for (const AttitudeRecord &a : attitudes) {
            s << a.step_index << ',' << a.sample_index << ',' << a.timestamp_s << ',' << a.q_wxyz[0] << ',' << a.q_wxyz[1]
              << ',' << a.q_wxyz[2] << ',' << a.q_wxyz[3] << ',' << a.star_count << ',' << (a.valid ? 1 : 0);
            if (a.true_q_wxyz)
                for (double v : *a.true_q_wxyz)
                    s << ',' << v;
            else
                s << ",,,,";
            // The table's readback at the sample; empty where it reported none.
            s << ',';
            if (std::isfinite(a.readback_rotation_deg))
                s << a.readback_rotation_deg;
            s << ',';
            if (std::isfinite(a.readback_tilt_deg))
                s << a.readback_tilt_deg;
            s << '\n';
            ++rows;
        }
    });
    return rows;
}

long long exportEnvironment(const Session &session, const QString &path, const ExportMark &mark)
{
    long long rows = 0;
    const std::vector<EnvironmentRecord> readings = session.environment();
    writeCsv(path, mark, [&](QTextStream &s) {
        s << "timestamp_s,temperature_c,relative_humidity_pct,pressure_hpa,sensor_temperature_c,in_range\n";
        for (const EnvironmentRecord &e : readings) {
            s << e.timestamp_s << ',' << e.temperature_c << ',' << e.relative_humidity_pct << ',' << e.pressure_hpa << ','
              << e.sensor_temperature_c << ',' << (e.in_range ? 1 : 0) << '\n';
            ++rows;
        }
    });
    return rows;
}

void exportLatestResult(const Session &session, const QString &path, const ExportMark &mark)
{
    const std::vector<AnalysisRecord> analyses = session.analyses();
    if (analyses.empty())
        throw std::runtime_error(session.path() + " has no analysis yet; run `starbench analyze --save` first");
    std::string json = analyses.back().result_json;
    if (!mark.unverified_reason.empty()) {
        QJsonObject result = QJsonDocument::fromJson(QByteArray::fromStdString(json)).object();
        result.insert(QStringLiteral("verification"),
                      QStringLiteral("unverified: ") + QString::fromStdString(mark.unverified_reason));
        json = QJsonDocument(result).toJson(QJsonDocument::Indented).toStdString();
    }
    files::writeFileAtomically(path.toStdString(), json);
}

} // namespace starbench::app
