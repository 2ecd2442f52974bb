// The engine's work queue: every item once, the first error surfaces with its message,
// and a stop request from the calling thread ends the run with Cancelled.

#include "dv/core/error.h"
#include "dv/core/parallel.h"
#include "dv/core/progress.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace dv;

TEST(ParallelFor, RunsEveryItemOnceOnEveryThreadCount)
{
    for (int threads : {0, 1, 2, 7}) {
        std::vector<std::atomic<int>> runs(100);
        parallelFor(runs.size(), threads, [&](std::size_t i, const std::atomic<bool> &) { ++runs[i]; });
        for (std::size_t i = 0; i < runs.size(); ++i)
            EXPECT_EQ(runs[i].load(), 1) << "item " << i << ", " << threads << " threads";
    }
    parallelFor(0, 2, [](std::size_t, const std::atomic<bool> &) { FAIL() << "no item to run"; });
}

namespace {

// Waits for `stop`, at most a few seconds (a bounded wait, so a broken queue fails the
// test instead of hanging it). True when stop came.
bool waitForStop(const std::atomic<bool> &stop)
{
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (!stop && std::chrono::steady_clock::now() < until)
        std::this_thread::yield();
    return stop;
}

} // namespace

TEST(ParallelFor, TheFirstErrorStopsTheRunAndKeepsItsMessage)
{
    std::atomic<int> ran{0};
    std::atomic<int> sawStop{0};
    try {
        parallelFor(1000, 2, [&](std::size_t i, const std::atomic<bool> &stop) {
            ++ran;
            if (i == 3)
                throw std::runtime_error("clip-0003.mp4: cannot be read");
            if (i > 3)
                sawStop += waitForStop(stop);
        });
        FAIL() << "no error came back";
    } catch (const Error &e) {
        EXPECT_STREQ(e.what(), "clip-0003.mp4: cannot be read");
    }
    // The other worker saw the stop in its item and took no further ones.
    EXPECT_LE(sawStop.load(), 1);
    EXPECT_LE(ran.load(), 5);
}

TEST(ParallelFor, AStopRequestCancelsAndLongItemsSeeIt)
{
    std::atomic<int> started{0};
    std::atomic<int> sawStop{0};
    bool cancelled = false;
    try {
        parallelFor(
            100, 2,
            [&](std::size_t, const std::atomic<bool> &stop) {
                ++started;
                sawStop += waitForStop(stop); // a long item that checks `stop`
            },
            [&](std::size_t) { return started == 0; }); // stop once work is under way
    } catch (const Cancelled &) {
        cancelled = true;
    }
    EXPECT_TRUE(cancelled);
    EXPECT_GE(sawStop.load(), 1);
    EXPECT_EQ(sawStop.load(), started.load());
    EXPECT_LE(started.load(), 2); // no new items after the stop
}
