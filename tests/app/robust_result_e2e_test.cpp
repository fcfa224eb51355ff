// The real starbench executable on benches that are not ideal: a part that cannot be
// analysed leaves the others' figures and makes the result incomplete (exit 6) in the
// table, the JSON and the report; a misaligned sensor with its principal point off the
// centre completes the acceptance run; and the exported samples are enough to recompute
// an HSFE figure independently, in Python.
#include "../support/starbench_process.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>
#include <map>

namespace {

using Outcome = starbench::testing_support::StarbenchOutcome;

Outcome run(const QStringList &args, int timeout_ms = 300000)
{
    return starbench::testing_support::runStarbench(args, timeout_ms);
}

// A small acceptance run: every part, in a few thousand captures.
QStringList smallAcceptance(const QString &out, const QStringList &extra)
{
    QStringList args{QStringLiteral("run"), QStringLiteral("acceptance"), QStringLiteral("--seed"), QStringLiteral("4")};
    for (const char *param : {"te_static.duration_s=20", "te_static.chunk_s=10", "te_single.positions=4",
                              "te_single.captures=20", "hsfe.captures_per_step=3", "lsfe.positions=150",
                              "lsfe.captures=3"})
        args << QStringLiteral("--param") << QString::fromLatin1(param);
    return args + extra + QStringList{QStringLiteral("--out"), out};
}

QJsonObject figureOf(const QJsonObject &result, const QString &quantity)
{
    for (const QJsonValue &f : result.value(QStringLiteral("figures")).toArray())
        if (f.toObject().value(QStringLiteral("quantity")).toString() == quantity)
            return f.toObject();
    return {};
}

} // namespace

