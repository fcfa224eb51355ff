#include "app/cli/options.h"

#include <QCommandLineParser>
#include <cstring>

namespace starbench::app {
namespace {

std::optional<int> positiveInt(const QString &text, int minimum)
{
    bool ok = false;
    const int value = text.toInt(&ok);
    if (!ok || value < minimum)
        return std::nullopt;
    return value;
}

} // namespace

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
    const QCommandLineOption headless(QStringLiteral("headless"),
                                      QStringLiteral("Run without a window: a single-star temporal-error "
                                                     "measurement on the bench, results printed and saved."));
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
    const QCommandLineOption positions(QStringLiteral("positions"),
                                       QStringLiteral("Headless: turntable positions N (>= 1)."),
                                       QStringLiteral("n"), QStringLiteral("10"));
    const QCommandLineOption captures(QStringLiteral("captures"),
                                      QStringLiteral("Headless: centroids per position K (>= 2)."),
                                      QStringLiteral("n"), QStringLiteral("50"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Headless: result file (JSON)."),
                                 QStringLiteral("file"));
    const QCommandLineOption procedure(
        QStringLiteral("procedure"),
        QStringLiteral("Headless: te-single (N positions x K centroids) or te-static (the 13-star pattern's "
                       "attitude series)."),
        QStringLiteral("name"), QStringLiteral("te-single"));
    const QCommandLineOption duration(QStringLiteral("duration-s"),
                                      QStringLiteral("Headless te-static: length of the attitude series."),
                                      QStringLiteral("seconds"), QStringLiteral("1800"));
    parser.addOptions({headless, procedure, bench, profile, set, seed, positions, captures, duration, out});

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
    options.headless = parser.isSet(headless);
    options.bench.kind = parser.value(bench).toStdString();
    options.bench.profile = parser.value(profile).toStdString();
    for (const QString &assignment : parser.values(set))
        options.bench.overrides.push_back(assignment.toStdString());
    bool seed_ok = true;
    if (parser.isSet(seed))
        options.bench.seed = parser.value(seed).toULongLong(&seed_ok);
    const auto n = positiveInt(parser.value(positions), 1);
    const auto k = positiveInt(parser.value(captures), 2);
    QString error;
    if (!seed_ok)
        error = QStringLiteral("--seed must be a non-negative integer, got \"%1\"").arg(parser.value(seed));
    else if (!n)
        error = QStringLiteral("--positions must be an integer >= 1, got \"%1\"").arg(parser.value(positions));
    else if (!k)
        error = QStringLiteral("--captures must be an integer >= 2, got \"%1\"").arg(parser.value(captures));
    bool duration_ok = false;
    options.duration_s = parser.value(duration).toDouble(&duration_ok);
    if (error.isEmpty() && (!duration_ok || !(options.duration_s > 0.0)))
        error = QStringLiteral("--duration-s must be a positive number, got \"%1\"").arg(parser.value(duration));
    if (parser.value(procedure) == QLatin1String("te-static"))
        options.procedure = Procedure::StaticTemporalError;
    else if (parser.value(procedure) != QLatin1String("te-single") && error.isEmpty())
        error = QStringLiteral("--procedure must be te-single or te-static, got \"%1\"").arg(parser.value(procedure));
    if (!error.isEmpty()) {
        result.exit_code = 2;
        result.output = error;
        return result;
    }
    options.positions = *n;
    options.captures = *k;
    options.out_path = parser.value(out);
    result.options = options;
    return result;
}

} // namespace starbench::app
