// What the wizard tests share: a simulated bench on a virtual clock built as the
// composition root builds it, the wizard's context for it, the real `starbench` as a
// process, and clicking through a wizard's pages.
#pragma once

#include "../support/starbench_process.h"

#include "app/cli/bench_options.h"
#include "app/cli/session_header.h"
#include "app/composition_root.h"
#include "core/campaign/campaign_json.h"
#include "core/campaign/run_preparation.h"
#include "core/session/session_store.h"
#include "ui/wizard/procedure_run_workflow.h"
#include "ui/wizard/procedure_wizard.h"

#include <QAbstractButton>
#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>
#include <memory>

namespace wizard_test {

using namespace starbench;

// One bench and the context of the wizards opened on it.
struct Bench {
    QTemporaryDir dir;
    app::BenchChoice choice;
    hal::Bench bench;
    std::unique_ptr<ui::WizardContext> context;

    explicit Bench(std::uint64_t seed, const std::vector<std::string> &overrides = {})
    {
        choice.seed = seed;
        choice.overrides = overrides;
        choice.clock = app::BenchClock::Virtual;
        bench = app::makeBench(choice);
        context = std::make_unique<ui::WizardContext>(bench);
        context->instrument = planInstrumentOf(bench);
        context->bench_json = app::sessionBenchJson(choice, bench.description);
        context->sessions_folder = dir.filePath(QStringLiteral("sessions"));
        context->seed = seed;
        context->software_version = "test";
        const app::BenchChoice run_choice = choice;
        context->open_run_bench = [run_choice] { return app::makeBench(run_choice); };
    }
};

using Outcome = starbench::testing_support::StarbenchOutcome;
using starbench::testing_support::runStarbench;

inline QAbstractButton *button(QWizard &wizard, QWizard::WizardButton which)
{
    return wizard.button(which);
}

template <typename T>
T *child(QWidget &parent, const QString &name)
{
    T *widget = parent.findChild<T *>(name);
    if (!widget)
        qWarning("no child %s", qPrintable(name));
    return widget;
}

// Clicks "No" or "Yes" on the next message box that opens.
inline void answerNextMessageBox(QMessageBox::StandardButton answer)
{
    auto *timer = new QTimer;
    timer->setInterval(20);
    QObject::connect(timer, &QTimer::timeout, timer, [timer, answer] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget())) {
            timer->stop();
            timer->deleteLater();
            box->button(answer)->click();
        }
    });
    timer->start();
}

using Params = QList<QPair<QString, QString>>;

// Bench check -> identification -> alignment -> parameters, on the real buttons and fields.
inline void toParameters(ui::ProcedureWizard &wizard, const QString &serial)
{
    wizard.show();
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::BenchCheckPageId));
    QAbstractButton *next = button(wizard, QWizard::NextButton);
    QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 20000);
    QVERIFY(wizard.workflow().benchCheckPassed());
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::ConditionsPageId));
    QVERIFY(!next->isEnabled());  // no serial yet
    QTest::keyClicks(child<QLineEdit>(wizard, QStringLiteral("serialEdit")), serial);
    QTest::keyClicks(child<QLineEdit>(wizard, QStringLiteral("modelEdit")), QStringLiteral("ST-16"));
    QTest::keyClicks(child<QLineEdit>(wizard, QStringLiteral("operatorEdit")), QStringLiteral("A. Tester"));
    QVERIFY(next->isEnabled());
    QVERIFY(child<QLabel>(wizard, QStringLiteral("labConditions"))->text().contains(QStringLiteral("hPa")));
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::AlignmentPageId));
    QTest::mouseClick(next, Qt::LeftButton);
    QCOMPARE(wizard.currentId(), int(ui::ProcedureWizard::ParametersPageId));
}

inline void setParameters(ui::ProcedureWizard &wizard, const Params &params)
{
    for (const auto &[name, value] : params) {
        auto *edit = child<QLineEdit>(wizard, QStringLiteral("param:") + name);
        QVERIFY(edit);
        edit->setText(value);
        QCOMPARE(wizard.workflow().parameterProblem(name), QString());
    }
}

// The latest analysis stored in a session.
inline StoredResult savedResult(const QString &path)
{
    const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
    const std::vector<AnalysisRecord> analyses = session->analyses();
    if (analyses.empty())
        throw std::runtime_error("no analysis saved in " + path.toStdString());
    return storedResultFromJson(analyses.back().result_json);
}

} // namespace wizard_test
