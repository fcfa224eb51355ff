#include "hal/sim/sim_clock.h"

#include <algorithm>
#include <thread>

namespace starbench::hal::sim {

SimClock::SimClock(ClockMode mode) : mode_(mode), start_(std::chrono::steady_clock::now()) {}

double SimClock::nowS() const
{
    if (mode_ == ClockMode::Virtual)
        return virtual_now_s_;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void SimClock::pass(double duration_s)
{
    if (duration_s <= 0.0)
        return;
    if (mode_ == ClockMode::Virtual)
        virtual_now_s_ += duration_s;
    else
        std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
}

void SimClock::advanceTo(double time_s)
{
    if (mode_ == ClockMode::Virtual)
        virtual_now_s_ = std::max(virtual_now_s_, time_s);
}

} // namespace starbench::hal::sim
