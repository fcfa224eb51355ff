#include "app/cli/profile_command.h"

#include "app/profiles.h"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <exception>

namespace starbench::app {

int runProfileCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Shows simulator profiles."));
    parser.addHelpOption();
    const QCommandLineOption set(QStringLiteral("set"), QStringLiteral("Override a parameter (repeatable)."),
                                 QStringLiteral("key=value"));
    parser.addOption(set);
    parser.addPositionalArgument(QStringLiteral("action"), QStringLiteral("show NAME|FILE, or list"));
    if (!parser.parse(arguments)) {
        err << "starbench profile: " << parser.errorText() << "\n";
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << parser.helpText();
        return 0;
    }
    const QStringList words = parser.positionalArguments();
    if (words.size() == 1 && words[0] == QLatin1String("list")) {
        out << shippedProfileNames().join(QLatin1Char('\n')) << "\n";
        return 0;
    }
    if (words.size() != 2 || words[0] != QLatin1String("show")) {
        err << "starbench profile: expected 'show NAME|FILE' or 'list'\nTry 'starbench profile --help'.\n";
        return 2;
    }
    try {
        const hal::sim::SimProfile profile = loadProfile(words[1], parser.values(set));
        out << QJsonDocument(hal::sim::profileToJson(profile)).toJson(QJsonDocument::Indented);
        return 0;
    } catch (const std::exception &e) {
        err << "starbench profile: " << e.what() << "\n";
        return 2;
    }
}

} // namespace starbench::app
