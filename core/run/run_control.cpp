#include "core/run/runner.h"

namespace starbench {

void RunControl::requestPause()
{
    std::lock_guard lock(mutex_);
    pause_ = true;
    changed_.notify_all();
}

void RunControl::resume()
{
    std::lock_guard lock(mutex_);
    pause_ = false;
    changed_.notify_all();
}

void RunControl::requestAbort()
{
    std::lock_guard lock(mutex_);
    abort_ = true;
    changed_.notify_all();
}

bool RunControl::waitWhilePaused()
{
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return !pause_.load() || abort_.load(); });
    return !abort_.load();
}

} // namespace starbench
