// The workstation switches its language while it runs: the shell installs the new
// translation and rebuilds the main window, carrying over the event log, the planner's
// parameters and the layout; with a test wizard open it waits for the wizard to close.
#include "app/cli/bench_options.h"
#include "app/composition_root.h"
#include "hal/api/bench.h"
#include "ui/i18n/workstation_translator.h"
#include "ui/log/event_log.h"
#include "ui/mainwindow/main_window.h"
#include "ui/mainwindow/workstation_shell.h"
#include "ui/planner/planner_panel.h"
#include "ui/settings/settings_dialog.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/wizard_context.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "workstation_rig.h"

using namespace starbench;

namespace {

QString firstMenuTitle(ui::MainWindow &window) { return window.menuBar()->actions().value(0)->text(); }

bool hasChinese(const QString &text) { return text.contains(QRegularExpression(QStringLiteral("[\\x{4e00}-\\x{9fff}]"))); }

bool logContains(ui::MainWindow &window, const QString &part)
{
    for (const auto &entry : window.eventLog().entries())
        if (entry.text.contains(part))
            return true;
    return false;
}

} // namespace

class LanguageSwitchTest : public QObject {
    Q_OBJECT

private slots:
    void init()
    {
        ui::installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en"));
        rig_ = std::make_unique<WorkstationRig>(5);
        shell_ = std::make_unique<ui::WorkstationShell>(rig_->bench, *rig_->wizards, *rig_->settings, QStringList{QStringLiteral("default")});
        shell_->show();
        QVERIFY(QTest::qWaitForWindowExposed(&shell_->window()));
    }
    void cleanup()
    {
        shell_.reset();
        rig_.reset();
        ui::installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en"));
    }

    void aSwitchRebuildsTheWindowInTheNewLanguageAndKeepsWhatTheOperatorHad()
    {
        QCOMPARE(firstMenuTitle(shell_->window()), QStringLiteral("&File"));
        shell_->window().eventLog().warning(QStringLiteral("collimator lamp replaced"));
        PlanParameters parameters = *shell_->window().plannerPanel().parameters();
        parameters.te_single.positions = 137;
        shell_->window().plannerPanel().setParameters(parameters);
        QSignalSpy rebuilt(shell_.get(), &ui::WorkstationShell::windowRebuilt);

        QVERIFY(shell_->switchLanguage(QStringLiteral("zh_CN")));
        QCOMPARE(rebuilt.count(), 1);
        ui::MainWindow &window = shell_->window();
        QCOMPARE(rebuilt.first().at(0).value<ui::MainWindow *>(), &window);
        QVERIFY2(hasChinese(firstMenuTitle(window)), qPrintable(firstMenuTitle(window)));
        auto *stop = window.findChild<QPushButton *>(QStringLiteral("jogEmergencyStop"));
        QVERIFY(stop);
        QVERIFY2(hasChinese(stop->text()), qPrintable(stop->text()));
        QVERIFY(window.isVisible());
        QVERIFY(logContains(window, QStringLiteral("collimator lamp replaced")));
        QVERIFY(logContains(window, QStringLiteral("zh_CN")));
        // One log across the windows, in time order: nothing of the new window before the old's.
        const auto &entries = window.eventLog().entries();
        for (qsizetype i = 1; i < entries.size(); ++i)
            QVERIFY2(entries[i - 1].time <= entries[i].time, qPrintable(entries[i].text));
        QCOMPARE(window.plannerPanel().parameters()->te_single.positions, 137);

        QVERIFY(shell_->switchLanguage(QStringLiteral("en")));
        QCOMPARE(firstMenuTitle(shell_->window()), QStringLiteral("&File"));
        QCOMPARE(shell_->window().findChild<QPushButton *>(QStringLiteral("jogEmergencyStop"))->text(),
                 QStringLiteral("EMERGENCY STOP"));
        QCOMPARE(rebuilt.count(), 2);
    }

    void choosingTheLanguageInTheSettingsDialogSwitchesIt()
    {
        QSignalSpy rebuilt(shell_.get(), &ui::WorkstationShell::windowRebuilt);
        QTimer::singleShot(0, [] {
            auto *dialog = qobject_cast<ui::SettingsDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            auto *language = dialog->findChild<QComboBox *>(QStringLiteral("settingsLanguage"));
            language->setCurrentIndex(language->findData(QStringLiteral("zh_CN")));
            QTest::mouseClick(dialog->findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok), Qt::LeftButton);
        });
        shell_->window().openSettings();
        QTRY_COMPARE(rebuilt.count(), 1);
        QCOMPARE(rebuilt.first().at(1).toString(), QStringLiteral("zh_CN"));
        QCOMPARE(rig_->settings->values().language, QStringLiteral("zh_CN"));
        QVERIFY(hasChinese(firstMenuTitle(shell_->window())));
    }

    void withAWizardOpenTheSwitchWaitsUntilItCloses()
    {
        ui::MainWindow *before = &shell_->window();
        ui::ProcedureWizard *wizard = before->openWizard(static_cast<int>(Procedure::TeSingle));
        QVERIFY(wizard);
        QSignalSpy rebuilt(shell_.get(), &ui::WorkstationShell::windowRebuilt);
        QVERIFY(shell_->switchLanguage(QStringLiteral("zh_CN")));
        QVERIFY(shell_->switchPending());
        QCOMPARE(rebuilt.count(), 0);
        QCOMPARE(&shell_->window(), before);
        // Said in the language just chosen.
        const QString waits = QCoreApplication::translate("starbench::ui::WorkstationShell",
                                                          "the new language applies once the test wizard is closed");
        QVERIFY2(hasChinese(waits), qPrintable(waits));
        QVERIFY(logContains(*before, waits));
        QVERIFY(wizard->close());
        QTRY_COMPARE(rebuilt.count(), 1);
        QVERIFY(!shell_->switchPending());
        QVERIFY(hasChinese(firstMenuTitle(shell_->window())));
    }

    void aLanguageWithoutATranslationChangesNothing()
    {
        QSignalSpy rebuilt(shell_.get(), &ui::WorkstationShell::windowRebuilt);
        QVERIFY(!shell_->switchLanguage(QStringLiteral("xx_YY")));
        QCOMPARE(rebuilt.count(), 0);
        QCOMPARE(firstMenuTitle(shell_->window()), QStringLiteral("&File"));
        QVERIFY(logContains(shell_->window(), QStringLiteral("xx_YY")));
    }

private:
    std::unique_ptr<WorkstationRig> rig_;
    std::unique_ptr<ui::WorkstationShell> shell_;
};

QTEST_MAIN(LanguageSwitchTest)
#include "language_switch_test.moc"
