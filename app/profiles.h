#pragma once

#include "hal/sim/sim_profile.h"

#include <QString>
#include <QStringList>

namespace starbench::app {

// The simulator profiles that come with StarBench (compiled in from resources/profiles).
QStringList shippedProfileNames();

// A profile by shipped name or by the path of a JSON file, with "key=value" overrides
// applied in order. Throws std::invalid_argument naming the profile, file or key.
hal::sim::SimProfile loadProfile(const QString &name_or_path, const QStringList &overrides = {});

} // namespace starbench::app
