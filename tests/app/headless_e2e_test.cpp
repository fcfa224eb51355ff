// Runs the real starbench executable headless, as command 1 does on a machine without a
// display, and checks what it prints and the result file it writes.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

class HeadlessE2eTest : public QObject {
    Q_OBJECT

private:
    static QProcess *run(const QStringList &args, QObject *parent)
    {
        auto *p = new QProcess(parent);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        p->setProcessEnvironment(env);
        p->start(QStringLiteral(STARBENCH_EXECUTABLE), args);
        p->waitForFinished(120000);
        return p;
    }

private slots:
    void headlessRunMeasuresAndWritesTheResult()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("result.json"));
        QProcess *p = run({QStringLiteral("--headless"), QStringLiteral("--positions"), QStringLiteral("5"),
                           QStringLiteral("--captures"), QStringLiteral("30"), QStringLiteral("--out"), out},
                          this);
        const QString stdout_text = QString::fromUtf8(p->readAllStandardOutput());
        QCOMPARE(p->exitCode(), 0);
        QVERIFY2(stdout_text.contains(QStringLiteral("TE 3 sigma")), qPrintable(stdout_text));
        QVERIFY(stdout_text.contains(QStringLiteral("result written to")));

        QFile file(out);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
        QCOMPARE(json.value(QStringLiteral("format")).toString(), QStringLiteral("starbench-result"));
        const QJsonArray positions = json.value(QStringLiteral("positions")).toArray();
        QCOMPARE(positions.size(), 5);
        qsizetype centroids = 0;
        for (const auto &position : positions)
            centroids += position.toObject().value(QStringLiteral("centroids_px")).toArray().size()
                         + position.toObject().value(QStringLiteral("lost_captures")).toInt();
        QCOMPARE(centroids, 5 * 30);
        const QJsonObject result = json.value(QStringLiteral("result")).toObject();
        QCOMPARE(result.value(QStringLiteral("pixel_angle_arcsec")).toDouble(), 35.15625);
        const double te_x = result.value(QStringLiteral("te_x_arcsec")).toDouble();
        QVERIFY2(te_x > 0.1 && te_x < 3.0, qPrintable(QString::number(te_x)));
        QVERIFY(std::abs(result.value(QStringLiteral("te_13_star_x_arcsec")).toDouble() - te_x / std::sqrt(13.0)) < 1e-12);
    }

    void sameSeedGivesTheSameResult()
    {
        QTemporaryDir dir;
        QStringList args{QStringLiteral("--headless"), QStringLiteral("--positions"), QStringLiteral("3"),
                         QStringLiteral("--captures"), QStringLiteral("20"), QStringLiteral("--seed"),
                         QStringLiteral("11"), QStringLiteral("--out")};
        double te[2] = {};
        for (int i = 0; i < 2; ++i) {
            const QString out = dir.filePath(QStringLiteral("r%1.json").arg(i));
            QCOMPARE(run(args + QStringList{out}, this)->exitCode(), 0);
            QFile f(out);
            QVERIFY(f.open(QIODevice::ReadOnly));
            te[i] = QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("result")].toObject()
                        [QStringLiteral("te_y_arcsec")].toDouble();
        }
        QVERIFY(te[0] > 0.0);
        QCOMPARE(te[0], te[1]);
    }

    void badArgumentsAndUnwritableOutputFailClearly()
    {
        QProcess *bad = run({QStringLiteral("--headless"), QStringLiteral("--positions"), QStringLiteral("zero")}, this);
        QCOMPARE(bad->exitCode(), 2);
        QVERIFY(QString::fromUtf8(bad->readAllStandardError()).contains(QStringLiteral("--positions")));

        QProcess *unwritable = run({QStringLiteral("--headless"), QStringLiteral("--positions"), QStringLiteral("1"),
                                    QStringLiteral("--captures"), QStringLiteral("2"), QStringLiteral("--out"),
                                    QStringLiteral("/proc/starbench/result.json")},
                                   this);
        QCOMPARE(unwritable->exitCode(), 1);
        QVERIFY(QString::fromUtf8(unwritable->readAllStandardError()).contains(QStringLiteral("/proc/starbench")));
    }

    void windowWithoutADisplayIsRefusedWithAHint()
    {
        QProcess *p = run({}, this);
        QCOMPARE(p->exitCode(), 2);
        QVERIFY(QString::fromUtf8(p->readAllStandardError()).contains(QStringLiteral("--headless")));
    }

    void idealProfileMeasuresZeroTemporalError()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("ideal.json"));
        QProcess *p = run({QStringLiteral("--headless"), QStringLiteral("--profile"), QStringLiteral("ideal"),
                           QStringLiteral("--positions"), QStringLiteral("3"), QStringLiteral("--captures"),
                           QStringLiteral("10"), QStringLiteral("--out"), out},
                          this);
        QCOMPARE(p->exitCode(), 0);
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject json = QJsonDocument::fromJson(f.readAll()).object();
        QVERIFY(json[QStringLiteral("bench")].toString().contains(QStringLiteral("profile ideal")));
        const QJsonObject result = json[QStringLiteral("result")].toObject();
        QVERIFY(result[QStringLiteral("te_x_arcsec")].toDouble() < 1e-9);
        QVERIFY(result[QStringLiteral("te_y_arcsec")].toDouble() < 1e-9);
    }

    void staticProcedureMeasuresTheAttitudeSeries()
    {
        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("static.json"));
        QProcess *p = run({QStringLiteral("--headless"), QStringLiteral("--procedure"), QStringLiteral("te-static"),
                           QStringLiteral("--duration-s"), QStringLiteral("60"), QStringLiteral("--out"), out},
                          this);
        const QString text = QString::fromUtf8(p->readAllStandardOutput());
        QCOMPARE(p->exitCode(), 0);
        QVERIFY2(text.contains(QStringLiteral("300 attitudes, 0 invalid")), qPrintable(text));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject result = QJsonDocument::fromJson(f.readAll()).object()[QStringLiteral("result")].toObject();
        const double x = result[QStringLiteral("x")].toObject()[QStringLiteral("te_arcsec")].toDouble();
        const double z = result[QStringLiteral("z")].toObject()[QStringLiteral("te_arcsec")].toDouble();
        QVERIFY2(x > 0.05 && x < 2.0, qPrintable(QString::number(x)));
        QVERIFY2(z > 3.0 * x, qPrintable(QString::number(z)));

        QProcess *bad = run({QStringLiteral("--headless"), QStringLiteral("--procedure"), QStringLiteral("hsfe-7")}, this);
        QCOMPARE(bad->exitCode(), 2);
        QVERIFY(QString::fromUtf8(bad->readAllStandardError()).contains(QStringLiteral("hsfe-7")));
    }

    void profileShowPrintsTheEffectiveProfile()
    {
        QProcess *p = run({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("default"),
                           QStringLiteral("--set"), QStringLiteral("detector.read_noise_e=2.5")},
                          this);
        QCOMPARE(p->exitCode(), 0);
        const QJsonObject json = QJsonDocument::fromJson(p->readAllStandardOutput()).object();
        QCOMPARE(json[QStringLiteral("detector")].toObject()[QStringLiteral("read_noise_e")].toDouble(), 2.5);
        QCOMPARE(json[QStringLiteral("optics")].toObject()[QStringLiteral("width_px")].toInt(), 2048);

        QProcess *unknown = run({QStringLiteral("profile"), QStringLiteral("show"), QStringLiteral("nosuch")}, this);
        QCOMPARE(unknown->exitCode(), 2);
        QVERIFY(QString::fromUtf8(unknown->readAllStandardError()).contains(QStringLiteral("unknown profile \"nosuch\"")));

        QProcess *bad_set = run({QStringLiteral("--headless"), QStringLiteral("--set"), QStringLiteral("optics.fov=3")}, this);
        QCOMPARE(bad_set->exitCode(), 2);
        QVERIFY(QString::fromUtf8(bad_set->readAllStandardError()).contains(QStringLiteral("optics.fov")));
    }

    void versionAndHelpNeedNoDisplay()
    {
        QProcess *v = run({QStringLiteral("--version")}, this);
        QCOMPARE(v->exitCode(), 0);
        QVERIFY(QString::fromUtf8(v->readAllStandardOutput()).startsWith(QStringLiteral("starbench ")));
        QProcess *h = run({QStringLiteral("--help")}, this);
        QCOMPARE(h->exitCode(), 0);
        QVERIFY(QString::fromUtf8(h->readAllStandardOutput()).contains(QStringLiteral("--headless")));
    }
};

QTEST_GUILESS_MAIN(HeadlessE2eTest)
#include "headless_e2e_test.moc"
