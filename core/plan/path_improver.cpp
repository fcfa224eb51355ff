#include "core/plan/path_improver.h"

#include "core/plan/move_time.h"

#include <algorithm>
#include <cmath>

namespace starbench {
namespace {

// Gains below this (seconds) are rounding, not improvement; it also stops cycling.
constexpr double kMinGainS = 1e-9;

} // namespace

PathImprover::PathImprover(const std::vector<hal::TurntablePosition> &nodes, MotionProfile profile,
                           std::vector<std::vector<int>> neighbours, std::vector<int> path)
    : nodes_(nodes), speed_(profile.max_speed_deg_s), acceleration_(profile.acceleration_deg_s2),
      ramp_distance_deg_(speed_ * speed_ / acceleration_), neighbours_(std::move(neighbours)),
      path_(std::move(path)), position_(nodes.size(), 0), last_(static_cast<int>(path_.size()) - 1),
      queued_(nodes.size(), 0)
{
    for (std::size_t p = 0; p < path_.size(); ++p)
        position_[static_cast<std::size_t>(path_[p])] = static_cast<int>(p);
}

double PathImprover::cost(int a, int b) const
{
    if (a == kNone || b == kNone)
        return 0.0;
    // axisMoveTimeS without its checks: this is the inner loop.
    const double d = maxAxisDistanceDeg(nodes_[static_cast<std::size_t>(a)], nodes_[static_cast<std::size_t>(b)]);
    return d <= ramp_distance_deg_ ? 2.0 * std::sqrt(d / acceleration_) : d / speed_ + speed_ / acceleration_;
}

void PathImprover::enqueue(int node)
{
    if (node == kNone || queued_[static_cast<std::size_t>(node)])
        return;
    queued_[static_cast<std::size_t>(node)] = 1;
    queue_.push_back(node);
}

void PathImprover::run(long long max_moves)
{
    for (int node : path_)
        enqueue(node);
    long long moves = 0;
    while (!queue_.empty() && moves < max_moves) {
        const int node = queue_.front();
        queue_.pop_front();
        queued_[static_cast<std::size_t>(node)] = 0;
        if (improveTwoOpt(node) || improveOrOpt(node)) {
            ++moves;
            enqueue(node);
        }
    }
}

bool PathImprover::improveTwoOpt(int node)
{
    // Move (lo, hi): drop the edges after positions lo and hi, reverse lo+1..hi, so the
    // new edges are (at(lo), at(hi)) and (at(lo + 1), at(hi + 1)).
    const auto gainOf = [this](int lo, int hi) {
        return edgeAfter(lo) + edgeAfter(hi) - cost(at(lo), at(hi)) - cost(at(lo + 1), at(hi + 1));
    };
    const int i = position_[static_cast<std::size_t>(node)];
    double best_gain = kMinGainS;
    int best_lo = -1, best_hi = -1;
    const auto &candidates = neighbours_[static_cast<std::size_t>(node)];
    if (i < last_) {  // new edge (node, c) replaces (node, successor)
        const double current = edgeAfter(i);
        for (int c : candidates) {
            if (current - cost(node, c) <= kMinGainS)
                break;
            const int j = position_[static_cast<std::size_t>(c)];
            if (j == i + 1 || j == i - 1)
                continue;
            const int lo = std::min(i, j), hi = std::max(i, j);
            if (const double gain = gainOf(lo, hi); gain > best_gain) {
                best_gain = gain;
                best_lo = lo;
                best_hi = hi;
            }
        }
    }
    if (i >= 1) {  // new edge (c, node) replaces (predecessor, node)
        const double current = edgeAfter(i - 1);
        for (int c : candidates) {
            if (current - cost(node, c) <= kMinGainS)
                break;
            const int j = position_[static_cast<std::size_t>(c)];
            if (j < 1 || j == i + 1 || j == i - 1)
                continue;
            const int lo = std::min(i, j) - 1, hi = std::max(i, j) - 1;
            if (const double gain = gainOf(lo, hi); gain > best_gain) {
                best_gain = gain;
                best_lo = lo;
                best_hi = hi;
            }
        }
    }
    if (best_lo < 0)
        return false;
    const int ends[] = {at(best_lo), at(best_lo + 1), at(best_hi), at(best_hi + 1)};
    reverse(best_lo + 1, best_hi);
    for (int n : ends)
        enqueue(n);
    return true;
}

bool PathImprover::improveOrOpt(int node)
{
    const int s = position_[static_cast<std::size_t>(node)];
    if (s < 1)
        return false;  // the start stays first
    double best_gain = kMinGainS;
    int best_e = -1, best_after = -1;
    bool best_reversed = false;
    int touched[6] = {kNone, kNone, kNone, kNone, kNone, kNone};
    for (int length = 1; length <= 3; ++length) {
        const int e = s + length - 1;
        if (e > last_)
            break;
        const int prev = at(s - 1), next = at(e + 1), first = node, last = at(e);
        const double removal_gain = cost(prev, first) + cost(last, next) - cost(prev, next);
        if (removal_gain <= kMinGainS)
            continue;
        for (int end : {first, last}) {
            const int other = end == first ? last : first;
            for (int c : neighbours_[static_cast<std::size_t>(end)]) {
                const double to_c = cost(end, c);
                if (to_c >= removal_gain - kMinGainS)
                    break;
                const int cp = position_[static_cast<std::size_t>(c)];
                if (cp >= s && cp <= e)
                    continue;
                if (cp != s - 1) {  // c, end .. other, w
                    const int w = at(cp + 1);
                    const double gain = removal_gain - (to_c + cost(other, w) - cost(c, w));
                    if (gain > best_gain) {
                        best_gain = gain;
                        best_e = e;
                        best_after = cp;
                        best_reversed = end != first;
                        const int t[6] = {prev, next, first, last, c, w};
                        std::copy(std::begin(t), std::end(t), touched);
                    }
                }
                if (cp >= 1 && cp != e + 1) {  // u, other .. end, c
                    const int u = at(cp - 1);
                    const double gain = removal_gain - (cost(u, other) + to_c - cost(u, c));
                    if (gain > best_gain) {
                        best_gain = gain;
                        best_e = e;
                        best_after = cp - 1;
                        best_reversed = end != last;
                        const int t[6] = {prev, next, first, last, u, c};
                        std::copy(std::begin(t), std::end(t), touched);
                    }
                }
            }
            if (length == 1)
                break;  // one node: both ends are the same
        }
    }
    if (best_e < 0)
        return false;
    moveSegment(s, best_e, best_after, best_reversed);
    for (int n : touched)
        enqueue(n);
    return true;
}

void PathImprover::reverse(int from_position, int to_position)
{
    std::reverse(path_.begin() + from_position, path_.begin() + to_position + 1);
    for (int p = from_position; p <= to_position; ++p)
        position_[static_cast<std::size_t>(path_[static_cast<std::size_t>(p)])] = p;
}

void PathImprover::moveSegment(int first_position, int last_position, int after_position, bool reversed)
{
    const int length = last_position - first_position + 1;
    std::vector<int> segment(path_.begin() + first_position, path_.begin() + last_position + 1);
    if (reversed)
        std::reverse(segment.begin(), segment.end());
    int lo = 0, hi = 0;
    if (after_position > last_position) {
        for (int k = last_position + 1; k <= after_position; ++k)
            path_[static_cast<std::size_t>(k - length)] = path_[static_cast<std::size_t>(k)];
        std::copy(segment.begin(), segment.end(), path_.begin() + (after_position - length + 1));
        lo = first_position;
        hi = after_position;
    } else {
        for (int k = first_position - 1; k > after_position; --k)
            path_[static_cast<std::size_t>(k + length)] = path_[static_cast<std::size_t>(k)];
        std::copy(segment.begin(), segment.end(), path_.begin() + (after_position + 1));
        lo = after_position + 1;
        hi = last_position;
    }
    for (int p = lo; p <= hi; ++p)
        position_[static_cast<std::size_t>(path_[static_cast<std::size_t>(p)])] = p;
}

} // namespace starbench
