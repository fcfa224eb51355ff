#pragma once

#include "core/plan/plan.h"

#include <vector>

namespace starbench::ui {

// LSFE points per detector cell: the detector cut into columns x rows equal cells,
// counts row major (row 0 at the top).
struct CoverageGrid {
    int columns = 0;
    int rows = 0;
    std::vector<int> counts;
    int count(int column, int row) const { return counts[static_cast<std::size_t>(row * columns + column)]; }
    int total() const;
    int maximum() const;
};

// Counts the LSFE steps' expected pixels of `plan` in a columns x rows grid over its
// detector. Throws std::invalid_argument when columns or rows is not positive.
CoverageGrid lsfeCoverage(const Plan &plan, int columns, int rows);

// Which star steps a phase histogram counts.
struct PhaseSelection {
    int route_id = 0;  // 0: every star step; 1..6: that HSFE route only
};

// The fractional pixel phase (position minus its pixel's left/top edge index, in [0, 1))
// of the planned spot positions, x and y apart. Bin i is centred on phase i / bins, so
// phases k/3 fall in the middle of a bin whatever rounding a planned position carries;
// the last half bin wraps to bin 0.
struct PhaseHistogram {
    int bins = 0;
    std::vector<int> x_counts;
    std::vector<int> y_counts;
    double binCentre(int bin) const { return static_cast<double>(bin) / bins; }
    int total() const;
};

// Throws std::invalid_argument when bins is not positive.
PhaseHistogram subPixelPhases(const Plan &plan, int bins, const PhaseSelection &selection = {});

// The phase of one coordinate in [0, 1): a value within 1e-9 px below a whole pixel
// counts as that pixel (planned positions are sums of fractions).
double pixelPhase(double position_px);

} // namespace starbench::ui
