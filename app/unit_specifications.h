#pragma once

#include "core/campaign/unit_specification.h"

#include <QString>
#include <optional>
#include <vector>

namespace starbench::app {

// The unit specifications that come with StarBench (compiled in from resources/specs).
std::vector<UnitSpecification> shippedUnitSpecifications();

// The lab's own specification folder: $STARBENCH_SPECS_DIR, or empty when it is not set.
QString labSpecificationFolder();

// Every *.json of `folder` (none when it is empty), read and checked. Throws
// std::invalid_argument / files::FileReadError naming the file that is wrong.
std::vector<UnitSpecification> folderUnitSpecifications(const QString &folder);

// The specification of `model`: the lab folder's when it has one (a lab may tighten or
// replace a shipped one), else the shipped one, else none. Throws as findUnitSpecification
// and folderUnitSpecifications.
std::optional<UnitSpecification> specificationForModel(const std::string &model,
                                                       const QString &lab_folder = labSpecificationFolder());

// "SIM-1 acceptance (:/specs/sim-1.json): 11 limits" for logs and the command line.
QString describeSpecification(const UnitSpecification &specification);

} // namespace starbench::app
