#include "app/headless_static.h"

#include "app/composition_root.h"
#include "app/result_file.h"
#include "core/measure/static_te_run.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QJsonArray>
#include <exception>

namespace starbench::app {
namespace {

QJsonObject axisToJson(const StaticAxisTemporalError &axis)
{
    return {{QStringLiteral("sigma_arcsec"), axis.sigma_arcsec},
            {QStringLiteral("te_arcsec"), axis.three_sigma.three_sigma.inArcseconds()},
            {QStringLiteral("te_interval_arcsec"),
             QJsonArray{axis.three_sigma.interval_arcsec.lower, axis.three_sigma.interval_arcsec.upper}}};
}

QJsonObject resultToJson(const Options &options, const std::string &bench, const StaticTeRunResult &r)
{
    QJsonArray samples;
    for (const hal::AttitudeSample &s : r.samples)
        samples.append(QJsonArray{s.timestamp_s, s.q_w, s.q_x, s.q_y, s.q_z, s.star_count, s.valid});
    const StaticTemporalError &te = r.temporal_error;
    return {{QStringLiteral("format"), QStringLiteral("starbench-result")},
            {QStringLiteral("format_version"), 1},
            {QStringLiteral("software_version"), QCoreApplication::applicationVersion()},
            {QStringLiteral("created"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
            {QStringLiteral("procedure"), QStringLiteral("te-static")},
            {QStringLiteral("bench"), QString::fromStdString(bench)},
            {QStringLiteral("profile"), QString::fromStdString(options.bench.profile)},
            {QStringLiteral("config"), QJsonObject{{QStringLiteral("duration_s"), options.duration_s},
                                                   {QStringLiteral("polynomial_order"), te.polynomial_order}}},
            {QStringLiteral("result"), QJsonObject{{QStringLiteral("sample_count"), te.sample_count},
                                                   {QStringLiteral("invalid_samples"), r.invalid_samples},
                                                   {QStringLiteral("sample_rate_hz"), te.sample_rate_hz},
                                                   {QStringLiteral("x"), axisToJson(te.x)},
                                                   {QStringLiteral("y"), axisToJson(te.y)},
                                                   {QStringLiteral("z"), axisToJson(te.z)}}},
            {QStringLiteral("samples_t_wxyz_stars_valid"), samples}};
}

} // namespace

int runHeadlessStatic(const Options &options, QTextStream &out, QTextStream &err)
{
    std::optional<hal::Bench> opened = openBench(options.bench, BenchClock::Virtual, err);
    if (!opened)
        return 2;
    hal::Bench &bench = *opened;
    try {
        StaticTeRunConfig config;
        config.duration_s = options.duration_s;
        out << "StarBench " << QCoreApplication::applicationVersion() << ", headless\n"
            << "bench: " << QString::fromStdString(bench.description) << "\n"
            << "static temporal error: " << options.duration_s << " s of attitude at " << config.attitude_rate_hz
            << " Hz from the static star pattern\n";
        out.flush();
        QElapsedTimer wall;
        wall.start();
        StaticTeRunResult r = runStaticTemporalError(*bench.star_sensor, *bench.star_simulator, config);
        toBoresightAxes(r.temporal_error);
        const StaticTemporalError &te = r.temporal_error;
        auto row = [](const char *axis, const StaticAxisTemporalError &a) {
            return QStringLiteral("%1 %2 %3  [%4, %5]\n")
                .arg(QString::fromLatin1(axis).leftJustified(6))
                .arg(a.sigma_arcsec, 10, 'f', 4)
                .arg(a.three_sigma.three_sigma.inArcseconds(), 10, 'f', 4)
                .arg(a.three_sigma.interval_arcsec.lower, 0, 'f', 4)
                .arg(a.three_sigma.interval_arcsec.upper, 0, 'f', 4);
        };
        out << "\n" << te.sample_count << " attitudes, " << r.invalid_samples << " invalid\n"
            << QStringLiteral("%1 %2 %3  %4\n")
                   .arg(QStringLiteral("axis").leftJustified(6), QStringLiteral("sigma (\")").rightJustified(10),
                        QStringLiteral("TE 3s (\")").rightJustified(10), QStringLiteral("95 % interval"))
            << row("X", te.x) << row("Y", te.y) << row("Z", te.z)
            << "wall time " << QString::number(static_cast<double>(wall.elapsed()) / 1000.0, 'f', 2) << " s\n";
        return saveResult(options.out_path, QStringLiteral("te-static"), 
                          resultToJson(options, bench.description, r), out, err);
    } catch (const std::exception &e) {
        err << "starbench: headless run failed: " << e.what() << "\n";
        return 1;
    }
}

} // namespace starbench::app
