// The wizard names the bench's equipment by archive registry entry, as `starbench run
// --registered-equipment` does: an item past its due date, or not in the registry, is refused
// naming it; allowed, the run records the same events and equipment as the command line's.
// Against a throw-away PostgreSQL 15 cluster of the test's own.
#include "wizard_test_support.h"

#include "app/wizard_setup.h"
#include "support/pg_cluster.h"
#include "ui/wizard/wizard_memory.h"

#include <QCheckBox>
#include <QSettings>

using namespace wizard_test;
using starbench::testing_support::PgCluster;

namespace {

// What a session records of its registry equipment: the header's items and the events
// that name their certificates and the allowed expiry.
struct EquipmentRecord {
    std::vector<std::string> items;   // "NAME SERIAL DUE"
    std::vector<std::string> events;  // "LEVEL TEXT"
};

EquipmentRecord equipmentRecord(const QString &path)
{
    const auto session = makeSqliteSessionStorage()->open(path.toStdString(), SessionOpenMode::ReadOnly);
    EquipmentRecord record;
    for (const CalibratedEquipment &e : session->header().identity.equipment)
        record.items.push_back(e.name + " " + e.serial + " " + e.calibration_due);
    for (const EventRecord &e : session->events())
        if (e.text.rfind("equipment from the archive's registry", 0) == 0 ||
            e.text.rfind("expired equipment allowed", 0) == 0)
            record.events.push_back(std::to_string(static_cast<int>(e.level)) + " " + e.text);
    return record;
}

} // namespace

class WizardEquipmentTest : public QObject {
    Q_OBJECT

    std::unique_ptr<PgCluster> cluster_;
    QString service_;

    void registerEquipment(const QStringList &item)
    {
        const Outcome registered = runStarbench(QStringList{QStringLiteral("archive"), QStringLiteral("register-equipment")} +
                                                item + QStringList{QStringLiteral("--service"), service_});
        QVERIFY2(registered.exit_code == 0, qPrintable(registered.err));
    }

    // Types the identity and the equipment entries on the conditions page and clicks Next.
    static void goOnWith(ui::ProcedureWizard &wizard, const QString &entries, bool allow_expired)
    {
        auto *equipment = child<QLineEdit>(wizard, QStringLiteral("registeredEquipmentEdit"));
        equipment->setText(entries);
        child<QCheckBox>(wizard, QStringLiteral("allowExpiredEquipmentCheck"))->setChecked(allow_expired);
        QTest::mouseClick(button(wizard, QWizard::NextButton), Qt::LeftButton);
    }

private slots:
    void initTestCase()
    {
        const std::string why = PgCluster::unavailable();
        if (!why.empty())
            QSKIP(why.c_str());
        cluster_ = std::make_unique<PgCluster>();
        service_ = QString::fromStdString(cluster_->conninfo());
        const Outcome migrated =
            runStarbench({QStringLiteral("archive"), QStringLiteral("migrate"), QStringLiteral("--service"), service_});
        QVERIFY2(migrated.exit_code == 0, qPrintable(migrated.err + migrated.out));
        registerEquipment({QStringLiteral("collimator"), QStringLiteral("COL-2"), QStringLiteral("CERT-7"),
                           QStringLiteral("2020-01-01")});
        registerEquipment({QStringLiteral("theodolite"), QStringLiteral("TH-1"), QStringLiteral("CERT-3"),
                           QStringLiteral("2099-12-31")});
        // Both the wizard (in this process) and the command line read the registry here.
        qputenv("STARBENCH_ARCHIVE_SERVICE", service_.toUtf8());
    }

