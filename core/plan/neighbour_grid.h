#pragma once

#include "hal/api/turntable.h"

#include <vector>

namespace starbench {

// A uniform grid over table positions for nearest-neighbour queries in the max-axis
// (Chebyshev) distance, the distance that sets a move's time when both axes move at
// once. About two points per cell. Ties are broken by the lower point index, so every
// answer is deterministic.
class NeighbourGrid {
public:
    explicit NeighbourGrid(const std::vector<hal::TurntablePosition> &points);

    // The `k` points nearest to point `index` (itself excluded), nearest first.
    std::vector<int> nearest(int index, int k) const;

    // Removal-aware queries for building a nearest-neighbour tour.
    void remove(int index);
    // The nearest point not removed, or -1 when all are.
    int nearestRemaining(const hal::TurntablePosition &query) const;

private:
    int cellX(double rotation_deg) const;
    int cellY(double tilt_deg) const;
    // Chebyshev distance from `query` to the outside of the block of cells within
    // `ring` of (cx, cy): no point beyond the block is nearer. Infinite once the block
    // covers the grid.
    double ringBoundDeg(const hal::TurntablePosition &query, int cx, int cy, int ring) const;
    template <class Visit> void visitRing(int cx, int cy, int ring, Visit &&visit) const;

    const std::vector<hal::TurntablePosition> &points_;
    double origin_rotation_deg_ = 0.0;
    double origin_tilt_deg_ = 0.0;
    double cell_deg_ = 1.0;
    int columns_ = 1;
    int rows_ = 1;
    std::vector<std::vector<int>> cells_;  // point indices per cell (remaining ones)
    std::vector<int> slot_;                 // where each point sits in its cell, -1 once removed
    int remaining_ = 0;
};

} // namespace starbench
