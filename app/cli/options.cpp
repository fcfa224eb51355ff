#include "app/cli/options.h"

#include <QCommandLineParser>
#include <cstring>

namespace starbench::app {

bool needsNoDisplay(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i) {
        for (const char *flag : {"--headless", "--help", "-h", "--version", "-v", "--help-all"})
            if (std::strcmp(argv[i], flag) == 0)
                return true;
    }
    return false;
}

ParseResult parseOptions(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("StarBench: accuracy test workstation for high-precision star sensors.\n"
                       "Without options it opens the workstation on the simulated bench."));
    const QCommandLineOption help_option = parser.addHelpOption();
    const QCommandLineOption version_option = parser.addVersionOption();
    const QCommandLineOption headless(
        QStringLiteral("headless"),
        QStringLiteral("Run without a window: starbench --headless [PROCEDURE] [run options] is `starbench run`\n"
                       "(see `starbench run --help`); with no procedure a short acceptance test, recorded\n"
                       "into the sessions folder, with its HTML report beside it."));
    const QCommandLineOption bench(QStringLiteral("bench"), QStringLiteral("Bench to use (sim)."),
                                   QStringLiteral("kind"), QStringLiteral("sim"));
    const QCommandLineOption seed(QStringLiteral("seed"),
                                  QStringLiteral("Seed of the simulated bench and the plan (default: the profile's)."),
                                  QStringLiteral("n"));
    const QCommandLineOption profile(QStringLiteral("profile"),
                                     QStringLiteral("Simulator profile: a shipped name or a JSON file."),
                                     QStringLiteral("name|file"), QStringLiteral("default"));
    const QCommandLineOption set(QStringLiteral("set"),
                                 QStringLiteral("Override a profile parameter, e.g. detector.read_noise_e=3 (repeatable)."),
                                 QStringLiteral("key=value"));
    parser.addOptions({headless, bench, profile, set, seed});

    ParseResult result;
    if (!parser.parse(arguments)) {
        result.exit_code = 2;
        result.output = parser.errorText() + QStringLiteral("\nTry 'starbench --help'.");
        return result;
    }
    if (parser.isSet(help_option)) {
        result.output = parser.helpText();
        return result;
    }
    if (parser.isSet(version_option)) {
        result.output = QStringLiteral("starbench %1\n").arg(QCoreApplication::applicationVersion());
        return result;
    }
    if (!parser.positionalArguments().isEmpty()) {
        result.exit_code = 2;
        result.output = QStringLiteral("unexpected argument \"%1\"\nTry 'starbench --help'.")
                            .arg(parser.positionalArguments().first());
        return result;
    }

    Options options;
    options.bench.kind = parser.value(bench).toStdString();
    options.bench.profile = parser.value(profile).toStdString();
    for (const QString &assignment : parser.values(set))
        options.bench.overrides.push_back(assignment.toStdString());
    bool seed_ok = true;
    if (parser.isSet(seed))
        options.bench.seed = parser.value(seed).toULongLong(&seed_ok);
    if (!seed_ok) {
        result.exit_code = 2;
        result.output = QStringLiteral("--seed must be a non-negative integer, got \"%1\"").arg(parser.value(seed));
        return result;
    }
    result.options = options;
    return result;
}

} // namespace starbench::app
