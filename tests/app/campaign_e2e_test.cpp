// Runs the real starbench executable through plan, run, verify, analyze and export on the
// simulated bench, kills a run with SIGKILL and resumes it, and feeds it bad input.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include "../support/starbench_process.h"

#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <csignal>
#include <sqlite3.h>

class CampaignE2eTest : public QObject {
    Q_OBJECT

private:
    using Outcome = starbench::testing_support::StarbenchOutcome;
    static Outcome run(const QStringList &args, int timeout_ms = 120000)
    {
        return starbench::testing_support::runStarbench(args, timeout_ms);
    }

    static QStringList smallTeSingle(const QString &out, int positions, int captures)
    {
        return {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"), QStringLiteral("5"),
                QStringLiteral("--param"), QStringLiteral("te_single.positions=%1").arg(positions),
                QStringLiteral("--param"), QStringLiteral("te_single.captures=%1").arg(captures),
                QStringLiteral("--uut-serial"), QStringLiteral("SN<42>&1"), QStringLiteral("--out"), out};
    }

    // The "TE single star X" value of a results table.
    static double teX(const QString &table)
    {
        const QRegularExpression row(QStringLiteral("TE single star X\\s+([0-9.]+)"));
        const QRegularExpressionMatch m = row.match(table);
        return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
    }

