#include "core/campaign/campaign_checks.h"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace starbench {
namespace {

constexpr const char *kTemporal = "temporal noise";
constexpr const char *kPixel = "pixel spatial error";
constexpr const char *kFov = "FOV spatial error";
constexpr const char *kBias = "bias";
constexpr const char *kTotal = "total (TE + HSFE + LSFE)";
constexpr const char *kNoTerm = "none (magnitude of the error)";
constexpr const char *kModelTerm = "none (model, not measured)";
constexpr const char *kLimitingMagnitude = "sensitivity (limiting magnitude)";
constexpr const char *kNea = "noise equivalent angle (NEA)";
constexpr const char *kRateError = "measurement error under angular rate (temporal error at rate)";
constexpr const char *kLatency = "time-tag error (latency of the measurement's date)";
constexpr const char *kTracking = "maximum tracking rate";
constexpr const char *kThermoElastic = "thermo-elastic error (bias against temperature)";

// "6", "6.5", "6.25": a rung's magnitude in its quantity's name.
std::string magnitudeText(double magnitude)
{
    std::ostringstream out;
    out << magnitude;
    return out.str();
}

// sensitivity.nea.x@6mag, sensitivity.nea.y@6.5mag: one per rung of the ladder.
bool isNeaQuantity(const std::string &quantity)
{
    static const std::regex pattern(R"(sensitivity\.nea\.[xy]@-?[0-9]+(\.[0-9]+)?mag)");
    return std::regex_match(quantity, pattern);
}

// rate.noise.x@1deg_s, rate.noise.y@0.05deg_s: one per rate of the sweeps.
bool isRateNoiseQuantity(const std::string &quantity)
{
    static const std::regex pattern(R"(rate\.noise\.[xy]@[0-9]+(\.[0-9]+)?deg_s)");
    return std::regex_match(quantity, pattern);
}

ResultFigure &add(std::vector<ResultFigure> &out, std::string quantity, std::string label, const char *term,
                  SigmaLevel level, double value, const ConfidenceInterval *interval,
                  std::optional<double> degrees_of_freedom = std::nullopt)
{
    ResultFigure f;
    f.quantity = std::move(quantity);
    f.label = std::move(label);
    f.ecss_term = term;
    f.level = level;
    f.value_arcsec = value;
    if (interval) {
        f.has_interval = true;
        f.interval_arcsec = *interval;
        f.degrees_of_freedom = degrees_of_freedom;
    }
    out.push_back(std::move(f));
    return out.back();
}

void addFigure(std::vector<ResultFigure> &out, std::string quantity, std::string label, const char *term,
               SigmaLevel level, const ErrorFigure &figure)
{
    add(out, std::move(quantity), std::move(label), term, level, figure.three_sigma.inArcseconds(),
        &figure.interval_arcsec, figure.degrees_of_freedom);
}

void addSensitivity(std::vector<ResultFigure> &out, const SensitivityResult &s)
{
    if (s.limiting_magnitude) {
        ResultFigure &f = add(out, "sensitivity.limiting_magnitude",
                              "limiting magnitude, mag (P = " + magnitudeText(s.detection_probability) + ")",
                              kLimitingMagnitude, SigmaLevel::Mean, *s.limiting_magnitude, nullptr);
        f.unit = "mag";
        f.at_least = true;
    }
    for (const SensitivityAtMagnitude &m : s.magnitudes) {
        if (!std::isfinite(m.nea_x_arcsec))
            continue;
        const std::string at = magnitudeText(m.magnitude);
        add(out, "sensitivity.nea.x@" + at + "mag", "NEA X at magnitude " + at, kNea, SigmaLevel::One, m.nea_x_arcsec,
            nullptr);
        add(out, "sensitivity.nea.y@" + at + "mag", "NEA Y at magnitude " + at, kNea, SigmaLevel::One, m.nea_y_arcsec,
            nullptr);
    }
}

// Per rate the noisier axis's 3 sigma (the figure a specification at that rate bounds),
// the lag in ms and the tracking-loss rate in deg/s.
void addRate(std::vector<ResultFigure> &out, const RateResult &r)
{
    std::vector<double> rates;
    for (const RateAtAxis &a : r.rates)
        if (std::find(rates.begin(), rates.end(), a.rate_deg_s) == rates.end())
            rates.push_back(a.rate_deg_s);
    std::sort(rates.begin(), rates.end());
    for (double rate : rates) {
        double x = NAN, y = NAN;
        for (const RateAtAxis &a : r.rates) {
            if (a.rate_deg_s != rate)
                continue;
            if (std::isfinite(a.noise_x_arcsec) && !(x >= a.noise_x_arcsec))
                x = a.noise_x_arcsec;
            if (std::isfinite(a.noise_y_arcsec) && !(y >= a.noise_y_arcsec))
                y = a.noise_y_arcsec;
        }
        const std::string at = magnitudeText(rate);
        if (std::isfinite(x))
            add(out, "rate.noise.x@" + at + "deg_s", "noise X at " + at + " deg/s", kRateError, SigmaLevel::Three, x,
                nullptr);
        if (std::isfinite(y))
            add(out, "rate.noise.y@" + at + "deg_s", "noise Y at " + at + " deg/s", kRateError, SigmaLevel::Three, y,
                nullptr);
    }
    if (std::isfinite(r.lag_ms)) {
        ResultFigure &f = add(out, "rate.latency_ms", "lag as a time offset, ms", kLatency, SigmaLevel::Mean, r.lag_ms,
                              nullptr);
        f.unit = "ms";
    }
    // Never lost: the fastest rate tested, which tracking held.
    const double lost = r.tracking_loss_deg_s ? *r.tracking_loss_deg_s : (rates.empty() ? NAN : rates.back());
    if (std::isfinite(lost)) {
        ResultFigure &f = add(out, "rate.tracking_loss_deg_s",
                              r.tracking_loss_deg_s ? "tracking lost at, deg/s" : "tracking held up to, deg/s",
                              kTracking, SigmaLevel::Mean, lost, nullptr);
        f.unit = "deg/s";
        f.at_least = true;
    }
}

// The coefficient is the linear fit's slope, per degree; the hysteresis the down leg's
// offset against the up leg's. Both are signed means: their limits bound their size.
void addThermal(std::vector<ResultFigure> &out, const ThermalResult &t)
{
    // Too few plateaus or pairs leave an interval undefined: the figure then has none.
    const auto defined = [](const ConfidenceInterval &i) {
        return std::isfinite(i.lower) && std::isfinite(i.upper) ? &i : nullptr;
    };
    for (const auto &[axis, a] : {std::pair<const char *, const ThermalAxis *>{"x", &t.x}, {"y", &t.y}}) {
        const std::string upper = axis == std::string("x") ? "X" : "Y";
        if (std::isfinite(a->coefficient_arcsec_per_c)) {
            ResultFigure &f = add(out, std::string("thermal.bias_coefficient.") + axis,
                                  "thermal bias coefficient " + upper + ", arcsec/degC", kThermoElastic,
                                  SigmaLevel::Mean, a->coefficient_arcsec_per_c, defined(a->coefficient_interval),
                                  t.degrees_of_freedom);
            f.unit = "arcsec/degC";
        }
        if (std::isfinite(a->hysteresis_arcsec))
            add(out, std::string("thermal.hysteresis.") + axis, "thermal hysteresis " + upper + " (down - up leg)",
                kThermoElastic, SigmaLevel::Mean, a->hysteresis_arcsec, defined(a->hysteresis_interval));
    }
}

ConfidenceInterval scaledInterval(const ConfidenceInterval &interval, double factor)
{
    return {interval.lower * factor, interval.upper * factor, interval.level};
}

// LSFE of one component as formula 12 gives it (1 sigma) and at 3 sigma.
void addLsfe(std::vector<ResultFigure> &out, const std::string &axis, const std::string &label,
             const LsfeComponent &c, bool magnitude)
{
    const double dof = c.lsfe_degrees_of_freedom;
    add(out, "lsfe." + axis, label + (magnitude ? " (magnitude)" : ""), kFov, SigmaLevel::One, c.lsfe.inArcseconds(),
        &c.lsfe_arcsec, dof)
        .magnitude = magnitude;
    const ConfidenceInterval three = scaledInterval(c.lsfe_arcsec, 3.0);
    add(out, "lsfe_3sigma." + axis, label + (magnitude ? " (magnitude, 3σ)" : " (3σ)"), kFov, SigmaLevel::Three,
        3.0 * c.lsfe.inArcseconds(), &three, dof)
        .magnitude = magnitude;
}

// What the roll figure assumed, in words, for its label and the JSON.
std::string layoutDescription(const StarLayout &layout, int star_count)
{
    if (layout.source == StarLayoutSource::Uniform)
        return std::to_string(star_count) + " stars uniform over the field (seed " + std::to_string(layout.seed)
               + "), each with the isotropic single-star error";
    return std::to_string(star_count) + " stars of " + layout.name + ", each with the isotropic single-star error";
}

SigmaLevel combinationLevel(const AnalysisOptions &options)
{
    return options.combination_convention == CombinationConvention::Paper ? SigmaLevel::Mixed : SigmaLevel::Three;
}

bool startsWith(const std::string &s, const char *prefix) { return s.rfind(prefix, 0) == 0; }

} // namespace

