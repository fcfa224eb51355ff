#pragma once

#include "core/run/runner.h"
#include "core/session/session_records.h"

#include <optional>
#include <span>

class QwtPlot;

namespace starbench::ui {

// The lab conditions of a run against the bench clock: lab and sensor temperature
// (degC, left axis) and relative humidity (%, right axis), with the run's limits as
// dashed horizontal markers when given (kept inside the visible range). Throws
// std::invalid_argument when there are no readings.
void buildEnvironmentPlot(QwtPlot &plot, std::span<const EnvironmentRecord> readings,
                          const std::optional<LabLimits> &limits = std::nullopt);

} // namespace starbench::ui
