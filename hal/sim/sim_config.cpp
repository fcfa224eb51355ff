#include "hal/sim/sim_config.h"

namespace starbench::hal::sim {

SimConfig idealConfig()
{
    SimConfig c;
    c.detector.shot_noise = false;
    c.detector.read_noise_e = 0.0;
    c.detector.background_e_per_s = 0.0;
    c.detector.dark_current_e_per_s = 0.0;
    c.detector.prnu_pct = 0.0;
    c.detector.dsnu_pct = 0.0;
    c.detector.hot_pixel_fraction = 0.0;
    c.turntable.jitter_rms_arcsec = 0.0;
    c.turntable.settle_amplitude_arcsec = 0.0;
    c.turntable.wander_rms_arcsec = 0.0;
    c.environment.temperature_drift_c = 0.0;
    c.environment.humidity_drift_pct = 0.0;
    c.environment.pressure_drift_hpa = 0.0;
    return c;
}

} // namespace starbench::hal::sim
