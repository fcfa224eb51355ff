#include "core/run/runner.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace starbench {
namespace {

TEST(RunControl, PauseBlocksUntilResumedAndAbortReleases)
{
    RunControl control;
    EXPECT_TRUE(control.waitWhilePaused());
    control.requestPause();
    std::atomic<bool> released{false};
    std::thread waiter([&] {
        EXPECT_TRUE(control.waitWhilePaused());
        released = true;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_FALSE(released.load());
    control.resume();
    waiter.join();
    EXPECT_TRUE(released.load());

    control.requestPause();
    std::thread aborted([&] { EXPECT_FALSE(control.waitWhilePaused()); });
    control.requestAbort();
    aborted.join();
    EXPECT_TRUE(control.abortRequested());
}

} // namespace
} // namespace starbench