const char *tableReferenceName(TableReference reference)
{
    return kTableReferenceNames.name(reference).data();
}

std::string ReferenceUse::describe() const
{
    const int steps = capture_readback_steps + settled_readback_steps + commanded_steps;
    std::string text = tableReferenceName(option);
    if (option == TableReference::Commanded)
        return text + " (the plan's angles at " + std::to_string(steps) + " steps)";
    std::string parts;
    const auto add = [&](int count, const char *what) {
        if (count > 0)
            parts += (parts.empty() ? "" : ", ") + std::string(what) + " at " + std::to_string(count) + " of "
                     + std::to_string(steps) + " steps";
    };
    add(capture_readback_steps, "capture readback");
    add(settled_readback_steps, "settled readback");
    add(commanded_steps, "no readback, commanded");
    return text + " (" + parts + ")";
}

const char *sigmaLevelName(SigmaLevel level)
{
    return kSigmaLevelNames.name(level).data();
}

const char *sigmaLevelSymbol(SigmaLevel level)
{
    switch (level) {
    case SigmaLevel::One:
        return "1σ";
    case SigmaLevel::Three:
        return "3σ";
    case SigmaLevel::Mixed:
        return "mixed";
    case SigmaLevel::Mean:
        return "mean";
    }
    return "?";
}

