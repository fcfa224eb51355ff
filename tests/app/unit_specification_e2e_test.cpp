// `starbench run` judged by the unit model's specification: the shipped SIM-1 file, a
// lab's own folder ($STARBENCH_SPECS_DIR) before the shipped ones, --spec FILE and none,
// a --limit replacing the file's, and a broken file refused before anything moves.
#include "../support/starbench_process.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using starbench::testing_support::runStarbench;
using starbench::testing_support::StarbenchOutcome;

class UnitSpecificationE2eTest : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    int runs_ = 0;

    StarbenchOutcome run(const QString &model, const QStringList &extra = {})
    {
        QStringList args{QStringLiteral("run"),         QStringLiteral("te-single"),
                         QStringLiteral("--param"),     QStringLiteral("te_single.positions=4"),
                         QStringLiteral("--param"),     QStringLiteral("te_single.captures=20"),
                         QStringLiteral("--seed"),      QStringLiteral("5"),
                         QStringLiteral("--uut-model"), model,
                         QStringLiteral("--out"),       dir_.filePath(QStringLiteral("s%1.starbench").arg(++runs_))};
        return runStarbench(args + extra);
    }

    static void writeSpec(const QString &path, const QByteArray &limits)
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(R"({"schema": "starbench.unit_specification", "version": 1, "model": "SIM-1",
                       "title": "SIM-1 tightened by the lab", "limits": )" + limits + "}");
    }

private slots:
    void init() { qunsetenv("STARBENCH_SPECS_DIR"); }

    void theShippedSpecificationJudgesItsModel()
    {
        const StarbenchOutcome o = run(QStringLiteral("SIM-1"));
        QVERIFY2(o.exit_code == 0, qPrintable(o.out + o.err));
        QVERIFY2(o.out.contains(QStringLiteral("limits: SIM-1 acceptance (:/specs/sim-1.json): 10 limits\n")), qPrintable(o.out));
        QVERIFY2(o.out.contains(QStringLiteral("unit verdict: PASS")), qPrintable(o.out));
    }

    void aModelWithoutASpecificationGetsNoVerdict()
    {
        const StarbenchOutcome o = run(QStringLiteral("ST-16"));
        QVERIFY2(o.exit_code == 0, qPrintable(o.out + o.err));
        QVERIFY(!o.out.contains(QStringLiteral("limits: ")));
        QVERIFY2(o.out.contains(QStringLiteral("unit verdict: NO VERDICT")), qPrintable(o.out));
        const StarbenchOutcome none = run(QStringLiteral("SIM-1"), {QStringLiteral("--spec"), QStringLiteral("none")});
        QVERIFY2(none.out.contains(QStringLiteral("unit verdict: NO VERDICT")), qPrintable(none.out));
    }

    void theLabsFolderComesBeforeTheShippedOneAndALimitReplacesItsOwn()
    {
        QTemporaryDir lab;
        writeSpec(lab.filePath(QStringLiteral("sim-1.json")), R"({"te_single.x": 0.01, "te_single.y": 10})");
        qputenv("STARBENCH_SPECS_DIR", lab.path().toUtf8());
        const StarbenchOutcome tight = run(QStringLiteral("sim-1"));
        QVERIFY2(tight.exit_code == 4, qPrintable(tight.out + tight.err));  // beyond a limit
        QVERIFY2(tight.out.contains(QStringLiteral("limits: SIM-1 tightened by the lab (%1): 2 limits\n")
                                        .arg(lab.filePath(QStringLiteral("sim-1.json")))),
                 qPrintable(tight.out));
        QVERIFY2(tight.out.contains(QStringLiteral("unit verdict: FAIL")), qPrintable(tight.out));
        const StarbenchOutcome relaxed = run(QStringLiteral("SIM-1"), {QStringLiteral("--limit"), QStringLiteral("te_single.x=10")});
        QVERIFY2(relaxed.exit_code == 0, qPrintable(relaxed.out + relaxed.err));
        QVERIFY2(relaxed.out.contains(QStringLiteral(": 2 limits, 1 set by --limit\n")), qPrintable(relaxed.out));
        QVERIFY2(relaxed.out.contains(QStringLiteral("unit verdict: PASS")), qPrintable(relaxed.out));
    }

    void aBrokenSpecificationIsRefusedBeforeTheRunNamingTheFileAndKey()
    {
        QTemporaryDir lab;
        const QString broken = lab.filePath(QStringLiteral("broken.json"));
        writeSpec(broken, R"({"te_single.x": 0})");
        const QString out_file = dir_.filePath(QStringLiteral("refused.starbench"));
        const StarbenchOutcome o = runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--spec"),
                                                 broken, QStringLiteral("--out"), out_file});
        QCOMPARE(o.exit_code, 2);
        QVERIFY2(o.err.contains(broken + QStringLiteral(": limits.te_single.x: expected a number above 0 arcsec, got 0")),
                 qPrintable(o.err));
        QVERIFY(!QFile::exists(out_file));  // nothing was created, nothing moved
        // The same file in the lab's folder stops every run, whatever its model: a folder
        // with a broken file would otherwise judge by the shipped limits without saying so.
        qputenv("STARBENCH_SPECS_DIR", lab.path().toUtf8());
        const StarbenchOutcome any = run(QStringLiteral("ST-16"));
        QCOMPARE(any.exit_code, 2);
        QVERIFY2(any.err.contains(QStringLiteral("broken.json: limits.te_single.x")), qPrintable(any.err));
    }
};

QTEST_MAIN(UnitSpecificationE2eTest)
#include "unit_specification_e2e_test.moc"
