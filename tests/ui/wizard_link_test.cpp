// The test wizard's bench check on a star sensor heard through its telemetry (a pty): it
// takes one attitude from the stream instead of a frame of pixels, and refuses a link
// whose share of bad or dropped frames is above the workstation's limit, naming the share
// and the limit. The setting itself: its default, its round trip, its range.
#include "app/composition_root.h"
#include "core/campaign/run_preparation.h"
#include "hal/api/bench.h"
#include "ui/settings/workstation_settings.h"
#include "telemetry_link_rig.h"
#include "ui/wizard/procedure_run_workflow.h"
#include "ui/wizard/procedure_wizard.h"
#include "ui/wizard/wizard_context.h"
#include "ui/wizard/wizard_settings.h"

#include <QAbstractButton>
#include <QTemporaryDir>
#include <QtTest>
#include <atomic>
#include <memory>
#include <stdexcept>
#include <thread>

using namespace starbench;

namespace {

// A simulated bench whose star sensor is the rig's telemetry sensor.
struct LinkBench {
    QTemporaryDir dir;
    testing_support::TelemetryLinkRig rig;
    hal::Bench bench;
    std::unique_ptr<ui::WizardContext> context;

    LinkBench()
    {
        app::BenchChoice choice;
        choice.seed = 3;
        choice.clock = app::BenchClock::Virtual;
        bench = app::makeBench(choice);
        PlanInstrument instrument = planInstrumentOf(bench);
        bench.star_sensor = rig.openSensor();
        context = std::make_unique<ui::WizardContext>(bench);
        context->instrument = instrument;
        context->sessions_folder = dir.filePath(QStringLiteral("sessions"));
        context->software_version = "test";
    }
};

// The sensor sending at its own pace (every 10 ms), its tags on its own clock from
// `first_tag_s` on, until destroyed.
class Stream {
public:
    Stream(testing_support::TelemetryLinkRig &rig, int first_k, double first_tag_s)
    {
        thread_ = std::thread([this, &rig, first_k, first_tag_s] {
            const auto start = std::chrono::steady_clock::now();
            for (int k = first_k; !stop_; ++k) {
                const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                rig.send(k, false, first_tag_s + t);
                std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the sensor's output rate
            }
        });
    }
    ~Stream()
    {
        stop_ = true;
        thread_.join();
    }

private:
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

const ui::BenchCheckItem *itemOf(const ui::BenchCheckResult &result, const QString &device)
{
    for (const ui::BenchCheckItem &item : result.items)
        if (item.device == device)
            return &item;
    return nullptr;
}

// Opens the wizard on the bench check and waits for its result.
ui::BenchCheckResult checkInWizard(ui::WizardContext &context, std::unique_ptr<ui::ProcedureWizard> &wizard)
{
    wizard.reset(ui::makeProcedureWizard(Procedure::TeSingle, context));
    wizard->show();
    if (!QTest::qWaitFor([&] { return wizard->workflow().benchCheck().has_value(); }, 20000))
        throw std::runtime_error("the bench check did not finish");
    return *wizard->workflow().benchCheck();
}

} // namespace

class WizardLinkTest : public QObject {
    Q_OBJECT

private slots:
    void theBenchCheckPassesOnAGoodLinkWithAnAttitude()
    {
        LinkBench b;
        Stream stream(b.rig, 0, 0.0);
        std::unique_ptr<ui::ProcedureWizard> wizard;
        const ui::BenchCheckResult result = checkInWizard(*b.context, wizard);
        const ui::BenchCheckItem *sensor = itemOf(result, QStringLiteral("Star sensor"));
        const ui::BenchCheckItem *link = itemOf(result, QStringLiteral("Sensor link"));
        QVERIFY(sensor && link);
        QVERIFY2(sensor->pass, qPrintable(sensor->detail));
        QVERIFY2(sensor->detail.contains(QStringLiteral("attitude received, 3 stars used")), qPrintable(sensor->detail));
        // simd-attitude has a star block: the star steps use the centroids it reports.
        const ui::BenchCheckItem *centroids = itemOf(result, QStringLiteral("Star centroids"));
        QVERIFY(centroids);
        QVERIFY2(centroids->detail.startsWith(QStringLiteral("reported by the sensor")), qPrintable(centroids->detail));
        QVERIFY2(link->pass, qPrintable(link->detail));
        QVERIFY2(link->detail.contains(QStringLiteral("bad 0.00 %, dropped 0.00 % (limit 1.00 %)")), qPrintable(link->detail));
        QVERIFY2(result.allPass(), qPrintable(link->detail));
        QTRY_VERIFY_WITH_TIMEOUT(wizard->button(QWizard::NextButton)->isEnabled(), 5000);
    }

