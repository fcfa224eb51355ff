// The files a user names on starbench's command line that are not what they claim: an
// image whose header lies about its size, a device or FIFO given as a configuration file,
// JSON with a key twice. Each is refused at once, named, with exit code 2 (bad input).
#include "../support/starbench_process.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <sys/stat.h>

class InputFilesE2eTest : public QObject {
    Q_OBJECT

private:
    using Outcome = starbench::testing_support::StarbenchOutcome;

    QString writeFile(const QString &name, const QByteArray &bytes)
    {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }

    // The shipped default profile with its description written twice (Qt's parser alone
    // would keep the second, silently).
    QString profileWithDuplicateKey()
    {
        QFile shipped(QStringLiteral(STARBENCH_PROFILES_DIR "/default.json"));
        if (!shipped.open(QIODevice::ReadOnly))
            qFatal("no shipped default profile");
        QByteArray text = shipped.readAll();
        const qsizetype brace = text.indexOf('{');
        text.insert(brace + 1, "\n  \"description\": \"first\",");
        return writeFile(QStringLiteral("twice.json"), text);
    }

    // 5760 bytes of FITS whose header declares 45000 x 45000 16-bit pixels.
    static QByteArray fitsBomb()
    {
        QByteArray header;
        for (const char *card : {"SIMPLE  =                    T", "BITPIX  =                   16",
                                 "NAXIS   =                    2", "NAXIS1  =                45000",
                                 "NAXIS2  =                45000", "END"})
            header += QByteArray(card).leftJustified(80, ' ');
        return header.leftJustified(2880, ' ') + QByteArray(2880, '\0');
    }

    QTemporaryDir dir_;

private slots:
    void aFitsBombIsRefusedAtOnceAsBadInput()
    {
        const QString bomb = writeFile(QStringLiteral("bomb.fits"), fitsBomb());
        QElapsedTimer timer;
        timer.start();
        const Outcome r = starbench::testing_support::runStarbench({QStringLiteral("spots"), bomb}, 30000);
        QVERIFY2(timer.elapsed() < 10000, qPrintable(QStringLiteral("took %1 ms").arg(timer.elapsed())));
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.err.contains(bomb + QStringLiteral(": FITS header declares 45000 x 45000 pixels in a file of 5760 bytes")),
                 qPrintable(r.err));
    }

    void devicesAndFifosAreRefusedAsConfigurationFiles()
    {
        const QString fifo = dir_.filePath(QStringLiteral("bench.json"));
        QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
        const struct {
            QStringList args;
            QString expected;
        } cases[] = {
            {{QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("/dev/zero")},
             QStringLiteral("cannot read profile file /dev/zero: it is a character device, not a regular file")},
            {{QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--dry-run"), QStringLiteral("--profile"),
              QStringLiteral("/dev/zero")},
             QStringLiteral("cannot read profile file /dev/zero: it is a character device")},
            {{QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--dry-run"), QStringLiteral("--bench"),
              QStringLiteral("/dev/zero")},
             QStringLiteral("cannot read bench configuration /dev/zero: it is a character device")},
            {{QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--dry-run"), QStringLiteral("--bench"), fifo},
             QStringLiteral("it is a FIFO (named pipe), not a regular file")},
        };
        for (const auto &c : cases) {
            QElapsedTimer timer;
            timer.start();
            const Outcome r = starbench::testing_support::runStarbench(c.args, 20000);
            QVERIFY2(timer.elapsed() < 10000, qPrintable(c.args.join(' ')));
            QVERIFY2(r.exit_code == 2, qPrintable(c.args.join(' ') + QStringLiteral(" -> ") + r.err));
            QVERIFY2(r.err.contains(c.expected), qPrintable(r.err));
        }
    }

    void aConfigurationFileWithAKeyTwiceIsRefusedNamingIt()
    {
        const QString profile = profileWithDuplicateKey();
        const Outcome show = starbench::testing_support::runStarbench({QStringLiteral("profile"), QStringLiteral("show"), profile});
        QCOMPARE(show.exit_code, 2);
        QVERIFY2(show.err.contains(profile + QStringLiteral(": description: expected each key once, got a second \"description\" (line 4)")),
                 qPrintable(show.err));

        const QString bench = writeFile(QStringLiteral("twice-bench.json"), R"({
  "schema": "starbench.bench", "version": 1,
  "devices": {
    "turntable": {"backend": "sim"}, "star_simulator": {"backend": "sim"},
    "star_sensor": {"backend": "replay", "backend": "sim"}, "environment": {"backend": "sim"}
  }
})");
        const Outcome plan = starbench::testing_support::runStarbench(
            {QStringLiteral("plan"), QStringLiteral("te-single"), QStringLiteral("--dry-run"), QStringLiteral("--bench"), bench});
        QCOMPARE(plan.exit_code, 2);
        QVERIFY2(plan.err.contains(QStringLiteral("twice-bench.json: devices.star_sensor.backend: expected each key once, got a second "
                                                      "\"backend\" (line 5)")),
                 qPrintable(plan.err));
    }

    void spotsOnABadFileIsBadInput()
    {
        const Outcome missing =
            starbench::testing_support::runStarbench({QStringLiteral("spots"), dir_.filePath(QStringLiteral("nope.png"))});
        QCOMPARE(missing.exit_code, 2);
        QVERIFY2(missing.err.contains(QStringLiteral("nope.png: no such file")), qPrintable(missing.err));
    }
};

QTEST_GUILESS_MAIN(InputFilesE2eTest)
#include "input_files_e2e_test.moc"
