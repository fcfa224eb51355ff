// Simulator profiles (hal/sim parseProfile): any bytes are a profile or an invalid_argument.
// An accepted profile must also survive profileToJson and be accepted again.
#include "fuzz_support.h"

#include "hal/sim/sim_profile.h"

#include <QJsonDocument>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace starbench::hal::sim;
    SimProfile profile;
    try {
        profile = parseProfile(QByteArray(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size)), "fuzz.json");
    } catch (const std::invalid_argument &) {
        return 0;
    }
    // What it writes it must read back (a refusal here escapes: it is a finding).
    parseProfile(QJsonDocument(profileToJson(profile)).toJson(), "fuzz.json (written back)");
    return 0;
}
