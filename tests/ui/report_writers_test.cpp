// The HTML and PDF reports of a campaign: what they contain, how they fail, how long a
// full-size report takes (printed, not asserted).
#include "pdf_pages.h"
#include "report_fixture.h"
#include "core/session/equipment_trace.h"
#include "ui/report/html_report.h"
#include "ui/report/report_format.h"
#include "ui/report/pdf_report.h"
#include "ui/report/report_model.h"
#include "ui/report/report_pages.h"

#include <QElapsedTimer>
#include <algorithm>
#include <QFile>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace starbench;
using namespace starbench::ui;

namespace {

QString fixed3(double value) { return QString::number(value, 'f', 3); }

QByteArray readFile(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

int pdfPageCount(const QByteArray &pdf)
{
    return static_cast<int>(QString::fromLatin1(pdf).count(QRegularExpression(QStringLiteral("/Type\\s*/Page\\b(?!s)"))));
}

// The table row of the HTML whose first cell is `first_cell`.
QString rowStartingWith(const QString &html, const QString &first_cell)
{
    const qsizetype at = html.indexOf(QStringLiteral("<tr><td>") + first_cell + QStringLiteral("</td>"));
    if (at < 0)
        return {};
    return html.mid(at, html.indexOf(QStringLiteral("</tr>"), at) - at);
}

template <typename Call> QString reportErrorMessage(Call call)
{
    try {
        call();
    } catch (const ReportError &e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

constexpr int kFullCampaignPlots = 11;  // TE 2, static TE 1, HSFE 4, LSFE 3, lab conditions 1

} // namespace

class ReportWritersTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase()
    {
        QVERIFY(dir_.isValid());
        input_ = fixture::reportInput(fixture::campaign());
        html_ = renderHtmlReport(input_);
    }

    void modelHasEveryPlot() { QCOMPARE(reportPlotCount(buildReportModel(input_)), kFullCampaignPlots); }

    void htmlEscapesTheIdentification()
    {
        QVERIFY(html_.contains(QStringLiteral("SN&lt;42&gt;&amp;Co")));
        QVERIFY(!html_.contains(QStringLiteral("SN<42>")));
        QVERIFY(html_.contains(QStringLiteral("<td>A. Tester</td>")));
        QVERIFY(html_.contains(QStringLiteral("<td>1.4.2</td>")));
        QVERIFY(html_.contains(QStringLiteral("Generated 2025-03-02T10:00:00Z")));
        QVERIFY(html_.startsWith(QStringLiteral("<!DOCTYPE html>")));
        QVERIFY(html_.contains(QStringLiteral("<meta charset=\"utf-8\">")));
    }

    void htmlNamesEveryTermInEcssWords()
    {
        for (const char *term : {"temporal noise", "pixel spatial error", "FOV spatial error", "bias"})
            QVERIFY2(html_.contains(QStringLiteral("<td>%1</td>").arg(QLatin1String(term))), term);
        QVERIFY(html_.contains(QStringLiteral("(ECSS: temporal noise)")));
        QVERIFY(html_.contains(QStringLiteral("(ECSS: pixel spatial error)")));
        QVERIFY(html_.contains(QStringLiteral("(ECSS: FOV spatial error) and bias")));
    }

    void htmlShowsValuesIntervalsAndChecksPerAxis()
    {
        const CampaignResult &r = input_.result;
        const QString te_x = rowStartingWith(html_, QStringLiteral("TE single star X"));
        QVERIFY(te_x.contains(fixed3(r.te_single->three_sigma_figures.x.three_sigma.inArcseconds())));
        const ConfidenceInterval &ci = r.te_single->three_sigma_figures.x.interval_arcsec;
        QVERIFY2(te_x.contains(QStringLiteral("[%1, %2] at 95 %").arg(fixed3(ci.lower), fixed3(ci.upper))), qPrintable(te_x));
        QVERIFY(te_x.contains(QStringLiteral("class=\"good\">PASS")));
        const QString te_y = rowStartingWith(html_, QStringLiteral("TE single star Y"));
        QVERIFY(te_y.contains(fixed3(r.te_single->three_sigma_figures.y.three_sigma.inArcseconds())));
        QVERIFY(te_y.contains(QStringLiteral("no limit")));

        const QString hsfe_y = rowStartingWith(html_, QStringLiteral("HSFE Y"));
        QVERIFY(hsfe_y.contains(fixed3(r.hsfe->y->three_sigma.inArcseconds())));
        QVERIFY(hsfe_y.contains(fixed3(r.hsfe->y->three_sigma_arcsec.upper)));
        QVERIFY(hsfe_y.contains(QStringLiteral("class=\"bad\">FAIL")));

        QVERIFY(rowStartingWith(html_, QStringLiteral("TE static pattern Z")).contains(fixed3(r.te_static->z.three_sigma.three_sigma.inArcseconds())));
        QVERIFY(rowStartingWith(html_, QStringLiteral("LSFE X")).contains(fixed3(r.lsfe->x.lsfe.inArcseconds())));
        // The levels beside the values: the LSFE at 1 sigma and, in its own row, at 3 sigma.
        const QString lsfe_x = rowStartingWith(html_, QStringLiteral("LSFE X"));
        QVERIFY2(lsfe_x.contains(QStringLiteral("<td>1σ</td>")), qPrintable(lsfe_x));
        const QString lsfe_x3 = rowStartingWith(html_, QStringLiteral("LSFE X (3σ)"));
        QVERIFY2(lsfe_x3.contains(fixed3(3.0 * r.lsfe->x.lsfe.inArcseconds())), qPrintable(lsfe_x3));
        QVERIFY2(lsfe_x3.contains(QStringLiteral("<td>3σ</td>")), qPrintable(lsfe_x3));
        QVERIFY(te_x.contains(QStringLiteral("<td>3σ</td>")));
        // The 3-sigma limit on the 1-sigma total-angle LSFE says what it was compared with.
        const QString lsfe_total = rowStartingWith(html_, QStringLiteral("LSFE total angle (magnitude)"));
        QVERIFY2(lsfe_total.contains(QStringLiteral("against the 3σ value %1").arg(fixed3(3.0 * r.lsfe->total.lsfe.inArcseconds()))),
                 qPrintable(lsfe_total));
        // The combination of this fixture is the paper's: its level is mixed, and the caption says so.
        QVERIFY(rowStartingWith(html_, QStringLiteral("single star X")).contains(QStringLiteral("<td>mixed</td>")));
        QVERIFY(html_.contains(QStringLiteral("The paper&#39;s convention")) || html_.contains(QStringLiteral("The paper's convention")));
        QVERIFY(rowStartingWith(html_, QStringLiteral("mean error angle (magnitude)")).contains(fixed3(r.lsfe->total.bias.inArcseconds())));
        QVERIFY(!html_.contains(QStringLiteral("bias total angle")));
        // The roll: a model, no interval, its layout stated.
        const QString z = rowStartingWith(html_, QStringLiteral("9 stars Z (model)"));
        QVERIFY2(z.contains(fixed3(r.budget->geometry.z.three_sigma.inArcseconds())), qPrintable(z));
        QVERIFY2(!z.contains(QStringLiteral(" at 95 %")), qPrintable(z));
        QVERIFY(html_.contains(QStringLiteral("9 stars uniform over the field (seed 1)")));

        // The checks table: one row per check, its verdict beside it.
        for (const SpecificationCheck &check : r.checks) {
            const QString row = rowStartingWith(html_, QString::fromStdString(check.quantity));
            QVERIFY2(!row.isEmpty(), check.quantity.c_str());
            QVERIFY(row.contains(fixed3(check.limit_arcsec)));
            QVERIFY(row.contains(check.pass ? QStringLiteral(">PASS<") : QStringLiteral(">FAIL<")));
        }
        QVERIFY(html_.contains(QStringLiteral("1 of 4 specification checks FAIL.")));
    }

    void htmlShowsTheCameraEstimateWithItsStandardErrors()
    {
        const CampaignResult &r = input_.result;
        QVERIFY(r.lsfe && r.lsfe->calibration);
        const CameraCalibration &c = *r.lsfe->calibration;
        QVERIFY(html_.contains(QStringLiteral("Camera estimated from the grid (1σ standard errors)")));
        for (const char *name : {"focal length", "mounting rotation about X", "mounting rotation about Z"}) {
            const QString row = rowStartingWith(html_, QString::fromLatin1(name));
            QVERIFY2(!row.isEmpty(), name);
        }
        for (const CalibrationParameter &p : c.parameters)
            QVERIFY2(html_.contains(QStringLiteral("<td>%1</td>").arg(formatNumber(p.std_error, 4))), p.name.c_str());
        QVERIFY(html_.contains(c.principal_point_estimated ? QStringLiteral("The principal point was estimated")
                                                           : QStringLiteral("The principal point was held at")));
        QVERIFY(html_.contains(QStringLiteral("Condition number of the normal matrix %1")
                                   .arg(formatNumber(c.normal_matrix_condition_number, 1))));
        QVERIFY(html_.contains(QStringLiteral("Largest correlations between the estimates")));
    }

    void htmlEmbedsEveryPlotAsInlineSvgWithUniqueIds()
    {
        QCOMPARE(static_cast<int>(html_.count(QStringLiteral("<svg"))), kFullCampaignPlots);
        QCOMPARE(static_cast<int>(html_.count(QStringLiteral("<img"))), 0);
        QVERIFY(!html_.contains(QStringLiteral("<?xml")));
        QVERIFY(!html_.contains(QStringLiteral("src=\"http")));
        QSet<QString> ids;
        const QRegularExpression id(QStringLiteral("id=\"([^\"]+)\""));
        for (auto it = id.globalMatch(html_); it.hasNext();) {
            const QString value = it.next().captured(1);
            QVERIFY2(!ids.contains(value), qPrintable(value));
            ids.insert(value);
        }
    }

    void htmlTurnsAnOversizedSvgIntoPng()
    {
        ReportOptions options;
        options.max_inline_svg_bytes = 1;  // every SVG is too large
        QString html = renderHtmlReport(input_, options);
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<svg"))), 0);
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<img"))), kFullCampaignPlots);
        options.html_plots = HtmlPlotFormat::InlineSvg;  // unless told otherwise
        html = renderHtmlReport(input_, options);
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<svg"))), kFullCampaignPlots);
    }

    void htmlCanEmbedPngPlots()
    {
        ReportOptions options;
        options.html_plots = HtmlPlotFormat::PngDataUri;
        options.html_plot_size_px = QSize(400, 250);
        const QString html = renderHtmlReport(input_, options);
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<img"))), kFullCampaignPlots);
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<svg"))), 0);
        const QRegularExpressionMatch png = QRegularExpression(QStringLiteral("data:image/png;base64,([A-Za-z0-9+/=]+)")).match(html);
        QVERIFY(png.hasMatch());
        QImage image;
        QVERIFY(image.loadFromData(QByteArray::fromBase64(png.captured(1).toLatin1()), "PNG"));
        QCOMPARE(image.size(), QSize(400, 250));
    }

    void htmlShowsIntegrityProminently()
    {
        QVERIFY(html_.contains(QStringLiteral("class=\"good banner\">Raw data VERIFIED")));
        ReportInput tampered = fixture::reportInput(fixture::campaign({4, 5, 20, 36, 40, 3}));
        tampered.integrity.verified = false;
        tampered.integrity.problem = "raw data changed after closing";
        const QString bad = renderHtmlReport(tampered);
        QVERIFY(bad.contains(QStringLiteral("class=\"bad banner\">Raw data NOT VERIFIED: raw data changed after closing")));
        tampered.integrity = SessionIntegrity{};
        QVERIFY(renderHtmlReport(tampered).contains(QStringLiteral("class=\"caution banner\">Session OPEN:")));
        tampered.integrity.problem = "2 committed steps lost";  // open, and commits gone
        QVERIFY(renderHtmlReport(tampered).contains(
            QStringLiteral("class=\"bad banner\">Session OPEN and NOT VERIFIED: 2 committed steps lost.")));
    }

    // The unit's verdict comes first: the fixture has a check that fails.
    void theUnitVerdictLeadsTheSummary()
    {
        const qsizetype verdict = html_.indexOf(QStringLiteral("Unit ST-200 SN&lt;42&gt;&amp;Co verdict: FAIL."));
        QVERIFY2(verdict >= 0, qPrintable(html_.left(4000)));
        QVERIFY(verdict < html_.indexOf(QStringLiteral("Raw data")));
        ReportInput passing = input_;
        passing.result.checks.erase(std::remove_if(passing.result.checks.begin(), passing.result.checks.end(),
                                                   [](const SpecificationCheck &c) { return !c.pass; }),
                                    passing.result.checks.end());
        QVERIFY(renderHtmlReport(passing).contains(QStringLiteral("verdict: PASS.")));
        passing.result.checks.clear();
        QVERIFY(renderHtmlReport(passing).contains(QStringLiteral("verdict: NO VERDICT.")));
        passing.result.not_analysed = {{"lsfe", "too few positions"}};
        QVERIFY(renderHtmlReport(passing).contains(QStringLiteral("verdict: INCOMPLETE.")));
        // A part below parts.min_valid_share: INVALID in the summary, with its share.
        ReportInput invalid = input_;
        invalid.result.checks.clear();
        invalid.result.not_analysed.clear();
        invalid.result.completeness = {{"hsfe", 60, 40}};
        const QString html = renderHtmlReport(invalid);
        QVERIFY(html.contains(QStringLiteral("verdict: INCOMPLETE.")));
        QVERIFY2(html.contains(QStringLiteral("INVALID: too few valid steps in 1 part of the result")),
                 qPrintable(html.left(4000)));
        QVERIFY(html.contains(QStringLiteral("Parts invalid")));
        QVERIFY(html.contains(QStringLiteral("66.7 %")));
        invalid.result.completeness = {{"hsfe", 60, 58}};
        QVERIFY(!renderHtmlReport(invalid).contains(QStringLiteral("Parts invalid")));
    }

    void htmlListsLabConditionsEquipmentEventsAndNotes()
    {
        QVERIFY(rowStartingWith(html_, QStringLiteral("lab temperature")).contains(QStringLiteral("<td>23.50</td>")));
        QVERIFY(rowStartingWith(html_, QStringLiteral("lab temperature")).contains(QStringLiteral("<td>20.00</td>")));
        QVERIFY(rowStartingWith(html_, QStringLiteral("pressure")).contains(QStringLiteral("hPa")));
        // Temperatures in the unit's own sign, never the ASCII stand-in.
        QVERIFY(rowStartingWith(html_, QStringLiteral("lab temperature")).contains(QStringLiteral("<td>°C</td>")));
        QVERIFY(!html_.contains(QStringLiteral("degC")));
        QVERIFY(html_.contains(QStringLiteral("60 readings over 590.0 s of bench time; 1 outside the run's limits")));
        QVERIFY(rowStartingWith(html_, QStringLiteral("collimator")).contains(QStringLiteral("OVERDUE")));
        QVERIFY(rowStartingWith(html_, QStringLiteral("turntable")).contains(QStringLiteral(">valid<")));
        QVERIFY(html_.contains(QStringLiteral("step 4: star lost (SNR &lt; 5)")));
        QVERIFY(html_.contains(QStringLiteral("class=\"bad\">error")));
        QVERIFY(!html_.contains(QStringLiteral("run started")));
        QVERIFY(html_.contains(QStringLiteral("2 warnings and errors; 1 information events are not listed.")));
        QVERIFY(html_.contains(QStringLiteral("Reviewed by Q&amp;A: &lt;ok&gt;")));
        QVERIFY(html_.contains(QStringLiteral("Analysis: 3 lost captures of step 4 left out")));
        QVERIFY(html_.contains(QStringLiteral("<td>lsfe.surface_order</td>")));
    }

    void htmlLeavesOutPartsTheResultDoesNotHave()
    {
        CampaignResult te_only = fixture::campaign({4, 5, 20, 36, 40, 3});
        te_only.te_static.reset();
        te_only.hsfe.reset();
        te_only.lsfe.reset();
        te_only.budget.reset();
        te_only.checks.clear();
        const ReportInput input = fixture::reportInput(std::move(te_only));
        const QString html = renderHtmlReport(input);
        QVERIFY(!html.contains(QStringLiteral("pixel spatial error")));
        QVERIFY(!html.contains(QStringLiteral("FOV spatial error")));
        QVERIFY(html.contains(QStringLiteral("verdict: NO VERDICT. No specification limits were given.")));
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<svg"))), 3);  // TE 2, lab conditions 1
    }

    void htmlShowsTheRateSectionWithItsEcssTermsLagAndTracking()
    {
        CampaignResult result = fixture::campaign({4, 5, 20, 36, 40, 3});
        RateResult rate;
        for (double w : {0.5, 5.0}) {
            RateAtAxis a;
            a.axis = "azimuth";
            a.rate_deg_s = w;
            a.samples = 20;
            a.valid = w > 1.0 ? 4 : 20;
            a.valid_share = a.valid / 20.0;
            a.mean_x_arcsec = -0.04 * w;
            a.mean_y_arcsec = 0.001;
            a.mean_lag_arcsec = 36.0 * w;
            a.noise_x_arcsec = 0.7 * w;
            a.noise_y_arcsec = 0.6;
            rate.rates.push_back(a);
        }
        rate.lag_ms = 8.003;
        rate.lag_interval_ms = {7.995, 8.011, 0.95};
        rate.tracking.push_back({"azimuth", 3.25, "lost between 0.5 and 5 deg/s"});
        rate.tracking_loss_deg_s = 3.25;
        result.rate = rate;
        result.checks.push_back({"rate.latency_ms", "time-tag error", 8.003, 5.0, false, SigmaLevel::Mean});
        result.checks.push_back({"rate.noise.x@0.5deg_s", "measurement error", 0.35, 1.0, true, SigmaLevel::Three});
        const QString html = renderHtmlReport(fixture::reportInput(std::move(result)));
        QVERIFY(html.contains(QStringLiteral("Accuracy under angular rate (beyond the method)")));
        QVERIFY(html.contains(QStringLiteral("the time-tag error")));
        QVERIFY(html.contains(QStringLiteral("maximum tracking rate")));
        QVERIFY(html.contains(QStringLiteral("8.003 ms, 95 % interval [7.995, 8.011] ms. Limit: at most 5.000 ms in size: FAIL.")));
        QVERIFY(html.contains(QStringLiteral("about azimuth, lost between 0.5 and 5 deg/s.")));
        const QString row = rowStartingWith(html, QStringLiteral("azimuth"));
        QVERIFY2(row.contains(QStringLiteral("20 / 20")) && row.contains(QStringLiteral("X PASS (3σ 0.350 ≤ 1.000)")),
                 qPrintable(row));
    }

    // A run with a thermal part: the lab section says its readings were judged on the
    // humidity alone; a run without one does not.
    void theLabSectionSaysHowTheThermalPartsReadingsWereJudged()
    {
        const QString sentence = QStringLiteral("During the thermal part the chamber sets the temperature");
        QVERIFY(!html_.contains(sentence));
        CampaignResult result = fixture::campaign({4, 5, 20, 36, 40, 3});
        ThermalResult thermal;
        thermal.positions = 1;
        thermal.pixel_angle_arcsec = 35.15625;
        thermal.plateaus = {{0, 20.0, 22.0, false, 0.0, 0.0}, {1, 30.0, 32.0, false, 17.6, -10.5}};
        result.thermal = thermal;
        const QString html = renderHtmlReport(fixture::reportInput(std::move(result)));
        QVERIFY(html.contains(QStringLiteral("Thermal stability")));
        QVERIFY(html.contains(sentence + QStringLiteral(": its readings are judged on the humidity alone, those of the "
                                                        "other parts on both.")));
    }

    void writesTheHtmlFileAndNamesAnUnwritablePath()
    {
        const QString path = dir_.filePath(QStringLiteral("report.html"));
        writeHtmlReport(path, input_);
        QCOMPARE(QString::fromUtf8(readFile(path)), html_);
        const QString bad = QStringLiteral("/nonexistent-starbench-dir/report.html");
        const QString message = reportErrorMessage([&] { writeHtmlReport(bad, input_); });
        QVERIFY2(message.contains(bad), qPrintable(message));
    }

    void writesAPdfOfSeveralPages()
    {
        const QString path = dir_.filePath(QStringLiteral("report.pdf"));
        writePdfReport(path, input_);
        const QByteArray pdf = readFile(path);
        QVERIFY(pdf.startsWith("%PDF-"));
        QVERIFY(pdf.trimmed().endsWith("%%EOF"));
        QVERIFY2(pdfPageCount(pdf) > 3, qPrintable(QString::number(pdfPageCount(pdf))));

        ReportInput minimal;
        minimal.generated_utc = "2025-03-02T10:00:00Z";
        const QString small_path = dir_.filePath(QStringLiteral("minimal.pdf"));
        writePdfReport(small_path, minimal);
        const QByteArray small = readFile(small_path);
        QVERIFY(small.startsWith("%PDF-"));
        // Everything on one page but the signature block (the operator's line, the
        // reviewer's to sign), which ends the report on a page of its own.
        QCOMPARE(pdfPageCount(small), 2);
        QVERIFY(small.size() > 2000);
        QVERIFY(small.size() < pdf.size());
        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (pdftotext.isEmpty())
            QSKIP("pdftotext is not installed (Debian package poppler-utils): the pages' text is not checked");
        const auto pageText = [&](int page) {
            QProcess process;
            process.start(pdftotext, {QStringLiteral("-f"), QString::number(page), QStringLiteral("-l"),
                                      QString::number(page), small_path, QStringLiteral("-")});
            process.waitForFinished(60000);
            return QString::fromUtf8(process.readAllStandardOutput());
        };
        const QString first = pageText(1);
        const QString second = pageText(2);
        QVERIFY2(first.contains(QStringLiteral("Analysis options")) && !first.contains(QStringLiteral("Reviewer")),
                 qPrintable(first.right(400)));
        QVERIFY2(second.contains(QStringLiteral("Reviewer")) && !second.contains(QStringLiteral("Analysis options")),
                 qPrintable(second));
    }

    // Equipment named by its registry entry: both reports list each item with the registry's
    // certificate as the run recorded it, and an expired item the run was allowed to use.
    void bothReportsListTheRegistryCertificatesAndAnAllowedExpiry()
    {
        ReportInput input = fixture::reportInput(fixture::campaign({4, 5, 20, 36, 40, 3}));
        const CalibratedEquipment simulator{"star simulator", "SS-1", "2027-06-30"};
        const CalibratedEquipment collimator{"collimator", "CL-3", "2024-12-31"};
        input.header.identity.equipment = {{"turntable", "TT-7", "2026-01-31"}, collimator, simulator};
        input.events.push_back({0.1, "2025-03-01T09:00:00Z", EventLevel::Info,
                                registryEquipmentEvent(collimator, "DKD-K-19 2023/118")});
        input.events.push_back({0.1, "2025-03-01T09:00:00Z", EventLevel::Info,
                                registryEquipmentEvent(simulator, "PTB-4711")});
        input.events.push_back(
            {0.2, "2025-03-01T09:00:00Z", EventLevel::Warning, expiredAllowedEvent({collimator})});
        const QString html = renderHtmlReport(input);
        const QString collimator_row = rowStartingWith(html, QStringLiteral("collimator"));
        QVERIFY2(collimator_row.contains(QStringLiteral("<td>DKD-K-19 2023/118</td>")), qPrintable(collimator_row));
        QVERIFY(collimator_row.contains(QStringLiteral("<td>2024-12-31</td>")));
        QVERIFY2(collimator_row.contains(QStringLiteral("EXPIRED at the run, allowed (--allow-expired-equipment)")),
                 qPrintable(collimator_row));
        const QString simulator_row = rowStartingWith(html, QStringLiteral("star simulator"));
        QVERIFY2(simulator_row.contains(QStringLiteral("<td>PTB-4711</td>")), qPrintable(simulator_row));
        QVERIFY(simulator_row.contains(QStringLiteral(">valid<")));
        QVERIFY(rowStartingWith(html, QStringLiteral("turntable")).contains(QStringLiteral("(not from the registry)")));
        QVERIFY(html.contains(QStringLiteral("the run was allowed with --allow-expired-equipment")));
        // Without the event that allowed it, the same item is overdue, not allowed.
        input.events.pop_back();
        const QString plain = renderHtmlReport(input);
        QVERIFY(rowStartingWith(plain, QStringLiteral("collimator")).contains(QStringLiteral("OVERDUE")));
        QVERIFY(!plain.contains(QStringLiteral("allowed (--allow-expired-equipment)")));
        input.events.push_back(
            {0.2, "2025-03-01T09:00:00Z", EventLevel::Warning, expiredAllowedEvent({collimator})});

        const QString pdftotext = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
        if (pdftotext.isEmpty())
            QSKIP("pdftotext is not installed (Debian package poppler-utils): the PDF's text is not checked");
        const QString path = dir_.filePath(QStringLiteral("equipment.pdf"));
        writePdfReport(path, input);
        QProcess process;
        process.start(pdftotext, {QStringLiteral("-layout"), path, QStringLiteral("-")});
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 0);
        const QString text = QString::fromUtf8(process.readAllStandardOutput()).simplified();
        for (const char *expected : {"DKD-K-19 2023/118", "PTB-4711", "(not from the registry)", "Calibration status",
                                     "--allow-expired-equipment"})
            QVERIFY2(text.contains(QLatin1String(expected)),
                     qPrintable(QLatin1String(expected) + QStringLiteral(" not in: ") +
                                text.mid(text.indexOf(QStringLiteral("Equipment")), 900)));
    }

    // The pages as pdftoppm renders them: below the body's last line the only ink is the
    // footer's rule and one line of 7 pt text, the page number standing clear of the title
    // (a plot of the next page drawn into the footer, or a footer font scaled twice, fails).
    void pdfFooterIsOneClearLineOnEveryPage()
    {
        ReportInput long_title = input_;
        long_title.header.identity.uut_model = std::string(160, 'M');
        for (const ReportInput *input : {&input_, &long_title}) {
            QTemporaryDir pages_dir;
            QVERIFY(pages_dir.isValid());
            const QString path = pages_dir.filePath(QStringLiteral("report.pdf"));
            writePdfReport(path, *input);
            const fixture::RenderedPdf pdf = fixture::renderPdfPages(path, pages_dir.path(), 100);
            QVERIFY2(pdf.error.isEmpty(), qPrintable(pdf.error));
            QVERIFY(pdf.pages.size() > 3);
            // A4 with margins of 15 mm (12 mm at the bottom): the body, then the footer's
            // rule kFooterGap below it, its text 4 layout units under the rule.
            const double mm_per_unit = 25.4 / ReportPages::kLayoutDpi;
            const double body_end_mm = 297.0 - 12.0 - ReportPages::kFooterHeight * mm_per_unit;
            const double rule_mm = body_end_mm + ReportPages::kFooterGap * mm_per_unit;
            const double text_top_mm = rule_mm + 4.0 * mm_per_unit;
            const double d = pdf.dots_per_mm;
            for (std::size_t i = 0; i < pdf.pages.size(); ++i) {
                const QImage &page = pdf.pages[i];
                const QString where = QStringLiteral("page %1 of %2").arg(i + 1).arg(pdf.pages.size());
                QCOMPARE(page.width(), static_cast<int>(210.0 * d + 0.5));
                // Nothing between the body and the rule, nothing under the footer's line.
                QVERIFY2(fixture::inkPixels(page, fixture::band(page, d, body_end_mm + 0.3, rule_mm - 0.4, 0, 210)) == 0,
                         qPrintable(where + QStringLiteral(": ink above the footer's rule")));
                const int below = fixture::inkPixels(page, fixture::band(page, d, text_top_mm + 3.8, 297.0, 0, 210));
                QVERIFY2(below == 0, qPrintable(where + QStringLiteral(": %1 ink pixels under the footer's line").arg(below)));
                // The footer's text: one line of 7 pt (its ink at most 3.5 mm tall).
                const fixture::PixelBand text = fixture::band(page, d, rule_mm + 0.4, text_top_mm + 3.8, 15.0, 195.0);
                const auto [first_row, end_row] = fixture::inkRows(page, text);
                QVERIFY2(end_row > first_row && (end_row - first_row) / d <= 3.5,
                         qPrintable(where + QStringLiteral(": footer text %1 mm tall").arg((end_row - first_row) / d)));
                // The page number: the rightmost run of ink with no gap over 1.5 mm, as wide
                // as "page i of n" is at 7 pt, with at least 3 mm of blank paper to its left.
                const std::vector<bool> columns = fixture::inkColumns(page, text);
                int right = static_cast<int>(columns.size()) - 1;
                while (right >= 0 && !columns[static_cast<std::size_t>(right)])
                    --right;
                QVERIFY2(right >= 0, qPrintable(where + QStringLiteral(": no page number")));
                int left = right, blank = 0;
                for (int x = right; x >= 0 && blank < 1.5 * d; --x) {
                    blank = columns[static_cast<std::size_t>(x)] ? 0 : blank + 1;
                    if (columns[static_cast<std::size_t>(x)])
                        left = x;
                }
                int gap = 0;
                for (int x = left - 1; x >= 0 && !columns[static_cast<std::size_t>(x)]; --x)
                    ++gap;
                const double width_mm = (right - left + 1) / d;
                QVERIFY2(width_mm > 8.0 && width_mm < 26.0,
                         qPrintable(where + QStringLiteral(": page number %1 mm wide").arg(width_mm)));
                QVERIFY2(gap / d >= 3.0, qPrintable(where + QStringLiteral(": %1 mm between the title and the page "
                                                                            "number").arg(gap / d)));
            }
            // And the footer says so in text.
            QProcess text_of_last;
            const QString last = QString::number(pdf.pages.size());
            text_of_last.start(QStandardPaths::findExecutable(QStringLiteral("pdftotext")),
                               {QStringLiteral("-f"), last, QStringLiteral("-l"), last, path, QStringLiteral("-")});
            QVERIFY(text_of_last.waitForFinished(60000));
            const QString footer_text = QString::fromUtf8(text_of_last.readAllStandardOutput());
            QVERIFY2(footer_text.contains(QStringLiteral("page %1 of %1").arg(last)), qPrintable(footer_text.right(200)));
        }
    }

    void pagesPaintOntoAnyPainter()
    {
        const ReportPages pages(input_, QSizeF(680.0, 1000.0));
        QVERIFY(pages.pageCount() > 3);
        QVERIFY(pages.title().contains(QStringLiteral("SN<42>&Co")));
        QImage page(680, 1000, QImage::Format_RGB32);
        page.fill(Qt::white);
        QPainter painter(&page);
        pages.paintPage(painter, 1, 1.0);  // the TE plots
        painter.end();
        int ink = 0;
        for (int y = 0; y < page.height(); y += 2)
            for (int x = 0; x < page.width(); x += 2)
                ink += page.pixel(x, y) != qRgb(255, 255, 255) ? 1 : 0;
        QVERIFY2(ink > 2000, qPrintable(QString::number(ink)));
        QVERIFY(reportErrorMessage([&] { ReportPages tiny(input_, QSizeF(50.0, 50.0)); }).contains("too small"));
    }

    void pdfNamesAnUnwritablePath()
    {
        const QString bad = QStringLiteral("/nonexistent-starbench-dir/report.pdf");
        const QString message = reportErrorMessage([&] { writePdfReport(bad, input_); });
        QVERIFY2(message.contains(bad), qPrintable(message));
    }

    void fullCampaignReportTime()
    {
        QElapsedTimer timer;
        timer.start();
        const ReportInput full = fixture::reportInput(fixture::campaign(fixture::fullSize()));
        QCOMPARE(full.result.lsfe->position_count, 5000);
        QCOMPARE(full.result.te_static->sample_count, 9000);
        qInfo("full campaign analysis (not part of the report): %lld ms", static_cast<long long>(timer.restart()));
        const QString html_path = dir_.filePath(QStringLiteral("full.html"));
        writeHtmlReport(html_path, full);
        const qint64 html_ms = timer.restart();
        ReportOptions svg;
        svg.html_plots = HtmlPlotFormat::InlineSvg;
        const QString svg_path = dir_.filePath(QStringLiteral("full-svg.html"));
        writeHtmlReport(svg_path, full, svg);
        const qint64 svg_ms = timer.restart();
        ReportOptions png;
        png.html_plots = HtmlPlotFormat::PngDataUri;
        const QString png_path = dir_.filePath(QStringLiteral("full-png.html"));
        writeHtmlReport(png_path, full, png);
        const qint64 png_ms = timer.restart();
        const QString pdf_path = dir_.filePath(QStringLiteral("full.pdf"));
        writePdfReport(pdf_path, full);
        const qint64 pdf_ms = timer.restart();
        const QByteArray pdf = readFile(pdf_path);
        qInfo("full-size report (TE 100 positions, static TE 9000 samples, HSFE 6 x 36, LSFE 5000 positions):");
        const QString html = QString::fromUtf8(readFile(html_path));
        qInfo("  HTML, auto (%d SVG, %d PNG): %lld ms, %lld bytes", static_cast<int>(html.count(QStringLiteral("<svg"))),
              static_cast<int>(html.count(QStringLiteral("<img"))), static_cast<long long>(html_ms),
              static_cast<long long>(QFile(html_path).size()));
        qInfo("  HTML, all inline SVG: %lld ms, %lld bytes", static_cast<long long>(svg_ms), static_cast<long long>(QFile(svg_path).size()));
        qInfo("  HTML, all PNG: %lld ms, %lld bytes", static_cast<long long>(png_ms), static_cast<long long>(QFile(png_path).size()));
        qInfo("  PDF: %lld ms, %lld bytes, %d pages", static_cast<long long>(pdf_ms), static_cast<long long>(pdf.size()),
              pdfPageCount(pdf));
        QCOMPARE(static_cast<int>(html.count(QStringLiteral("<svg")) + html.count(QStringLiteral("<img"))), kFullCampaignPlots);
        QVERIFY(html.count(QStringLiteral("<img")) >= 1);  // the 5000-point residual map
        QVERIFY(pdf.startsWith("%PDF-"));
    }

private:
    QTemporaryDir dir_;
    ReportInput input_;
    QString html_;
};

QTEST_MAIN(ReportWritersTest)
#include "report_writers_test.moc"
