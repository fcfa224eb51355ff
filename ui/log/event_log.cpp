#include "ui/log/event_log.h"

namespace starbench::ui {

void EventLog::add(Level level, const QString &text)
{
    entries_.push_back({QDateTime::currentDateTime(), level, text});
    emit entryAdded(entries_.back());
}

void EventLog::append(const Entry &entry)
{
    entries_.push_back(entry);
    emit entryAdded(entries_.back());
}

QString EventLog::format(const Entry &entry)
{
    static const char *const kLevelNames[] = {"info", "warning", "error"};
    return QStringLiteral("%1  %2  %3")
        .arg(entry.time.toString(QStringLiteral("HH:mm:ss.zzz")),
             QString::fromLatin1(kLevelNames[static_cast<int>(entry.level)]).leftJustified(7), entry.text);
}

} // namespace starbench::ui
