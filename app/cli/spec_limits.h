#pragma once

#include "core/campaign/campaign_analysis.h"

#include <QStringList>

namespace starbench::app {

// "quantity=arcsec" pairs (from --limit or settings) as specification limits. Throws
// std::invalid_argument naming the entry that is malformed or names no known quantity.
SpecificationLimits parseSpecificationLimits(const QStringList &entries);

} // namespace starbench::app
