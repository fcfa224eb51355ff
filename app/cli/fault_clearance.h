#pragma once

#include "hal/api/turntable.h"

#include <QString>
#include <QTextStream>
#include <optional>
#include <string>

namespace starbench::app {

// A person's word before a run moves a table that holds a fault only a person may clear
// (an emergency stop, a limit switch, a following error): `--clear-faults`, or "yes" at the
// prompt when standard input is a terminal.
struct FaultClearance {
    bool may_run = true;
    // The event to record in the session when a fault was cleared ("cleared by the operator").
    std::optional<std::string> cleared_event;
    std::string refusal;  // why the run may not start, when !may_run
};

// Asks `in` only when `interactive`; never clears a fault without the person's word.
FaultClearance clearFaultsForAPerson(hal::Turntable &turntable, bool clear_faults, bool interactive,
                                     QTextStream &in, QTextStream &out);

// True when standard input is a terminal a person can answer at.
bool stdinIsTerminal();

} // namespace starbench::app
