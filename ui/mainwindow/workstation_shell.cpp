#include "ui/mainwindow/workstation_shell.h"

#include "ui/i18n/workstation_translator.h"
#include "ui/log/event_log.h"
#include "ui/mainwindow/main_window.h"
#include "ui/planner/planner_panel.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/operator_session.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/wizard_context.h"

#include <QCoreApplication>
#include <QTimer>

namespace starbench::ui {

WorkstationShell::WorkstationShell(hal::Bench &bench, WizardContext &wizards, WorkstationSettings &settings,
                                   QStringList shipped_profiles, QObject *parent)
    : QObject(parent), bench_(bench), wizards_(wizards), settings_(settings),
      shipped_profiles_(std::move(shipped_profiles)), log_(new EventLog(this)), operator_(new OperatorSession(this))
{
    wizards_.operator_session = operator_;
    buildWindow();
}

WorkstationShell::~WorkstationShell()
{
    window_.reset();
    wizards_.operator_session = nullptr;
}

void WorkstationShell::show() { window_->show(); }

void WorkstationShell::buildWindow()
{
    window_ = std::make_unique<MainWindow>(bench_, wizards_, settings_, log_);
    window_->setShippedProfiles(shipped_profiles_);
    // Queued: the window that asks is inside its settings dialog's slot when it does.
    connect(window_.get(), &MainWindow::languageChosen, this,
            [this](const QString &language) { switchLanguage(language); }, Qt::QueuedConnection);
}

bool WorkstationShell::switchLanguage(const QString &language)
{
    if (!installWorkstationLanguage(*QCoreApplication::instance(), language)) {
        window_->eventLog().error(tr("no translation for language \"%1\"; the language stays as it is").arg(language));
        return false;
    }
    pending_language_ = language;
    if (ProcedureWizard *wizard = window_->openWizardWindow()) {
        window_->eventLog().info(tr("the new language applies once the test wizard is closed"));
        connect(wizard, &QObject::destroyed, this, [this] { QTimer::singleShot(0, this, &WorkstationShell::rebuild); });
        return true;
    }
    rebuild();
    return true;
}

void WorkstationShell::rebuild()
{
    if (pending_language_.isEmpty() || window_->openWizardWindow())
        return;
    const QString language = pending_language_;
    pending_language_.clear();
    const bool was_visible = window_->isVisible();
    settings_.saveWindow(*window_);
    const std::optional<PlanParameters> parameters = window_->plannerPanel().parameters();
    window_.reset();  // stops its live acquisition before the new window starts its own

    buildWindow();
    if (parameters)
        window_->plannerPanel().setParameters(*parameters);
    window_->eventLog().info(tr("language: %1").arg(language));
    if (was_visible)
        window_->show();
    emit windowRebuilt(window_.get(), language);
}

} // namespace starbench::ui
