#include "ui/reviewer/library_trend.h"

#include "core/campaign/campaign_json.h"
#include "core/session/session_store.h"

#include <QFileInfo>
#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace starbench::ui {

LibraryTrend libraryTrend(const QStringList &paths, const std::string &quantity, const QString &uut_model)
{
    if (quantity.empty())
        throw std::invalid_argument("trend: no figure named (e.g. te_single.x)");
    LibraryTrend out;
    out.trend.quantity = quantity;
    for (const QString &path : paths) {
        const QString name = QFileInfo(path).fileName();
        try {
            const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
            const SessionHeader header = session->header();
            if (!uut_model.isEmpty() && QString::fromStdString(header.identity.uut_model) != uut_model)
                continue;
            ++out.sessions_read;
            const SessionIntegrity integrity = session->integrity();
            if (!integrity.problem.empty()) {
                out.skipped << QStringLiteral("%1: integrity check failed").arg(name);
                continue;
            }
            const std::vector<AnalysisRecord> analyses = session->analyses();
            if (analyses.empty()) {
                out.skipped << QStringLiteral("%1: no analysis stored").arg(name);
                continue;
            }
            const StoredResult stored = storedResultFromJson(analyses.back().result_json);
            const auto figure = std::find_if(stored.figures.begin(), stored.figures.end(),
                                             [&](const ResultFigure &f) { return f.quantity == quantity; });
            if (figure == stored.figures.end())
                continue;
            archive::TrendPoint point;
            point.session_uuid = path.toStdString();
            point.serial = header.identity.uut_serial;
            point.created_utc = header.identity.created_utc;
            point.value_arcsec = figure->value_arcsec;
            if (figure->has_interval) {
                point.lower_arcsec = figure->interval_arcsec.lower;
                point.upper_arcsec = figure->interval_arcsec.upper;
            }
            for (const SpecificationCheck &check : stored.checks)
                if (check.quantity == quantity)
                    point.limit_arcsec = check.limit_arcsec;
            out.trend.points.push_back(std::move(point));
        } catch (const std::exception &e) {
            out.skipped << QStringLiteral("%1: %2").arg(name, QString::fromUtf8(e.what()));
        }
    }
    // By creation time; sessions of the same second by serial, then file.
    std::sort(out.trend.points.begin(), out.trend.points.end(), [](const archive::TrendPoint &a, const archive::TrendPoint &b) {
        return std::tie(a.created_utc, a.serial, a.session_uuid) < std::tie(b.created_utc, b.serial, b.session_uuid);
    });
    archive::computeControlLimits(out.trend);
    return out;
}

} // namespace starbench::ui
