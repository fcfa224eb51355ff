#include "app/cli/subcommands.h"

#include "app/cli/archive_command.h"
#include "app/cli/export_command.h"
#include "app/cli/plan_command.h"
#include "app/cli/profile_command.h"
#include "app/cli/report_command.h"
#include "app/cli/run_command.h"
#include "app/cli/session_commands.h"
#include "app/cli/spots_command.h"

#include <cstring>

namespace starbench::app {
namespace {

using Runner = int (*)(const QStringList &, QTextStream &, QTextStream &);

struct Subcommand {
    const char *name;
    Runner run;
};

constexpr Subcommand kSubcommands[] = {
    {"run", runRunCommand},
    {"plan", runPlanCommand},
    {"analyze", runAnalyzeCommand},
    {"verify", runVerifyCommand},
    {"export", runSessionExportCommand},
    {"report", runReportCommand},
    {"profile", runProfileCommand},
    {"spots", runSpotsCommand},
    {"archive", runArchiveCommand},
};

} // namespace

bool isSubcommand(const char *word)
{
    for (const Subcommand &s : kSubcommands)
        if (std::strcmp(word, s.name) == 0)
            return true;
    return false;
}

bool needsOffscreenWidgets(const char *word)
{
    return std::strcmp(word, "report") == 0;
}

std::optional<int> runSubcommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    if (arguments.size() < 2)
        return std::nullopt;
    for (const Subcommand &s : kSubcommands) {
        if (arguments[1] == QLatin1String(s.name)) {
            // The subcommand sees "starbench profile" as its program name and its own options after.
            QStringList own = arguments.mid(1);
            own[0] = arguments[0] + QLatin1Char(' ') + own[0];
            return s.run(own, out, err);
        }
    }
    return std::nullopt;
}

} // namespace starbench::app
