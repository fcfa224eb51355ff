#pragma once

// Campaign results with known content for the plot and report tests, computed by the
// core analyses from synthetic data (the analysis of a recorded session is not needed).

#include "../core/analysis/spatial_synthetic.h"
#include "core/analysis/static_temporal_error.h"
#include "core/analysis/temporal_error.h"
#include "core/geometry/star_geometry.h"
#include "ui/report/report_input.h"

#include <random>
#include <vector>

namespace starbench::fixture {

struct CampaignSize {
    int te_positions = 12;
    int te_samples = 20;
    int static_samples = 400;
    int hsfe_steps = 36;  // per route, six routes
    int lsfe_positions = 300;
    int lsfe_samples = 4;
};

inline CampaignSize fullSize() { return {100, 50, 9000, 36, 5000, 10}; }

inline constexpr double kTeNoisePx = 0.02;

// The raw centroids of the te-single positions, kept for the deviation scatter.
inline std::vector<std::vector<CentroidSample>> teCentroids(int positions, int samples, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, kTeNoisePx);
    std::vector<std::vector<CentroidSample>> out;
    for (int p = 0; p < positions; ++p) {
        const double x = 100.0 + 180.0 * (p % 10), y = 100.0 + 180.0 * (p / 10);
        std::vector<CentroidSample> s;
        for (int k = 0; k < samples; ++k)
            s.push_back({x + noise(rng) * (1.0 + 0.02 * p), y + noise(rng)});
        out.push_back(std::move(s));
    }
    return out;
}

inline std::vector<TePositionSummary> summarise(const std::vector<std::vector<CentroidSample>> &positions,
                                                const SingleStarTemporalError &te)
{
    std::vector<TePositionSummary> out;
    for (std::size_t p = 0; p < positions.size(); ++p) {
        TePositionSummary s;
        s.step_index = static_cast<int>(p);
        for (const CentroidSample &c : positions[p]) {
            s.mean_x_px += c.x_px / static_cast<double>(positions[p].size());
            s.mean_y_px += c.y_px / static_cast<double>(positions[p].size());
        }
        s.expected_x_px = s.mean_x_px;
        s.expected_y_px = s.mean_y_px;
        s.sigma_x_px = te.sigma_x_px[p];
        s.sigma_y_px = te.sigma_y_px[p];
        s.samples = static_cast<int>(positions[p].size());
        out.push_back(s);
    }
    return out;
}

inline StaticTemporalError staticTe(int samples, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> time_s;
    std::vector<AttitudeError> errors;
    for (int i = 0; i < samples; ++i) {
        time_s.push_back(50.0 + i * 0.2);
        const double drift = 0.001 * i * 0.2;  // arcsec: removed by the trend
        errors.push_back({Angle::arcseconds(0.3 * noise(rng) + drift), Angle::arcseconds(0.35 * noise(rng)),
                          Angle::arcseconds(2.0 * noise(rng))});
    }
    return staticTemporalErrorFromErrors(time_s, errors);
}

inline HsfeResult hsfe(int steps, unsigned seed)
{
    std::mt19937_64 rng(seed);
    synthetic::SyntheticRouteSpec spec;
    spec.steps = steps;
    spec.noise_px = 0.002;
    return analyseHsfe(synthetic::makeSixRoutes(spec, rng), synthetic::kScale);
}

inline LsfeResult lsfe(int positions, int samples, unsigned seed)
{
    const auto grid = synthetic::makeGrid(positions, samples, synthetic::nominalPinhole(), {0.1, 0.03}, 0.02, seed);
    return analyseLsfe(grid.positions, LsfeInstrument{synthetic::kNominalCamera, synthetic::kScale});
}

inline SpecificationCheck check(const std::string &quantity, const char *term, double value_arcsec, double limit_arcsec,
                                SigmaLevel level = SigmaLevel::Three)
{
    return {quantity, term, value_arcsec, limit_arcsec, std::abs(value_arcsec) <= limit_arcsec, level};
}

