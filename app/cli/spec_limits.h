#pragma once

#include "core/campaign/campaign_analysis.h"
#include "core/campaign/unit_specification.h"

#include <optional>
#include <string>

#include <QStringList>

namespace starbench::app {

// "quantity=arcsec" pairs (from --limit or settings) as specification limits. Throws
// std::invalid_argument naming the entry that is malformed or names no known quantity.
SpecificationLimits parseSpecificationLimits(const QStringList &entries);

// The specification a run is judged against by default (--spec): "none" for none, a
// file's path for that file, and when the option is not given the unit model's own
// (app/unit_specifications.h: the lab's folder, then the shipped ones). Throws
// std::invalid_argument / files::FileReadError naming the file that is wrong.
std::optional<UnitSpecification> chosenSpecification(bool option_set, const QString &option_value,
                                                     const std::string &uut_model);

} // namespace starbench::app
