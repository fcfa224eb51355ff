#include "ui/i18n/workstation_translator.h"
#include "ui/planner/planner_fields.h"

#include <QApplication>
#include <QFile>
#include <QRegularExpression>
#include <QTest>

using namespace starbench::ui;

// The Chinese translation is complete, compiled in, and found under the classes'
// qualified names, as tr() asks for them.
class I18nTest : public QObject {
    Q_OBJECT
private slots:
    void everyMessageOfTheCatalogueIsTranslated()
    {
        QFile ts(QStringLiteral(STARBENCH_TS_FILE));
        QVERIFY2(ts.open(QIODevice::ReadOnly), qPrintable(ts.fileName()));
        const QString text = QString::fromUtf8(ts.readAll());
        const qsizetype messages = text.count(QStringLiteral("<message"));
        QVERIFY(messages > 100);
        QCOMPARE(text.count(QStringLiteral("type=\"unfinished\"")), 0);
        QCOMPARE(text.count(QStringLiteral("<translation></translation>")), 0);
    }

    void chineseIsFoundUnderTheQualifiedClassNames()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        const QString menu = QCoreApplication::translate("starbench::ui::MainWindow", "&File");
        QVERIFY2(menu != QStringLiteral("&File"), qPrintable(menu));
        QVERIFY(menu.contains(QStringLiteral("&F")));  // the accelerator survives
        QVERIFY(menu.contains(QRegularExpression(QStringLiteral("[\\x{4e00}-\\x{9fff}]"))));
        QVERIFY(QCoreApplication::translate("starbench::ui::JogPanel", "EMERGENCY STOP") != QStringLiteral("EMERGENCY STOP"));
        // A message nobody translated comes back as it is.
        QCOMPARE(QCoreApplication::translate("starbench::ui::MainWindow", "no such text"),
                 QStringLiteral("no such text"));
    }

    // Texts that come from tables rather than tr() calls (the planner's and the wizard's
    // parameter labels, their refusals) are in the catalogue and shown in Chinese too.
    void theParameterLabelsAndTheirRefusalsAreTranslated()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        const QRegularExpression chinese(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
        for (const PlannerField &field : plannerFields()) {
            QVERIFY2(field.label() != QString::fromLatin1(field.label_source) && field.label().contains(chinese),
                     field.label_source);
            starbench::PlanParameters parameters;
            const QString refusal = field.parse(parameters, QStringLiteral("banana"));
            QVERIFY2(refusal.contains(chinese), qPrintable(field.key + QStringLiteral(": ") + refusal));
        }
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
        QCOMPARE(findPlannerField(QStringLiteral("te_single.positions"))->label(), QStringLiteral("Positions N"));
    }

    void englishNeedsNothingAndAnUnknownLanguageIsRefused()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
        QVERIFY(!installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("xx_YY")));
    }
};

QTEST_MAIN(I18nTest)
#include "i18n_test.moc"
