#include "signals.hpp"

#include <pybind11/pybind11.h>

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

namespace lanecast::python {
namespace {

/// The helper thread of one calling thread, kept while the calling thread lives: a render's
/// OpenMP team and the kernel's per-thread view workspaces belong to the thread that renders,
/// and a new helper per call would build them again (16 ms a render on 2 threads, measured).
/// The destructor ends and joins the helper (when the calling thread exits).
struct Helper {
    std::mutex mutex;
    std::condition_variable wake, ended;
    std::function<void()> job;  ///< the job to run; empty when there is none
    bool done = false, quit = false;
    pid_t pid = getpid();
    std::thread thread;

    void loop() {
        std::unique_lock lock(mutex);
        for (;;) {
            wake.wait(lock, [&] { return quit || job; });
            if (quit) return;
            const std::function<void()> run = std::move(job);
            job = nullptr;
            lock.unlock();
            run();
            lock.lock();
            done = true;
            ended.notify_all();
        }
    }

    ~Helper() {
        {
            const std::lock_guard lock(mutex);
            quit = true;
        }
        wake.notify_all();
        if (thread.joinable()) thread.join();
    }
};

/// The calling thread's helper, started on first use; null when no thread can be started. In a
/// child of fork() the parent's helper does not exist: its state is abandoned (never destroyed:
/// its mutex may be held, its thread cannot be joined) and a new helper is started.
Helper* helper() {
    thread_local std::unique_ptr<Helper> h;
    if (h && h->pid != getpid()) static_cast<void>(h.release());
    if (h) return h.get();
    auto fresh = std::make_unique<Helper>();
    try {
        fresh->thread = std::thread([p = fresh.get()] { p->loop(); });
    } catch (const std::system_error&) {
        return nullptr;
    }
    h = std::move(fresh);
    return h.get();
}

}  // namespace

bool signal_raised() {
    pybind11::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
}

Status run_interruptibly(const std::function<Status(const std::atomic<bool>& stop)>& job) {
    std::atomic<bool> stop{false};
    bool interrupted = false;
    Status status = Status::ok;
    {
        pybind11::gil_scoped_release release;
        Helper* h = helper();
        if (h == nullptr) return job(stop);  // the GIL is re-taken as `release` ends
        std::unique_lock lock(h->mutex);
        h->done = false;
        h->job = [&] { status = job(stop); };
        h->wake.notify_one();
        while (!h->ended.wait_for(lock, std::chrono::milliseconds(kPollMilliseconds), [&] { return h->done; })) {
            if (interrupted) continue;
            lock.unlock();
            if (signal_raised()) interrupted = true, stop = true;
            lock.lock();
        }
    }
    if (interrupted) throw pybind11::error_already_set();
    return status;
}

}  // namespace lanecast::python
