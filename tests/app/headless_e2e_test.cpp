// Runs the real starbench executable headless, as command 1 does on a machine without a
// display: `starbench --headless` is `starbench run` under another name. It records a real
// session, writes its HTML report beside it, prints the table and both paths, and gives
// the same figures as the `starbench run` command line it prints.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

class HeadlessE2eTest : public QObject {
    Q_OBJECT

private:
    struct Outcome {
        int exit_code = -1;
        QString out, err;
    };
    // With no display, and a home of its own: the default sessions folder lands there.
    Outcome run(const QStringList &args)
    {
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        env.insert(QStringLiteral("HOME"), home_.path());
        env.insert(QStringLiteral("XDG_CONFIG_HOME"), home_.filePath(QStringLiteral(".config")));
        env.insert(QStringLiteral("XDG_DOCUMENTS_DIR"), home_.filePath(QStringLiteral("Documents")));
        p.setProcessEnvironment(env);
        p.start(QStringLiteral(STARBENCH_EXECUTABLE), args);
        p.waitForFinished(300000);
        return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
    }
    static QString pathAfter(const QString &text, const QString &label)
    {
        const QRegularExpressionMatch m = QRegularExpression(QStringLiteral("(?m)^%1: (.+)$").arg(label)).match(text);
        return m.hasMatch() ? m.captured(1).trimmed() : QString();
    }
    // Every figure of a session's analysis, by quantity.
    QMap<QString, double> figuresOf(const QString &session)
    {
        const Outcome a = run({QStringLiteral("analyze"), session, QStringLiteral("--json")});
        QMap<QString, double> figures;
        for (const QJsonValue &f : QJsonDocument::fromJson(a.out.toUtf8()).object().value(QStringLiteral("figures")).toArray())
            figures.insert(f.toObject().value(QStringLiteral("quantity")).toString(),
                           f.toObject().value(QStringLiteral("value_arcsec")).toDouble());
        return figures;
    }

