// Thread pool: persistent workers that spin briefly, then sleep, between parallelFors; each
// thread takes jobs from the front of its own share and then steals from the back of others'.
#include "soft/thread_pool.hpp"

#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <stdexcept>

namespace phong::soft {

namespace {

// A frame runs several parallelFors a few microseconds apart (vertex stage, geometry, tiles)
// and a renderer in a loop starts the next frame as soon as the last returns: spinning this
// long before sleeping saves each of them two futex round trips, which a virtual machine
// makes slow (tens of microseconds), at a bounded cost in idle CPU.
constexpr auto kSpin = std::chrono::microseconds(50);

template <class Ready> bool spinUntil(Ready ready) {
    const auto until = std::chrono::steady_clock::now() + kSpin;
    for (unsigned i = 1;; ++i) {
        if (ready()) return true;
        _mm_pause();
        if (i % 64 == 0 && std::chrono::steady_clock::now() > until) return false;
    }
}

std::uint32_t front(std::uint64_t span) { return std::uint32_t(span); }
std::uint32_t back(std::uint64_t span) { return std::uint32_t(span >> 32); }
std::uint64_t spanOf(std::uint64_t front, std::uint64_t back) { return front | back << 32; }

bool takeFront(std::atomic<std::uint64_t>& span, std::size_t& job) {
    std::uint64_t s = span.load(std::memory_order_relaxed);
    while (front(s) < back(s))
        if (span.compare_exchange_weak(s, s + 1, std::memory_order_relaxed)) {
            job = front(s);
            return true;
        }
    return false;
}

bool takeBack(std::atomic<std::uint64_t>& span, std::size_t& job) {
    std::uint64_t s = span.load(std::memory_order_relaxed);
    while (front(s) < back(s))
        if (span.compare_exchange_weak(s, s - (std::uint64_t(1) << 32), std::memory_order_relaxed)) {
            job = back(s) - 1;
            return true;
        }
    return false;
}

} // namespace

ThreadPool::ThreadPool(int threads) : shares_(std::make_unique<Share[]>(std::size_t(std::max(threads, 1)))) {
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

// The thread's own share front to back, then the back of whichever share has most left: a
// thief starts as far as it can from the share's owner, and they meet at its last jobs.
std::size_t ThreadPool::take(int thread) {
    std::size_t job = 0;
    if (takeFront(shares_[std::size_t(thread)].span, job)) return job;
    for (;;) {
        Share* victim = nullptr;
        std::uint32_t most = 0;
        for (int t = 0; t < size(); ++t) {
            std::uint64_t s = shares_[std::size_t(t)].span.load(std::memory_order_relaxed);
            if (front(s) < back(s) && back(s) - front(s) > most)
                most = back(s) - front(s), victim = &shares_[std::size_t(t)];
        }
        if (!victim) return count_;
        if (takeBack(victim->span, job)) return job;
    }
}

void ThreadPool::runJobs(int thread) {
    for (std::size_t i = take(thread); i < count_; i = take(thread)) {
        try {
            (*job_)(i, thread);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
        }
    }
    // Jobs may write with streaming stores (framebuffer.cpp: fillBackground), which are weakly
    // ordered: this makes them visible before the thread reports its jobs done, so that what
    // parallelFor's caller reads afterwards is there. Once per thread, not once per job: a
    // fence waits for every streaming store before it to drain.
    _mm_sfence();
}

// False when the pool is stopping.
bool ThreadPool::waitForWork(std::size_t seen) {
    if (spinUntil([&] { return generation_.load(std::memory_order_acquire) != seen; })) return true;
    std::unique_lock lock(mutex_);
    wake_.wait(lock, [&] { return stop_ || generation_.load(std::memory_order_relaxed) != seen; });
    return !stop_;
}

void ThreadPool::workerLoop(int thread) {
    for (std::size_t seen = 0; waitForWork(seen);) {
        seen = generation_.load(std::memory_order_acquire);
        // Counted first, then the check (both sequentially consistent, as the caller's close
        // and its read of active_ are): either the caller sees this worker counted and waits
        // for it, or the worker sees the call closed and touches none of its state.
        active_.fetch_add(1, std::memory_order_seq_cst);
        if (open_.load(std::memory_order_seq_cst)) {
            if (_mm_getcsr() != mxcsr_) _mm_setcsr(mxcsr_);
            runJobs(thread);
        }
        if (active_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard lock(mutex_); // the caller checks active_ under it before sleeping
            done_.notify_all();
        }
    }
}

void ThreadPool::parallelFor(std::size_t count, const std::function<void(std::size_t, int)>& job) {
    if (count == 0) return;
    if (count >= std::numeric_limits<std::uint32_t>::max()) throw std::length_error("ThreadPool: too many jobs");
    // One job, or no workers: the caller runs it all, and no worker is woken.
    const bool alone = workers_.empty() || count == 1;
    const std::size_t n = alone ? 1 : std::size_t(size());
    {
        std::lock_guard lock(mutex_);
        job_ = &job;
        count_ = count;
        mxcsr_ = _mm_getcsr();
        error_ = nullptr;
        for (std::size_t t = 0; t < std::size_t(size()); ++t)
            shares_[t].span.store(t < n ? spanOf(count * t / n, count * (t + 1) / n) : 0, std::memory_order_relaxed);
        if (!alone) {
            open_.store(true, std::memory_order_seq_cst);
            generation_.fetch_add(1, std::memory_order_release);
        }
    }
    if (!alone) wake_.notify_all();
    runJobs(0); // returns once every job is taken (the caller steals what no worker took)
    if (!alone) {
        open_.store(false, std::memory_order_seq_cst);
        if (!spinUntil([&] { return active_.load(std::memory_order_seq_cst) == 0; })) {
            std::unique_lock lock(mutex_);
            done_.wait(lock, [&] { return active_.load(std::memory_order_acquire) == 0; });
        }
    }
    job_ = nullptr;
    if (error_) std::rethrow_exception(error_);
}

} // namespace phong::soft
