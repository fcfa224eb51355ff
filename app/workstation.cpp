#include "app/workstation.h"

#include "app/cli/bench_options.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "app/profiles.h"
#include "ui/i18n/workstation_translator.h"
#include "ui/mainwindow/workstation_shell.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_settings.h"

#include <QApplication>
#include <QDir>
#include <QIcon>
#include <QStandardPaths>

namespace starbench::app {
namespace {

// The command line's bench, or the one the settings name when the command line names none.
BenchChoice chooseBench(const Options &options, const ui::WorkstationValues &settings)
{
    BenchChoice choice = options.bench;
    if (choice.configuration.empty() && choice.kind == "sim" && !settings.bench_configuration.isEmpty())
        choice.configuration = settings.bench_configuration.toStdString();
    if (!choice.profile_explicit && !settings.simulator_profile.isEmpty()) {
        choice.profile = settings.simulator_profile.toStdString();
        choice.profile_explicit = !choice.configuration.empty();
    }
    return choice;
}

QString sessionsFolder(const ui::WorkstationValues &settings)
{
    if (!settings.sessions_folder.isEmpty())
        return settings.sessions_folder;
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return QDir(documents.isEmpty() ? QDir::homePath() : documents).filePath(QStringLiteral("StarBench sessions"));
}

} // namespace

int runWorkstation(const Options &options, QTextStream &err)
{
    ui::WorkstationSettings settings;
    const ui::WorkstationValues values = settings.values();
    if (!ui::installWorkstationLanguage(*QCoreApplication::instance(), values.language))
        err << "starbench: no translation for language \"" << values.language << "\"; using English\n";

    const BenchChoice choice = chooseBench(options, values);
    std::optional<hal::Bench> bench = openBench(choice, BenchClock::RealTime, err);
    if (!bench)
        return 2;

    ui::WizardContext wizards(*bench);
    wizards.instrument = planInstrumentOf(*bench);
    wizards.sessions_folder = sessionsFolder(values);
    wizards.seed = choice.seed.value_or(1);
    wizards.software_version = STARBENCH_VERSION;
    ui::applyWorkstationValues(values, wizards);
    try {
        wizards.bench_json = sessionBenchJson(choice, bench->description);
    } catch (const std::exception &e) {
        err << "starbench: " << e.what() << "\n";
        return 2;
    }
    // The plain simulated bench runs a wizard's test on a fresh bench of its own on the
    // virtual clock, as `starbench run` does: as fast as the computer allows, and the
    // session equals the command line's with the same seed.
    if (choice.configuration.empty() && choice.kind == "sim") {
        wizards.open_run_bench = [choice] {
            BenchChoice run_choice = choice;
            run_choice.clock = BenchClock::Virtual;
            return makeBench(run_choice);
        };
    }

    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/starbench.svg")));
    ui::WorkstationShell shell(*bench, wizards, settings, shippedProfileNames());
    shell.show();
    return QApplication::exec();
}

} // namespace starbench::app
