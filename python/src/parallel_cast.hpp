#pragma once
/// \file parallel_cast.hpp
/// A ray stream cast in chunks over std::threads, interruptibly (docs/design.md §16): rays are
/// independent and Scene is safe to query from many threads, so every split gives the same
/// bits as one call. Threads take chunks of kChunkRays rays in turn; between two of its chunks
/// the calling thread re-takes the GIL to run Python's signal handlers (PyErr_CheckSignals), so
/// Ctrl-C stops the cast within about one chunk's time.
#include "signals.hpp"

#include <lanecast/packet.hpp>
#include <lanecast/status.hpp>

#include <pybind11/pybind11.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <system_error>
#include <thread>
#include <vector>

namespace lanecast::python {

/// Below this many rays per thread, starting a thread costs more than it saves.
inline constexpr std::size_t kMinRaysPerThread = 16384;

/// Rays per chunk: a few milliseconds of casting in usual scenes (a multiple of the packet size).
inline constexpr std::size_t kChunkRays = 16384;
static_assert(kChunkRays % kPacketSize == 0);

/// The rays [begin, end) of `s`.
template <class T>
[[nodiscard]] RayStream<T> slice(const RayStream<T>& s, std::size_t begin, std::size_t end) noexcept {
    RayStream<T> out = s;
    out.origin += begin * s.stride;
    out.direction += begin * s.stride;
    if (out.tmin) out.tmin += begin * s.interval_stride;
    if (out.tmax) out.tmax += begin * s.interval_stride;
    out.count = end - begin;
    return out;
}

/// Calls job(begin, end) → Status for consecutive chunks covering [0, count) on at most
/// `threads` threads (0 = one per hardware thread; one when there are few rays; the caller alone
/// when none can be started). Called with the GIL held; releases it while the job runs. Returns
/// the first non-ok status (the other chunks then stop). When a signal handler raises (Ctrl-C:
/// KeyboardInterrupt), the chunks not yet started are skipped, the threads are joined and
/// py::error_already_set is thrown: the outputs are then partly written.
template <class Job>
[[nodiscard]] Status cast_in_chunks(std::size_t count, unsigned threads, const Job& job) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t parts = std::min<std::size_t>(threads, std::max<std::size_t>(1, count / kMinRaysPerThread));
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::vector<Status> status(parts, Status::ok);
    bool interrupted = false;
    auto work = [&](std::size_t part, bool caller) {
        while (!stop.load(std::memory_order_relaxed)) {
            const std::size_t begin = next.fetch_add(kChunkRays);
            if (begin >= count) return;
            const Status s = job(begin, std::min(count, begin + kChunkRays));
            if (s != Status::ok) status[part] = s, stop = true;
            if (caller && signal_raised()) interrupted = true, stop = true;
        }
    };
    {
        pybind11::gil_scoped_release release;
        std::vector<std::thread> pool;
        pool.reserve(parts - 1);
        for (std::size_t p = 1; p < parts; ++p) {
            try {
                pool.emplace_back(work, p, false);
            } catch (const std::system_error&) {  // no thread to be had: the others take its chunks
                break;
            }
        }
        work(0, true);
        for (auto& t : pool) t.join();
    }
    if (interrupted) throw pybind11::error_already_set();
    for (const Status s : status)
        if (s != Status::ok) return s;
    return Status::ok;
}

}  // namespace lanecast::python
