#include "core/plan/visit_order.h"

#include "core/plan/move_time.h"
#include "core/plan/neighbour_grid.h"
#include "core/plan/path_improver.h"

#include <numeric>

namespace starbench {

std::vector<int> shortTravelOrder(const std::vector<hal::TurntablePosition> &points,
                                  const hal::TurntablePosition &start, double max_speed_deg_s,
                                  double acceleration_deg_s2)
{
    axisMoveTimeS(0.0, max_speed_deg_s, acceleration_deg_s2);  // validates the profile
    if (points.size() < 2)
        return std::vector<int>(points.size(), 0);

    // Node 0 is the start, fixed at the head of the path; node i + 1 is points[i].
    std::vector<hal::TurntablePosition> nodes;
    nodes.reserve(points.size() + 1);
    nodes.push_back(start);
    nodes.insert(nodes.end(), points.begin(), points.end());

    NeighbourGrid grid(nodes);
    // Candidates first: building the tour empties the grid.
    constexpr int kNeighbours = 10;
    std::vector<std::vector<int>> neighbours(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        neighbours[i] = grid.nearest(static_cast<int>(i), kNeighbours);

    std::vector<int> path;
    path.reserve(nodes.size());
    path.push_back(0);
    grid.remove(0);
    for (std::size_t i = 1; i < nodes.size(); ++i) {
        const int next = grid.nearestRemaining(nodes[static_cast<std::size_t>(path.back())]);
        grid.remove(next);
        path.push_back(next);
    }

    PathImprover improver(nodes, {max_speed_deg_s, acceleration_deg_s2}, std::move(neighbours), std::move(path));
    improver.run(100 * static_cast<long long>(nodes.size()));

    std::vector<int> order;
    order.reserve(points.size());
    for (std::size_t p = 1; p < improver.path().size(); ++p)
        order.push_back(improver.path()[p] - 1);
    return order;
}

PathCost pathCost(const std::vector<hal::TurntablePosition> &points, const std::vector<int> &order,
                  const hal::TurntablePosition &start, double max_speed_deg_s, double acceleration_deg_s2)
{
    PathCost cost;
    hal::TurntablePosition at = start;
    for (int index : order) {
        const auto &to = points.at(static_cast<std::size_t>(index));
        cost.travel_deg += maxAxisDistanceDeg(at, to);
        cost.move_time_s += moveTimeS(at, to, max_speed_deg_s, acceleration_deg_s2);
        at = to;
    }
    return cost;
}

VisitOrderSummary orderForShortTravel(std::vector<PlanStep> &steps, Procedure part,
                                      const PlanInstrument &instrument)
{
    std::vector<hal::TurntablePosition> targets;
    targets.reserve(steps.size());
    for (const auto &s : steps)
        targets.push_back(s.target);
    const hal::TurntablePosition home{};
    std::vector<int> generated(steps.size());
    std::iota(generated.begin(), generated.end(), 0);
    const std::vector<int> ordered =
        shortTravelOrder(targets, home, instrument.max_speed_deg_s, instrument.acceleration_deg_s2);

    const PathCost before = pathCost(targets, generated, home, instrument.max_speed_deg_s,
                                     instrument.acceleration_deg_s2);
    const PathCost after = pathCost(targets, ordered, home, instrument.max_speed_deg_s,
                                    instrument.acceleration_deg_s2);
    std::vector<PlanStep> visited;
    visited.reserve(steps.size());
    for (int index : ordered)
        visited.push_back(steps[static_cast<std::size_t>(index)]);
    steps = std::move(visited);

    VisitOrderSummary summary;
    summary.part = part;
    summary.generated_travel_deg = before.travel_deg;
    summary.ordered_travel_deg = after.travel_deg;
    summary.generated_move_time_s = before.move_time_s;
    summary.ordered_move_time_s = after.move_time_s;
    return summary;
}

} // namespace starbench
