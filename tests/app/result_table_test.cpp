// The CLI's result table: its label column fits the longest label (the rate's and the
// thermal part's are longer than the method's), and each row names its own unit, so a lag
// in ms or a rate in deg/s is not read as arcsec.
#include "app/cli/result_table.h"
#include "core/campaign/campaign_checks.h"

#include <QStringList>
#include <algorithm>
#include <map>
#include <QtTest>

using namespace starbench;

class ResultTableTest : public QObject {
    Q_OBJECT

private slots:
    void columnsFitTheirLabelsAndEachRowNamesItsUnit();
};

namespace {

CampaignResult rateAndThermalResult()
{
    CampaignResult result;
    RateResult rate;
    RateAtAxis at;
    at.rate_deg_s = 1.0;
    at.axis = "azimuth";
    at.samples = at.valid = 20;
    at.noise_x_arcsec = 2.0625;
    at.noise_y_arcsec = 0.5625;
    rate.rates = {at};
    rate.lag_ms = 8.125;
    result.rate = rate;
    ThermalResult thermal;
    thermal.x.coefficient_arcsec_per_c = 0.25;
    thermal.x.coefficient_interval = {0.125, 0.375, 0.95};
    thermal.x.hysteresis_arcsec = 0.0625;
    thermal.x.hysteresis_interval = {-0.125, 0.25, 0.95};
    result.thermal = thermal;
    return result;
}

} // namespace

void ResultTableTest::columnsFitTheirLabelsAndEachRowNamesItsUnit()
{
    const std::vector<ResultFigure> figures = resultFigures(rateAndThermalResult());
    QString text;
    QTextStream out(&text);
    app::printResultTable(figures, {}, nullptr, out);
    out.flush();
    const QStringList lines = text.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), static_cast<qsizetype>(figures.size()) + 1);
    const QString &header = lines.front();
    QVERIFY2(header.startsWith(QStringLiteral("quantity ")), qPrintable(header));
    QVERIFY2(!header.contains(QStringLiteral("arcsec")), qPrintable(header));  // the value has no one unit
    // The value column ends where its header does; the unit column starts where its header does.
    const qsizetype value_end = header.indexOf(QStringLiteral("value")) + 5;
    const qsizetype unit_start = header.indexOf(QStringLiteral("unit"));
    QVERIFY2(value_end > 5 && unit_start > value_end, qPrintable(header));
    qsizetype longest_label = 0;
    for (const ResultFigure &f : figures)
        longest_label = std::max(longest_label, QString::fromStdString(f.label).size());
    QVERIFY2(longest_label > 32, "the rate's and the thermal part's labels are longer than the method's");
    std::map<std::string, QString> unit_of;
    for (std::size_t k = 0; k < figures.size(); ++k) {
        const QString &row = lines[static_cast<qsizetype>(k) + 1];
        const QString label = QString::fromStdString(figures[k].label);
        // The label, then at least one space before the value: never run into it.
        QVERIFY2(row.startsWith(label + QLatin1Char(' ')), qPrintable(row));
        const bool value_ends_there = value_end < row.size() && row[value_end - 1] != QLatin1Char(' ')
                                      && row[value_end] == QLatin1Char(' ');
        QVERIFY2(value_ends_there, qPrintable(header + QLatin1Char('\n') + row));
        const QString value = row.mid(label.size(), value_end - label.size()).trimmed();
        bool number = false;
        QCOMPARE(value.toDouble(&number), figures[k].value_arcsec);
        QVERIFY2(number, qPrintable(row));
        unit_of[figures[k].quantity] = row.mid(unit_start).section(QLatin1Char(' '), 0, 0);
    }
    QCOMPARE(unit_of.at("rate.noise.x@1deg_s"), QStringLiteral("arcsec"));
    QCOMPARE(unit_of.at("rate.latency_ms"), QStringLiteral("ms"));
    QCOMPARE(unit_of.at("rate.tracking_loss_deg_s"), QStringLiteral("deg/s"));
    QCOMPARE(unit_of.at("thermal.bias_coefficient.x"), QStringLiteral("arcsec/degC"));
    QCOMPARE(unit_of.at("thermal.hysteresis.x"), QStringLiteral("arcsec"));
}

QTEST_GUILESS_MAIN(ResultTableTest)
#include "result_table_test.moc"
