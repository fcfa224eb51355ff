#include "app/workstation.h"

#include "app/cli/bench_options.h"
#include "app/composition_root.h"
#include "app/profiles.h"
#include "app/wizard_setup.h"
#include "ui/i18n/workstation_translator.h"
#include "ui/mainwindow/workstation_shell.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"

#include <QApplication>
#include <QIcon>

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
    try {
        setUpWizardContext(choice, *bench, values, STARBENCH_VERSION, wizards);
    } catch (const std::exception &e) {
        err << "starbench: " << e.what() << "\n";
        return 2;
    }

    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/starbench.svg")));
    ui::WorkstationShell shell(*bench, wizards, settings, shippedProfileNames());
    shell.show();
    return QApplication::exec();
}

} // namespace starbench::app
