#include "ui/reviewer/session_review.h"

#include "core/campaign/analysis_options.h"
#include "core/campaign/campaign_json.h"
#include "core/units/utc_time.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <cmath>
#include <functional>

namespace starbench::ui {
namespace {

// lupdate files a free tr() call under its namespace, so the lookup uses that context.
QString tr(const char *text)
{
    return QCoreApplication::translate("starbench::ui", text);
}

EnvironmentStatistic statistic(const std::vector<EnvironmentRecord> &readings,
                               const std::function<double(const EnvironmentRecord &)> &value)
{
    EnvironmentStatistic s{value(readings.front()), 0.0, value(readings.front())};
    double sum = 0.0;
    for (const EnvironmentRecord &r : readings) {
        const double v = value(r);
        s.min = std::min(s.min, v);
        s.max = std::max(s.max, v);
        sum += v;
    }
    s.mean = sum / static_cast<double>(readings.size());
    return s;
}

} // namespace

SpecificationLimits limitsOfLatestAnalysis(const std::vector<AnalysisRecord> &analyses)
{
    SpecificationLimits limits;
    if (analyses.empty())
        return limits;
    try {
        // A limit an older version took and this one refuses (bias.total) is left out.
        for (const SpecificationCheck &check : storedResultFromJson(analyses.back().result_json).checks)
            if (!limitRefusal(check.quantity))
                limits[check.quantity] = check.limit_arcsec;
    } catch (const std::exception &) {
        limits.clear();  // a result this version cannot read: shown without pass/fail
    }
    return limits;
}

ReviewOutcome<ReviewedSession> loadSessionForReview(const QString &path, const AnalysisOptions &options)
{
    auto review = std::make_shared<ReviewedSession>();
    review->path = path;
    review->options = options;
    std::unique_ptr<Session> session;
    try {
        session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
        review->schema_version = session->schemaVersion();
        review->header = session->header();
        review->integrity = session->integrity();
        review->steps = session->steps();
        review->environment = session->environment();
        review->events = session->events();
        review->analyses = session->analyses();
        review->timeline = buildSessionTimeline(review->steps, review->events, review->environment, session->planJson());
    } catch (const std::exception &e) {
        return {nullptr, QString::fromUtf8(e.what())};
    }
    try {
        review->lab_limits = runOptionsFromJson(review->header.run_options_json).lab;
    } catch (const std::exception &) {
        // Run options this version cannot read: no limit lines on the trend plot.
    }
    review->limits = limitsOfLatestAnalysis(review->analyses);
    try {
        review->result = analyseSession(*session, options, review->limits);
        for (const TePositionSummary &position : review->result->te_positions) {
            std::vector<CentroidSample> centroids;
            for (const CaptureRecord &c : session->captures(position.step_index))
                if ((c.flags & kCaptureLost) == 0 && std::isfinite(c.x_px) && std::isfinite(c.y_px))
                    centroids.push_back({c.x_px, c.y_px});
            review->te_centroids.push_back(std::move(centroids));
        }
    } catch (const std::exception &e) {
        review->analysis_error = QString::fromUtf8(e.what());
    }
    return {review, {}};
}

ReviewOutcome<CampaignResult> reanalyseSession(const QString &path, const AnalysisOptions &options,
                                               const SpecificationLimits &limits)
{
    try {
        const std::unique_ptr<Session> session =
            makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
        return {std::make_shared<const CampaignResult>(analyseSession(*session, options, limits)), {}};
    } catch (const std::exception &e) {
        return {nullptr, QString::fromUtf8(e.what())};
    }
}

int saveAnalysisToSession(const QString &path, const CampaignResult &result)
{
    const std::unique_ptr<Session> session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
    const SessionIntegrity integrity = session->integrity();
    if (integrity.closed && !integrity.verified)
        throw SessionError("session '" + path.toStdString()
                           + "' failed its integrity check; no result is added to it: " + integrity.problem);
    QJsonObject option_json;
    for (const auto &[name, value] : describeAnalysisOptions(result.options))
        option_json.insert(QString::fromStdString(name), QString::fromStdString(value));
    const std::string version = QCoreApplication::applicationVersion().toStdString();
    const std::string now = utcNow();
    const AnalysisRecord record{0, result.procedure, QJsonDocument(option_json).toJson(QJsonDocument::Compact).toStdString(),
                                campaignResultToJson(result, version, now), version, now};
    return session->addAnalysis(record);
}

AnalysisOptions analysisOptionsFrom(const std::vector<std::pair<std::string, std::string>> &assignments)
{
    AnalysisOptions options;
    for (const auto &[name, value] : assignments)
        applyAnalysisOption(options, name + "=" + value);
    return options;
}

QString integrityBannerText(const SessionIntegrity &integrity)
{
    if (!integrity.closed && !integrity.problem.empty())
        return tr("Session OPEN and NOT VERIFIED: %1. The figures below come from data that may have been "
                  "changed or lost.")
            .arg(QString::fromStdString(integrity.problem));
    if (!integrity.closed)
        return tr("Session OPEN: the run did not finish, its raw data carries no digest yet.");
    if (integrity.verified)
        return tr("Raw data VERIFIED (SHA-256 %1).").arg(QString::fromStdString(integrity.stored_sha256));
    return tr("Raw data NOT VERIFIED: %1 (stored SHA-256 %2, computed %3). The figures below come from data "
              "that may have been changed.")
        .arg(QString::fromStdString(integrity.problem), QString::fromStdString(integrity.stored_sha256),
             QString::fromStdString(integrity.computed_sha256));
}

EnvironmentSummary summariseEnvironment(const std::vector<EnvironmentRecord> &readings)
{
    EnvironmentSummary s;
    s.readings = static_cast<int>(readings.size());
    if (readings.empty())
        return s;
    for (const EnvironmentRecord &r : readings)
        if (!r.in_range)
            ++s.out_of_range;
    s.span_s = readings.back().timestamp_s - readings.front().timestamp_s;
    s.temperature_c = statistic(readings, [](const EnvironmentRecord &r) { return r.temperature_c; });
    s.relative_humidity_pct = statistic(readings, [](const EnvironmentRecord &r) { return r.relative_humidity_pct; });
    s.pressure_hpa = statistic(readings, [](const EnvironmentRecord &r) { return r.pressure_hpa; });
    s.sensor_temperature_c = statistic(readings, [](const EnvironmentRecord &r) { return r.sensor_temperature_c; });
    return s;
}

} // namespace starbench::ui
