#include "ui/log/log_panel.h"

#include "ui/log/event_log.h"

namespace starbench::ui {

LogPanel::LogPanel(EventLog &log, QWidget *parent) : QPlainTextEdit(parent)
{
    setReadOnly(true);
    setMaximumBlockCount(5000);
    for (const auto &entry : log.entries())
        appendPlainText(EventLog::format(entry));
    connect(&log, &EventLog::entryAdded, this,
            [this](const EventLog::Entry &entry) { appendPlainText(EventLog::format(entry)); });
}

} // namespace starbench::ui
