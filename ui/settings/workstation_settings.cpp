#include "ui/settings/workstation_settings.h"

#include "core/campaign/campaign_checks.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QMainWindow>
#include <cmath>
#include <stdexcept>

namespace starbench::ui {
namespace {
const QString kBench = QStringLiteral("bench/configuration");
const QString kProfile = QStringLiteral("bench/simulator_profile");
const QString kLimits = QStringLiteral("limits");
const QString kSessions = QStringLiteral("folders/sessions");
const QString kReports = QStringLiteral("folders/reports");
const QString kLanguage = QStringLiteral("ui/language");
const QString kLinkLoss = QStringLiteral("bench/max_link_loss_pct");
const QString kRoles = QStringLiteral("operator/roles");
const QString kGeometry = QStringLiteral("window/geometry");
const QString kState = QStringLiteral("window/state");

// The texts are marked with QT_TRANSLATE_NOOP("WorkstationSettings", …) where they are
// written, so that lupdate files them under the context looked up here.
QString trSettings(const char *text)
{
    return QCoreApplication::translate("WorkstationSettings", text);
}

QStringList knownQuantityNames()
{
    QStringList names;
    for (const std::string &q : knownQuantities())
        names << QString::fromStdString(q);
    return names;
}

bool looksLikePath(const QString &profile)
{
    return profile.contains(QLatin1Char('/')) || profile.endsWith(QLatin1String(".json"));
}

void checkFolder(QStringList &problems, const QString &setting, const QString &path)
{
    if (!path.isEmpty() && !QFileInfo(path).isDir())
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "%1: \"%2\" is not an existing folder")).arg(setting, path);
}
} // namespace

QStringList workstationLanguages()
{
    return {QStringLiteral("en"), QStringLiteral("zh_CN")};
}

QString parseLimitText(const QString &quantity, const QString &text, std::optional<double> &limit_arcsec)
{
    limit_arcsec.reset();
    const QString t = text.trimmed();
    if (t.isEmpty())
        return {};
    bool ok = false;
    const double value = t.toDouble(&ok);
    if (!ok || !std::isfinite(value) || value <= 0.0)
        return trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "limit %1: \"%2\" is not a positive number of arcsec")).arg(quantity, text);
    limit_arcsec = value;
    return {};
}

QStringList validateWorkstationValues(const WorkstationValues &values, const QStringList &shipped_profiles)
{
    QStringList problems;
    if (!values.bench_configuration.isEmpty() && !QFileInfo(values.bench_configuration).isFile())
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "bench configuration: \"%1\" is not an existing file")).arg(values.bench_configuration);
    const QString &profile = values.simulator_profile;
    if (profile.isEmpty())
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "simulator profile: not set"));
    else if (looksLikePath(profile) && !QFileInfo(profile).isFile())
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "simulator profile: \"%1\" is not an existing file")).arg(profile);
    else if (!looksLikePath(profile) && !shipped_profiles.isEmpty() && !shipped_profiles.contains(profile))
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "simulator profile: no shipped profile \"%1\" (shipped: %2)"))
                        .arg(profile, shipped_profiles.join(QStringLiteral(", ")));
    const QStringList known = knownQuantityNames();
    for (auto it = values.limits_arcsec.cbegin(); it != values.limits_arcsec.cend(); ++it) {
        if (!known.contains(it.key()))
            problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "limit %1: no such quantity")).arg(it.key());
        else if (!std::isfinite(it.value()) || it.value() <= 0.0)
            problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "limit %1: %2 is not a positive number of arcsec")).arg(it.key()).arg(it.value());
    }
    checkFolder(problems, trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "sessions folder")), values.sessions_folder);
    checkFolder(problems, trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "reports folder")), values.reports_folder);
    if (!workstationLanguages().contains(values.language))
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "language: \"%1\" is not one of %2"))
                        .arg(values.language, workstationLanguages().join(QStringLiteral(", ")));
    if (!std::isfinite(values.max_link_loss_pct) || values.max_link_loss_pct < 0.0 || values.max_link_loss_pct > 100.0)
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "link loss share: %1 % is not between 0 and 100 %")).arg(values.max_link_loss_pct);
    if (values.operator_roles.isEmpty())
        problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "operator roles: none given (an operator signs in with one)"));
    for (qsizetype i = 0; i < values.operator_roles.size(); ++i) {
        const QString &role = values.operator_roles[i];
        if (role.trimmed().isEmpty() || role.trimmed() != role)
            problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "operator roles: \"%1\" is empty or has spaces around it")).arg(role);
        else if (values.operator_roles.indexOf(role) != i)
            problems << trSettings(QT_TRANSLATE_NOOP("WorkstationSettings", "operator roles: \"%1\" is given twice")).arg(role);
    }
    return problems;
}

