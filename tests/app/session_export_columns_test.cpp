// The captures CSV against the captures' column table (core/session/capture_columns.h):
// every exported column is in the header and carries the capture's value.
#include "app/cli/session_export.h"
#include "core/plan/plan.h"
#include "core/session/capture_columns.h"
#include "core/session/session_store.h"

#include <cmath>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <variant>

using namespace starbench;

class SessionExportColumnsTest : public QObject {
    Q_OBJECT

private slots:
    void everyExportedCaptureColumnIsInTheHeaderWithItsValue();
};

namespace {

CaptureRecord captureWithTruth()
{
    CaptureRecord c;
    c.step_index = 1;
    c.capture_index = 4;
    c.timestamp_s = 12.25;
    c.frame_sequence = 9000000000u;
    c.x_px = 511.125;
    c.y_px = 383.875;
    c.energy_adu = 25000.5;
    c.peak_adu = 3100.25;
    c.snr = 140.5;
    c.flags = kCaptureEdge;
    c.truth = CaptureTruthRecord{511.0625, 383.9375, 1.5, -0.75};
    c.readback_rotation_deg = 1.500001;
    c.readback_tilt_deg = -0.749999;
    return c;
}

// The cell's value as a number, or empty when the export leaves the field empty.
QString expectedText(const session_schema::CsvCell &cell)
{
    return std::visit(
        [](const auto &value) -> QString {
            if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::monostate>)
                return QString();
            else
                return QString::number(static_cast<double>(value), 'g', 17);
        },
        cell);
}

} // namespace

void SessionExportColumnsTest::everyExportedCaptureColumnIsInTheHeaderWithItsValue()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    Plan plan;
    for (int i = 0; i < 2; ++i) {
        PlanStep step;
        step.index = i;
        step.captures = 5;
        plan.steps.push_back(step);
    }
    SessionHeader header;
    header.identity.operator_name = "A. Operator";
    header.identity.created_utc = "2026-01-01T00:00:00Z";
    header.procedure = "te-single";
    header.bench_json = "{}";
    header.plan_json = planToJson(plan);
    header.run_options_json = "{}";
    const std::string path = dir.filePath("export.starbench").toStdString();
    CaptureRecord without_readback = captureWithTruth();
    without_readback.capture_index = 5;
    without_readback.truth.reset();
    without_readback.readback_rotation_deg = std::nan("");
    const std::vector<CaptureRecord> written = {captureWithTruth(), without_readback};
    auto storage = makeSqliteSessionStorage();
    {
        auto session = storage->create(path, header);
        StepRecords step;
        step.outcome.step_index = 1;
        step.captures = written;
        session->commitStep(step);
        session->close();
    }
    auto session = storage->open(path, SessionOpenMode::Verify);
    const QString csv = dir.filePath("captures.csv");
    QCOMPARE(app::exportCaptures(*session, csv), 2LL);

    QFile file(csv);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    const QStringList names = lines[0].split(QLatin1Char(','));
    int exported = 0;
    for (std::size_t row = 0; row < written.size(); ++row) {
        const QStringList cells = lines[static_cast<int>(row) + 1].split(QLatin1Char(','));
        QCOMPARE(cells.size(), names.size());
        for (const session_schema::CaptureColumn &column : session_schema::captureTable()) {
            if (column.csv_place == session_schema::CsvPlace::None)
                continue;
            const int at = static_cast<int>(names.indexOf(QString::fromLatin1(column.csv_name)));
            QVERIFY2(at >= 0, column.name);
            const QString expected = expectedText(column.csv(written[row]));
            const QString text = cells[at];
            if (expected.isEmpty())
                QVERIFY2(text.isEmpty(), column.name);
            else
                QVERIFY2(text.toDouble() == expected.toDouble(),
                         qPrintable(QString::fromLatin1(column.name) + ": " + text + " != " + expected));
            exported += row == 0 ? 1 : 0;
        }
    }
    QCOMPARE(exported, 16); // the window and has_truth stay out
    // Where the capture has no truth and the table reported no rotation, the fields are empty.
    const QStringList second = lines[2].split(QLatin1Char(','));
    QCOMPARE(second[names.indexOf(QStringLiteral("truth_x_px"))], QString());
    QCOMPARE(second[names.indexOf(QStringLiteral("capture_readback_rotation_deg"))], QString());
    QCOMPARE(second[names.indexOf(QStringLiteral("capture_readback_tilt_deg"))].toDouble(), -0.749999);
}

QTEST_GUILESS_MAIN(SessionExportColumnsTest)
#include "session_export_columns_test.moc"
