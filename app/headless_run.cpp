#include "app/headless_run.h"

#include "app/headless_static.h"
#include "app/result_file.h"

#include "core/analysis/error_budget.h"
#include "hal/api/device_fault.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QJsonArray>
#include <exception>

namespace starbench::app {
QJsonObject resultToJson(const Options &options, const std::string &bench_description,
                         const SingleStarTeRunConfig &config, const SingleStarTeRunResult &result)
{
    const auto &te = result.temporal_error;
    const AxisErrors thirteen = scaleToStarCount(te.three_sigma, 13);
    QJsonArray overrides;
    for (const std::string &o : options.bench.overrides)
        overrides.append(QString::fromStdString(o));
    QJsonArray positions;
    for (const PositionRecord &p : result.positions) {
        QJsonArray centroids;
        for (const CentroidSample &c : p.centroids)
            centroids.append(QJsonArray{c.x_px, c.y_px});
        positions.append(QJsonObject{
            {QStringLiteral("commanded"), QJsonObject{{QStringLiteral("rotation_deg"), p.commanded.rotation_deg},
                                                      {QStringLiteral("tilt_deg"), p.commanded.tilt_deg}}},
            {QStringLiteral("expected_px"), QJsonArray{p.expected_x_px, p.expected_y_px}},
            {QStringLiteral("lost_captures"), p.lost_captures},
            {QStringLiteral("centroids_px"), centroids}});
    }
    return QJsonObject{
        {QStringLiteral("format"), QStringLiteral("starbench-result")},
        {QStringLiteral("format_version"), 1},
        {QStringLiteral("software_version"), QCoreApplication::applicationVersion()},
        {QStringLiteral("created"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate)},
        {QStringLiteral("procedure"), QStringLiteral("te-single")},
        {QStringLiteral("bench"), QString::fromStdString(bench_description)},
        {QStringLiteral("plan_seed"), QString::number(config.seed)},
        {QStringLiteral("profile"), QString::fromStdString(options.bench.profile)},
        {QStringLiteral("overrides"), overrides},
        {QStringLiteral("config"),
         QJsonObject{{QStringLiteral("positions"), config.position_count},
                     {QStringLiteral("captures_per_position"), config.captures_per_position},
                     {QStringLiteral("window_px"), config.window_px},
                     {QStringLiteral("field_fraction"), config.field_fraction}}},
        {QStringLiteral("result"),
         QJsonObject{{QStringLiteral("pixel_angle_arcsec"), result.pixel_angle_arcsec},
                     {QStringLiteral("sigma_x_px"), te.mean_sigma_x_px},
                     {QStringLiteral("sigma_y_px"), te.mean_sigma_y_px},
                     {QStringLiteral("te_x_arcsec"), te.three_sigma.x.inArcseconds()},
                     {QStringLiteral("te_y_arcsec"), te.three_sigma.y.inArcseconds()},
                     {QStringLiteral("te_13_star_x_arcsec"), thirteen.x.inArcseconds()},
                     {QStringLiteral("te_13_star_y_arcsec"), thirteen.y.inArcseconds()}}},
        {QStringLiteral("positions"), positions}};
}

int runHeadless(const Options &options, QTextStream &out, QTextStream &err)
{
    if (options.procedure == Procedure::StaticTemporalError)
        return runHeadlessStatic(options, out, err);

    SingleStarTeRunConfig config;
    config.position_count = options.positions;
    config.captures_per_position = options.captures;
    config.seed = options.bench.seed.value_or(1);

    std::optional<hal::Bench> opened = openBench(options.bench, BenchClock::Virtual, err);
    if (!opened)
        return 2;
    hal::Bench &bench = *opened;

    try {
        out << "StarBench " << QCoreApplication::applicationVersion() << ", headless\n"
            << "bench: " << QString::fromStdString(bench.description) << "\n"
            << "single-star temporal error: " << config.position_count << " positions x "
            << config.captures_per_position << " captures\n";
        out.flush();

        QElapsedTimer wall;
        wall.start();
        const int report_every = std::max(1, config.position_count / 10);
        const SingleStarTeRunResult result = runSingleStarTemporalError(
            *bench.turntable, *bench.star_sensor, config, [&](int done, int total) {
                if (done % report_every == 0 || done == total) {
                    out << "  position " << done << "/" << total << "\n";
                    out.flush();
                }
            });
        const double wall_s = static_cast<double>(wall.elapsed()) / 1000.0;

        const auto &te = result.temporal_error;
        const AxisErrors thirteen = scaleToStarCount(te.three_sigma, 13);
        auto row = [](const char *label, double x, double y, int decimals) {
            return QStringLiteral("%1 %2 %3\n")
                .arg(QString::fromLatin1(label).leftJustified(18))
                .arg(x, 9, 'f', decimals)
                .arg(y, 9, 'f', decimals);
        };
        out << "\nIFOV " << QString::number(result.pixel_angle_arcsec, 'f', 4) << " arcsec/px\n"
            << QStringLiteral("%1 %2 %3\n").arg(QString().leftJustified(18), QStringLiteral("X").rightJustified(9),
                                                 QStringLiteral("Y").rightJustified(9))
            << row("mean sigma (px)", te.mean_sigma_x_px, te.mean_sigma_y_px, 5)
            << row("TE 3 sigma (\")", te.three_sigma.x.inArcseconds(), te.three_sigma.y.inArcseconds(), 4)
            << row("TE, 13 stars (\")", thirteen.x.inArcseconds(), thirteen.y.inArcseconds(), 4)
            << "wall time " << QString::number(wall_s, 'f', 2) << " s\n";

        return saveResult(options.out_path, QStringLiteral("te-single"), 
                          resultToJson(options, bench.description, config, result), out, err);
    } catch (const std::exception &e) {
        err << "starbench: headless run failed: " << e.what() << "\n";
        return 1;
    }
}

} // namespace starbench::app
