#pragma once

#include <QObject>
#include <QPointer>
#include <QStringList>
#include <memory>

namespace starbench::hal {
struct Bench;
}

namespace starbench::ui {

class EventLog;
class MainWindow;
class OperatorSession;
class WorkstationSettings;
struct WizardContext;

// Owns the workstation's main window and switches its language while it runs. Widgets
// built in code take their texts when they are constructed, so the shell installs the
// new translation and builds a fresh window; what the operator had is carried over: the
// window's layout (through the settings), the event log and the planner's parameters.
// With a test wizard open the switch waits until the wizard has closed, so no run is
// disturbed. `bench`, `wizards` and `settings` must outlive the shell.
class WorkstationShell : public QObject {
    Q_OBJECT
public:
    WorkstationShell(hal::Bench &bench, WizardContext &wizards, WorkstationSettings &settings,
                     QStringList shipped_profiles, QObject *parent = nullptr);
    ~WorkstationShell() override;

    MainWindow &window() { return *window_; }
    void show();

    // Installs `language` ("en", "zh_CN") and rebuilds the window now, or once the open
    // wizard has closed. Returns false, changing nothing, for a language without a
    // translation.
    bool switchLanguage(const QString &language);
    bool switchPending() const { return !pending_language_.isEmpty(); }

signals:
    // A fresh window in `language` has replaced the previous one.
    void windowRebuilt(starbench::ui::MainWindow *window, const QString &language);

private:
    void buildWindow();
    void rebuild();

    hal::Bench &bench_;
    WizardContext &wizards_;
    WorkstationSettings &settings_;
    QStringList shipped_profiles_;
    EventLog *log_;  // one log for every window the shell builds, so it stays in time order
    OperatorSession *operator_;  // signed in once per workstation session, across the windows
    std::unique_ptr<MainWindow> window_;
    QString pending_language_;
};

} // namespace starbench::ui
