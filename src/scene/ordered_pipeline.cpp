// Parallel work with an in-order reduction (see ordered_pipeline.hpp). The thread that finishes
// producing a job takes the consumer's role if it is free and consumes every job that is ready
// in order; the flag and the ready marks change under one mutex, so no ready job is left behind.

#include "scene/ordered_pipeline.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace phong {
namespace {

class Pipeline {
  public:
    Pipeline(std::size_t count, std::size_t window, const std::function<void(std::size_t)>& produce,
             const std::function<void(std::size_t)>& consume)
        : count_(count), window_(std::max<std::size_t>(window, 1)), produce_(produce), consume_(consume),
          ready_(count, 0) {}

    void work() {
        std::size_t k = 0;
        while (claim(k)) {
            if (!run(produce_, k)) return;
            std::unique_lock lock(mutex_);
            ready_[k] = 1;
            if (consuming_) continue;
            consuming_ = true;
            while (!stop_ && consumed_ < count_ && ready_[consumed_]) {
                std::size_t next = consumed_;
                lock.unlock();
                bool ok = run(consume_, next);
                lock.lock();
                if (!ok) break;
                ++consumed_;
                wake_.notify_all();
            }
            consuming_ = false;
        }
    }

    void rethrow() {
        if (error_) std::rethrow_exception(error_);
    }

  private:
    bool claim(std::size_t& k) {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stop_ || next_ >= count_ || next_ < consumed_ + window_; });
        if (stop_ || next_ >= count_) return false;
        k = next_++;
        return true;
    }

    bool run(const std::function<void(std::size_t)>& step, std::size_t k) {
        try {
            step(k);
            return true;
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            stop_ = true;
            wake_.notify_all();
            return false;
        }
    }

    const std::size_t count_, window_;
    const std::function<void(std::size_t)>&produce_, &consume_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<char> ready_;
    std::size_t next_ = 0, consumed_ = 0;
    bool consuming_ = false, stop_ = false;
    std::exception_ptr error_;
};

} // namespace

void orderedPipeline(std::size_t count, int threads, std::size_t window,
                     const std::function<void(std::size_t)>& produce, const std::function<void(std::size_t)>& consume) {
    Pipeline pipeline(count, window, produce, consume);
    std::size_t helpers = std::min<std::size_t>(std::size_t(std::max(threads, 1)), count);
    std::vector<std::thread> workers; // (std::thread: emscripten's libc++ has no jthread)
    for (std::size_t i = 1; i < helpers; ++i) {
        try {
            workers.emplace_back([&] { pipeline.work(); });
        } catch (const std::system_error&) { // no thread to be had (a WebAssembly build): fewer do it all
            break;
        }
    }
    pipeline.work();
    for (std::thread& worker : workers) worker.join();
    pipeline.rethrow();
}

int loaderThreads(int threads) {
    if (threads > 0) return threads;
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

} // namespace phong
