#pragma once
/// \file ordered_pipeline.hpp
/// Streams work through `threads` workers with bounded memory and ordered output: each worker
/// owns one Chunk (its buffers are reused, so nothing grows with the input), takes the next
/// input under one lock, processes it while the others read, process or write, and writes
/// its result when every earlier chunk has been written. Memory is `threads` chunks at most.
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <new>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace lanecast::cli {

/// How many workers a run has: `count` (>= 1), the calling thread included. When not all
/// of them can be started (std::thread throws: RLIMIT_NPROC, no memory for a stack), an
/// `exact` count is an error ("cast: cannot start 4 threads (1 could be started): REASON")
/// and the run reads nothing; otherwise it runs on the workers that could be started.
struct Workers {
    int count = 1;
    bool exact = false;
};

/// `read(chunk)` fills a chunk, in input order (called under the read lock), and returns
/// false at the end of the input; `process(chunk)` runs concurrently; `write(chunk)` is
/// called in input order and returns an error message to stop the whole run. The first
/// error in input order is returned. A read error is reported by `read` storing it in the
/// chunk for `process`/`write` to return, after which `read` must keep returning false.
/// std::bad_alloc from `read` or `process` stops the run with "cast: out of memory ..." in its
/// turn; the callbacks catch their own first to name what they were doing. The run's own errors
/// start with "cast: ".
template <class Chunk, class Read, class Process, class Write>
std::optional<std::string> run_ordered(Workers workers, Read read, Process process, Write write) {
    std::mutex read_lock, write_lock;
    std::condition_variable turn;
    std::size_t next_read = 0, next_write = 0;
    bool started = false, stopped = false, input_done = false;
    std::optional<std::string> error;

    auto worker = [&] {
        {
            std::unique_lock lock(write_lock);  // no input is read before every worker runs
            turn.wait(lock, [&] { return started || stopped; });
            if (stopped) return;
        }
        Chunk chunk;
        for (;;) {
            std::size_t index = 0;
            std::optional<std::string> err;
            {
                std::lock_guard lock(read_lock);
                bool more = false;
                try {
                    more = !input_done && read(chunk);
                } catch (const std::bad_alloc&) {  // the input ends here, reported in its turn
                    more = true, input_done = true, err = "cast: out of memory reading the input";
                }
                if (!more) {
                    input_done = true;
                    return;
                }
                index = next_read++;
            }
            {
                std::lock_guard lock(write_lock);
                if (stopped) return;
            }
            try {
                if (!err) process(chunk);
            } catch (const std::bad_alloc&) {  // stop cleanly, never terminate
                err = "cast: out of memory";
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
    pool.reserve(std::size_t(workers.count > 1 ? workers.count - 1 : 0));
    try {
        for (int i = 1; i < workers.count; ++i) pool.emplace_back(worker);
    } catch (const std::system_error& e) {
        if (workers.exact)
            error = "cast: cannot start " + std::to_string(workers.count) + " threads (" +
                    std::to_string(pool.size() + 1) + " could be started): " + e.code().message();
    }
    {
        std::lock_guard lock(write_lock);
        (error ? stopped : started) = true;
    }
    turn.notify_all();
    if (!error) worker();
    for (auto& t : pool) t.join();
    return error;
}

}  // namespace lanecast::cli
