#pragma once

#include "core/plan/plan.h"

#include <vector>

namespace starbench {

// The order in which to visit `points`, starting from the table at `start`, that keeps
// the total move time short (the path is open: it ends at the last point). Nearest
// neighbour first, then 2-opt and Or-opt moves (segments of 1-3 points) restricted to
// each point's 10 nearest neighbours in max-axis distance, until no move improves or
// 100 moves per point have been made. The cost of a move is moveTimeS; no clock is
// read, so the result is deterministic. Returns a permutation of 0..points.size()-1.
// Throws std::invalid_argument when the speed or acceleration is not positive.
std::vector<int> shortTravelOrder(const std::vector<hal::TurntablePosition> &points,
                                  const hal::TurntablePosition &start, double max_speed_deg_s,
                                  double acceleration_deg_s2);

struct PathCost {
    double travel_deg = 0.0;   // sum of the larger axis distance of each move
    double move_time_s = 0.0;
};

// Cost of visiting `points` in `order` from `start`.
PathCost pathCost(const std::vector<hal::TurntablePosition> &points, const std::vector<int> &order,
                  const hal::TurntablePosition &start, double max_speed_deg_s, double acceleration_deg_s2);

// Reorders `steps` (their targets) with shortTravelOrder from home (0, 0) and returns
// the travel of the generated and of the visited order. Indices are left to the caller.
VisitOrderSummary orderForShortTravel(std::vector<PlanStep> &steps, Procedure part,
                                      const PlanInstrument &instrument);

} // namespace starbench
