// Bench configurations (app parseBenchConfig): a configuration or an invalid_argument.
#include "fuzz_support.h"

#include "app/bench_config.h"

#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    try {
        const starbench::app::BenchConfig config = starbench::app::parseBenchConfig(
            QByteArray(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size)), "fuzz.json");
        for (const starbench::app::BenchDevice device : starbench::app::kBenchDevices)
            (void)starbench::app::backendName(config.device(device));
    } catch (const std::invalid_argument &) {
    }
    return 0;
}
