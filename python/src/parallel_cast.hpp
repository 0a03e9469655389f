#pragma once
/// \file parallel_cast.hpp
/// A ray stream split into contiguous ranges over std::threads (docs/design.md §16): rays are
/// independent and Scene is safe to query from many threads, so every split gives the same
/// bits as one call.
#include <lanecast/packet.hpp>
#include <lanecast/status.hpp>

#include <algorithm>
#include <cstddef>
#include <system_error>
#include <thread>
#include <vector>

namespace lanecast::python {

/// Below this many rays per thread, starting a thread costs more than it saves.
inline constexpr std::size_t kMinRaysPerThread = 16384;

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

/// Calls job(begin, end) → Status over `count` items split into at most `threads` ranges
/// (0 = one per hardware thread), ranges a multiple of the packet size, the calling thread
/// taking the first. Returns the first non-ok status, else ok.
template <class Job>
[[nodiscard]] Status split_over_threads(std::size_t count, unsigned threads, const Job& job) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t most = std::max<std::size_t>(1, count / kMinRaysPerThread);
    const std::size_t parts = std::min<std::size_t>(threads, most);
    if (parts <= 1) return job(std::size_t{0}, count);
    const std::size_t per = (count / parts + kPacketSize - 1) / kPacketSize * kPacketSize;
    std::vector<Status> status(parts, Status::ok);
    std::vector<std::thread> pool;
    pool.reserve(parts - 1);
    for (std::size_t p = 1; p < parts; ++p) {
        const std::size_t begin = std::min(count, p * per), end = p + 1 == parts ? count : std::min(count, begin + per);
        try {
            pool.emplace_back([&, p, begin, end] { status[p] = job(begin, end); });
        } catch (const std::system_error&) {  // no thread to be had: this range on the caller
            status[p] = job(begin, end);
        }
    }
    status[0] = job(std::size_t{0}, std::min(count, per));
    for (auto& t : pool) t.join();
    for (const Status s : status)
        if (s != Status::ok) return s;
    return Status::ok;
}

}  // namespace lanecast::python
