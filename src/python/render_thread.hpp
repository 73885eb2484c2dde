// RenderThread: one thread of its own on which every call of a gl Renderer runs — created,
// drawn with and destroyed there. An EGL context is current on one thread at a time, and Python
// code creates a Renderer on one thread and draws with it on others (thread pools, Dask
// workers); handing each call to the renderer's own thread makes that work. Consumes callables;
// produces their results (or rethrows their exceptions) on the calling thread.
#pragma once

#include <condition_variable>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

namespace phong::python {

class RenderThread {
  public:
    RenderThread() : thread_([this] { loop(); }) {}
    ~RenderThread() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        thread_.join();
    }
    RenderThread(const RenderThread&) = delete;
    RenderThread& operator=(const RenderThread&) = delete;

    // Runs `f` on the thread and waits for it; one call at a time (callers hold their own lock).
    template <class F> auto run(F f) -> decltype(f()) {
        auto task = std::make_shared<std::packaged_task<decltype(f())()>>(std::move(f));
        auto result = task->get_future();
        {
            std::lock_guard<std::mutex> lock(mutex_);
            job_ = [task] { (*task)(); };
        }
        wake_.notify_all();
        return result.get();
    }

  private:
    void loop() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            wake_.wait(lock, [this] { return stopping_ || job_; });
            if (!job_) return; // stopping, nothing left to run
            std::function<void()> job = std::move(job_);
            job_ = nullptr;
            lock.unlock();
            job();
            lock.lock();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::function<void()> job_;
    bool stopping_ = false;
    std::thread thread_; // last: started once the members above exist
};

} // namespace phong::python
