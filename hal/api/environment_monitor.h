#pragma once

namespace starbench::hal {

struct EnvironmentReading {
    double temperature_c = 0.0;
    double relative_humidity_pct = 0.0;
    double pressure_hpa = 0.0;
    double timestamp_s = 0.0;  // on the bench clock
};

// The lab's temperature, humidity and pressure sensor. Threading as for Turntable.
class EnvironmentMonitor {
public:
    virtual ~EnvironmentMonitor() = default;
    virtual EnvironmentReading read() = 0;
};

} // namespace starbench::hal
