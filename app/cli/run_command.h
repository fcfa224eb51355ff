#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// Exit codes of the commands that run, plan, analyse and verify (docs/CLI.md).
enum ExitCode {
    kExitOk = 0,
    kExitFailed = 1,          // the run failed, the analysis failed, or verification failed
    kExitUsage = 2,           // a bad option, parameter, profile or file
    kExitRejected = 3,        // the dry run rejected the plan: nothing moved
    kExitSpecFailed = 4,      // finished, but a result is beyond its specification limit
    kExitInterrupted = 5,     // aborted, interrupted or held for a person: the session is kept and can be resumed
    // finished, but the result is incomplete: a part has fewer valid steps than its share
    // (parts.min_valid_share), or a part could not be analysed (its reason is printed)
    kExitIncomplete = 6,
};

// `starbench run PROCEDURE ... --out FILE` and `starbench run --resume FILE`.
int runRunCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
