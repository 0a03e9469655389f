#pragma once
// The render loop both cameras' tile kernels run in (docs/design.md §10, §13): tile rows over
// the render's threads; binned, the thread that takes a row fills its tiles' lists into a buffer
// of its own (tile_lists.hpp) and points each tile at its run.
#include "render/hit_targets.hpp"
#include "render/tile_lists.hpp"
#include "render/tile_shape.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanecast::detail {

/// Calls kernel(tile) for every tile of grid g (kTileCols × tile_rows pixels, the last column
/// and row of tiles cut at tile.hres × tile.vres) on `threads` threads, each tile a copy of
/// `tile` with its c0, r0, w, h set. Binned (`rows` not null: one buffer per thread, from
/// size_row_buffers), fill(ty, buffer) fills tile row ty's lists into the thread's buffer
/// first and each tile's `spheres` are its run there; unbinned, every tile keeps
/// tile.spheres. Work items are whole rows of tiles: a thread's pixels are then whole image
/// rows, and no cache line of the outputs is written by two threads (8-pixel-wide tiles would
/// share them). Once `stop` (may be null) reads true, rows not yet started are skipped; each row
/// finished adds its pixels to `done` (may be null).
template <class Tile, class Lists, class Fill>
void render_tile_rows(const Tile& tile, const TileGrid& g, int tile_rows, int threads, std::vector<Lists>* rows,
                      Fill&& fill, void (*kernel)(const Tile&), const std::atomic<bool>* stop,
                      std::atomic<std::uint64_t>* done) {
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        Tile tl = tile;
        Lists* const lists = rows != nullptr ? &(*rows)[std::size_t(omp_get_thread_num())] : nullptr;
#pragma omp for schedule(dynamic, 1)
        for (int ty = 0; ty < g.ny; ++ty) {
            if (stop != nullptr && stop->load(std::memory_order_relaxed)) continue;
            if (lists != nullptr) fill(ty, *lists);
            for (int tx = 0; tx < g.nx; ++tx) {
                tl.c0 = tx * kTileCols, tl.r0 = ty * tile_rows;
                tl.w = std::min(kTileCols, tl.hres - tl.c0), tl.h = std::min(tile_rows, tl.vres - tl.r0);
                if (lists != nullptr) tl.spheres = lists->run(std::size_t(tx));
                kernel(tl);
            }
            count_done(done, std::uint64_t(tl.hres) * std::uint64_t(std::min(tile_rows, tl.vres - ty * tile_rows)));
        }
    }
}

}  // namespace lanecast::detail
