// The thread pool: every job runs exactly once on a valid thread, whatever the thread count
// and job costs; a thread stuck in one job does not hold back the rest of its share (the
// others steal it); the first exception comes back after all jobs ran; parallelFors in quick
// succession (the spin-then-sleep hand-over) lose no job and no wake-up; every job runs in the
// caller's floating-point mode.
#include "soft/thread_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <immintrin.h>
#include <stdexcept>
#include <thread>
#include <vector>

namespace phong::soft {
namespace {

TEST(ThreadPool, EveryJobRunsExactlyOnceOnAValidThread) {
    for (int threads : {1, 2, 3, 7})
        for (std::size_t count : {1u, 2u, 5u, 7u, 1000u}) {
            ThreadPool pool(threads);
            std::vector<std::atomic<int>> runs(count);
            std::atomic<bool> badThread{false};
            pool.parallelFor(count, [&](std::size_t i, int thread) {
                if (thread < 0 || thread >= threads) badThread = true;
                if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(200)); // uneven costs
                ++runs[i];
            });
            EXPECT_FALSE(badThread);
            for (std::size_t i = 0; i < count; ++i)
                ASSERT_EQ(runs[i], 1) << threads << " threads, job " << i << " of " << count;
        }
}

// Shares of 2 threads: [0, 2) and [2, 4). Job 0 waits for jobs 1, 2 and 3, so job 1 can only
// run if the other thread takes it from the back of thread 0's share.
TEST(ThreadPool, AThreadStuckInAJobHasTheRestOfItsShareStolen) {
    ThreadPool pool(2);
    std::atomic<int> others{0};
    std::atomic<bool> timedOut{false};
    pool.parallelFor(4, [&](std::size_t i, int) {
        if (i != 0) {
            ++others;
            return;
        }
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (others < 3 && !timedOut) {
            if (std::chrono::steady_clock::now() > until) timedOut = true;
            std::this_thread::yield();
        }
    });
    EXPECT_FALSE(timedOut) << "job 1 was left to the thread blocked in job 0";
    EXPECT_EQ(others, 3);
}

TEST(ThreadPool, TheFirstExceptionComesBackAfterEveryJobRan) {
    ThreadPool pool(3);
    std::atomic<int> ran{0};
    auto run = [&] {
        pool.parallelFor(50, [&](std::size_t i, int) {
            ++ran;
            if (i % 10 == 3) throw std::runtime_error("job failed");
        });
    };
    EXPECT_THROW(run(), std::runtime_error);
    EXPECT_EQ(ran, 50);
    ran = 0;
    pool.parallelFor(4, [&](std::size_t, int) { ++ran; }); // the pool still works
    EXPECT_EQ(ran, 4);
}

// Back to back and with pauses longer than the workers' spin, so that both hand-overs (a
// spinning worker, a sleeping one) are taken many times.
TEST(ThreadPool, ManyParallelForsInARowLoseNoJob) {
    ThreadPool pool(3);
    std::atomic<std::size_t> sum{0};
    std::size_t expected = 0;
    for (int round = 0; round < 3000; ++round) {
        const std::size_t count = std::size_t(round % 5);
        pool.parallelFor(count, [&](std::size_t i, int) { sum += i + 1; });
        expected += count * (count + 1) / 2;
        if (round % 100 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
    EXPECT_EQ(sum, expected);
}

} // namespace

// Workers take the caller's MXCSR for each parallelFor (the soft renderer's FrameFloatMode), and
// a later call's mode replaces an earlier one's.
TEST(ThreadPool, JobsRunInTheCallersFloatingPointMode) {
    const unsigned before = _mm_getcsr();
    ThreadPool pool(3);
    for (unsigned mode : {0x1F80u | 0x8040u, 0x1F80u | 0x6000u, 0x1F80u}) {
        std::vector<unsigned> seen(64, 0);
        _mm_setcsr(mode);
        pool.parallelFor(seen.size(), [&](std::size_t i, int) {
            std::this_thread::sleep_for(std::chrono::microseconds(100)); // every thread gets some
            seen[i] = _mm_getcsr();
        });
        _mm_setcsr(before);
        for (std::size_t i = 0; i < seen.size(); ++i) ASSERT_EQ(seen[i], mode) << "job " << i;
    }
}

} // namespace phong::soft
