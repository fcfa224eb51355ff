#include "app/composition_root.h"
#include "hal/sim/sim_bench.h"
#include "ui/i18n/bench_description.h"
#include "ui/i18n/workstation_translator.h"
#include "ui/planner/pixel_angle_text.h"
#include "ui/planner/planner_fields.h"
#include "ui/reviewer/archive_search.h"
#include "ui/reviewer/session_summary.h"
#include "ui/settings/workstation_settings.h"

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

    // The bench description the composition root and the simulated bench write (English,
    // as the session header keeps it) is shown in Chinese: no English word is left but the
    // names it carries (the profile, the configuration file's path).
    void theBenchDescriptionsAreTranslated()
    {
        std::vector<std::string> descriptions;
        for (const auto clock : {starbench::app::BenchClock::Virtual, starbench::app::BenchClock::RealTime}) {
            starbench::app::BenchChoice choice;
            choice.clock = clock;
            descriptions.push_back(starbench::app::makeBench(choice).description);
        }
        starbench::app::BenchChoice paper;
        paper.profile = "paper";
        paper.seed = 42;
        descriptions.push_back(starbench::app::makeBench(paper).description);
        starbench::app::BenchChoice configured;
        configured.configuration = "sim";
        descriptions.push_back(starbench::app::makeBench(configured).description);
        descriptions.push_back(starbench::hal::sim::makeSimulatedBench(starbench::hal::sim::SimConfig{}).description);

        const QRegularExpression chinese(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
        const QRegularExpression path(QStringLiteral("\\S*(/|\\.json)\\S*"));
        const QRegularExpression english_word(QStringLiteral("[A-Za-z]{2,}"));
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        for (const std::string &description : descriptions) {
            const QString shown = translatedBenchDescription(description);
            QVERIFY2(shown.contains(chinese), description.c_str());
            QString rest = shown;
            rest.remove(path).remove(QRegularExpression(QStringLiteral("\\b(default|paper|sim)\\b")));
            QVERIFY2(!rest.contains(english_word), qPrintable(QString::fromStdString(description) +
                                                              QStringLiteral(" -> ") + shown));
        }
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
        for (const std::string &description : descriptions)
            QCOMPARE(translatedBenchDescription(description), QString::fromStdString(description));
        QCOMPARE(translatedBenchDescription("a bench of its own"), QStringLiteral("a bench of its own"));
    }

    // The HSFE micro-step typed as an angle: its label, its refusal and its pixel
    // equivalent follow the language.
    void theAngleFieldIsTranslated()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        const QRegularExpression chinese(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
        QVERIFY2(angleFieldLabel().contains(chinese), qPrintable(angleFieldLabel()));
        QString problem;
        QVERIFY(!parseAngleAsPixels(QStringLiteral("banana"), 35.15625, problem));
        QVERIFY2(problem.contains(chinese) && problem.contains(QStringLiteral("banana")), qPrintable(problem));
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
        QCOMPARE(angleFieldLabel(), QStringLiteral("Micro-step (″ or °)"));
    }

    // A file's own tr() helper outside any class: the text lupdate found is the one looked
    // up (the reviewer's integrity states, the archive search's refusals).
    void theReviewersFreeTextsAreTranslated()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        const QRegularExpression chinese(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
        const QString verified = integrityStateName(starbench::ui::SessionIntegrityState::Verified);
        QVERIFY2(verified.contains(chinese), qPrintable(verified));
        ArchiveSearchFields fields;
        fields.from_date = QStringLiteral("banana");
        const QString refusal = archiveSearchOf(fields).error;
        QVERIFY2(refusal.contains(chinese) && refusal.contains(QStringLiteral("banana")), qPrintable(refusal));
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
        QCOMPARE(integrityStateName(starbench::ui::SessionIntegrityState::Verified), QStringLiteral("VERIFIED"));
    }

    // The settings' refusals, which the Settings dialog shows as they are.
    void theSettingsRefusalsAreTranslated()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("zh_CN")));
        const QRegularExpression chinese(QStringLiteral("[\\x{4e00}-\\x{9fff}]"));
        WorkstationValues values;
        values.operator_roles.clear();
        values.max_link_loss_pct = 250.0;
        const QStringList problems = validateWorkstationValues(values);
        QVERIFY(problems.size() >= 2);
        for (const QString &problem : problems)
            QVERIFY2(problem.contains(chinese), qPrintable(problem));
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
    }

    void englishNeedsNothingAndAnUnknownLanguageIsRefused()
    {
        QVERIFY(installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("en")));
        QVERIFY(!installWorkstationLanguage(*QCoreApplication::instance(), QStringLiteral("xx_YY")));
    }
};

QTEST_MAIN(I18nTest)
#include "i18n_test.moc"
