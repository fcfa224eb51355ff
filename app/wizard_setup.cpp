#include "app/wizard_setup.h"

#include "app/cli/archive_command.h"
#include "app/cli/recorded_run.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "app/unit_specifications.h"
#include "core/campaign/run_preparation.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_settings.h"

#include <QDateTime>
#include <QDir>
#include <QStandardPaths>
#include <QTextStream>
#include <stdexcept>

namespace starbench::app {

QString sessionsFolder(const ui::WorkstationValues &settings)
{
    if (!settings.sessions_folder.isEmpty())
        return settings.sessions_folder;
    const QString documents = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    return QDir(documents.isEmpty() ? QDir::homePath() : documents).filePath(QStringLiteral("StarBench sessions"));
}

void setUpWizardContext(const BenchChoice &choice, hal::Bench &bench, const ui::WorkstationValues &values,
                        const std::string &software_version, ui::WizardContext &wizards)
{
    wizards.instrument = planInstrumentOf(bench);
    wizards.sessions_folder = sessionsFolder(values);
    wizards.seed = choice.seed.value_or(1);
    wizards.software_version = software_version;
    ui::applyWorkstationValues(values, wizards);
    wizards.queue_for_archive = [](const QString &session_path) { queueForArchive(session_path); };
    wizards.specification_for_model = [](const std::string &uut_model) { return specificationForModel(uut_model); };
    setUpWizardEquipment(wizards);
    setUpWizardResume(wizards);
    if (!choice.configuration.empty() || choice.kind != "sim") {
        wizards.bench_json = sessionBenchJson(choice, bench.description);
        return;
    }
    // The plain simulated bench: as fast as the computer allows, and the session equals
    // the command line's with the same seed.
    BenchChoice run_choice = choice;
    run_choice.clock = BenchClock::Virtual;
    wizards.bench_json = sessionBenchJson(run_choice, makeBench(run_choice).description);
    wizards.open_run_bench = [run_choice] { return makeBench(run_choice); };
}

void setUpWizardResume(ui::WizardContext &wizards)
{
    wizards.open_resumable = [](const QString &session_path) {
        RecordedRun recorded = openRecordedRun(*makeSqliteSessionStorage(), session_path.toStdString());
        QString bench_problems;
        QTextStream err(&bench_problems);
        std::optional<hal::Bench> bench = openBench(recorded.choice, BenchClock::Virtual, err);
        if (!bench)
            throw std::invalid_argument(bench_problems.trimmed().toStdString());
        // As `starbench run --resume` without --clear-faults: a fault only a person may clear
        // keeps the table still (a simulated bench is fresh and holds none).
        if (!bench->deterministic)
            if (const std::optional<std::string> fault = faultForAPerson(*bench->turntable))
                throw std::invalid_argument(*fault + ": clear it at the controller, then resume");
        ui::ResumableRun run;
        run.run_options = resumedRunOptions(recorded, *bench);
        run.session = std::move(recorded.session);
        run.plan = std::move(recorded.plan);
        run.bench = std::move(bench);
        return run;
    };
}

void setUpWizardEquipment(ui::WizardContext &wizards)
{
    wizards.registered_equipment = [](const QStringList &entries, std::vector<std::string> &events) {
        return registeredEquipment(entries, events);
    };
    wizards.expired_equipment = [](const std::vector<CalibratedEquipment> &items) {
        SessionIdentity identity;
        identity.equipment = items;
        return expiredEquipment(identity, QDateTime::currentDateTimeUtc().date());
    };
}

} // namespace starbench::app
