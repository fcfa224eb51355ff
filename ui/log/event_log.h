#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QVector>

namespace starbench::ui {

// The workstation's event log: what the operator did and what the devices said.
// Lives on the UI thread; other threads post to it with a queued invocation.
class EventLog : public QObject {
    Q_OBJECT
public:
    enum class Level { Info, Warning, Error };
    Q_ENUM(Level)
    struct Entry {
        QDateTime time;
        Level level;
        QString text;
    };

    using QObject::QObject;

    void info(const QString &text) { add(Level::Info, text); }
    void warning(const QString &text) { add(Level::Warning, text); }
    void error(const QString &text) { add(Level::Error, text); }
    // An entry kept from elsewhere (a window rebuilt), with its own time.
    void append(const Entry &entry);
    const QVector<Entry> &entries() const { return entries_; }

    static QString format(const Entry &entry);

signals:
    void entryAdded(const starbench::ui::EventLog::Entry &entry);

private:
    void add(Level level, const QString &text);
    QVector<Entry> entries_;
};

} // namespace starbench::ui
