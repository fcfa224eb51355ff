// Runs `starbench spots` on image files written here and checks what it finds.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <random>

namespace {

struct Star {
    double x_px, y_px, electrons;
};

// A 16-bit binary PGM (big-endian samples) of pixel-integrated Gaussian stars over a
// noisy background.
QByteArray pgmWithStars(int width, int height, const std::vector<Star> &stars)
{
    std::mt19937_64 rng(5);
    std::normal_distribution<double> noise(0.0, 5.0);
    auto fraction = [](int p, double c) {
        const double k = 1.0 / (std::sqrt(2.0) * 0.9);
        return 0.5 * (std::erf((p + 0.5 - c) * k) - std::erf((p - 0.5 - c) * k));
    };
    QByteArray out = QStringLiteral("P5\n%1 %2\n65535\n").arg(width).arg(height).toLatin1();
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) {
            double v = 200.0 + noise(rng);
            for (const Star &s : stars)
                v += s.electrons * fraction(c, s.x_px) * fraction(r, s.y_px);
            const auto adu = static_cast<quint16>(std::clamp(std::lround(v), 0L, 65535L));
            out.append(static_cast<char>(adu >> 8));
            out.append(static_cast<char>(adu & 0xFF));
        }
    return out;
}

} // namespace

class SpotsE2eTest : public QObject {
    Q_OBJECT

private:
    QProcess *run(const QStringList &args)
    {
        auto *p = new QProcess(this);
        p->start(QStringLiteral(STARBENCH_EXECUTABLE), QStringList{QStringLiteral("spots")} + args);
        p->waitForFinished(60000);
        return p;
    }
    QString writeFile(const QString &name, const QByteArray &bytes)
    {
        const QString path = dir_.filePath(name);
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size())
            qFatal("cannot write %s", qPrintable(path));
        return path;
    }
    QTemporaryDir dir_;

private slots:
    void findsEveryStarOfAPgmAtItsPosition()
    {
        const std::vector<Star> stars{{40.3, 30.7, 20000}, {120.55, 90.2, 8000}, {200.0, 150.45, 30000}};
        const QString path = writeFile(QStringLiteral("three.pgm"), pgmWithStars(256, 192, stars));
        QProcess *p = run({QStringLiteral("--json"), QStringLiteral("--estimator"), QStringLiteral("gauss"), path});
        QCOMPARE(p->exitCode(), 0);
        const QJsonObject doc = QJsonDocument::fromJson(p->readAllStandardOutput()).object();
        QCOMPARE(doc[QStringLiteral("format")].toString(), QStringLiteral("starbench-spots"));
        QCOMPARE(doc[QStringLiteral("estimator")].toString(), QStringLiteral("gauss"));
        const QJsonObject image = doc[QStringLiteral("images")].toArray().first().toObject();
        QCOMPARE(image[QStringLiteral("width")].toInt(), 256);
        QVERIFY(std::abs(image[QStringLiteral("background_adu")].toDouble() - 200.0) < 1.0);
        const QJsonArray spots = image[QStringLiteral("spots")].toArray();
        QCOMPARE(spots.size(), 3);
        for (const Star &s : stars) {
            bool matched = false;
            for (const auto &v : spots) {
                const QJsonObject o = v.toObject();
                if (std::hypot(o[QStringLiteral("x")].toDouble() - s.x_px, o[QStringLiteral("y")].toDouble() - s.y_px) < 0.05) {
                    matched = true;
                    QVERIFY(std::abs(o[QStringLiteral("energy")].toDouble() - s.electrons) < 0.05 * s.electrons);
                    QVERIFY(o[QStringLiteral("snr")].toDouble() > 20.0);
                    QVERIFY(o[QStringLiteral("flags")].toArray().isEmpty());
                }
            }
            QVERIFY2(matched, qPrintable(QStringLiteral("no spot near (%1, %2)").arg(s.x_px).arg(s.y_px)));
        }
    }

    void printsATableByDefault()
    {
        const QString path = writeFile(QStringLiteral("one.pgm"), pgmWithStars(64, 64, {{31.25, 32.75, 15000}}));
        QProcess *p = run({path});
        QCOMPARE(p->exitCode(), 0);
        const QString text = QString::fromUtf8(p->readAllStandardOutput());
        QVERIFY2(text.contains(QStringLiteral("1 spots")), qPrintable(text));
        QVERIFY(text.contains(QStringLiteral("31.2")));
    }

    void badFilesAndArgumentsAreNamed()
    {
        const QString good = writeFile(QStringLiteral("good.pgm"), pgmWithStars(64, 64, {{20.0, 20.0, 9000}}));
        const QString truncated = writeFile(QStringLiteral("cut.pgm"), pgmWithStars(64, 64, {}).left(500));
        QProcess *p = run({QStringLiteral("--json"), truncated, good});
        QCOMPARE(p->exitCode(), 2);  // one file was bad input; the good one is still measured
        QVERIFY(QString::fromUtf8(p->readAllStandardError()).contains(QStringLiteral("cut.pgm")));
        const QJsonObject doc = QJsonDocument::fromJson(p->readAllStandardOutput()).object();
        QCOMPARE(doc[QStringLiteral("images")].toArray().size(), 1);

        QProcess *missing = run({dir_.filePath(QStringLiteral("nope.fits"))});
        QCOMPARE(missing->exitCode(), 2);
        QVERIFY(QString::fromUtf8(missing->readAllStandardError()).contains(QStringLiteral("nope.fits")));

        QProcess *none = run({});
        QCOMPARE(none->exitCode(), 2);
        QProcess *estimator = run({QStringLiteral("--estimator"), QStringLiteral("median"), good});
        QCOMPARE(estimator->exitCode(), 2);
        const QString refused = QString::fromUtf8(estimator->readAllStandardError());
        QVERIFY2(refused.contains(QStringLiteral(
                     "starbench spots: --estimator: expected one of cog, cog2, iwc, gauss, got \"median\"")),
                 qPrintable(refused));
        QProcess *threshold = run({QStringLiteral("--threshold"), QStringLiteral("-1"), good});
        QCOMPARE(threshold->exitCode(), 2);
    }
};

QTEST_GUILESS_MAIN(SpotsE2eTest)
#include "spots_e2e_test.moc"
