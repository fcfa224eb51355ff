#pragma once

#include "core/analysis/lsfe.h"
#include "ui/plots/lsfe_surface_grid.h"

class QwtPlot;

namespace starbench::ui {

// The raster an LSFE surface plot samples its surface on.
inline constexpr int kLsfeSurfaceColumns = 121;
inline constexpr int kLsfeSurfaceRows = 121;

// The fitted LSFE error surface of one component (arcsec) as a spectrogram over the
// table-angle region of the grid (rotation, tilt in deg), with a colour bar. Throws
// std::invalid_argument when the result has no positions (see sampleLsfeSurface).
void buildLsfeSurfacePlot(QwtPlot &plot, const LsfeResult &lsfe, LsfeComponentId component = LsfeComponentId::Total);

// The residual of one component after the surface fit (delta-theta, arcsec) at every
// position, as a coloured scatter over the table angles. Throws std::invalid_argument
// when the result has no positions.
void buildLsfeResidualMapPlot(QwtPlot &plot, const LsfeResult &lsfe, LsfeComponentId component = LsfeComponentId::Total);

// The error vector (measured minus predicted: theta_x, theta_y in arcsec) at every
// position over the table angles. Arrows are scaled so the largest is
// kLsfeLongestArrowPx long (the title gives the longest error in arcsec); arrows falling in
// the same cell of a coarse raster are averaged so a dense grid stays readable. Throws
// std::invalid_argument when the result has no positions.
inline constexpr double kLsfeLongestArrowPx = 28.0;
void buildLsfeErrorVectorPlot(QwtPlot &plot, const LsfeResult &lsfe);

} // namespace starbench::ui