// A full campaign: every part, the budget, checks that pass and one that fails.
inline CampaignResult campaign(const CampaignSize &size = {}, unsigned seed = 7)
{
    CampaignResult r;
    r.procedure = "acceptance";
    r.pixel_angle_arcsec = synthetic::kScale.pixelAngle().inArcseconds();
    const auto centroids = teCentroids(size.te_positions, size.te_samples, seed);
    r.te_single = temporalErrorFromPositions(centroids, synthetic::kScale);
    r.te_positions = summarise(centroids, *r.te_single);
    r.te_static = staticTe(size.static_samples, seed + 1);
    r.te_static_star_count = 13;
    r.hsfe = hsfe(size.hsfe_steps, seed + 2);
    r.lsfe = lsfe(size.lsfe_positions, size.lsfe_samples, seed + 3);
    const double level = 0.95;
    const AxisErrorFigures hsfe_figures{
        makeErrorFigure(r.hsfe->x->three_sigma, r.hsfe->x->degrees_of_freedom, level),
        makeErrorFigure(r.hsfe->y->three_sigma, r.hsfe->y->degrees_of_freedom, level)};
    const double lsfe_dof = r.lsfe->position_count - 1.0;
    const AxisErrorFigures lsfe_figures{makeErrorFigure(r.lsfe->x.lsfe, lsfe_dof, level),
                                        makeErrorFigure(r.lsfe->y.lsfe, lsfe_dof, level)};
    r.options.combination_convention = CombinationConvention::Paper;  // the 1-sigma LSFE as it stands
    r.budget = combineErrorBudget(r.te_single->three_sigma_figures, hsfe_figures, lsfe_figures, 9,
                                  uniformStarGeometry(9, Angle::degrees(20.0), 1));
    const double te_x = r.te_single->three_sigma_figures.x.three_sigma.inArcseconds();
    const double hsfe_y = r.hsfe->y->three_sigma.inArcseconds();
    r.checks = {check("te_single.x", "temporal noise", te_x, 2.0 * te_x),
                check("hsfe.y", "pixel spatial error", hsfe_y, 0.5 * hsfe_y),  // fails
                check("lsfe.total", "FOV spatial error", 3.0 * r.lsfe->total.lsfe.inArcseconds(), 10.0),
                check("bias.vector", "bias",
                      std::hypot(r.lsfe->x.bias.inArcseconds(), r.lsfe->y.bias.inArcseconds()), 10.0,
                      SigmaLevel::Mean)};
    r.notes = {"3 lost captures of step 4 left out"};
    return r;
}

inline ui::ReportInput reportInput(CampaignResult result)
{
    ui::ReportInput input;
    SessionIdentity &id = input.header.identity;
    id.operator_name = "A. Tester";
    id.uut_model = "ST-200";
    id.uut_serial = "SN<42>&Co";
    id.uut_firmware = "1.4.2";
    id.software_version = "0.9.0";
    id.created_utc = "2025-03-01T09:00:00Z";
    id.equipment = {{"turntable", "TT-7", "2026-01-31"}, {"collimator", "CL-3", "2024-12-31"}};
    input.header.procedure = "acceptance";
    input.integrity.closed = true;
    input.integrity.verified = true;
    input.integrity.stored_sha256 = input.integrity.computed_sha256 = std::string(64, 'a');
    input.result = std::move(result);
    for (int i = 0; i < 60; ++i)
        input.environment.push_back({i * 10.0, 20.0 + 0.02 * i, 50.0 + 0.1 * i, 1013.0 + 0.01 * i, 25.0 + 0.01 * i,
                                     i != 30});
    input.environment[30].temperature_c = 23.5;
    input.lab_limits = LabLimits{};
    input.events = {{1.0, "2025-03-01T09:00:01Z", EventLevel::Info, "run started"},
                    {300.0, "2025-03-01T09:05:00Z", EventLevel::Warning, "lab temperature 23.5 °C above the maximum 23.0 °C"},
                    {420.0, "2025-03-01T09:07:00Z", EventLevel::Error, "step 4: star lost (SNR < 5)"}};
    input.notes = {"Reviewed by Q&A: <ok>"};
    input.generated_utc = "2025-03-02T10:00:00Z";
    return input;
}

} // namespace starbench::fixture
