#pragma once

#include "app/cli/bench_options.h"

namespace starbench::hal {
struct Bench;
}
namespace starbench::ui {
struct WizardContext;
struct WorkstationValues;
}

namespace starbench::app {

// Where the workstation's sessions go: the settings' folder, else "StarBench sessions"
// in the user's documents (or home) folder.
QString sessionsFolder(const ui::WorkstationValues &settings);

// The test wizards' context on the workstation's bench: the planner's instrument, the
// bench description for the session header, the seed, the software version, and the
// settings' limits and sessions folder. On the plain simulated bench each wizard's run
// gets a fresh bench of its own on the virtual clock, as `starbench run` opens one, and
// the header describes that bench (its clock included), not the window's real-time one.
// The equipment named by registry entry is resolved and checked as `starbench run`
// does (setUpWizardEquipment), and an OPEN session is resumed as `starbench run --resume`
// resumes it (setUpWizardResume). Throws std::exception when the bench description cannot be built.
void setUpWizardContext(const BenchChoice &choice, hal::Bench &bench, const ui::WorkstationValues &values,
                        const std::string &software_version, ui::WizardContext &wizards);

// The wizards' equipment by archive registry entry and its calibration check, through the
// command line's own code (registeredEquipment, expiredEquipment).
void setUpWizardEquipment(ui::WizardContext &wizards);

// File > Resume: an OPEN session continued with the checks of `starbench run --resume`
// (openRecordedRun, the header's bench on the virtual clock, a table fault refused).
void setUpWizardResume(ui::WizardContext &wizards);

} // namespace starbench::app
