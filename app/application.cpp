#include "app/application.h"

#include "app/cli/options.h"
#include "app/cli/subcommands.h"
#include "app/composition_root.h"
#include "app/headless_run.h"
#include "app/workstation.h"

#include <QApplication>
#include <QCoreApplication>
#include <QTextStream>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

namespace starbench::app {
namespace {

bool displayAvailable()
{
    return qEnvironmentVariableIsSet("DISPLAY") || qEnvironmentVariableIsSet("WAYLAND_DISPLAY")
           || qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
}

void describeApplication()
{
    QCoreApplication::setOrganizationName(QStringLiteral("StarBench"));
    QCoreApplication::setApplicationName(QStringLiteral("StarBench"));
    QCoreApplication::setApplicationVersion(QStringLiteral(STARBENCH_VERSION));
}

} // namespace

int runApplication(int argc, char **argv)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    describeApplication();

    // A window needs a display; everything else runs on a plain core application.
    std::unique_ptr<QCoreApplication> qapp;
    const bool windowless = needsNoDisplay(argc, argv) || (argc > 1 && isSubcommand(argv[1]));
    // --headless writes an HTML report, whose plots are widgets drawn offscreen.
    const bool headless = std::any_of(argv + 1, argv + argc, [](const char *a) { return std::strcmp(a, "--headless") == 0; });
    if (headless || (argc > 1 && needsOffscreenWidgets(argv[1]))) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        qapp = std::make_unique<QApplication>(argc, argv);
    } else if (windowless) {
        qapp = std::make_unique<QCoreApplication>(argc, argv);
    } else {
        if (!displayAvailable()) {
            err << "starbench: no display found (DISPLAY is not set); use --headless, or run under Xvfb\n";
            return 2;
        }
        qapp = std::make_unique<QApplication>(argc, argv);
    }

    if (const auto exit_code = runSubcommand(QCoreApplication::arguments(), out, err))
        return *exit_code;
    if (QCoreApplication::arguments().contains(QStringLiteral("--headless")))
        return runHeadless(QCoreApplication::arguments(), out, err);

    const ParseResult parsed = parseOptions(QCoreApplication::arguments());
    if (!parsed.options) {
        (parsed.exit_code == 0 ? out : err) << parsed.output << (parsed.output.endsWith('\n') ? "" : "\n");
        return parsed.exit_code;
    }
    return runWorkstation(*parsed.options, err);
}

} // namespace starbench::app
