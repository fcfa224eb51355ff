#pragma once

#include "core/analysis/temporal_error.h"
#include "core/campaign/campaign_result.h"

#include <span>
#include <vector>

class QwtPlot;

namespace starbench::ui {

// Which sigma of a position colours the sigma map.
enum class TeSigmaComponent { X, Y, Isotropic };  // Isotropic: sqrt((sx^2 + sy^2) / 2)

// The sigma map of the single-star TE: one dot per position at its mean centroid on the
// detector (image orientation: y down), coloured by its sigma in pixels, with a colour
// bar. Throws std::invalid_argument when there are no positions.
void buildTeSigmaMapPlot(QwtPlot &plot, std::span<const TePositionSummary> positions,
                         TeSigmaComponent component = TeSigmaComponent::Isotropic);

// sigma_x and sigma_y of every position against its step index: the spread of the
// noise over the field behind the mean sigma. Throws std::invalid_argument when there
// are no positions.
void buildTeSigmaPerPositionPlot(QwtPlot &plot, std::span<const TePositionSummary> positions);

// The centroids of every position as deviations from that position's mean (px), pooled
// into one scatter: the shape of the temporal noise. Positions with no sample are left
// out; throws std::invalid_argument when no position has a sample.
void buildTeDeviationScatterPlot(QwtPlot &plot, std::span<const std::vector<CentroidSample>> positions);

} // namespace starbench::ui
