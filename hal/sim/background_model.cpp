#include "hal/sim/background_model.h"

#include <algorithm>
#include <cmath>

namespace starbench::hal::sim {
namespace {

double normalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// P(round(bias + e / gain) = k) for e ~ N(mean_e, sigma_e^2), sigma_e > 0.
double quantisedProbability(int k, double mean_e, double sigma_e, const BackgroundLevel &l)
{
    const double lo_e = (k - 0.5 - l.bias_adu) * l.gain_e_per_adu;
    const double hi_e = (k + 0.5 - l.bias_adu) * l.gain_e_per_adu;
    return normalCdf((hi_e - mean_e) / sigma_e) - normalCdf((lo_e - mean_e) / sigma_e);
}

} // namespace

AliasTable makeBackgroundTable(const BackgroundLevel &l)
{
    const double lambda = std::max(l.expected_e, 0.0);
    const double spread_e = std::sqrt((l.shot_noise ? lambda : 0.0) + l.read_noise_e * l.read_noise_e);
    const auto to_adu = [&](double e) { return l.bias_adu + e / l.gain_e_per_adu; };
    const int k_lo = std::max(0, static_cast<int>(std::floor(to_adu(lambda - 10.0 * spread_e - 10.0))));
    const int k_hi = std::min(static_cast<int>(l.adu_max), static_cast<int>(std::ceil(to_adu(lambda + 10.0 * spread_e + 10.0))));

    std::vector<std::uint16_t> values;
    std::vector<double> weights;
    for (int k = k_lo; k <= k_hi; ++k) {
        double p = 0.0;
        if (l.read_noise_e <= 0.0 && (!l.shot_noise || lambda == 0.0)) {
            p = std::lround(to_adu(lambda)) == k ? 1.0 : 0.0;
        } else if (!l.shot_noise || lambda > 1000.0) {
            p = quantisedProbability(k, lambda, spread_e, l);
        } else {
            // Sum over the Poisson counts n that matter.
            const int n_hi = static_cast<int>(std::ceil(lambda + 12.0 * std::sqrt(lambda) + 12.0));
            double log_pn = -lambda;  // log P(n = 0)
            for (int n = 0; n <= n_hi; ++n) {
                if (n > 0)
                    log_pn += std::log(lambda) - std::log(static_cast<double>(n));
                const double pn = std::exp(log_pn);
                if (pn < 1e-16)
                    continue;
                if (l.read_noise_e > 0.0)
                    p += pn * quantisedProbability(k, n, l.read_noise_e, l);
                else if (std::lround(to_adu(n)) == k)
                    p += pn;
            }
        }
        values.push_back(static_cast<std::uint16_t>(k));
        weights.push_back(p);
    }
    return AliasTable(std::move(values), weights);
}

} // namespace starbench::hal::sim
