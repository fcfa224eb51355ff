// Measurement plans (core/plan planFromJson): a plan or an invalid_argument. An accepted
// plan must be written (planToJson) and read back.
#include "fuzz_support.h"

#include "core/plan/plan.h"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    starbench::Plan plan;
    try {
        plan = starbench::planFromJson(std::string(reinterpret_cast<const char *>(data), size));
    } catch (const std::invalid_argument &) {
        return 0;
    }
    (void)starbench::planFromJson(starbench::planToJson(plan));
    return 0;
}
