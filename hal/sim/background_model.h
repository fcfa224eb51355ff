#pragma once

#include "hal/sim/alias_table.h"

namespace starbench::hal::sim {

// What a pixel with no star on it collects in one exposure, and how it is read out.
struct BackgroundLevel {
    double expected_e = 0.0;      // background light + dark signal
    double read_noise_e = 0.0;
    double gain_e_per_adu = 1.0;
    double bias_adu = 0.0;
    double adu_max = 65535.0;
    bool shot_noise = true;
};

// The exact distribution of such a pixel's ADU value: Poisson shot noise (Gaussian
// beyond 1000 e-, where the two agree to far better than the quantisation), plus
// Gaussian read noise, over the bias, rounded and clipped to the ADC range; as an alias
// table to draw from.
AliasTable makeBackgroundTable(const BackgroundLevel &level);

} // namespace starbench::hal::sim