    void expiredOrUnknownEquipmentIsRefusedAndAnAllowedRunRecordsWhatTheCommandLineDoes()
    {
        const std::uint64_t seed = 23;
        Bench bench(seed);
        app::setUpWizardEquipment(*bench.context);
        std::unique_ptr<ui::ProcedureWizard> wizard(ui::makeProcedureWizard(Procedure::TeSingle, *bench.context));
        wizard->show();
        QAbstractButton *next = button(*wizard, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 20000);
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ConditionsPageId));
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("serialEdit")), QStringLiteral("SN-77"));
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("modelEdit")), QStringLiteral("ST-16"));
        QTest::keyClicks(child<QLineEdit>(*wizard, QStringLiteral("operatorEdit")), QStringLiteral("A. Tester"));
        auto *problem = child<QLabel>(*wizard, QStringLiteral("equipmentProblem"));

        const QString entries = QStringLiteral("collimator:COL-2, theodolite:TH-1");
        goOnWith(*wizard, entries, false);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ConditionsPageId));
        QVERIFY2(problem->text().contains(
                     QStringLiteral("equipment past its calibration due date: collimator COL-2 (due 2020-01-01)")),
                 qPrintable(problem->text()));
        QVERIFY2(!problem->text().contains(QStringLiteral("TH-1")), qPrintable(problem->text()));

        goOnWith(*wizard, QStringLiteral("theodolite:TH-9"), true);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ConditionsPageId));
        QVERIFY2(problem->text().contains(
                     QStringLiteral("\"theodolite:TH-9\": not in the archive's equipment registry")),
                 qPrintable(problem->text()));

        goOnWith(*wizard, entries, true);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::AlignmentPageId));
        QTest::mouseClick(next, Qt::LeftButton);
        QCOMPARE(wizard->currentId(), int(ui::ProcedureWizard::ParametersPageId));
        const Params params{{QStringLiteral("te_single.positions"), QStringLiteral("3")},
                            {QStringLiteral("te_single.captures"), QStringLiteral("3")}};
        setParameters(*wizard, params);
        QTest::mouseClick(button(*wizard, QWizard::CommitButton), Qt::LeftButton);
        QVERIFY2(wizard->currentId() == int(ui::ProcedureWizard::RunPageId), qPrintable(wizard->workflow().runProblem()));
        QTRY_VERIFY_WITH_TIMEOUT(next->isEnabled(), 60000);
        const QString wizard_session = wizard->workflow().run().sessionPath();

        QStringList args{QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"),
                         QString::number(seed)};
        for (const auto &[name, value] : params)
            args << QStringLiteral("--param") << QStringLiteral("%1=%2").arg(name, value);
        const QString cli_session = bench.dir.filePath(QStringLiteral("cli.starbench"));
        args << QStringLiteral("--registered-equipment") << QStringLiteral("collimator:COL-2")
             << QStringLiteral("--registered-equipment") << QStringLiteral("theodolite:TH-1")
             << QStringLiteral("--allow-expired-equipment") << QStringLiteral("--out") << cli_session;
        const Outcome cli = runStarbench(args);
        QVERIFY2(cli.exit_code == 0, qPrintable(cli.err + cli.out));

        const EquipmentRecord from_wizard = equipmentRecord(wizard_session);
        const EquipmentRecord from_cli = equipmentRecord(cli_session);
        const std::vector<std::string> items{"collimator COL-2 2020-01-01", "theodolite TH-1 2099-12-31"};
        QVERIFY(from_wizard.items == items);
        QCOMPARE(from_wizard.events.size(), std::size_t(3));
        QVERIFY2(from_wizard.events[0].find("collimator COL-2 (certificate CERT-7") != std::string::npos,
                 from_wizard.events[0].c_str());
        QVERIFY2(from_wizard.events[2].find("allowed (--allow-expired-equipment): collimator COL-2 (due 2020-01-01)") !=
                     std::string::npos,
                 from_wizard.events[2].c_str());
        QVERIFY(from_cli.items == from_wizard.items);
        QVERIFY(from_cli.events == from_wizard.events);
    }

    void theEquipmentEntriesAreRemembered()
    {
        QTemporaryDir dir;
        QSettings settings(dir.filePath(QStringLiteral("memory.ini")), QSettings::IniFormat);
        ui::UnitIdentity identity;
        identity.operator_name = QStringLiteral("A. Tester");
        identity.registered_equipment = QStringLiteral("collimator:COL-2 theodolite:TH-1");
        identity.allow_expired_equipment = true;
        ui::WizardMemory memory(settings);
        memory.rememberRun(Procedure::TeSingle, identity, {});
        const ui::UnitIdentity remembered = memory.identity();
        QCOMPARE(remembered.registered_equipment, identity.registered_equipment);
        QVERIFY(!remembered.allow_expired_equipment);  // asked again at every run
    }
};

QTEST_MAIN(WizardEquipmentTest)
#include "wizard_equipment_test.moc"
