// Star layout files (combination.star_layout=FILE, core/campaign/star_layout.h): the input
// is the file. The refusal is std::invalid_argument; a layout read has at least 2 unit
// directions pointing into the field.
#include "fuzz_support.h"

#include "core/campaign/star_layout.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const starbench::fuzz::TempDir dir;
    const auto path = dir.write("layout.json", data, size);
    try {
        const starbench::StarLayout layout = starbench::readStarLayoutFile(path.string());
        if (layout.directions.size() < 2)
            std::abort();
        for (const Eigen::Vector3d &d : layout.directions)
            if (!(std::abs(d.norm() - 1.0) < 1e-9 && d.z() > 0.0))
                std::abort();
    } catch (const std::invalid_argument &) {
    }
    return 0;
}