SigmaLevel sigmaLevelFromName(const std::string &name)
{
    return kSigmaLevelNames.parse(name, "sigma level");
}

const char *combinationConventionName(CombinationConvention convention)
{
    return kCombinationConventionNames.name(convention).data();
}

std::optional<double> threeSigmaValue(const ResultFigure &figure)
{
    switch (figure.level) {
    case SigmaLevel::Three:
        return figure.value_arcsec;
    case SigmaLevel::One:
        return 3.0 * figure.value_arcsec;
    case SigmaLevel::Mixed:
    case SigmaLevel::Mean:
        return std::nullopt;
    }
    return std::nullopt;
}

std::vector<ResultFigure> resultFigures(const CampaignResult &r)
{
    std::vector<ResultFigure> out;
    constexpr SigmaLevel k3 = SigmaLevel::Three;
    if (r.te_single) {
        addFigure(out, "te_single.x", "TE single star X", kTemporal, k3, r.te_single->three_sigma_figures.x);
        addFigure(out, "te_single.y", "TE single star Y", kTemporal, k3, r.te_single->three_sigma_figures.y);
        const std::string n = std::to_string(r.te_single->equivalent_star_count);
        addFigure(out, "te_equivalent.x", "TE " + n + " stars X", kTemporal, k3, r.te_single->equivalent_three_sigma.x);
        addFigure(out, "te_equivalent.y", "TE " + n + " stars Y", kTemporal, k3, r.te_single->equivalent_three_sigma.y);
    }
    if (r.te_static) {
        addFigure(out, "te_static.x", "TE static pattern X", kTemporal, k3, r.te_static->x.three_sigma);
        addFigure(out, "te_static.y", "TE static pattern Y", kTemporal, k3, r.te_static->y.three_sigma);
        addFigure(out, "te_static.z", "TE static pattern Z", kTemporal, k3, r.te_static->z.three_sigma);
    }
    if (r.hsfe) {
        for (const std::optional<HsfeAxisResult> *axis : {&r.hsfe->x, &r.hsfe->y})
            if (*axis) {
                const bool x = (*axis)->axis == RouteAxis::X;
                add(out, x ? "hsfe.x" : "hsfe.y", x ? "HSFE X" : "HSFE Y", kPixel, k3,
                    (*axis)->three_sigma.inArcseconds(), &(*axis)->three_sigma_arcsec,
                    (*axis)->interval_degrees_of_freedom);
            }
    }
    if (r.lsfe) {
        addLsfe(out, "x", "LSFE X", r.lsfe->x, false);
        addLsfe(out, "y", "LSFE Y", r.lsfe->y, false);
        addLsfe(out, "total", "LSFE total angle", r.lsfe->total, true);
        const double bias_x = r.lsfe->x.bias.inArcseconds();
        const double bias_y = r.lsfe->y.bias.inArcseconds();
        add(out, "bias.x", "bias X", kBias, SigmaLevel::Mean, bias_x, nullptr);
        add(out, "bias.y", "bias Y", kBias, SigmaLevel::Mean, bias_y, nullptr);
        add(out, "bias.vector", "bias vector length", kBias, SigmaLevel::Mean, std::hypot(bias_x, bias_y), nullptr)
            .magnitude = true;
        // The mean of theta_i = |error|: bias and spread together, never a bias.
        add(out, "lsfe.mean_angle", "mean error angle (magnitude)", kNoTerm, SigmaLevel::Mean,
            r.lsfe->total.bias.inArcseconds(), nullptr)
            .magnitude = true;
    }
    if (r.budget) {
        const SigmaLevel level = combinationLevel(r.options);
        addFigure(out, "combined.x", "single star X", kTotal, level, r.budget->single_star.x);
        addFigure(out, "combined.y", "single star Y", kTotal, level, r.budget->single_star.y);
        const std::string n = std::to_string(r.budget->star_count);
        addFigure(out, "n_star.x", n + " stars X", kTotal, level, r.budget->n_star.x);
        addFigure(out, "n_star.y", n + " stars Y", kTotal, level, r.budget->n_star.y);
        // A model: the same ratio for every session with this layout. No interval: it would
        // only restate the single-star figure's, not measure the roll.
        ResultFigure &z = add(out, "n_star.z", n + " stars Z (model)", kModelTerm, level,
                              r.budget->geometry.z.three_sigma.inArcseconds(), nullptr);
        z.model_based = true;
        z.model = "roll from the star layout: " + layoutDescription(r.options.star_layout, r.budget->star_count);
    }
    if (r.sensitivity)
        addSensitivity(out, *r.sensitivity);
    if (r.rate)
        addRate(out, *r.rate);
    if (r.thermal)
        addThermal(out, *r.thermal);
    return out;
}