    QTemporaryDir home_;

private slots:
    // README's first command without a display: no option at all.
    void headlessRecordsASessionAndItsReportAndMatchesTheRunItPrints()
    {
        const Outcome h = run({QStringLiteral("--headless"), QStringLiteral("--seed"), QStringLiteral("7")});
        QVERIFY2(h.exit_code == 0, qPrintable(h.out + h.err));
        QVERIFY2(h.out.contains(QRegularExpression(QStringLiteral("(?m)^TE single star X\\s+[0-9.]+"))), qPrintable(h.out));
        QVERIFY2(h.out.contains(QRegularExpression(QStringLiteral("(?m)^single star X\\s+[0-9.]+"))), qPrintable(h.out));
        const QString session = pathAfter(h.out, QStringLiteral("session"));
        const QString report = pathAfter(h.out, QStringLiteral("report"));
        QVERIFY2(session.startsWith(home_.path()) && session.endsWith(QStringLiteral(".starbench")), qPrintable(h.out));
        QVERIFY2(QFileInfo(session).absolutePath().endsWith(QStringLiteral("StarBench sessions")), qPrintable(session));
        QCOMPARE(report, session.left(session.size() - 10) + QStringLiteral(".html"));

        const Outcome v = run({QStringLiteral("verify"), session});
        QVERIFY2(v.exit_code == 0, qPrintable(v.out + v.err));
        QFile html(report);
        QVERIFY(html.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(html.readAll());
        QVERIFY(text.contains(QStringLiteral("TE single star")));
        QVERIFY(text.contains(QStringLiteral("LSFE")));

        // The command line it ran, run again by hand, gives the same figures.
        const QRegularExpressionMatch line =
            QRegularExpression(QStringLiteral("(?m)^starbench --headless: run (.+)$")).match(h.out);
        QVERIFY2(line.hasMatch(), qPrintable(h.out));
        QStringList args = QProcess::splitCommand(line.captured(1));
        const qsizetype out_at = args.indexOf(QStringLiteral("--out"));
        QVERIFY(out_at > 0);
        QTemporaryDir dir;
        args[out_at + 1] = dir.filePath(QStringLiteral("by-hand.starbench"));
        const Outcome by_hand = run(QStringList{QStringLiteral("run")} + args);
        QVERIFY2(by_hand.exit_code == 0, qPrintable(by_hand.out + by_hand.err));
        const QMap<QString, double> headless = figuresOf(session);
        QVERIFY(headless.size() > 10);
        QCOMPARE(figuresOf(args[out_at + 1]), headless);
    }

    void aProcedureAndItsParametersGoToTheRun()
    {
        QTemporaryDir dir;
        const QString session = dir.filePath(QStringLiteral("ideal.starbench"));
        const Outcome h = run({QStringLiteral("--headless"), QStringLiteral("te-single"), QStringLiteral("--profile"),
                               QStringLiteral("ideal"), QStringLiteral("--param"), QStringLiteral("te_single.positions=3"),
                               QStringLiteral("--param"), QStringLiteral("te_single.captures=10"), QStringLiteral("--out"),
                               session});
        QVERIFY2(h.exit_code == 0, qPrintable(h.out + h.err));
        QCOMPARE(pathAfter(h.out, QStringLiteral("session")), QFileInfo(session).absoluteFilePath());
        QVERIFY(QFile::exists(dir.filePath(QStringLiteral("ideal.html"))));
        // The ideal profile has no noise: no temporal error at all.
        const QMap<QString, double> figures = figuresOf(session);
        QVERIFY(figures.contains(QStringLiteral("te_single.x")));
        QVERIFY(figures.value(QStringLiteral("te_single.x")) < 1e-9);
        QVERIFY(figures.value(QStringLiteral("te_single.y")) < 1e-9);
        QVERIFY(!figures.contains(QStringLiteral("lsfe.x")));

        const QString static_session = dir.filePath(QStringLiteral("static.starbench"));
        const Outcome s = run({QStringLiteral("--headless"), QStringLiteral("te-static"), QStringLiteral("--param"),
                               QStringLiteral("te_static.duration_s=60"), QStringLiteral("--out"), static_session});
        QVERIFY2(s.exit_code == 0, qPrintable(s.out + s.err));
        const QMap<QString, double> te_static = figuresOf(static_session);
        QVERIFY2(te_static.value(QStringLiteral("te_static.x")) > 0.05, qPrintable(s.out));
        QVERIFY2(te_static.value(QStringLiteral("te_static.z")) > 3.0 * te_static.value(QStringLiteral("te_static.x")),
                 qPrintable(s.out));
    }

    void badArgumentsAndUnwritableOutputFailClearlyAndLeaveNoFile()
    {
        QTemporaryDir dir;
        const Outcome bad_param = run({QStringLiteral("--headless"), QStringLiteral("--param"),
                                       QStringLiteral("te_single.positions=zero"), QStringLiteral("--out"),
                                       dir.filePath(QStringLiteral("bad.starbench"))});
        QCOMPARE(bad_param.exit_code, 2);
        QVERIFY2(bad_param.err.contains(QStringLiteral("te_single.positions")), qPrintable(bad_param.err));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bad.starbench"))));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("bad.html"))));

        const Outcome bad_set = run({QStringLiteral("--headless"), QStringLiteral("--set"), QStringLiteral("optics.fov=3")});
        QCOMPARE(bad_set.exit_code, 2);
        QVERIFY(bad_set.err.contains(QStringLiteral("optics.fov")));
        QVERIFY(pathAfter(bad_set.out, QStringLiteral("session")).isEmpty());

        const Outcome unwritable = run({QStringLiteral("--headless"), QStringLiteral("--out"),
                                        QStringLiteral("/proc/starbench/s.starbench")});
        QVERIFY(unwritable.exit_code != 0);
        QVERIFY2(unwritable.err.contains(QStringLiteral("/proc/starbench")), qPrintable(unwritable.err));

        const Outcome unknown = run({QStringLiteral("--headless"), QStringLiteral("hsfe-7")});
        QCOMPARE(unknown.exit_code, 2);
        QVERIFY2(unknown.err.contains(QStringLiteral("hsfe-7")), qPrintable(unknown.err));
    }

    void windowWithoutADisplayIsRefusedWithAHint()
    {
        const Outcome p = run({});
        QCOMPARE(p.exit_code, 2);
        QVERIFY(p.err.contains(QStringLiteral("--headless")));
    }

    void profileShowPrintsTheEffectiveProfile()
    {
        const Outcome p = run({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("default"),
                               QStringLiteral("--set"), QStringLiteral("detector.read_noise_e=2.5")});
        QCOMPARE(p.exit_code, 0);
        const QJsonObject json = QJsonDocument::fromJson(p.out.toUtf8()).object();
        QCOMPARE(json[QStringLiteral("detector")].toObject()[QStringLiteral("read_noise_e")].toDouble(), 2.5);
        QCOMPARE(json[QStringLiteral("optics")].toObject()[QStringLiteral("width_px")].toInt(), 2048);

        const Outcome unknown = run({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("nosuch")});
        QCOMPARE(unknown.exit_code, 2);
        QVERIFY(unknown.err.contains(QStringLiteral("unknown profile \"nosuch\"")));
    }

    void versionAndHelpNeedNoDisplay()
    {
        const Outcome v = run({QStringLiteral("--version")});
        QCOMPARE(v.exit_code, 0);
        QVERIFY(v.out.startsWith(QStringLiteral("starbench ")));
        const Outcome h = run({QStringLiteral("--help")});
        QCOMPARE(h.exit_code, 0);
        QVERIFY(h.out.contains(QStringLiteral("--headless")));
        const Outcome hh = run({QStringLiteral("--headless"), QStringLiteral("--help")});
        QCOMPARE(hh.exit_code, 0);
        QVERIFY2(hh.out.contains(QStringLiteral("--settle-window")), qPrintable(hh.out));  // run's own help
    }
};

QTEST_GUILESS_MAIN(HeadlessE2eTest)
#include "headless_e2e_test.moc"