    static double figure(const QString &table, const QString &label)
    {
        const QRegularExpression row(QStringLiteral("(?m)^") + QRegularExpression::escape(label) + QStringLiteral("\\s+(-?[0-9.]+)"));
        const QRegularExpressionMatch m = row.match(table);
        return m.hasMatch() ? m.captured(1).toDouble() : -1.0;
    }

private slots:
    // The paper's protocol on the paper profile reproduces the paper's figures under the
    // paper's convention (--reference paper: its 1-sigma LSFE added to the 3-sigma TE and
    // HSFE): every figure within 15 %, the static 13-star TE included (the profile's table
    // latches its encoders on the exposures, so the readback sees the table's jitter). Analysed by default, the same session's combination is at
    // 3 sigma throughout: the LSFE enters it 3 times larger.
    void acceptanceOnThePaperProfileReproducesThePaper()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("a.starbench"));
        const Outcome r = run({QStringLiteral("run"), QStringLiteral("acceptance"), QStringLiteral("--profile"),
                               QStringLiteral("paper"), QStringLiteral("--reference"), QStringLiteral("paper"),
                               QStringLiteral("--out"), session},
                              300000);
        QVERIFY2(r.exit_code == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains(QStringLiteral("the paper's convention")), qPrintable(r.out));
        const struct {
            const char *label;
            double paper;
            double tolerance;
        } expected[] = {
            {"TE single star X", 0.528, 0.15},  {"TE single star Y", 0.81, 0.15},   {"HSFE X", 0.5984, 0.15},
            {"HSFE Y", 0.6688, 0.15},           {"LSFE X", 2.23, 0.15},             {"LSFE Y", 2.25, 0.15},
            {"TE static pattern X", 0.14, 0.15}, {"TE static pattern Y", 0.22, 0.15}, {"TE static pattern Z", 0.85, 0.15},
            {"single star X", 2.37, 0.15},      {"single star Y", 2.48, 0.15},      {"9 stars X", 0.79, 0.15},
            {"9 stars Y", 0.83, 0.15},
        };
        for (const auto &e : expected) {
            const double value = figure(r.out, QString::fromLatin1(e.label));
            QVERIFY2(std::abs(value / e.paper - 1.0) <= e.tolerance,
                     qPrintable(QStringLiteral("%1: %2 against the paper's %3").arg(QLatin1String(e.label)).arg(value).arg(e.paper)));
        }
        // The levels are printed beside the figures, and the paper's column only beside ours
        // at its level: its 2.23" (1 sigma) beside the LSFE, not beside the LSFE at 3 sigma.
        QVERIFY2(QRegularExpression(QStringLiteral("(?m)^LSFE X\\s+[0-9.]+ 1σ .* 2\\.2300 ")).match(r.out).hasMatch(),
                 qPrintable(r.out));
        QVERIFY2(QRegularExpression(QStringLiteral("(?m)^LSFE X \\(3σ\\)\\s+[0-9.]+ 3σ [^\n]*FOV spatial error\\s*$"))
                     .match(r.out).hasMatch(),
                 qPrintable(r.out));
        QVERIFY2(QRegularExpression(QStringLiteral("(?m)^single star X\\s+[0-9.]+ mixed .* 2\\.3700 ")).match(r.out).hasMatch(),
                 qPrintable(r.out));

        const Outcome a = run({QStringLiteral("analyze"), session}, 300000);
        QVERIFY2(a.exit_code == 0, qPrintable(a.out + a.err));
        QVERIFY2(a.out.contains(QStringLiteral("every term at 3σ")), qPrintable(a.out));
        const double te = figure(a.out, QStringLiteral("TE single star X"));
        const double hsfe = figure(a.out, QStringLiteral("HSFE X"));
        const double lsfe = figure(a.out, QStringLiteral("LSFE X"));
        const double combined = figure(a.out, QStringLiteral("single star X"));
        // The table prints 4 decimals: the hand computation agrees to their rounding.
        QVERIFY2(std::abs(combined - std::sqrt(te * te + hsfe * hsfe + 9.0 * lsfe * lsfe)) < 1e-3,
                 qPrintable(a.out));
        QVERIFY2(std::abs(figure(a.out, QStringLiteral("LSFE X (3σ)")) - 3.0 * lsfe) < 1e-3, qPrintable(a.out));
        QVERIFY2(combined > 2.0 * figure(r.out, QStringLiteral("single star X")), qPrintable(a.out));
        // The same session with the paper's reference in analyze: the paper's convention again.
        const Outcome ap = run({QStringLiteral("analyze"), session, QStringLiteral("--reference"), QStringLiteral("paper")},
                               300000);
        QCOMPARE(figure(ap.out, QStringLiteral("single star X")), figure(r.out, QStringLiteral("single star X")));
    }

    void planDryRunReportsAndRejectsOutOfLimitPlans()
    {
        const Outcome ok = run({QStringLiteral("plan"), QStringLiteral("lsfe"), QStringLiteral("--dry-run"),
                                QStringLiteral("--json")});
        QCOMPARE(ok.exit_code, 0);
        const QJsonObject json = QJsonDocument::fromJson(ok.out.toUtf8()).object();
        QVERIFY2(!json.isEmpty(), qPrintable(ok.out));
        QVERIFY(json.value(QStringLiteral("ok")).toBool());

        const Outcome rejected = run({QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--set"),
                                      QStringLiteral("turntable.limits.rotation_max_deg=1"), QStringLiteral("--dry-run")});
        QCOMPARE(rejected.exit_code, 3);
        QVERIFY2(rejected.out.contains(QStringLiteral("REJECTED")), qPrintable(rejected.out));

        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("never.starbench"));
        const Outcome refused = run({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--set"),
                                     QStringLiteral("turntable.limits.rotation_max_deg=1"), QStringLiteral("--out"), session});
        QCOMPARE(refused.exit_code, 3);
        QVERIFY2(refused.err.contains(QStringLiteral("nothing moved")), qPrintable(refused.err));
        QVERIFY(!QFile::exists(session));
    }

    void runVerifyAnalyzeExport()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("te.starbench"));
        const Outcome r = run(smallTeSingle(session, 4, 25));
        QVERIFY2(r.exit_code == 0, qPrintable(r.out + r.err));
        QVERIFY2(r.out.contains(QStringLiteral("temporal noise")), qPrintable(r.out));
        const double te = teX(r.out);

        const Outcome v = run({QStringLiteral("verify"), session});
        QVERIFY2(v.exit_code == 0, qPrintable(v.err));
        QVERIFY(v.out.contains(QStringLiteral("verified")));

        const Outcome a = run({QStringLiteral("analyze"), session, QStringLiteral("--json"), QStringLiteral("--set"),
                               QStringLiteral("te.equivalent_stars=9")});
        QVERIFY2(a.exit_code == 0, qPrintable(a.err));
        const QJsonObject result = QJsonDocument::fromJson(a.out.toUtf8()).object();
        QCOMPARE(result.value(QStringLiteral("schema")).toString(), QStringLiteral("starbench.result"));
        QCOMPARE(result.value(QStringLiteral("options")).toObject().value(QStringLiteral("te.equivalent_stars")).toString(),
                 QStringLiteral("9"));
        // The run's 95 % interval of its 100 captures holds the true TE of the default
        // profile: 1.5906" (3σ, interval 1.5424 .. 1.6506) from an independent run of 2000
        // captures (seed 99, 20 positions of 100). The printed figure is the interval's value.
        QJsonObject te_x;
        for (const QJsonValue &f : result.value(QStringLiteral("figures")).toArray())
            if (f.toObject().value(QStringLiteral("quantity")).toString() == QStringLiteral("te_single.x"))
                te_x = f.toObject();
        const QJsonObject interval = te_x.value(QStringLiteral("interval_arcsec")).toObject();
        const double lower = interval.value(QStringLiteral("lower")).toDouble(-1.0);
        const double upper = interval.value(QStringLiteral("upper")).toDouble(-1.0);
        constexpr double kLongRunTeArcsec = 1.5906;
        QVERIFY2(lower > 0.0 && lower <= kLongRunTeArcsec && kLongRunTeArcsec <= upper,
                 qPrintable(QStringLiteral("interval [%1, %2]").arg(lower).arg(upper)));
        QVERIFY2(upper - lower < 0.3 * kLongRunTeArcsec, qPrintable(QStringLiteral("interval [%1, %2]").arg(lower).arg(upper)));
        QVERIFY2(std::abs(te - te_x.value(QStringLiteral("value_arcsec")).toDouble()) < 1e-4, qPrintable(r.out));

        const Outcome failing = run({QStringLiteral("analyze"), session, QStringLiteral("--limit"),
                                     QStringLiteral("te_single.x=0.000001")});
        QCOMPARE(failing.exit_code, 4);
        QVERIFY(failing.out.contains(QStringLiteral("FAIL")));
        QVERIFY2(failing.out.contains(QStringLiteral("FAIL (3σ ")), qPrintable(failing.out));
        // The former "bias total angle" was the mean error angle: its name is refused, and the
        // message names what to use; a limit on the paper's mixed combination is refused too.
        const Outcome retired = run({QStringLiteral("analyze"), session, QStringLiteral("--limit"),
                                     QStringLiteral("bias.total=1")});
        QCOMPARE(retired.exit_code, 2);
        QVERIFY2(retired.err.contains(QStringLiteral("lsfe.mean_angle")) && retired.err.contains(QStringLiteral("bias.vector")),
                 qPrintable(retired.err));
        const Outcome mixed = run({QStringLiteral("analyze"), session, QStringLiteral("--set"),
                                   QStringLiteral("combination.convention=paper"), QStringLiteral("--limit"),
                                   QStringLiteral("combined.x=1")});
        QCOMPARE(mixed.exit_code, 2);
        QVERIFY2(mixed.err.contains(QStringLiteral("combination.convention=3sigma")), qPrintable(mixed.err));

        // A tool that edits a closed session behind StarBench's back: verify fails.
        const QString tampered = dir.filePath(QStringLiteral("tampered.starbench"));
        QVERIFY(QFile::copy(session, tampered));
        sqlite3 *db = nullptr;
        QCOMPARE(sqlite3_open(tampered.toUtf8().constData(), &db), SQLITE_OK);
        const int rc = sqlite3_exec(db,
                                    "DROP TRIGGER captures_append_only_update; "
                                    "UPDATE captures SET x_px = x_px + 0.001 WHERE step_index = 2 AND capture_index = 3",
                                    nullptr, nullptr, nullptr);
        sqlite3_close(db);
        QCOMPARE(rc, SQLITE_OK);
        const Outcome t = run({QStringLiteral("verify"), tampered});
        QCOMPARE(t.exit_code, 1);
        QVERIFY2(t.err.contains(QStringLiteral("INTEGRITY FAILURE")), qPrintable(t.err));

        // Reports from the command line, with no display.
        const QString html = dir.filePath(QStringLiteral("report.html"));
        const Outcome h = run({QStringLiteral("report"), session, QStringLiteral("--out"), html});
        QVERIFY2(h.exit_code == 0, qPrintable(h.err));
        QFile html_file(html);
        QVERIFY(html_file.open(QIODevice::ReadOnly));
        const QString html_text = QString::fromUtf8(html_file.readAll());
        QVERIFY(html_text.contains(QStringLiteral("SN&lt;42&gt;&amp;1")));
        QVERIFY(html_text.contains(QStringLiteral("temporal noise")));
        const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
        QCOMPARE(run({QStringLiteral("report"), session, QStringLiteral("--out"), pdf}).exit_code, 0);
        QFile pdf_file(pdf);
        QVERIFY(pdf_file.open(QIODevice::ReadOnly));
        QVERIFY(pdf_file.read(5) == "%PDF-");
        QCOMPARE(run({QStringLiteral("report"), session, QStringLiteral("--out"), dir.filePath(QStringLiteral("r.doc"))}).exit_code, 2);

        const QString csv = dir.filePath(QStringLiteral("samples.csv"));
        const Outcome e = run({QStringLiteral("export"), session, QStringLiteral("--samples"), csv});
        QVERIFY2(e.exit_code == 0, qPrintable(e.err));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = file.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 4 * 25);
        QVERIFY(lines[0].startsWith("step,capture,timestamp_s"));
        // The simulator's truth travels with every capture, and so do its step's plan and
        // outcome: part, route, commanded angles, expected pixel, whether it is a drift
        // reference visit, status, settled readback, the readback with the capture, and
        // when the step finished.
        QVERIFY(lines[0].contains("truth_tilt_deg,part,route,route_step,commanded_rotation_deg,commanded_tilt_deg,"
                                  "expected_x_px,expected_y_px,drift_reference,step_status,readback_rotation_deg,"
                                  "readback_tilt_deg,capture_readback_rotation_deg,capture_readback_tilt_deg,"
                                  "step_finished_s"));
        const QList<QByteArray> first = lines[1].split(',');
        QCOMPARE(first.size(), 28);
        QVERIFY(!first[13].isEmpty());
        QCOMPARE(first[14], QByteArray("te-single"));
        QCOMPARE(first[21], QByteArray("0"));  // te-single has no drift reference
        QCOMPARE(first[22], QByteArray("done"));
        QVERIFY(!first[24].isEmpty());
        // The table's readback with the capture: near the settled one, not the same number.
        bool ok_settled = false, ok_capture = false;
        const double settled_tilt = first[24].toDouble(&ok_settled);
        const double capture_tilt = first[26].toDouble(&ok_capture);
        QVERIFY(ok_settled && ok_capture);
        QVERIFY(std::abs(capture_tilt - settled_tilt) < 5.0 / 3600.0);
        QVERIFY(first[27].toDouble() > 0.0);  // when the step finished
        const QString steps_csv = dir.filePath(QStringLiteral("steps.csv"));
        QCOMPARE(run({QStringLiteral("export"), session, QStringLiteral("--steps"), steps_csv}).exit_code, 0);
        QFile steps_file(steps_csv);
        QVERIFY(steps_file.open(QIODevice::ReadOnly));
        const QList<QByteArray> step_lines = steps_file.readAll().trimmed().split('\n');
        QCOMPARE(step_lines.size(), 1 + 4);
        QVERIFY(step_lines[0].startsWith("step,kind,part,route,route_step,commanded_rotation_deg"));
    }

    void killedRunResumesToTheSameResult()
    {
        QTemporaryDir dir;
        const QString whole = dir.filePath(QStringLiteral("whole.starbench"));
        const Outcome reference = run(smallTeSingle(whole, 50, 400));
        QVERIFY2(reference.exit_code == 0, qPrintable(reference.err));

        const QString killed = dir.filePath(QStringLiteral("killed.starbench"));
        QProcess p;
        p.start(QStringLiteral(STARBENCH_EXECUTABLE), smallTeSingle(killed, 50, 400));
        // Kill it as soon as a fifth of the steps are committed (the progress lines say so).
        QString seen;
        while (!seen.contains(QStringLiteral("progress 20%")) && p.state() != QProcess::NotRunning) {
            p.waitForReadyRead(5);
            seen += QString::fromUtf8(p.readAllStandardOutput());
        }
        QVERIFY2(p.state() == QProcess::Running, qPrintable(seen));
        ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
        p.waitForFinished();
        QCOMPARE(p.exitStatus(), QProcess::CrashExit);

        const Outcome open = run({QStringLiteral("verify"), killed});
        QCOMPARE(open.exit_code, 1);
        QVERIFY2(open.err.contains(QStringLiteral("still open")), qPrintable(open.err));

        const Outcome resumed = run({QStringLiteral("run"), QStringLiteral("--resume"), killed});
        QVERIFY2(resumed.exit_code == 0, qPrintable(resumed.out + resumed.err));
        QVERIFY2(resumed.out.contains(QStringLiteral("already recorded")), qPrintable(resumed.out));
        QCOMPARE(run({QStringLiteral("verify"), killed}).exit_code, 0);
        // The simulated bench replays the committed steps, reproducing every recorded capture,
        // so the resumed run ends exactly as the uninterrupted one with the same seed.
        QVERIFY2(resumed.out.contains(QStringLiteral("every capture reproduced as recorded")), qPrintable(resumed.out));
        const double te_whole = teX(reference.out);
        const double te_resumed = teX(resumed.out);
        QVERIFY2(te_whole > 0.0 && te_resumed == te_whole,
                 qPrintable(QStringLiteral("%1 vs %2").arg(te_resumed).arg(te_whole)));
        const Outcome a_whole = run({QStringLiteral("analyze"), whole, QStringLiteral("--json")});
        const Outcome a_resumed = run({QStringLiteral("analyze"), killed, QStringLiteral("--json")});
        const QJsonArray f_whole = QJsonDocument::fromJson(a_whole.out.toUtf8()).object().value(QStringLiteral("figures")).toArray();
        const QJsonArray f_resumed =
            QJsonDocument::fromJson(a_resumed.out.toUtf8()).object().value(QStringLiteral("figures")).toArray();
        QVERIFY(!f_whole.isEmpty());
        QCOMPARE(f_resumed, f_whole);
        // A closed session cannot be resumed.
        const Outcome again = run({QStringLiteral("run"), QStringLiteral("--resume"), killed});
        QCOMPARE(again.exit_code, 2);
    }

    void badInputIsNamed()
    {
        QTemporaryDir dir;
        const Outcome unknown = run({QStringLiteral("run"), QStringLiteral("te-singel"), QStringLiteral("--out"),
                                     dir.filePath(QStringLiteral("x.starbench"))});
        QCOMPARE(unknown.exit_code, 2);
        QVERIFY(unknown.err.contains(QStringLiteral("te-singel")));
        const Outcome param = run({QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--param"),
                                   QStringLiteral("te_single.positions=many")});
        QCOMPARE(param.exit_code, 2);
        QVERIFY(param.err.contains(QStringLiteral("te_single.positions")));

        const QString foreign = dir.filePath(QStringLiteral("foreign.starbench"));
        QFile f(foreign);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a session file at all, just text\n");
        f.close();
        const Outcome v = run({QStringLiteral("verify"), foreign});
        QCOMPARE(v.exit_code, 2);
        QVERIFY2(v.err.contains(QStringLiteral("foreign.starbench")), qPrintable(v.err));
        const Outcome missing = run({QStringLiteral("analyze"), dir.filePath(QStringLiteral("missing.starbench"))});
        QCOMPARE(missing.exit_code, 2);
    }
};

QTEST_GUILESS_MAIN(CampaignE2eTest)
#include "campaign_e2e_test.moc"