class RobustResultE2eTest : public QObject {
    Q_OBJECT

private slots:
    void aPartThatCannotBeAnalysedLeavesTheOthersAndSaysWhy()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("short.starbench"));
        // Routes of 2 steps cannot carry HSFE's linear trend.
        const Outcome r = run(smallAcceptance(session, {QStringLiteral("--param"), QStringLiteral("hsfe.steps_per_route=2")}));
        QVERIFY2(r.exit_code == 6, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("(?m)^HSFE\\s+-\\s+NOT ANALYSED: .*needs at least 3"))),
                 qPrintable(r.out));
        QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("(?m)^combination\\s+-\\s+NOT ANALYSED: "))),
                 qPrintable(r.out));
        QVERIFY2(r.out.contains(QStringLiteral("INCOMPLETE: hsfe: not analysed")), qPrintable(r.out));
        for (const char *kept : {"TE single star X", "TE static pattern Z", "LSFE X"})
            QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("(?m)^%1\\s+[0-9.]+").arg(QLatin1String(kept)))),
                     qPrintable(r.out));

        const Outcome a = run({QStringLiteral("analyze"), session, QStringLiteral("--json")});
        QCOMPARE(a.exit_code, 6);
        const QJsonObject result = QJsonDocument::fromJson(a.out.toUtf8()).object();
        QCOMPARE(result.value(QStringLiteral("version")).toInt(), 4);
        QCOMPARE(result.value(QStringLiteral("complete")).toBool(true), false);
        const QJsonArray failed = result.value(QStringLiteral("not_analysed")).toArray();
        QCOMPARE(failed.size(), 2);
        QCOMPARE(failed[0].toObject().value(QStringLiteral("part")).toString(), QStringLiteral("hsfe"));
        QVERIFY(failed[0].toObject().value(QStringLiteral("reason")).toString().contains(QStringLiteral("needs at least 3")));
        QVERIFY(figureOf(result, QStringLiteral("hsfe.x")).isEmpty());
        QVERIFY(!figureOf(result, QStringLiteral("lsfe.x")).isEmpty());
        QVERIFY(!figureOf(result, QStringLiteral("te_single.y")).isEmpty());

        const QString html = dir.filePath(QStringLiteral("report.html"));
        const Outcome h = run({QStringLiteral("report"), session, QStringLiteral("--out"), html});
        QVERIFY2(h.exit_code == 0, qPrintable(h.err));
        QFile file(html);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(file.readAll());
        QVERIFY(text.contains(QStringLiteral("INCOMPLETE: 2 parts of the result could not be analysed")));
        QVERIFY(text.contains(QStringLiteral("Parts not analysed")));
        QVERIFY(text.contains(QStringLiteral("needs at least 3")));
    }

    // A principal point 15 px off the centre and the sensor turned 0.25 deg about its
    // boresight: centroids up to 20 px from the plan's pixels, which the former 5 px guard
    // refused, failing the whole run.
    void aMisalignedSensorWithAnOffsetPrincipalPointCompletesTheRun()
    {
        QTemporaryDir dir;
        const Outcome r = run(smallAcceptance(dir.filePath(QStringLiteral("off.starbench")),
                                              {QStringLiteral("--set"), QStringLiteral("optics.principal_offset_x_px=15"),
                                               QStringLiteral("--set"), QStringLiteral("mounting.about_z_arcsec=900")}));
        QVERIFY2(r.exit_code == 0, qPrintable(r.out + r.err));
        for (const char *figure : {"HSFE X", "HSFE Y", "LSFE X", "single star X"})
            QVERIFY2(r.out.contains(QRegularExpression(QStringLiteral("(?m)^%1\\s+[0-9.]+").arg(QLatin1String(figure)))),
                     qPrintable(r.out));
        QVERIFY(!r.out.contains(QStringLiteral("NOT ANALYSED")));
    }

    // 0.5 deg about X puts the star about 51 px from the plan's pixels: beyond the default
    // 64 px acquisition window, within a 160 px one given on the command line.
    void aSensorMisalignedBeyondTheDefaultWindowIsFoundInAWiderOne()
    {
        QTemporaryDir dir;
        const auto teSingle = [&](const QString &name, const QStringList &extra) {
            return run(QStringList{QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"),
                                   QStringLiteral("5"), QStringLiteral("--param"), QStringLiteral("te_single.positions=4"),
                                   QStringLiteral("--param"), QStringLiteral("te_single.captures=20"),
                                   QStringLiteral("--set"), QStringLiteral("mounting.about_x_arcsec=1800"),
                                   QStringLiteral("--out"), dir.filePath(name)}
                       + extra);
        };
        const Outcome narrow = teSingle(QStringLiteral("narrow.starbench"), {});
        // Every step fails to find it: the run is held for a person (exit 5).
        QVERIFY2(narrow.exit_code == 5, qPrintable(narrow.out + narrow.err));
        QVERIFY2((narrow.out + narrow.err).contains(QStringLiteral("star not found in the 64")), qPrintable(narrow.out));

        const Outcome wide = teSingle(QStringLiteral("wide.starbench"), {QStringLiteral("--acquisition-window"), QStringLiteral("160")});
        QVERIFY2(wide.exit_code == 0, qPrintable(wide.out + wide.err));
        QVERIFY2(wide.out.contains(QRegularExpression(QStringLiteral("(?m)^TE single star X\\s+[0-9.]+"))), qPrintable(wide.out));
        QVERIFY2(!(wide.out + wide.err).contains(QStringLiteral("star not found")), qPrintable(wide.out));

        // The window is the recorded run's: a resume may not change it.
        const Outcome resumed = run({QStringLiteral("run"), QStringLiteral("--resume"), dir.filePath(QStringLiteral("wide.starbench")),
                                     QStringLiteral("--acquisition-window"), QStringLiteral("200")});
        QCOMPARE(resumed.exit_code, 2);
        QVERIFY2(resumed.err.contains(QStringLiteral("--acquisition-window")), qPrintable(resumed.err));
        for (const char *bad : {"2", "5000", "wide"}) {
            const Outcome r = teSingle(QStringLiteral("bad.starbench"), {QStringLiteral("--acquisition-window"), QString::fromLatin1(bad)});
            QVERIFY2(r.exit_code == 2, qPrintable(QString::fromLatin1(bad) + ": " + r.err));
            QVERIFY2(r.err.contains(QStringLiteral("acquisition")), qPrintable(r.err));
            QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bad.starbench"))));
        }
    }

    // A table with 1" of white jitter: the default settle filter (0.2 s at 50 Hz) never sees
    // it at rest; a 1 s window at 500 Hz does. A controller that latches its encoders on the
    // sensor's exposures (turntable.exposure_latch) then takes the jitter out of the TE,
    // which readbacks between the exposures cannot.
    void aJitteryTableSettlesWithALongerFilterAndALatchedReadbackTakesTheJitterOut()
    {
        QTemporaryDir dir;
        const auto teSingle = [&](const QString &name, const QStringList &extra) {
            return run(QStringList{QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"),
                                   QStringLiteral("5"), QStringLiteral("--param"), QStringLiteral("te_single.positions=6"),
                                   QStringLiteral("--param"), QStringLiteral("te_single.captures=50"),
                                   QStringLiteral("--out"), dir.filePath(name)}
                       + extra);
        };
        const QStringList jitter{QStringLiteral("--set"), QStringLiteral("turntable.jitter_rms_arcsec=1")};
        const QStringList latch{QStringLiteral("--set"), QStringLiteral("turntable.exposure_latch=true")};
        const QStringList filter{QStringLiteral("--settle-window"), QStringLiteral("1"), QStringLiteral("--settle-poll"),
                                 QStringLiteral("500")};
        const Outcome held = teSingle(QStringLiteral("held.starbench"), jitter + latch);
        QVERIFY2(held.exit_code == 5, qPrintable(held.out + held.err));
        QVERIFY2(held.err.contains(QStringLiteral("not settled within")), qPrintable(held.err));

        const auto teX = [](const Outcome &o) {
            const QRegularExpressionMatch m =
                QRegularExpression(QStringLiteral("(?m)^TE single star X\\s+([0-9.]+)")).match(o.out);
            return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
        };
        const Outcome still = teSingle(QStringLiteral("still.starbench"),
                                       {QStringLiteral("--set"), QStringLiteral("turntable.jitter_rms_arcsec=0")});
        const Outcome latched = teSingle(QStringLiteral("latched.starbench"), jitter + latch + filter);
        const Outcome unlatched = teSingle(QStringLiteral("unlatched.starbench"), jitter + filter);
        for (const Outcome *o : {&still, &latched, &unlatched}) {
            QVERIFY2(o->exit_code == 0, qPrintable(o->out + o->err));
            QVERIFY2(teX(*o) > 0.0, qPrintable(o->out));
        }
        qInfo("TE single X, arcsec: still table %.4f; 1\" jitter latched %.4f, not latched %.4f", teX(still),
              teX(latched), teX(unlatched));
        QVERIFY2(std::abs(teX(latched) / teX(still) - 1.0) < 0.2, qPrintable(latched.out));
        QVERIFY2(teX(unlatched) > 2.0 * teX(still), qPrintable(unlatched.out));

        // The filter is the recorded run's, and a bad value is refused before a session exists.
        const Outcome resumed = run({QStringLiteral("run"), QStringLiteral("--resume"), dir.filePath(QStringLiteral("held.starbench")),
                                     QStringLiteral("--settle-window"), QStringLiteral("2")});
        QCOMPARE(resumed.exit_code, 2);
        QVERIFY2(resumed.err.contains(QStringLiteral("--settle-window is the recorded run's")), qPrintable(resumed.err));
        const std::pair<QStringList, const char *> bad[] = {
            {{QStringLiteral("--settle-window"), QStringLiteral("long")}, "--settle-window: expected a number of seconds"},
            {{QStringLiteral("--settle-poll"), QStringLiteral("0")}, "run options: settle_poll_hz: expected a number above 0 Hz, got 0"},
            {{QStringLiteral("--settle-window"), QStringLiteral("0.001")}, "run options: settle_window_s: expected a window spanning at least one poll period"},
            // The policies by their one table of names, its names listed.
            {{QStringLiteral("--on-failure"), QStringLiteral("retry")}, "--on-failure: expected one of skip, pause, abort, got \"retry\""},
            {{QStringLiteral("--lab-policy"), QStringLiteral("stop")}, "--lab-policy: expected one of warn, pause, got \"stop\""}};
        for (const auto &[args, message] : bad) {
            const Outcome r = teSingle(QStringLiteral("bad.starbench"), args);
            QVERIFY2(r.exit_code == 2 && r.err.contains(QLatin1String(message)), qPrintable(r.err));
            QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bad.starbench"))));
        }
    }

    void hsfeRecomputedFromTheExportedSamplesAloneMatchesTheAnalysis()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("hsfe.starbench"));
        const Outcome r = run({QStringLiteral("run"), QStringLiteral("hsfe"), QStringLiteral("--seed"), QStringLiteral("9"),
                               QStringLiteral("--param"), QStringLiteral("hsfe.captures_per_step=4"),
                               QStringLiteral("--out"), session});
        QVERIFY2(r.exit_code == 0, qPrintable(r.out + r.err));
        const QString csv = dir.filePath(QStringLiteral("samples.csv"));
        const Outcome e = run({QStringLiteral("export"), session, QStringLiteral("--samples"), csv});
        QVERIFY2(e.exit_code == 0, qPrintable(e.err));
        // As analysed by default (the drift measured, not taken out of HSFE), and with it
        // taken out (drift.remove_hsfe=true, the script's --remove-drift).
        std::map<QString, double> figures_by_mode;
        for (const bool remove_drift : {false, true}) {
            QStringList analyze{QStringLiteral("analyze"), session, QStringLiteral("--json")};
            QStringList script{QStringLiteral(STARBENCH_RECOMPUTE_HSFE), csv, QString::number(72000.0 / 2048.0, 'g', 17)};
            if (remove_drift) {
                analyze << QStringLiteral("--set") << QStringLiteral("drift.remove_hsfe=true");
                script << QStringLiteral("--remove-drift");
            }
            const Outcome a = run(analyze);
            QVERIFY2(a.exit_code == 0, qPrintable(a.err));
            const QJsonObject result = QJsonDocument::fromJson(a.out.toUtf8()).object();

            QProcess python;
            // The default profile's instrument: 20 deg over 2048 px.
            python.start(QStringLiteral("/usr/bin/python3"), script);
            QVERIFY(python.waitForFinished(60000));
            QVERIFY2(python.exitCode() == 0, python.readAllStandardError().constData());
            const QJsonObject recomputed = QJsonDocument::fromJson(python.readAllStandardOutput()).object();
            for (const QString &quantity : {QStringLiteral("hsfe.x"), QStringLiteral("hsfe.y")}) {
                const double analysed = figureOf(result, quantity).value(QStringLiteral("value_arcsec")).toDouble();
                const double independent = recomputed.value(quantity).toDouble(-1.0);
                QVERIFY2(analysed > 0.0, qPrintable(a.out));
                QVERIFY2(std::abs(independent / analysed - 1.0) < 1e-9,
                         qPrintable(QStringLiteral("%1%2: analysis %3, from the CSV %4")
                                        .arg(quantity, remove_drift ? QStringLiteral(" (drift taken out)") : QString())
                                        .arg(analysed, 0, 'g', 17)
                                        .arg(independent, 0, 'g', 17)));
                figures_by_mode[quantity + (remove_drift ? QStringLiteral("+") : QString())] = analysed;
            }
        }
        // The two are different computations: taking the visits' drift out changed the figure.
        QVERIFY(figures_by_mode[QStringLiteral("hsfe.x")] != figures_by_mode[QStringLiteral("hsfe.x+")]);
    }
};

QTEST_GUILESS_MAIN(RobustResultE2eTest)
#include "robust_result_e2e_test.moc"