std::vector<std::string> knownQuantities()
{
    return {"te_single.x",  "te_single.y",  "te_equivalent.x", "te_equivalent.y",   "te_static.x",
            "te_static.y",  "te_static.z",  "hsfe.x",          "hsfe.y",            "lsfe.x",
            "lsfe.y",       "lsfe.total",   "lsfe_3sigma.x",   "lsfe_3sigma.y",     "lsfe_3sigma.total",
            "bias.x",       "bias.y",       "bias.vector",     "combined.x",        "combined.y",
            "n_star.x",     "n_star.y",     "n_star.z"};
}

std::optional<std::string> limitRefusal(const std::string &quantity)
{
    if (quantity == "bias.total")
        return std::string("bias.total is no longer a limit: it was the mean error angle (the mean of the total "
                           "error angle, bias and spread together, never zero), now reported as lsfe.mean_angle, "
                           "which takes no limit; bound the bias with bias.x, bias.y or bias.vector "
                           "(sqrt(bias.x^2 + bias.y^2))");
    if (quantity == "lsfe.mean_angle")
        return std::string("lsfe.mean_angle (the mean error angle) takes no limit: it is bias and spread together; "
                           "bound the bias with bias.x, bias.y or bias.vector and the spread with lsfe.x, lsfe.y");
    const std::vector<std::string> known = knownQuantities();
    // The sensitivity procedure's, beyond the method's list: its limiting magnitude, and the
    // NEA of each rung of the ladder the plan chose.
    if (quantity == "sensitivity.limiting_magnitude" || isNeaQuantity(quantity))
        return std::nullopt;
    // The rate procedure's: the noise at each rate of the sweeps, the lag, the tracking loss.
    if (quantity == "rate.latency_ms" || quantity == "rate.tracking_loss_deg_s" || isRateNoiseQuantity(quantity))
        return std::nullopt;
    // The thermal procedure's: the coefficient (arcsec/degC) and the hysteresis (arcsec).
    for (const char *thermal : {"thermal.bias_coefficient.x", "thermal.bias_coefficient.y", "thermal.hysteresis.x",
                                "thermal.hysteresis.y"})
        if (quantity == thermal)
            return std::nullopt;
    if (std::find(known.begin(), known.end(), quantity) == known.end())
        return "unknown quantity \"" + quantity + "\"";
    return std::nullopt;
}

