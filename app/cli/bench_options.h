#pragma once

#include "app/composition_root.h"
#include "core/plan/plan.h"
#include "hal/api/bench.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QStringList>

namespace starbench::app {

// The options every command that opens a bench or builds a plan shares:
// --bench, --profile, --set (simulator), --seed, --param (plan).
struct BenchOptions {
    QCommandLineOption bench{QStringLiteral("bench"), QStringLiteral("Bench: sim (default) or a bench configuration file."),
                             QStringLiteral("sim|FILE"), QStringLiteral("sim")};
    QCommandLineOption profile{QStringLiteral("profile"), QStringLiteral("Simulator profile: a shipped name or a JSON file."),
                               QStringLiteral("NAME|FILE"), QStringLiteral("default")};
    QCommandLineOption set{QStringLiteral("set"),
                           QStringLiteral("Override a simulator parameter, e.g. detector.read_noise_e=3 (repeatable)."),
                           QStringLiteral("key=value")};
    QCommandLineOption seed{QStringLiteral("seed"), QStringLiteral("Seed of the simulated bench and of the plan."),
                            QStringLiteral("N")};
    QCommandLineOption param{QStringLiteral("param"),
                             QStringLiteral("A plan parameter, e.g. te_single.positions=100 (repeatable; "
                                            "`starbench plan --list-params` lists them)."),
                             QStringLiteral("name=value")};

    void addTo(QCommandLineParser &parser) const { parser.addOptions({bench, profile, set, seed, param}); }
    // Throws std::invalid_argument naming the option that is wrong.
    BenchChoice benchChoice(const QCommandLineParser &parser) const;
    PlanParameters planParameters(const QCommandLineParser &parser, Procedure procedure) const;
};

// Applies "te_single.positions=100" and the like; throws std::invalid_argument naming the
// parameter when it is unknown or its value is not of its type.
void applyPlanParameter(PlanParameters &parameters, const QString &assignment);
QStringList describePlanParameters(const PlanParameters &parameters);

} // namespace starbench::app
