#include "signals.hpp"

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>

namespace lanecast::python {

bool signal_raised() {
    pybind11::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
}

Status run_interruptibly(const std::function<Status(const std::atomic<bool>& stop)>& job) {
    std::atomic<bool> stop{false};
    std::mutex mutex;
    std::condition_variable ended;
    bool done = false, interrupted = false;
    Status status = Status::ok;
    {
        pybind11::gil_scoped_release release;
        std::thread helper;
        try {
            helper = std::thread([&] {
                const Status s = job(stop);
                const std::lock_guard lock(mutex);
                status = s, done = true;
                ended.notify_one();
            });
        } catch (const std::system_error&) {
            return job(stop);  // the GIL is re-taken as `release` ends
        }
        for (std::unique_lock lock(mutex); !ended.wait_for(lock, std::chrono::milliseconds(kPollMilliseconds), [&] { return done; });) {
            if (interrupted) continue;
            lock.unlock();
            if (signal_raised()) interrupted = true, stop = true;
            lock.lock();
        }
        helper.join();
    }
    if (interrupted) throw pybind11::error_already_set();
    return status;
}

}  // namespace lanecast::python
