#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench plan PROCEDURE [bench options] [--param name=value]... --dry-run [--json] [--out plan.json]`
int runPlanCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
