#include "ui/reviewer/session_summary.h"

#include "core/campaign/campaign_json.h"
#include "core/session/session_store.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace starbench::ui {
namespace {

// lupdate files a free tr() call under its namespace, so the lookup uses that context.
QString tr(const char *text)
{
    return QCoreApplication::translate("starbench::ui", text);
}

void summariseLatestAnalysis(const std::vector<AnalysisRecord> &analyses, SessionSummary &summary)
{
    summary.analyses = static_cast<int>(analyses.size());
    if (analyses.empty()) {
        summary.verdict = SessionVerdict::NotAnalysed;
        return;
    }
    try {
        const StoredResult stored = storedResultFromJson(analyses.back().result_json);
        summary.checks = static_cast<int>(stored.checks.size());
        for (const SpecificationCheck &check : stored.checks)
            if (!check.pass)
                ++summary.failed_checks;
        if (stored.checks.empty())
            summary.verdict = SessionVerdict::NoLimits;
        else
            summary.verdict = summary.failed_checks == 0 ? SessionVerdict::Pass : SessionVerdict::Fail;
    } catch (const std::exception &) {
        summary.verdict = SessionVerdict::Unknown;  // a result of another version: listed, not judged
    }
}

} // namespace

SessionSummary summariseSessionFile(const QString &path)
{
    SessionSummary summary;
    summary.path = path;
    summary.file_name = QFileInfo(path).fileName();
    try {
        const std::unique_ptr<Session> session =
            makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
        const SessionHeader &header = session->header();
        summary.uut_serial = QString::fromStdString(header.identity.uut_serial);
        summary.uut_model = QString::fromStdString(header.identity.uut_model);
        summary.procedure = QString::fromStdString(header.procedure);
        summary.operator_name = QString::fromStdString(header.identity.operator_name);
        summary.created_utc = QString::fromStdString(header.identity.created_utc);
        summary.created = QDateTime::fromString(summary.created_utc, Qt::ISODate);
        const SessionIntegrity integrity = session->integrity();
        // An open session whose chain or commit record disagrees with its rows (an edited
        // step, commits a damaged log lost) fails verification as a closed one would.
        if (!integrity.problem.empty())
            summary.integrity = SessionIntegrityState::Tampered;
        else
            summary.integrity = !integrity.closed ? SessionIntegrityState::Open
                                : integrity.verified ? SessionIntegrityState::Verified
                                                     : SessionIntegrityState::Tampered;
        summary.problem = QString::fromStdString(integrity.problem);
        summariseLatestAnalysis(session->analyses(), summary);
    } catch (const std::exception &e) {
        summary.integrity = SessionIntegrityState::Damaged;
        summary.verdict = SessionVerdict::Unknown;
        summary.problem = QString::fromUtf8(e.what());
    }
    return summary;
}

QString integrityStateName(SessionIntegrityState state)
{
    switch (state) {
    case SessionIntegrityState::Verified:
        return tr("VERIFIED");
    case SessionIntegrityState::Tampered:
        return tr("NOT VERIFIED");
    case SessionIntegrityState::Open:
        return tr("OPEN");
    case SessionIntegrityState::Damaged:
        return tr("DAMAGED");
    }
    return {};
}

QString verdictName(SessionVerdict verdict)
{
    switch (verdict) {
    case SessionVerdict::Pass:
        return tr("PASS");
    case SessionVerdict::Fail:
        return tr("FAIL");
    case SessionVerdict::NoLimits:
        return tr("no limits");
    case SessionVerdict::NotAnalysed:
        return tr("not analysed");
    case SessionVerdict::Unknown:
        return tr("unknown");
    }
    return {};
}

} // namespace starbench::ui
