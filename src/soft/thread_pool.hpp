// Thread pool: consumes a count of independent jobs; runs them on RenderOptions::threads
// threads (the caller included), each job exactly once. Each thread starts at the front of
// its own contiguous share of the indices and, when that is done, takes jobs from the back
// of the share with the most left (work stealing), so that threads work far apart: two
// threads writing neighbouring tiles of one image slow each other down by a third (the
// thread-scaling notes in docs/design-notes.md). Which thread runs a job never changes what
// the job writes, so every stage that uses it produces byte-identical output for any
// thread count.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace phong::soft {

class ThreadPool {
public:
    explicit ThreadPool(int threads); // threads ≥ 1: the caller plus threads − 1 workers
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    int size() const { return int(workers_.size()) + 1; }

    // Calls job(index, thread) for every index in [0, count); thread ∈ [0, size()) names the
    // caller's scratch space. Returns when all are done; rethrows the first exception. The
    // workers run the jobs in the caller's floating-point mode (MXCSR: rounding, and whether
    // denormals are flushed), so that which thread runs a job cannot change what it computes.
    void parallelFor(std::size_t count, const std::function<void(std::size_t, int)>& job);

private:
    // One thread's share: the jobs [front, back) not taken yet, as front | back << 32 so
    // that the owner (front) and thieves (back) take jobs with one compare-and-swap.
    struct alignas(64) Share {
        std::atomic<std::uint64_t> span{0};
    };

    void workerLoop(int thread);
    void runJobs(int thread);
    std::size_t take(int thread); // a job index, or count_ when none is left
    bool waitForWork(std::size_t seen);

    std::vector<std::thread> workers_;
    std::unique_ptr<Share[]> shares_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t, int)>* job_ = nullptr;
    std::size_t count_ = 0;
    unsigned mxcsr_ = 0;                     // the caller's floating-point mode, for the workers
    std::atomic<std::size_t> generation_{0}; // bumped (under mutex_) when a parallelFor starts
    // A worker joins a parallelFor only while it is open, and the caller, once it has taken the
    // last job, closes it and waits for the workers that joined: not for one still waking up
    // (a futex wake-up takes tens of microseconds in a virtual machine), which then joins
    // nothing. active_ counts the workers that joined, or are checking whether they may.
    std::atomic<bool> open_{false};
    std::atomic<int> active_{0};
    bool stop_ = false;
    std::exception_ptr error_;
};

} // namespace phong::soft
