// The unit model's specification file judges a wizard's run where Settings set no limit:
// the verdict banner says which file the limits came from, and a limit set in Settings
// replaces the file's for its quantity.
#include "wizard_test_support.h"

#include "app/unit_specifications.h"
#include "ui/wizard/wizard_run.h"

#include <QFile>
#include <QSignalSpy>
#include <QTableWidget>

using namespace wizard_test;

namespace {

// ST-16 (the model toParameters types) with a TE limit no sensor meets and a loose one.
void writeTightSpecification(const QString &folder)
{
    QFile file(folder + QStringLiteral("/st-16.json"));
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write(R"({"schema": "starbench.unit_specification", "version": 1, "model": "st-16 ",
                   "title": "ST-16 flight acceptance",
                   "limits": {"te_single.x": 0.01, "te_single.y": 10.0}})");
}

} // namespace

class WizardSpecificationTest : public QObject {
    Q_OBJECT

    QString runToVerdict(Bench &bench)
    {
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-40"));
        if (QTest::currentTestFailed())
            return {};
        setParameters(*wizard, {{QStringLiteral("te_single.positions"), QStringLiteral("4")},
                                {QStringLiteral("te_single.captures"), QStringLiteral("20")}});
        QAbstractButton *start = button(*wizard, QWizard::CommitButton);
        if (!start->isEnabled())
            qWarning("%s", qPrintable(wizard->workflow().planProblem()));
        QTest::mouseClick(start, Qt::LeftButton);
        if (wizard->currentId() != int(ui::ProcedureWizard::RunPageId))
            qWarning("%s", qPrintable(wizard->workflow().runProblem()));
        QAbstractButton *next = button(*wizard, QWizard::NextButton);
        if (!QTest::qWaitFor([&] { return next->isEnabled(); }, 60000))
            return QStringLiteral("(the run did not end)");
        QTest::mouseClick(next, Qt::LeftButton);
        return child<QLabel>(*wizard, QStringLiteral("unitVerdictBanner"))->text();
    }

private slots:
    void theModelsSpecificationJudgesTheRunAndSaysSo()
    {
        Bench bench(41);
        QTemporaryDir specs;
        writeTightSpecification(specs.path());
        const QString folder = specs.path();
        bench.context->specification_for_model = [folder](const std::string &model) {
            return app::specificationForModel(model, folder);
        };
        const QString verdict = runToVerdict(bench);
        QVERIFY2(verdict.contains(QStringLiteral("FAIL")), qPrintable(verdict));
        QVERIFY2(verdict.contains(QStringLiteral("Limits: ST-16 flight acceptance (st-16.json)")), qPrintable(verdict));
        QVERIFY2(!verdict.contains(QStringLiteral("Settings")), qPrintable(verdict));
    }

    void aLimitSetInSettingsReplacesTheFilesForItsQuantity()
    {
        Bench bench(41);
        QTemporaryDir specs;
        writeTightSpecification(specs.path());
        const QString folder = specs.path();
        bench.context->specification_for_model = [folder](const std::string &model) {
            return app::specificationForModel(model, folder);
        };
        bench.context->limits["te_single.x"] = 10.0;
        const QString verdict = runToVerdict(bench);
        QVERIFY2(verdict.contains(QStringLiteral("PASS")), qPrintable(verdict));
        QVERIFY2(verdict.contains(QStringLiteral("ST-16 flight acceptance (st-16.json), 1 set in Settings")),
                 qPrintable(verdict));
    }

    void withoutASpecificationOrLimitsNoVerdictIsAskedFor()
    {
        Bench bench(41);
        QTemporaryDir empty_folder;
        const QString folder = empty_folder.path();
        bench.context->specification_for_model = [folder](const std::string &model) {
            return app::specificationForModel(model, folder);
        };
        const QString verdict = runToVerdict(bench);
        QVERIFY2(verdict.contains(QStringLiteral("NO VERDICT")), qPrintable(verdict));
        QVERIFY2(!verdict.contains(QStringLiteral("Limits:")), qPrintable(verdict));
    }

    // Two files claiming one model: the run does not start, and the wizard names both.
    void twoSpecificationsForOneModelStopTheRunNamingBoth()
    {
        Bench bench(41);
        QTemporaryDir specs;
        writeTightSpecification(specs.path());
        QVERIFY(QFile::copy(specs.filePath(QStringLiteral("st-16.json")), specs.filePath(QStringLiteral("copy.json"))));
        const QString folder = specs.path();
        bench.context->specification_for_model = [folder](const std::string &model) {
            return app::specificationForModel(model, folder);
        };
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        toParameters(*wizard, QStringLiteral("SN-41"));
        if (QTest::currentTestFailed())
            return;
        QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ParametersPageId));
        const QString problem = wizard->workflow().runProblem();
        QVERIFY2(problem.contains(QStringLiteral("st-16.json")) && problem.contains(QStringLiteral("copy.json")),
                 qPrintable(problem));
    }
};

QTEST_MAIN(WizardSpecificationTest)
#include "wizard_specification_test.moc"
