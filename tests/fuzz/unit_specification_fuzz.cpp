// Unit specification files (resources/specs, a lab's folder, --spec FILE;
// core/campaign/unit_specification.h): the input is the file's text. The refusal is
// std::invalid_argument; a specification read has a model and only positive, finite
// limits on known quantities.
#include "fuzz_support.h"

#include "core/campaign/campaign_checks.h"
#include "core/campaign/unit_specification.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try {
        const starbench::UnitSpecification spec =
            starbench::parseUnitSpecification(std::string_view(reinterpret_cast<const char *>(data), size), "fuzz.json");
        if (spec.model.empty() || spec.limits.empty())
            std::abort();
        for (const auto &[quantity, limit] : spec.limits)
            if (starbench::limitRefusal(quantity) || !std::isfinite(limit) || limit <= 0.0)
                std::abort();
    } catch (const std::invalid_argument &) {
    }
    return 0;
}