SigmaLevel quantityLevel(const std::string &quantity, const AnalysisOptions &options)
{
    if (quantity == "lsfe.mean_angle" || quantity == "sensitivity.limiting_magnitude" || quantity == "rate.latency_ms"
        || quantity == "rate.tracking_loss_deg_s" || startsWith(quantity, "thermal."))
        return SigmaLevel::Mean;
    if (startsWith(quantity, "rate.noise."))
        return SigmaLevel::Three;
    if (startsWith(quantity, "sensitivity.nea."))
        return SigmaLevel::One;
    if (startsWith(quantity, "lsfe."))
        return SigmaLevel::One;
    if (startsWith(quantity, "bias."))
        return SigmaLevel::Mean;
    if (startsWith(quantity, "combined.") || startsWith(quantity, "n_star."))
        return combinationLevel(options);
    return SigmaLevel::Three;
}

void validateSpecificationLimits(const SpecificationLimits &limits, const AnalysisOptions &options)
{
    for (const auto &[quantity, limit] : limits) {
        if (const std::optional<std::string> refusal = limitRefusal(quantity))
            throw std::invalid_argument("specification limit: " + *refusal);
        if (!(std::isfinite(limit) && limit > 0.0))
            throw std::invalid_argument("specification limit for " + quantity + " must be positive, got "
                                        + std::to_string(limit));
        if (quantityLevel(quantity, options) == SigmaLevel::Mixed)
            throw std::invalid_argument("specification limit for " + quantity
                                        + ": under combination.convention=paper the combination adds a 1-sigma LSFE "
                                          "to 3-sigma TE and HSFE, so it has no 3-sigma value to compare a limit "
                                          "with; use combination.convention=3sigma");
    }
}

std::vector<SpecificationCheck> checkSpecification(const CampaignResult &result, const SpecificationLimits &limits)
{
    validateSpecificationLimits(limits, result.options);
    std::vector<SpecificationCheck> checks;
    for (const ResultFigure &f : resultFigures(result)) {
        const auto it = limits.find(f.quantity);
        if (it == limits.end())
            continue;
        if (f.at_least) {
            // The limiting magnitude: at least as faint as the specification's.
            SpecificationCheck check{f.quantity, f.ecss_term, f.value_arcsec, it->second,
                                     f.value_arcsec >= it->second, SigmaLevel::Mean};
            check.unit = f.unit;
            check.at_least = true;
            checks.push_back(check);
            continue;
        }
        if (f.level == SigmaLevel::Mean) {
            // A bias is signed; its size is what the limit bounds.
            checks.push_back({f.quantity, f.ecss_term, f.value_arcsec, it->second,
                              std::abs(f.value_arcsec) <= it->second, SigmaLevel::Mean});
            checks.back().unit = f.unit;  // a lag is in ms
            continue;
        }
        const std::optional<double> three_sigma = threeSigmaValue(f);
        if (!three_sigma)  // refused above
            throw std::logic_error("specification limit for " + f.quantity + ": the figure has no 3-sigma value");
        checks.push_back({f.quantity, f.ecss_term, *three_sigma, it->second, *three_sigma <= it->second,
                          SigmaLevel::Three});
    }
    return checks;
}

} // namespace starbench
