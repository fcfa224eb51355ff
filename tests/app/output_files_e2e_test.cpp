// Every file starbench writes is whole or absent: a full device, a disk that fills
// mid-file and a full filesystem each make the command fail (exit 1, the system's
// reason) and leave no partial file, and never replace a good file with a partial one.
// Exports of a session that fails its integrity check are refused unless forced, and
// then marked.
#include "../support/small_filesystem.h"
#include "../support/starbench_process.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

namespace {

using Outcome = starbench::testing_support::StarbenchOutcome;
using starbench::testing_support::runStarbench;

// In the child only: files may grow to `bytes`, and a write past that fails with EFBIG
// (SIGXFSZ ignored) — a disk that fills while the file is being written.
std::function<void()> fileSizeLimit(rlim_t bytes)
{
    return [bytes] {
        const rlimit limit{bytes, bytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        ::signal(SIGXFSZ, SIG_IGN);
    };
}

QByteArray contentOf(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeText(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
        qFatal("cannot write %s", qPrintable(path));
}

} // namespace

class OutputFilesE2eTest : public QObject {
    Q_OBJECT

private:
    QString path(const QString &name) const { return dir_.filePath(name); }
    // The names in the test's folder other than the sessions: what the writers left.
    QStringList outputs() const
    {
        QStringList names = QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden | QDir::System);
        names.removeAll(QStringLiteral("s.starbench"));
        names.removeAll(QStringLiteral("tampered.starbench"));
        return names;
    }
    void clearOutputs()
    {
        for (const QString &name : outputs())
            QFile::remove(path(name));
    }

    QTemporaryDir dir_;
    QString session_;
    QString tampered_;

private slots:
    void initTestCase()
    {
        session_ = path(QStringLiteral("s.starbench"));
        const Outcome r = runStarbench({QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--seed"),
                                        QStringLiteral("3"), QStringLiteral("--param"), QStringLiteral("te_single.positions=4"),
                                        QStringLiteral("--param"), QStringLiteral("te_single.captures=10"),
                                        QStringLiteral("--out"), session_});
        QVERIFY2(r.exit_code == 0, qPrintable(r.out + r.err));
        // A tool that edits the closed session behind StarBench's back.
        tampered_ = path(QStringLiteral("tampered.starbench"));
        QVERIFY(QFile::copy(session_, tampered_));
        sqlite3 *db = nullptr;
        QCOMPARE(sqlite3_open(tampered_.toUtf8().constData(), &db), SQLITE_OK);
        const int rc = sqlite3_exec(db,
                                    "DROP TRIGGER captures_append_only_update; "
                                    "UPDATE captures SET x_px = x_px + 0.001 WHERE step_index = 1 AND capture_index = 2",
                                    nullptr, nullptr, nullptr);
        sqlite3_close(db);
        QCOMPARE(rc, SQLITE_OK);
    }

    void init() { clearOutputs(); }

    // A full device: /dev/full's device number on nodes of the test's own, so that a writer
    // that replaced its target with a file (as renaming onto it would) harms only them.
    void writingToAFullDeviceFails()
    {
        const QString full_pdf = path(QStringLiteral("full.pdf"));
        const QString full_csv = path(QStringLiteral("full.csv"));
        for (const QString &node : {full_pdf, full_csv})
            if (::mknod(node.toLocal8Bit().constData(), S_IFCHR | 0666, makedev(1, 7)) != 0)
                QSKIP("cannot make a /dev/full node (needs root, as CI has)");
        const Outcome report = runStarbench({QStringLiteral("report"), session_, QStringLiteral("--out"), full_pdf});
        QCOMPARE(report.exit_code, 1);
        QVERIFY2(report.err.contains(QStringLiteral("cannot write ") + full_pdf + QStringLiteral(": No space left on device")),
                 qPrintable(report.err));
        QVERIFY2(!report.out.contains(QStringLiteral("report written")), qPrintable(report.out));

        for (const char *option : {"--samples", "--attitudes", "--environment", "--results"}) {
            const Outcome e = runStarbench({QStringLiteral("export"), session_, QString::fromLatin1(option), full_csv});
            QVERIFY2(e.exit_code == 1, qPrintable(QString::fromLatin1(option) + QStringLiteral(": ") + e.err));
            QVERIFY2(e.err.contains(QStringLiteral(": No space left on device")), qPrintable(e.err));
        }
        const Outcome plan = runStarbench({QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--dry-run"),
                                           QStringLiteral("--out"), full_csv});
        QCOMPARE(plan.exit_code, 1);
        QVERIFY2(plan.err.contains(QStringLiteral("No space left on device")), qPrintable(plan.err));

        for (const QString &node : {full_pdf, full_csv}) {
            struct stat status {};
            QCOMPARE(::stat(node.toLocal8Bit().constData(), &status), 0);
            QVERIFY2(S_ISCHR(status.st_mode), qPrintable(node + QStringLiteral(" was replaced by a file")));
        }
    }

    void aDiskThatFillsMidFileKeepsTheGoodFile()
    {
        const QString pdf = path(QStringLiteral("report.pdf"));
        const QString csv = path(QStringLiteral("samples.csv"));
        writeText(pdf, "a good report\n");
        writeText(csv, "good,samples\n");
        const Outcome report =
            runStarbench({QStringLiteral("report"), session_, QStringLiteral("--out"), pdf}, 120000, fileSizeLimit(20000));
        QCOMPARE(report.exit_code, 1);
        QVERIFY2(report.err.contains(QStringLiteral("cannot write ") + pdf + QStringLiteral(": File too large")),
                 qPrintable(report.err));
        const Outcome e =
            runStarbench({QStringLiteral("export"), session_, QStringLiteral("--samples"), csv}, 120000, fileSizeLimit(1000));
        QCOMPARE(e.exit_code, 1);
        QVERIFY2(e.err.contains(QStringLiteral("File too large")), qPrintable(e.err));

        QCOMPARE(contentOf(pdf), QByteArray("a good report\n"));
        QCOMPARE(contentOf(csv), QByteArray("good,samples\n"));
        QCOMPARE(outputs(), (QStringList{QStringLiteral("report.pdf"), QStringLiteral("samples.csv")}));

        // Without the limit the same commands replace them whole.
        QCOMPARE(runStarbench({QStringLiteral("report"), session_, QStringLiteral("--out"), pdf}).exit_code, 0);
        QVERIFY(contentOf(pdf).startsWith("%PDF-"));
        QVERIFY(contentOf(pdf).trimmed().endsWith("%%EOF"));
    }

    // A filesystem that fills less than a page before the report's end: the last bytes are
    // the ones a writer that does not check its final flush loses silently.
    void aFullFilesystemLeavesNoPartialFile()
    {
        const QString whole = path(QStringLiteral("whole.pdf"));
        QCOMPARE(runStarbench({QStringLiteral("report"), session_, QStringLiteral("--out"), whole}).exit_code, 0);
        const qint64 report_bytes = QFileInfo(whole).size();
        QVERIFY(report_bytes > 16384);
        const starbench::testing_support::SmallFilesystem small(std::size_t(report_bytes - 1) / 4096 * 4096);
        if (!small.ok())
            QSKIP(small.reason().c_str());
        const QString pdf = QString::fromStdString((small.path() / "report.pdf").string());
        const Outcome report = runStarbench({QStringLiteral("report"), session_, QStringLiteral("--out"), pdf});
        QCOMPARE(report.exit_code, 1);
        QVERIFY2(report.err.contains(QStringLiteral("No space left on device")), qPrintable(report.err));
        QVERIFY2(!report.out.contains(QStringLiteral("report written")), qPrintable(report.out));
        QVERIFY(QDir(QString::fromStdString(small.path().string()))
                    .entryList(QDir::NoDotAndDotDot | QDir::AllEntries | QDir::Hidden)
                    .isEmpty());
    }

    void anUnverifiedSessionIsExportedOnlyWhenForcedAndThenMarked()
    {
        const QString csv = path(QStringLiteral("t.csv"));
        const QString json = path(QStringLiteral("t.json"));
        const Outcome refused = runStarbench({QStringLiteral("export"), tampered_, QStringLiteral("--samples"), csv,
                                              QStringLiteral("--results"), json});
        QCOMPARE(refused.exit_code, 1);
        QVERIFY2(refused.err.contains(QStringLiteral("failed its integrity check")), qPrintable(refused.err));
        QVERIFY2(refused.err.contains(QStringLiteral("--force")), qPrintable(refused.err));
        QVERIFY(outputs().isEmpty());

        const Outcome forced = runStarbench({QStringLiteral("export"), tampered_, QStringLiteral("--samples"), csv,
                                             QStringLiteral("--results"), json, QStringLiteral("--force")});
        QVERIFY2(forced.exit_code == 0, qPrintable(forced.err));
        QVERIFY2(forced.err.contains(QStringLiteral("unverified")), qPrintable(forced.err));
        const QList<QByteArray> lines = contentOf(csv).split('\n');
        QVERIFY2(lines[0].startsWith("# unverified: "), lines[0].constData());
        QVERIFY(lines[1].startsWith("step,capture,timestamp_s"));
        const QJsonObject result = QJsonDocument::fromJson(contentOf(json)).object();
        QCOMPARE(result.value(QStringLiteral("verification")).toString().left(12), QStringLiteral("unverified: "));
        QCOMPARE(result.value(QStringLiteral("schema")).toString(), QStringLiteral("starbench.result"));

        // The intact session carries no mark.
        QCOMPARE(runStarbench({QStringLiteral("export"), session_, QStringLiteral("--samples"), csv, QStringLiteral("--results"),
                               json}).exit_code,
                 0);
        QVERIFY(contentOf(csv).startsWith("step,capture,timestamp_s"));
        QVERIFY(!QJsonDocument::fromJson(contentOf(json)).object().contains(QStringLiteral("verification")));
    }

    void exportOfABadFileIsBadInput()
    {
        const Outcome missing = runStarbench({QStringLiteral("export"), path(QStringLiteral("nope.starbench")),
                                              QStringLiteral("--samples"), path(QStringLiteral("x.csv"))});
        QCOMPARE(missing.exit_code, 2);
        QVERIFY2(missing.err.contains(QStringLiteral("nope.starbench")), qPrintable(missing.err));
        writeText(path(QStringLiteral("notes.starbench")), "not a session\n");
        const Outcome text = runStarbench({QStringLiteral("export"), path(QStringLiteral("notes.starbench")),
                                           QStringLiteral("--samples"), path(QStringLiteral("x.csv"))});
        QCOMPARE(text.exit_code, 2);
        QVERIFY(!QFile::exists(path(QStringLiteral("x.csv"))));
    }
};

QTEST_GUILESS_MAIN(OutputFilesE2eTest)
#include "output_files_e2e_test.moc"
