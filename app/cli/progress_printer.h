#pragma once

#include "core/run/runner.h"

#include <QElapsedTimer>
#include <QString>
#include <QTextStream>
#include <mutex>
#include <optional>

namespace starbench::app {

// Prints a run's progress: a bar redrawn in place on a terminal, a plain line per tenth of
// the run when the output is piped. On a virtual clock the bench time says nothing of how
// long the person waits: the ETA is then the wall time still to go, from the wall time
// per bench second so far, with the bench time beside it. Thread-safe: the runner calls it
// from its thread.
class ProgressPrinter {
public:
    ProgressPrinter(QTextStream &out, bool terminal, bool virtual_clock = false)
        : out_(out), terminal_(terminal), virtual_clock_(virtual_clock)
    {
        wall_.start();
    }
    void update(const RunProgress &progress);
    void message(const QString &line);  // an event line, printed between bars
    void finish();

    // "ETA 12 s (bench 26 h 43 min)" on a virtual clock, "ETA 26 h 43 min" on a real one.
    QString etaText(const RunProgress &progress) const;

private:
    QTextStream &out_;
    bool terminal_;
    bool virtual_clock_;
    QElapsedTimer wall_;
    std::mutex mutex_;
    int last_decile_ = -1;
    bool bar_shown_ = false;
};

// The line `starbench run` prints for a runner event, or nothing: the replay check always
// (it tells whether a resumed run reproduces the recording), the rest only when they warn
// or fail ("warning: TEXT", "error: TEXT"). Steps' progress is in the bar.
std::optional<QString> runEventLine(const RunEvent &event);

// True when stdout is a terminal (and TERM is not "dumb").
bool stdoutIsTerminal();
QString formatDuration(double seconds);

} // namespace starbench::app
