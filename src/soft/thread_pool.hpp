// Thread pool: consumes a count of independent jobs; runs them on RenderOptions::threads
// threads (the caller included), each job exactly once, handed out by an atomic counter.
// Which thread runs a job never changes what the job writes, so every stage that uses it
// produces byte-identical output for any thread count.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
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
    // caller's scratch space. Returns when all are done; rethrows the first exception.
    void parallelFor(std::size_t count, const std::function<void(std::size_t, int)>& job);

private:
    void workerLoop(int thread);
    void runJobs(int thread);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t, int)>* job_ = nullptr;
    std::size_t count_ = 0;
    std::size_t next_ = 0; // the next job; set under mutex_, then taken with atomic_ref
    std::size_t generation_ = 0;
    int busy_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

} // namespace phong::soft
