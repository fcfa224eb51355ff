// Runner options (core/run runOptionsFromJson): options or an invalid_argument. Accepted
// options must be written (runOptionsToJson) and read back.
#include "fuzz_support.h"

#include "core/run/runner.h"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    starbench::RunOptions options;
    try {
        options = starbench::runOptionsFromJson(std::string(reinterpret_cast<const char *>(data), size));
    } catch (const std::invalid_argument &) {
        return 0;
    }
    (void)starbench::runOptionsFromJson(starbench::runOptionsToJson(options));
    return 0;
}
