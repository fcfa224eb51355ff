#pragma once

#include "core/campaign/campaign_analysis.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace starbench {

// A unit model's specification file (resources/specs/*.json, or a lab's own folder): the
// 3-sigma limits, in arcsec, that a test of that model is judged against by default, so a
// verdict is never blank because nobody typed the limits in.
//
//   {"schema": "starbench.unit_specification", "version": 1, "model": "SIM-1",
//    "title": "...", "limits": {"te_single.x": 1.0, "lsfe.x": 9.0}}
struct UnitSpecification {
    std::string model;   // matched against the unit's model, ignoring case and outer blanks
    std::string title;   // shown beside the verdict ("SIM-1 acceptance")
    std::string source;  // the file it came from
    SpecificationLimits limits;
};

// Throws std::invalid_argument "SOURCE: key.path: expected ..., got ..." for JSON that is not
// a specification (unknown keys, a limit on no known quantity or not a positive number).
UnitSpecification parseUnitSpecification(std::string_view json, const std::string &source);

// Reads and parses a file (bounded; FileReadError when it cannot be read).
UnitSpecification readUnitSpecificationFile(const std::string &path);

// The specification of `model` among `specifications`, or none. Throws std::invalid_argument
// naming both files when two of them claim the model: which one judges would be a guess.
std::optional<UnitSpecification> findUnitSpecification(const std::vector<UnitSpecification> &specifications,
                                                       const std::string &model);

// The limits a test uses: the specification's, each replaced by the one set explicitly
// (settings or --limit) for the same quantity, and the explicit ones it does not name.
SpecificationLimits limitsWithSpecification(const std::optional<UnitSpecification> &specification,
                                            const SpecificationLimits &explicit_limits);

} // namespace starbench