WorkstationSettings::WorkstationSettings()
    : settings_(std::make_unique<QSettings>(QStringLiteral("StarBench"), QStringLiteral("StarBench")))
{
}

WorkstationSettings::WorkstationSettings(const QString &file_path, QSettings::Format format)
    : settings_(std::make_unique<QSettings>(file_path, format))
{
}

WorkstationValues WorkstationSettings::values() const
{
    WorkstationValues v;
    v.bench_configuration = settings_->value(kBench, v.bench_configuration).toString();
    v.simulator_profile = settings_->value(kProfile, v.simulator_profile).toString();
    v.sessions_folder = settings_->value(kSessions, v.sessions_folder).toString();
    v.reports_folder = settings_->value(kReports, v.reports_folder).toString();
    v.language = settings_->value(kLanguage, v.language).toString();
    bool loss_ok = false;
    const double loss = settings_->value(kLinkLoss, v.max_link_loss_pct).toDouble(&loss_ok);
    if (loss_ok)
        v.max_link_loss_pct = loss;
    if (settings_->contains(kRoles))
        v.operator_roles = settings_->value(kRoles).toStringList();
    settings_->beginGroup(kLimits);
    for (const QString &quantity : settings_->childKeys()) {
        bool ok = false;
        const double value = settings_->value(quantity).toDouble(&ok);
        if (ok)
            v.limits_arcsec[quantity] = value;
    }
    settings_->endGroup();
    return v;
}

void WorkstationSettings::setValues(const WorkstationValues &values, const QStringList &shipped_profiles)
{
    const QStringList problems = validateWorkstationValues(values, shipped_profiles);
    if (!problems.isEmpty())
        throw std::invalid_argument("settings: " + problems.join(QStringLiteral("; ")).toStdString());
    settings_->setValue(kBench, values.bench_configuration);
    settings_->setValue(kProfile, values.simulator_profile);
    settings_->setValue(kSessions, values.sessions_folder);
    settings_->setValue(kReports, values.reports_folder);
    settings_->setValue(kLanguage, values.language);
    settings_->setValue(kLinkLoss, values.max_link_loss_pct);
    settings_->setValue(kRoles, values.operator_roles);
    settings_->remove(kLimits);
    settings_->beginGroup(kLimits);
    for (auto it = values.limits_arcsec.cbegin(); it != values.limits_arcsec.cend(); ++it)
        settings_->setValue(it.key(), it.value());
    settings_->endGroup();
}

QStringList WorkstationSettings::limitEntries() const
{
    QStringList entries;
    const WorkstationValues v = values();
    for (auto it = v.limits_arcsec.cbegin(); it != v.limits_arcsec.cend(); ++it)
        entries << it.key() + QLatin1Char('=') + QString::number(it.value(), 'g', 17);
    return entries;
}

void WorkstationSettings::restoreWindow(QMainWindow &window) const
{
    const QByteArray geometry = windowGeometry();
    if (!geometry.isEmpty())
        window.restoreGeometry(geometry);
    const QByteArray state = windowState();
    if (!state.isEmpty())
        window.restoreState(state);
}

void WorkstationSettings::saveWindow(const QMainWindow &window)
{
    settings_->setValue(kGeometry, window.saveGeometry());
    settings_->setValue(kState, window.saveState());
}

QByteArray WorkstationSettings::windowGeometry() const
{
    return settings_->value(kGeometry).toByteArray();
}

QByteArray WorkstationSettings::windowState() const
{
    return settings_->value(kState).toByteArray();
}

void WorkstationSettings::sync()
{
    settings_->sync();
}

QString WorkstationSettings::fileName() const
{
    return settings_->fileName();
}

} // namespace starbench::ui
