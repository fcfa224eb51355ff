#include "app/cli/options.h"

#include <QtTest>

using namespace starbench::app;

class OptionsTest : public QObject {
    Q_OBJECT

private slots:
    void defaultsOpenTheWindowOnTheSimulatedBench()
    {
        const ParseResult r = parseOptions({QStringLiteral("starbench")});
        QVERIFY(r.options);
        QCOMPARE(QString::fromStdString(r.options->bench.kind), QStringLiteral("sim"));
        QCOMPARE(QString::fromStdString(r.options->bench.profile), QStringLiteral("default"));
        QVERIFY(!r.options->bench.seed.has_value());
    }

    void profileAndOverridesAreCollectedInOrder()
    {
        const ParseResult r = parseOptions({QStringLiteral("starbench"), QStringLiteral("--profile"), QStringLiteral("ideal"),
                                            QStringLiteral("--set"), QStringLiteral("detector.read_noise_e=2"),
                                            QStringLiteral("--set"), QStringLiteral("exposure_ms=50")});
        QVERIFY(r.options);
        QCOMPARE(QString::fromStdString(r.options->bench.profile), QStringLiteral("ideal"));
        QCOMPARE(r.options->bench.overrides.size(), std::size_t(2));
        QCOMPARE(QString::fromStdString(r.options->bench.overrides[1]), QStringLiteral("exposure_ms=50"));
    }

    void theSeedIsTheBenchs()
    {
        const ParseResult r = parseOptions({QStringLiteral("starbench"), QStringLiteral("--seed"), QStringLiteral("99")});
        QVERIFY(r.options);
        QCOMPARE(r.options->bench.seed.value_or(0), 99u);
    }

    void badValuesAreNamed_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("named");
        QTest::newRow("a headless-era option") << QStringList{"--positions", "7"} << "positions";
        QTest::newRow("seed") << QStringList{"--seed", "-3"} << "--seed";
        QTest::newRow("unknown") << QStringList{"--frobnicate"} << "frobnicate";
        QTest::newRow("positional") << QStringList{"extra"} << "extra";
    }
    void badValuesAreNamed()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, named);
        args.prepend(QStringLiteral("starbench"));
        const ParseResult r = parseOptions(args);
        QVERIFY(!r.options);
        QCOMPARE(r.exit_code, 2);
        QVERIFY2(r.output.contains(named), qPrintable(r.output));
    }

    void helpAndVersionExitCleanly()
    {
        QCoreApplication::setApplicationVersion(QStringLiteral("9.8.7"));
        const ParseResult help = parseOptions({QStringLiteral("starbench"), QStringLiteral("--help")});
        QVERIFY(!help.options);
        QCOMPARE(help.exit_code, 0);
        QVERIFY(help.output.contains(QStringLiteral("--headless")));
        const ParseResult version = parseOptions({QStringLiteral("starbench"), QStringLiteral("--version")});
        QCOMPARE(version.exit_code, 0);
        QVERIFY(version.output.contains(QStringLiteral("9.8.7")));
    }
};

QTEST_GUILESS_MAIN(OptionsTest)
#include "options_test.moc"
