#include "app/cli/fault_clearance.h"

#include "core/campaign/run_preparation.h"
#include "hal/api/device_fault.h"

#include <unistd.h>

namespace starbench::app {

bool stdinIsTerminal()
{
    return ::isatty(STDIN_FILENO) == 1;
}

FaultClearance clearFaultsForAPerson(hal::Turntable &turntable, bool clear_faults, bool interactive,
                                     QTextStream &in, QTextStream &out)
{
    const std::optional<std::string> fault = faultForAPerson(turntable);
    if (!fault)
        return {};
    bool cleared_by_word = clear_faults;
    std::string how = "--clear-faults";
    if (!clear_faults && interactive) {
        out << QString::fromStdString(*fault) << ", which only a person may clear.\n"
            << "Is the bench safe, and should the fault be cleared now? [y/N] ";
        out.flush();
        const QString answer = in.readLine().trimmed().toLower();
        cleared_by_word = answer == QLatin1String("y") || answer == QLatin1String("yes");
        how = "the prompt";
    }
    if (!cleared_by_word)
        return {false, std::nullopt,
                *fault + ", which only a person may clear: make the bench safe, then run again with --clear-faults"
                    + std::string(interactive ? " or answer yes at the prompt" : "")};
    try {
        turntable.clearFault();
    } catch (const hal::DeviceFault &e) {
        return {false, std::nullopt, *fault + "; clearing it failed: " + e.what()};
    }
    if (const std::optional<std::string> still = faultForAPerson(turntable))
        return {false, std::nullopt, *still + " after the clear: it must be cleared at the controller"};
    return {true, *fault + "; cleared by the operator (" + how + ")", {}};
}

} // namespace starbench::app
