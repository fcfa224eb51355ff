#include "core/plan/neighbour_grid.h"

#include "core/plan/move_time.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace starbench {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Candidate {
    double distance_deg;
    int index;
    bool operator<(const Candidate &other) const
    {
        return distance_deg < other.distance_deg || (distance_deg == other.distance_deg && index < other.index);
    }
};

} // namespace

NeighbourGrid::NeighbourGrid(const std::vector<hal::TurntablePosition> &points) : points_(points)
{
    if (points.empty())
        return;
    double min_r = kInfinity, max_r = -kInfinity, min_t = kInfinity, max_t = -kInfinity;
    for (const auto &p : points) {
        min_r = std::min(min_r, p.rotation_deg);
        max_r = std::max(max_r, p.rotation_deg);
        min_t = std::min(min_t, p.tilt_deg);
        max_t = std::max(max_t, p.tilt_deg);
    }
    origin_rotation_deg_ = min_r;
    origin_tilt_deg_ = min_t;
    const double span_r = max_r - min_r;
    const double span_t = max_t - min_t;
    const double n = static_cast<double>(points.size());
    // About two points per cell; a degenerate (line or point) set gets cells along its span.
    const double area = std::max(span_r, 1e-9) * std::max(span_t, 1e-9);
    cell_deg_ = std::max({std::sqrt(2.0 * area / n), std::max(span_r, span_t) / n, 1e-9});
    columns_ = std::max(1, static_cast<int>(std::floor(span_r / cell_deg_)) + 1);
    rows_ = std::max(1, static_cast<int>(std::floor(span_t / cell_deg_)) + 1);
    cells_.resize(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_));
    slot_.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        auto &cell = cells_[static_cast<std::size_t>(cellY(points[i].tilt_deg) * columns_
                                                     + cellX(points[i].rotation_deg))];
        slot_[i] = static_cast<int>(cell.size());
        cell.push_back(static_cast<int>(i));
    }
    remaining_ = static_cast<int>(points.size());
}

int NeighbourGrid::cellX(double rotation_deg) const
{
    const int c = static_cast<int>(std::floor((rotation_deg - origin_rotation_deg_) / cell_deg_));
    return std::clamp(c, 0, columns_ - 1);
}

int NeighbourGrid::cellY(double tilt_deg) const
{
    const int c = static_cast<int>(std::floor((tilt_deg - origin_tilt_deg_) / cell_deg_));
    return std::clamp(c, 0, rows_ - 1);
}

double NeighbourGrid::ringBoundDeg(const hal::TurntablePosition &q, int cx, int cy, int ring) const
{
    double bound = kInfinity;
    if (cx - ring > 0)
        bound = std::min(bound, q.rotation_deg - (origin_rotation_deg_ + (cx - ring) * cell_deg_));
    if (cx + ring < columns_ - 1)
        bound = std::min(bound, origin_rotation_deg_ + (cx + ring + 1) * cell_deg_ - q.rotation_deg);
    if (cy - ring > 0)
        bound = std::min(bound, q.tilt_deg - (origin_tilt_deg_ + (cy - ring) * cell_deg_));
    if (cy + ring < rows_ - 1)
        bound = std::min(bound, origin_tilt_deg_ + (cy + ring + 1) * cell_deg_ - q.tilt_deg);
    return std::max(bound, 0.0);
}

template <class Visit> void NeighbourGrid::visitRing(int cx, int cy, int ring, Visit &&visit) const
{
    const int x0 = std::max(cx - ring, 0), x1 = std::min(cx + ring, columns_ - 1);
    const int y0 = std::max(cy - ring, 0), y1 = std::min(cy + ring, rows_ - 1);
    for (int y = y0; y <= y1; ++y) {
        const bool edge_row = (y == cy - ring || y == cy + ring);
        for (int x = x0; x <= x1; ++x) {
            if (!edge_row && x != cx - ring && x != cx + ring)
                continue;  // inside the ring: visited before
            for (int index : cells_[static_cast<std::size_t>(y * columns_ + x)])
                visit(index);
        }
    }
}

std::vector<int> NeighbourGrid::nearest(int index, int k) const
{
    const auto &q = points_[static_cast<std::size_t>(index)];
    const int cx = cellX(q.rotation_deg), cy = cellY(q.tilt_deg);
    std::vector<Candidate> best;  // sorted, at most k
    const int max_ring = std::max(columns_, rows_);
    for (int ring = 0; ring <= max_ring; ++ring) {
        visitRing(cx, cy, ring, [&](int other) {
            if (other == index)
                return;
            const Candidate c{maxAxisDistanceDeg(q, points_[static_cast<std::size_t>(other)]), other};
            if (static_cast<int>(best.size()) == k && !(c < best.back()))
                return;
            best.insert(std::upper_bound(best.begin(), best.end(), c), c);
            if (static_cast<int>(best.size()) > k)
                best.pop_back();
        });
        const double bound = ringBoundDeg(q, cx, cy, ring);
        if (bound == kInfinity || (static_cast<int>(best.size()) == k && best.back().distance_deg < bound))
            break;
    }
    std::vector<int> out;
    out.reserve(best.size());
    for (const auto &c : best)
        out.push_back(c.index);
    return out;
}

void NeighbourGrid::remove(int index)
{
    const int slot = slot_[static_cast<std::size_t>(index)];
    if (slot < 0)
        return;
    const auto &p = points_[static_cast<std::size_t>(index)];
    auto &cell = cells_[static_cast<std::size_t>(cellY(p.tilt_deg) * columns_ + cellX(p.rotation_deg))];
    const int moved = cell.back();
    cell[static_cast<std::size_t>(slot)] = moved;
    slot_[static_cast<std::size_t>(moved)] = slot;
    cell.pop_back();
    slot_[static_cast<std::size_t>(index)] = -1;
    --remaining_;
}

int NeighbourGrid::nearestRemaining(const hal::TurntablePosition &q) const
{
    if (remaining_ == 0)
        return -1;
    const int cx = cellX(q.rotation_deg), cy = cellY(q.tilt_deg);
    Candidate best{kInfinity, -1};
    const int max_ring = std::max(columns_, rows_);
    for (int ring = 0; ring <= max_ring; ++ring) {
        visitRing(cx, cy, ring, [&](int other) {
            const Candidate c{maxAxisDistanceDeg(q, points_[static_cast<std::size_t>(other)]), other};
            if (c < best)
                best = c;
        });
        const double bound = ringBoundDeg(q, cx, cy, ring);
        if (bound == kInfinity || (best.index >= 0 && best.distance_deg < bound))
            break;
    }
    return best.index;
}

} // namespace starbench
