#include "ui/reviewer/session_overview.h"

#include "ui/layout/display_path.h"
#include "ui/report/report_format.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QPlainTextEdit>
#include <QTableWidget>
#include <QVBoxLayout>

namespace starbench::ui {
namespace {

QTableWidget *makeTable(const QStringList &header, QWidget *parent)
{
    auto *table = new QTableWidget(0, static_cast<int>(header.size()), parent);
    table->setHorizontalHeaderLabels(header);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->horizontalHeader()->setStretchLastSection(true);
    table->verticalHeader()->setVisible(false);
    return table;
}

void addRow(QTableWidget *table, const QStringList &cells)
{
    const int row = table->rowCount();
    table->insertRow(row);
    for (int c = 0; c < cells.size(); ++c)
        table->setItem(row, c, new QTableWidgetItem(cells[c]));
}

QString stepCounts(const std::vector<StepOutcome> &steps)
{
    int done = 0, skipped = 0, failed = 0;
    for (const StepOutcome &s : steps)
        (s.status == StepStatus::Done ? done : s.status == StepStatus::Skipped ? skipped : failed) += 1;
    return QObject::tr("%1 committed: %2 done, %3 skipped, %4 failed").arg(steps.size()).arg(done).arg(skipped).arg(failed);
}

} // namespace

SessionOverview::SessionOverview(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    auto *id_box = new QGroupBox(tr("Identification"), this);
    identification_ = new QFormLayout(id_box);
    layout->addWidget(id_box);
    equipment_ = makeTable({tr("Equipment"), tr("Serial"), tr("Calibration due")}, this);
    equipment_->setObjectName(QStringLiteral("equipmentTable"));
    layout->addWidget(new QLabel(tr("Equipment"), this));
    layout->addWidget(equipment_);
    lab_ = makeTable({tr("Quantity"), tr("Min"), tr("Mean"), tr("Max")}, this);
    lab_->setObjectName(QStringLiteral("labConditionsTable"));
    layout->addWidget(new QLabel(tr("Lab conditions"), this));
    layout->addWidget(lab_);
    bench_ = new QPlainTextEdit(this);
    bench_->setReadOnly(true);
    bench_->setObjectName(QStringLiteral("benchText"));
    layout->addWidget(new QLabel(tr("Bench"), this));
    layout->addWidget(bench_, 1);
}

void SessionOverview::setSession(const std::shared_ptr<const ReviewedSession> &session)
{
    while (identification_->rowCount() > 0)
        identification_->removeRow(0);
    equipment_->setRowCount(0);
    lab_->setRowCount(0);
    bench_->clear();
    if (!session)
        return;
    const SessionIdentity &id = session->header.identity;
    const auto field = [this](const QString &label, const QString &value) {
        auto *text = new QLabel(value.isEmpty() ? QStringLiteral("—") : value, this);
        text->setTextInteractionFlags(Qt::TextSelectableByMouse);
        text->setObjectName(label);
        identification_->addRow(label, text);
    };
    field(tr("File"), displayPath(session->path));
    field(tr("Procedure"), QString::fromStdString(session->header.procedure));
    field(tr("Unit serial"), QString::fromStdString(id.uut_serial));
    field(tr("Model"), QString::fromStdString(id.uut_model));
    field(tr("Firmware"), QString::fromStdString(id.uut_firmware));
    field(tr("Operator"), QString::fromStdString(id.operator_name));
    field(tr("Created (UTC)"), QString::fromStdString(id.created_utc));
    field(tr("StarBench version"), QString::fromStdString(id.software_version));
    field(tr("Schema version"), QString::number(session->schema_version));
    field(tr("Steps"), stepCounts(session->steps));
    field(tr("Analyses stored"), QString::number(session->analyses.size()));
    for (const CalibratedEquipment &e : id.equipment)
        addRow(equipment_, {QString::fromStdString(e.name), QString::fromStdString(e.serial), QString::fromStdString(e.calibration_due)});

    const EnvironmentSummary env = summariseEnvironment(session->environment);
    field(tr("Environment readings"),
          tr("%1 over %2 s, %3 out of range").arg(env.readings).arg(formatNumber(env.span_s, 1)).arg(env.out_of_range));
    if (env.readings > 0) {
        const auto row = [this](const QString &name, const EnvironmentStatistic &s, int decimals) {
            addRow(lab_, {name, formatNumber(s.min, decimals), formatNumber(s.mean, decimals), formatNumber(s.max, decimals)});
        };
        row(tr("Lab temperature (°C)"), env.temperature_c, 2);
        row(tr("Relative humidity (%)"), env.relative_humidity_pct, 1);
        row(tr("Pressure (hPa)"), env.pressure_hpa, 1);
        row(tr("Sensor temperature (°C)"), env.sensor_temperature_c, 2);
    }
    if (session->lab_limits)
        field(tr("Lab limits"), tr("%1 to %2 °C, %3 to %4 % RH")
                                    .arg(formatNumber(session->lab_limits->temperature_min_c, 1),
                                         formatNumber(session->lab_limits->temperature_max_c, 1),
                                         formatNumber(session->lab_limits->humidity_min_pct, 0),
                                         formatNumber(session->lab_limits->humidity_max_pct, 0)));
    const QByteArray bench = QByteArray::fromStdString(session->header.bench_json);
    const QJsonDocument doc = QJsonDocument::fromJson(bench);
    bench_->setPlainText(doc.isNull() ? QString::fromUtf8(bench) : QString::fromUtf8(doc.toJson(QJsonDocument::Indented)));
}

QString SessionOverview::fieldText(const QString &label) const
{
    const auto *text = findChild<QLabel *>(label);
    return text ? text->text() : QString();
}

} // namespace starbench::ui
