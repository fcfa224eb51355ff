#include "app/cli/progress_printer.h"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace starbench::app {

bool stdoutIsTerminal()
{
    return isatty(fileno(stdout)) != 0 && qEnvironmentVariable("TERM") != QLatin1String("dumb");
}

QString formatDuration(double seconds)
{
    if (!std::isfinite(seconds) || seconds < 0.0)
        return QStringLiteral("--");
    const auto total = static_cast<long long>(std::llround(seconds));
    const long long h = total / 3600, m = (total % 3600) / 60, s = total % 60;
    if (h > 0)
        return QStringLiteral("%1 h %2 min").arg(h).arg(m, 2, 10, QLatin1Char('0'));
    if (m > 0)
        return QStringLiteral("%1 min %2 s").arg(m).arg(s, 2, 10, QLatin1Char('0'));
    return QStringLiteral("%1 s").arg(s);
}

void ProgressPrinter::update(const RunProgress &p)
{
    std::lock_guard lock(mutex_);
    const double fraction = p.steps_total > 0 ? static_cast<double>(p.steps_done) / p.steps_total : 0.0;
    const QString part = QString::fromStdString(procedureName(p.part));
    if (terminal_) {
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(std::lround(fraction * kWidth));
        out_ << "\r[" << QString(filled, QLatin1Char('#')) << QString(kWidth - filled, QLatin1Char('.')) << "] "
             << QStringLiteral("%1%").arg(fraction * 100.0, 5, 'f', 1) << "  step " << p.steps_done << "/"
             << p.steps_total << "  " << part << "  bench " << formatDuration(p.bench_elapsed_s) << ", "
             << etaText(p) << "   ";
        bar_shown_ = true;
    } else {
        const int decile = static_cast<int>(std::floor(fraction * 10.0 + 1e-9));
        if (decile == last_decile_)
            return;
        last_decile_ = decile;
        out_ << "progress " << QStringLiteral("%1%").arg(fraction * 100.0, 0, 'f', 0) << ": step " << p.steps_done
             << "/" << p.steps_total << " (" << part << "), bench time " << formatDuration(p.bench_elapsed_s)
             << ", " << etaText(p) << "\n";
    }
    out_.flush();
}

QString ProgressPrinter::etaText(const RunProgress &p) const
{
    if (!virtual_clock_)
        return QStringLiteral("ETA ") + formatDuration(p.eta_s);
    const double wall_s = static_cast<double>(wall_.elapsed()) / 1000.0;
    const double wall_eta_s = p.bench_elapsed_s > 0.0 ? p.eta_s * wall_s / p.bench_elapsed_s : -1.0;
    return QStringLiteral("ETA %1 (bench %2)").arg(formatDuration(wall_eta_s), formatDuration(p.eta_s));
}

void ProgressPrinter::message(const QString &line)
{
    std::lock_guard lock(mutex_);
    if (bar_shown_)
        out_ << "\n";
    bar_shown_ = false;
    out_ << line << "\n";
    out_.flush();
}

void ProgressPrinter::finish()
{
    std::lock_guard lock(mutex_);
    if (bar_shown_)
        out_ << "\n";
    bar_shown_ = false;
    out_.flush();
}

std::optional<QString> runEventLine(const RunEvent &event)
{
    const QString text = QString::fromStdString(event.record.text);
    if (event.kind == RunEventKind::ReplayChecked)
        return text;
    switch (event.record.level) {
    case EventLevel::Info:
        return std::nullopt;
    case EventLevel::Warning:
        return QStringLiteral("warning: ") + text;
    case EventLevel::Error:
        return QStringLiteral("error: ") + text;
    }
    return std::nullopt;
}

} // namespace starbench::app