    void theBenchCheckRefusesALinkThatDropsMoreThanTheLimit()
    {
        LinkBench b;
        for (int k = 0; k < 10; ++k)  // tagged 0.2 s apart at the sensor's 5 Hz
            b.rig.send(k);
        b.rig.send(30);  // 20 frames lost between 9 and 30
        Stream stream(b.rig, 31, 6.2);
        std::unique_ptr<ui::ProcedureWizard> wizard;
        const ui::BenchCheckResult result = checkInWizard(*b.context, wizard);
        const ui::BenchCheckItem *sensor = itemOf(result, QStringLiteral("Star sensor"));
        const ui::BenchCheckItem *link = itemOf(result, QStringLiteral("Sensor link"));
        QVERIFY(sensor && link);
        QVERIFY2(sensor->pass, qPrintable(sensor->detail));  // the attitudes themselves are good
        QVERIFY(!link->pass);
        QVERIFY2(link->detail.contains(QStringLiteral("dropped frames are ")), qPrintable(link->detail));
        QVERIFY2(link->detail.contains(QStringLiteral("(20 of ")), qPrintable(link->detail));
        QVERIFY2(link->detail.contains(QStringLiteral("above the limit of 1.00 %")), qPrintable(link->detail));
        QVERIFY(!result.allPass());
        QVERIFY(!wizard->button(QWizard::NextButton)->isEnabled());
    }

    void theBenchCheckRefusesBadFramesAboveTheSetLimit()
    {
        LinkBench b;
        ui::WorkstationValues values;
        values.max_link_loss_pct = 5.0;
        ui::applyWorkstationValues(values, *b.context);
        QCOMPARE(b.context->max_link_loss_share, 0.05);
        for (int k = 0; k < 10; ++k)
            b.rig.send(k, k % 2 == 1);  // every other frame's check fails
        Stream stream(b.rig, 10, 2.0);
        std::unique_ptr<ui::ProcedureWizard> wizard;
        const ui::BenchCheckResult result = checkInWizard(*b.context, wizard);
        const ui::BenchCheckItem *link = itemOf(result, QStringLiteral("Sensor link"));
        QVERIFY(link);
        QVERIFY(!link->pass);
        QVERIFY2(link->detail.contains(QStringLiteral("bad frames are ")), qPrintable(link->detail));
        QVERIFY2(link->detail.contains(QStringLiteral("(5 of ")), qPrintable(link->detail));
        QVERIFY2(link->detail.contains(QStringLiteral("above the limit of 5.00 %")), qPrintable(link->detail));
    }

    void theLinkLossLimitIsAWorkstationSetting()
    {
        QTemporaryDir dir;
        ui::WorkstationSettings settings(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
        QCOMPARE(settings.values().max_link_loss_pct, 1.0);  // the default
        ui::WorkstationValues values = settings.values();
        values.max_link_loss_pct = 2.5;
        settings.setValues(values);
        settings.sync();
        ui::WorkstationSettings again(dir.filePath(QStringLiteral("s.ini")), QSettings::IniFormat);
        QCOMPARE(again.values().max_link_loss_pct, 2.5);
        values.max_link_loss_pct = 150.0;
        const QStringList problems = ui::validateWorkstationValues(values);
        QCOMPARE(problems.size(), 1);
        QVERIFY2(problems.front().contains(QStringLiteral("link loss share")), qPrintable(problems.front()));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, settings.setValues(values));
        QCOMPARE(settings.values().max_link_loss_pct, 2.5);
    }
};

QTEST_MAIN(WizardLinkTest)
#include "wizard_link_test.moc"
