#pragma once

#include "core/run/runner.h"

#include <QString>
#include <QTextStream>
#include <mutex>

namespace starbench::app {

// Prints a run's progress: a bar redrawn in place on a terminal, a plain line per tenth of
// the run when the output is piped. Thread-safe: the runner calls it from its thread.
class ProgressPrinter {
public:
    ProgressPrinter(QTextStream &out, bool terminal) : out_(out), terminal_(terminal) {}
    void update(const RunProgress &progress);
    void message(const QString &line);  // an event line, printed between bars
    void finish();

private:
    QTextStream &out_;
    bool terminal_;
    std::mutex mutex_;
    int last_decile_ = -1;
    bool bar_shown_ = false;
};

// True when stdout is a terminal (and TERM is not "dumb").
bool stdoutIsTerminal();
QString formatDuration(double seconds);

} // namespace starbench::app
