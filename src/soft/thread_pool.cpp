// Thread pool: persistent workers that sleep between frames and share one job counter.
#include "soft/thread_pool.hpp"

#include <atomic>

namespace phong::soft {

namespace {
// The shared counter: a plain size_t updated through std::atomic_ref so the pool stays movable-free.
std::size_t takeNext(std::size_t& next) { return std::atomic_ref<std::size_t>(next).fetch_add(1); }
} // namespace

ThreadPool::ThreadPool(int threads) {
    for (int t = 1; t < threads; ++t) workers_.emplace_back([this, t] { workerLoop(t); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
}

void ThreadPool::runJobs(int thread) {
    for (std::size_t i = takeNext(next_); i < count_; i = takeNext(next_)) {
        try {
            (*job_)(i, thread);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
        }
    }
}

void ThreadPool::workerLoop(int thread) {
    std::size_t seen = 0;
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
        }
        runJobs(thread);
        std::lock_guard lock(mutex_);
        if (--busy_ == 0) done_.notify_all();
    }
}

void ThreadPool::parallelFor(std::size_t count, const std::function<void(std::size_t, int)>& job) {
    if (count == 0) return;
    {
        std::lock_guard lock(mutex_);
        job_ = &job;
        count_ = count;
        next_ = 0;
        error_ = nullptr;
        busy_ = int(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    runJobs(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    job_ = nullptr;
    if (error_) std::rethrow_exception(error_);
}

} // namespace phong::soft
