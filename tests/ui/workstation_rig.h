#pragma once

// What the main window needs, as the window tests build it: a simulated bench on the
// real-time clock, its wizard context with the sessions in a temporary folder, and the
// settings in an INI file there.
#include "app/cli/bench_options.h"
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "hal/api/bench.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"

#include <QTemporaryDir>
#include <memory>

struct WorkstationRig {
    QTemporaryDir folder;
    starbench::hal::Bench bench;
    std::unique_ptr<starbench::ui::WizardContext> wizards;
    std::unique_ptr<starbench::ui::WorkstationSettings> settings;

    explicit WorkstationRig(unsigned seed) : bench(benchOf(seed))
    {
        wizards = std::make_unique<starbench::ui::WizardContext>(bench);
        wizards->instrument = starbench::planInstrumentOf(bench);
        wizards->sessions_folder = folder.path();
        settings = std::make_unique<starbench::ui::WorkstationSettings>(folder.filePath(QStringLiteral("settings.ini")),
                                                                        QSettings::IniFormat);
    }
    WorkstationRig(const WorkstationRig &) = delete;
    WorkstationRig &operator=(const WorkstationRig &) = delete;

private:
    static starbench::hal::Bench benchOf(unsigned seed)
    {
        starbench::app::BenchChoice choice;
        choice.seed = seed;
        choice.clock = starbench::app::BenchClock::RealTime;
        return starbench::app::makeBench(choice);
    }
};
