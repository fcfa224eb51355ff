// The workstation settings in a temporary QSettings file (never the user's): values and
// the window round-trip, bad values are refused by name, and the dialog will not accept
// a negative limit.
#include "app/cli/spec_limits.h"
#include "ui/settings/settings_dialog.h"
#include "ui/settings/workstation_settings.h"

#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QLineEdit>
#include <QMainWindow>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace starbench;
using namespace starbench::ui;

class SettingsTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init()
    {
        dir_ = std::make_unique<QTemporaryDir>();
        QVERIFY(dir_->isValid());
        bench_file_ = dir_->filePath(QStringLiteral("bench.json"));
        QFile file(bench_file_);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{}");
    }

    void valuesRoundTripThroughTheFile()
    {
        const QString path = dir_->filePath(QStringLiteral("starbench.ini"));
        WorkstationValues values;
        values.bench_configuration = bench_file_;
        values.simulator_profile = QStringLiteral("noisy");
        values.limits_arcsec = {{QStringLiteral("te_single.x"), 5.5}, {QStringLiteral("lsfe.total"), 12.0}};
        values.sessions_folder = dir_->path();
        values.reports_folder = dir_->path();
        values.language = QStringLiteral("zh_CN");
        {
            WorkstationSettings settings(path, QSettings::IniFormat);
            settings.setValues(values);
            settings.sync();
            QCOMPARE(settings.fileName(), path);
        }
        WorkstationSettings again(path, QSettings::IniFormat);
        const WorkstationValues read = again.values();
        QCOMPARE(read.bench_configuration, values.bench_configuration);
        QCOMPARE(read.simulator_profile, values.simulator_profile);
        QCOMPARE(read.limits_arcsec, values.limits_arcsec);
        QCOMPARE(read.sessions_folder, values.sessions_folder);
        QCOMPARE(read.reports_folder, values.reports_folder);
        QCOMPARE(read.language, values.language);
        // The entries are what the command line's --limit takes.
        const SpecificationLimits limits = app::parseSpecificationLimits(again.limitEntries());
        QCOMPARE(limits.size(), std::size_t{2});
        QCOMPARE(limits.at("te_single.x"), 5.5);
        QCOMPARE(limits.at("lsfe.total"), 12.0);
    }

    void windowGeometryAndStateRoundTrip()
    {
        const QString path = dir_->filePath(QStringLiteral("window.ini"));
        QMainWindow window;
        window.setCentralWidget(new QWidget);
        auto *dock = new QDockWidget(QStringLiteral("dock"), &window);
        dock->setObjectName(QStringLiteral("dockTest"));
        window.addDockWidget(Qt::LeftDockWidgetArea, dock);
        window.resize(640, 480);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        dock->hide();
        {
            WorkstationSettings settings(path, QSettings::IniFormat);
            settings.saveWindow(window);
            settings.sync();
        }
        QMainWindow restored;
        restored.setCentralWidget(new QWidget);
        auto *restored_dock = new QDockWidget(QStringLiteral("dock"), &restored);
        restored_dock->setObjectName(QStringLiteral("dockTest"));
        restored.addDockWidget(Qt::LeftDockWidgetArea, restored_dock);
        restored.resize(300, 200);
        WorkstationSettings settings(path, QSettings::IniFormat);
        QVERIFY(!settings.windowGeometry().isEmpty());
        QCOMPARE(settings.windowState(), window.saveState());
        settings.restoreWindow(restored);
        restored.show();
        QVERIFY(QTest::qWaitForWindowExposed(&restored));
        QCOMPARE(restored.size(), QSize(640, 480));
        QVERIFY(restored_dock->isHidden());
    }

    void badValuesAreRefusedByName()
    {
        WorkstationSettings settings(dir_->filePath(QStringLiteral("bad.ini")), QSettings::IniFormat);
        WorkstationValues values;
        values.sessions_folder = dir_->filePath(QStringLiteral("missing"));
        values.limits_arcsec[QStringLiteral("hsfe.x")] = -1.0;
        values.limits_arcsec[QStringLiteral("nonsense.q")] = 1.0;
        values.language = QStringLiteral("fr");
        const QStringList problems = validateWorkstationValues(values, {QStringLiteral("default")});
        const QString all = problems.join(QLatin1Char('\n'));
        QVERIFY2(all.contains(QStringLiteral("sessions folder")), qPrintable(all));
        QVERIFY(all.contains(QStringLiteral("limit hsfe.x")));
        QVERIFY(all.contains(QStringLiteral("nonsense.q")));
        QVERIFY(all.contains(QStringLiteral("language")));
        QCOMPARE(problems.size(), 4);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, settings.setValues(values));
        QVERIFY(settings.values().limits_arcsec.isEmpty());  // nothing written

        WorkstationValues unknown_profile;
        unknown_profile.simulator_profile = QStringLiteral("nope");
        QVERIFY(validateWorkstationValues(unknown_profile, {QStringLiteral("default")}).join(QString()).contains(QStringLiteral("nope")));
        QVERIFY(validateWorkstationValues(unknown_profile).isEmpty());
    }

    void dialogRefusesANegativeLimit()
    {
        WorkstationSettings settings(dir_->filePath(QStringLiteral("dialog.ini")), QSettings::IniFormat);
        SettingsDialog dialog(settings, {QStringLiteral("default"), QStringLiteral("noisy")});
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        auto *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
        QVERIFY(ok->isEnabled());
        auto *limit = dialog.findChild<QLineEdit *>(QStringLiteral("settingsLimit:te_single.x"));
        QVERIFY(limit);
        QTest::keyClicks(limit, QStringLiteral("-3"));
        QVERIFY(!ok->isEnabled());
        QVERIFY(dialog.problems().join(QString()).contains(QStringLiteral("te_single.x")));
        dialog.accept();
        QVERIFY(dialog.isVisible());
        QVERIFY(dialog.result() != QDialog::Accepted);
        QVERIFY(settings.values().limits_arcsec.isEmpty());

        limit->selectAll();
        QTest::keyClicks(limit, QStringLiteral("3.5"));
        QVERIFY(ok->isEnabled());
        QTest::mouseClick(ok, Qt::LeftButton);
        QCOMPARE(dialog.result(), static_cast<int>(QDialog::Accepted));
        QCOMPARE(settings.values().limits_arcsec.value(QStringLiteral("te_single.x")), 3.5);
    }

    void dialogRefusesAMissingFolder()
    {
        WorkstationSettings settings(dir_->filePath(QStringLiteral("folders.ini")), QSettings::IniFormat);
        SettingsDialog dialog(settings);
        auto *reports = dialog.findChild<QLineEdit *>(QStringLiteral("settingsReports"));
        reports->setText(dir_->filePath(QStringLiteral("no-such-folder")));
        QVERIFY(dialog.problems().join(QString()).contains(QStringLiteral("reports folder")));
        reports->setText(dir_->path());
        QVERIFY(dialog.problems().isEmpty());
    }

private:
    std::unique_ptr<QTemporaryDir> dir_;
    QString bench_file_;
};

QTEST_MAIN(SettingsTest)
#include "settings_test.moc"
