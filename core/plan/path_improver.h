#pragma once

#include "hal/api/turntable.h"

#include <deque>
#include <vector>

namespace starbench {

struct MotionProfile {
    double max_speed_deg_s = 10.0;
    double acceleration_deg_s2 = 20.0;
};

// Local search on an open path whose first node is fixed (the table's start): 2-opt
// (reverse a stretch) and Or-opt (move a run of 1-3 nodes elsewhere, either way round),
// each tried only towards a node's candidate neighbours. Nodes whose edges changed are
// queued again ("don't look bits"); the search ends when the queue is empty or after
// `max_moves` improving moves. Cost of an edge: the trapezoidal move time.
class PathImprover {
public:
    PathImprover(const std::vector<hal::TurntablePosition> &nodes, MotionProfile profile,
                 std::vector<std::vector<int>> neighbours, std::vector<int> path);

    void run(long long max_moves);
    const std::vector<int> &path() const { return path_; }

private:
    static constexpr int kNone = -1;

    double cost(int a, int b) const;
    // The node at `position`, kNone past the end (the open path's missing last edge).
    int at(int position) const
    {
        return position >= 0 && position <= last_ ? path_[static_cast<std::size_t>(position)] : kNone;
    }
    double edgeAfter(int position) const { return cost(at(position), at(position + 1)); }
    bool improveTwoOpt(int node);
    bool improveOrOpt(int node);
    void reverse(int from_position, int to_position);
    void moveSegment(int first_position, int last_position, int after_position, bool reversed);
    void enqueue(int node);

    const std::vector<hal::TurntablePosition> &nodes_;
    double speed_;
    double acceleration_;
    double ramp_distance_deg_;
    std::vector<std::vector<int>> neighbours_;
    std::vector<int> path_;
    std::vector<int> position_;
    int last_;  // position of the path's last node
    std::deque<int> queue_;
    std::vector<char> queued_;
};

} // namespace starbench
