#pragma once

#include <QPlainTextEdit>

namespace starbench::ui {

class EventLog;

// Shows the event log as it grows.
class LogPanel : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit LogPanel(EventLog &log, QWidget *parent = nullptr);
};

} // namespace starbench::ui
