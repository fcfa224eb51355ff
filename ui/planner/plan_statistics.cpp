#include "ui/planner/plan_statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace starbench::ui {
namespace {
constexpr double kWholePixelTolerancePx = 1e-9;

int cellOf(double position_px, int size_px, int cells)
{
    // The detector spans [-0.5, size - 0.5); a point on its far edge goes to the last cell.
    const double fraction = (position_px + 0.5) / size_px;
    return std::clamp(static_cast<int>(std::floor(fraction * cells)), 0, cells - 1);
}

int phaseBin(double phase, int bins)
{
    return static_cast<int>(std::lround(phase * bins)) % bins;
}
} // namespace

int CoverageGrid::total() const
{
    return std::accumulate(counts.begin(), counts.end(), 0);
}

int CoverageGrid::maximum() const
{
    return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

CoverageGrid lsfeCoverage(const Plan &plan, int columns, int rows)
{
    if (columns < 1 || rows < 1)
        throw std::invalid_argument("coverage grid must have at least one column and one row, got "
                                    + std::to_string(columns) + " x " + std::to_string(rows));
    CoverageGrid grid;
    grid.columns = columns;
    grid.rows = rows;
    grid.counts.assign(static_cast<std::size_t>(columns * rows), 0);
    for (const PlanStep &step : plan.steps) {
        // The grid's points; the drift reference, revisited at the centre, is not coverage.
        if (step.part != Procedure::Lsfe || step.kind != StepKind::StarCaptures || step.drift_reference)
            continue;
        const int column = cellOf(step.expected_x_px, plan.instrument.width_px, columns);
        const int row = cellOf(step.expected_y_px, plan.instrument.height_px, rows);
        ++grid.counts[static_cast<std::size_t>(row * columns + column)];
    }
    return grid;
}

double pixelPhase(double position_px)
{
    const double phase = position_px - std::floor(position_px + kWholePixelTolerancePx);
    return std::max(phase, 0.0);
}

int PhaseHistogram::total() const
{
    return std::accumulate(x_counts.begin(), x_counts.end(), 0);
}

PhaseHistogram subPixelPhases(const Plan &plan, int bins, const PhaseSelection &selection)
{
    if (bins < 1)
        throw std::invalid_argument("phase histogram must have at least one bin, got " + std::to_string(bins));
    PhaseHistogram histogram;
    histogram.bins = bins;
    histogram.x_counts.assign(static_cast<std::size_t>(bins), 0);
    histogram.y_counts.assign(static_cast<std::size_t>(bins), 0);
    for (const PlanStep &step : plan.steps) {
        if (step.kind != StepKind::StarCaptures)
            continue;
        if (selection.route_id != 0 && step.route_id != selection.route_id)
            continue;
        ++histogram.x_counts[static_cast<std::size_t>(phaseBin(pixelPhase(step.expected_x_px), bins))];
        ++histogram.y_counts[static_cast<std::size_t>(phaseBin(pixelPhase(step.expected_y_px), bins))];
    }
    return histogram;
}

} // namespace starbench::ui
