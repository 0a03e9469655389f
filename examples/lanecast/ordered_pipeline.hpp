#pragma once
/// \file ordered_pipeline.hpp
/// Streams work through `threads` workers with bounded memory and ordered output: each worker
/// owns one Chunk (its buffers are reused, so nothing grows with the input), takes the next
/// input under one lock, processes it while the others read, process or write, and writes
/// its result when every earlier chunk has been written. Memory is `threads` chunks at most.
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace lanecast::cli {

/// `read(chunk)` fills a chunk, in input order (called under the read lock), and returns
/// false at the end of the input; `process(chunk)` runs concurrently; `write(chunk)` is
/// called in input order and returns an error message to stop the whole run. The first
/// error in input order is returned. A read error is reported by `read` storing it in the
/// chunk for `process`/`write` to return, after which `read` must keep returning false.
template <class Chunk, class Read, class Process, class Write>
std::optional<std::string> run_ordered(int threads, Read read, Process process, Write write) {
    std::mutex read_lock, write_lock;
    std::condition_variable turn;
    std::size_t next_read = 0, next_write = 0;
    bool stopped = false, input_done = false;
    std::optional<std::string> error;

    auto worker = [&] {
        Chunk chunk;
        for (;;) {
            std::size_t index = 0;
            {
                std::lock_guard lock(read_lock);
                if (input_done || !read(chunk)) {
                    input_done = true;
                    return;
                }
                index = next_read++;
            }
            {
                std::lock_guard lock(write_lock);
                if (stopped) return;
            }
            std::optional<std::string> err;
            try {
                process(chunk);
            } catch (const std::exception& e) {  // std::bad_alloc: stop cleanly, never terminate
                err = std::string("out of memory: ") + e.what();
            }
            std::unique_lock lock(write_lock);
            turn.wait(lock, [&] { return stopped || next_write == index; });
            if (stopped) return;
            if (!err) err = write(chunk);
            if (err) {
                error = std::move(err);
                stopped = true;
            }
            ++next_write;
            turn.notify_all();
            if (stopped) return;
        }
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    return error;
}

}  // namespace lanecast::cli
