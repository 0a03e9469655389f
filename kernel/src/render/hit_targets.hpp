#pragma once
// Where a render's hit pass writes (both cameras, docs/design.md §10, §13), and when it stops early.
#include <atomic>
#include <cstdint>

namespace lanecast::detail {

/// Where the hit pass writes, per pixel (row 0 = bottom): t and id, and/or display bytes
/// (rgb8, PNG row order) taken from palette8 (4-byte entries per id + 1, the 4th padding).
/// Null targets are skipped. `stop` is RenderOptions::stop: the loops over rows or regions skip
/// those not yet started once it reads true. `done` is RenderOptions::progress: each loop adds
/// the pixels of a row, row of tiles or region when it has finished it.
struct HitTargets {
    double* t;
    std::int32_t* id;
    const std::uint8_t* palette8;
    std::uint8_t* rgb8;
    const std::atomic<bool>* stop = nullptr;
    std::atomic<std::uint64_t>* done = nullptr;
};

/// Adds `pixels` to `done` when it is set (relaxed: a count for a progress report, read while
/// the render runs).
inline void count_done(std::atomic<std::uint64_t>* done, std::uint64_t pixels) noexcept {
    if (done != nullptr) done->fetch_add(pixels, std::memory_order_relaxed);
}

}  // namespace lanecast::detail
