#pragma once

// The starbench executable run as a test's child process (STARBENCH_EXECUTABLE, defined
// by the test's target): exit code and output, killed when it overruns.
#include <QProcess>
#include <QString>
#include <QStringList>
#include <functional>

namespace starbench::testing_support {

struct StarbenchOutcome {
    int exit_code = -1;  // -1 when it crashed or was killed for overrunning
    QString out;
    QString err;
};

// `in_child` runs in the child between fork and exec (QProcess::setChildProcessModifier):
// e.g. a resource limit for that one process.
inline StarbenchOutcome runStarbench(const QStringList &args, int timeout_ms = 120000,
                                     const std::function<void()> &in_child = {})
{
    QProcess p;
    if (in_child)
        p.setChildProcessModifier(in_child);
    p.start(QStringLiteral(STARBENCH_EXECUTABLE), args);
    if (!p.waitForFinished(timeout_ms))
        p.kill();
    p.waitForFinished();
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

} // namespace starbench::testing_support
