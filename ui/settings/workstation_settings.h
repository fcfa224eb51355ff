#pragma once

#include <QByteArray>
#include <QMap>
#include <QSettings>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

class QMainWindow;

namespace starbench::ui {

// The workstation's settings, kept in QSettings (organisation and application
// "StarBench"): the bench configuration file (empty: the simulated bench), the simulator
// profile (a shipped name or a JSON file), the specification limits (the quantities and
// arcsec values of the CLI's --limit), the sessions and reports folders, the language
// ("en" or "zh_CN"), the largest share of bad or dropped frames the bench check accepts
// from a sensor's link (percent), the roles an operator signs in with, and the main
// window's geometry and dock state.
struct WorkstationValues {
    QString bench_configuration;
    QString simulator_profile = QStringLiteral("default");
    QMap<QString, double> limits_arcsec;  // quantity -> 3-sigma limit
    QString sessions_folder;
    QString reports_folder;
    QString language = QStringLiteral("en");
    double max_link_loss_pct = 1.0;  // bad or dropped frames of a sensor's link, percent
    // The roles an operator signs in with (File > Sign in), in the order offered.
    QStringList operator_roles = defaultOperatorRoles();

    static QStringList defaultOperatorRoles() { return {QStringLiteral("technician"), QStringLiteral("reviewer")}; }
};

// Every problem of `values`, each naming the setting ("limit te_single.x: ..."): a bench
// configuration or profile file that does not exist, a folder that is set but is not an
// existing directory (empty: the application's default), a limit on an unknown quantity or one that is not a positive finite number,
// an unknown language, a link loss share outside 0..100 %, no operator role or an empty or repeated one. A profile without '/' and not ending in ".json" is a shipped name:
// it is checked against `shipped_profiles` when that list is not empty.
QStringList validateWorkstationValues(const WorkstationValues &values, const QStringList &shipped_profiles = {});

// The languages offered: "en", "zh_CN".
QStringList workstationLanguages();

// A limit as typed in the dialog; empty text is no limit. Returns the reason it is refused.
QString parseLimitText(const QString &quantity, const QString &text, std::optional<double> &limit_arcsec);

class WorkstationSettings {
public:
    // The user's settings (QSettings("StarBench", "StarBench")).
    WorkstationSettings();
    // Settings in a file of its own (tests, portable installs).
    WorkstationSettings(const QString &file_path, QSettings::Format format);

    WorkstationValues values() const;
    // Writes `values` after validateWorkstationValues; throws std::invalid_argument with
    // every problem when there is any, writing nothing.
    void setValues(const WorkstationValues &values, const QStringList &shipped_profiles = {});

    // The limits as the CLI's --limit entries, "quantity=arcsec".
    QStringList limitEntries() const;

    void restoreWindow(QMainWindow &window) const;
    void saveWindow(const QMainWindow &window);
    QByteArray windowGeometry() const;
    QByteArray windowState() const;

    void sync();
    QString fileName() const;
    // The store itself, for what keeps its own keys in it (the wizards' WizardMemory).
    QSettings &store() { return *settings_; }

private:
    std::unique_ptr<QSettings> settings_;
};

} // namespace starbench::ui
