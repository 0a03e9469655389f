#pragma once
// The tiled sphere lists both cameras' binnings build (docs/design.md §10, §13). A binning
// turns each sphere into an entry — the columns its camera's tile kernel reads (sphere_run.hpp)
// and the tiles it reaches — in the order the tiles must try them, then distributes the entries
// by counting sorts, which keep that order: first into tile rows (few cursors, cheap), on the
// render's threads, each over a contiguous chunk of the entries with its own counts; then —
// inside the parallel render loop, by the thread that renders the row, while its entries are in
// cache — into the row's tiles, each tile's list written straight into its own SoA run. A row
// lists chunk 0's entries, then chunk 1's, ...: the order itself, whatever the number of threads.
#include "common/aligned_vector.hpp"
#include "render/sphere_run.hpp"

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace lanecast::detail {

/// Below this many spheres the per-sphere binning passes stay on the calling thread: waking a
/// second thread costs more than the passes themselves (measured: chapter3-opener's 35 spheres).
inline constexpr std::size_t kParallelBinFrom = 4096;

struct TileGrid {
    int nx, ny;  ///< tiles across and up
};

/// The tiles a sphere can reach, inclusive (empty: tx0 > tx1), and its pixel rows.
struct TileRect {
    int tx0, tx1, ty0, ty1;
    std::int32_t row0, row1;
};

/// One sphere as a binning carries it: its camera's columns (value[k], k a `Cols` index) and
/// where it reaches.
template <class T, class Cols>
struct TileEntry {
    T value[Cols::count];
    TileRect rect;
};

/// The first stage's results and buffers, kept between renders so that they allocate nothing.
template <class T, class Cols>
struct RowLists {
    std::vector<TileEntry<T, Cols>> entry;      ///< per listed sphere, in list order
    std::vector<TileEntry<T, Cols>> row_entry;  ///< per tile row, the entries reaching it, in order
    std::vector<std::uint32_t> tile_count;      ///< per chunk of `entry` and tile: its entries
    std::vector<std::uint32_t> row_cursor;      ///< per chunk and tile row: its count, then its next slot
    std::vector<std::uint32_t> row_start;       ///< per tile row: where its list starts in row_entry
    std::vector<std::uint32_t> tile_start;      ///< per tile: where its list would start, rows concatenated
    std::size_t row_max = 0;                    ///< the most entries of any tile row
};

/// One tile row's tiles' lists, concatenated: tile tx owns entries [start[tx], start[tx + 1]).
/// A render thread fills one row into its own, reused from row to row (fill_tiles).
template <class T, class Cols>
struct TileLists {
    std::vector<std::uint32_t> start;
    AlignedVector<T> value[Cols::count];
    std::vector<std::int32_t> row0, row1;

    /// Tile tx's list as its kernel reads it. Precondition: tx < the row's tiles.
    [[nodiscard]] SphereRun<T, Cols> run(std::size_t tx) const noexcept {
        SphereRun<T, Cols> s;
        const std::size_t e = start[tx];
        for (int k = 0; k < Cols::count; ++k) s.value[k] = value[k].data() + e;
        s.row0 = row0.data() + e, s.row1 = row1.data() + e, s.n = start[tx + 1] - e;
        return s;
    }
};

/// Chunk c of n items cut into `chunks` contiguous, nearly equal chunks: [first, end).
[[nodiscard]] inline std::pair<std::size_t, std::size_t> chunk_of(std::size_t n, int chunks, int c) noexcept {
    return {n * std::size_t(c) / std::size_t(chunks), n * std::size_t(c + 1) / std::size_t(chunks)};
}

/// From per-chunk tile counts `count[c·tiles + k]` (tiles = rows of nx): `start[k]` (tiles + 1
/// entries) = the entries of all tiles before k. Returns the most entries of any tile row.
std::size_t tile_starts(const std::vector<std::uint32_t>& count, int chunks, std::size_t nx,
                        std::vector<std::uint32_t>& start);

/// Per-chunk row counts `cursor[c·rows + ty]` become each chunk's first slot in the rows'
/// concatenated lists, where row ty lists chunk 0's entries, then chunk 1's, ...;
/// `row_start[ty]` (rows + 1 entries) = where row ty's list begins. Returns the total.
std::uint32_t row_cursors(std::vector<std::uint32_t>& cursor, int chunks, std::size_t rows,
                          std::vector<std::uint32_t>& row_start);

/// The first stage, on `chunks` threads (each a contiguous chunk of j): make(j, entry[j]) sets
/// every field of entry j < n (in place: a returned entry would be copied twice more), which is
/// counted per tile and per tile row, then sent to the lists of the rows it reaches (a few
/// sequential streams, so that the fill reads its row's entries in sequence, not scattered).
/// `make` must be safe to call concurrently for different j. The lists, tile_start and row_max
/// do not depend on `chunks`.
template <class T, class Cols, class Make>
void list_rows(RowLists<T, Cols>& s, const TileGrid& g, std::size_t n, int chunks, Make&& make) {
    const std::size_t nx = std::size_t(g.nx), tiles = nx * std::size_t(g.ny), rows = std::size_t(g.ny);
    s.entry.resize(n);
    s.tile_count.assign(std::size_t(chunks) * tiles, 0), s.row_cursor.assign(std::size_t(chunks) * rows, 0);
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        std::uint32_t* const tally = s.tile_count.data() + std::size_t(c) * tiles;
        std::uint32_t* const row_tally = s.row_cursor.data() + std::size_t(c) * rows;
        for (auto [j, end] = chunk_of(n, chunks, c); j < end; ++j) {
            make(j, s.entry[j]);
            const TileRect& d = s.entry[j].rect;
            for (int ty = d.ty0; ty <= d.ty1; ++ty) {
                ++row_tally[ty];
                for (int tx = d.tx0; tx <= d.tx1; ++tx) ++tally[std::size_t(ty) * nx + std::size_t(tx)];
            }
        }
    }
    // Tiles: entries of every chunk. Rows: chunk 0's entries, then chunk 1's, ...: the row
    // counts become each chunk's cursor in the row's list.
    s.tile_start.resize(tiles + 1), s.row_start.resize(rows + 1);
    s.row_max = tile_starts(s.tile_count, chunks, nx, s.tile_start);
    s.row_entry.resize(row_cursors(s.row_cursor, chunks, rows, s.row_start));
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        std::uint32_t* const next = s.row_cursor.data() + std::size_t(c) * rows;
        for (auto [j, end] = chunk_of(n, chunks, c); j < end; ++j)
            for (int ty = s.entry[j].rect.ty0; ty <= s.entry[j].rect.ty1; ++ty) s.row_entry[next[ty]++] = s.entry[j];
    }
}

/// One row buffer per render thread (max(threads, 1)), each sized for nx tiles and s.row_max
/// entries, allocated here: nothing allocates inside the render loop.
template <class T, class Cols>
void size_row_buffers(std::vector<TileLists<T, Cols>>& rows, const RowLists<T, Cols>& s, int nx, int threads) {
    rows.resize(std::size_t(threads > 1 ? threads : 1));
    for (TileLists<T, Cols>& t : rows) {
        t.start.resize(std::size_t(nx) + 1);
        for (AlignedVector<T>& v : t.value) v.resize(s.row_max);
        t.row0.resize(s.row_max), t.row1.resize(s.row_max);
    }
}

/// The second stage, for tile row `ty` of a grid nx tiles across (rows may be filled
/// concurrently, into different `out`, sized by size_row_buffers): the row's tiles tx =
/// 0..nx−1 as tiles 0..nx−1 of `out`, each listing its entries in list order.
template <class T, class Cols>
void fill_tiles(const RowLists<T, Cols>& s, int nx, int ty, TileLists<T, Cols>& out) noexcept {
    const std::size_t k0 = std::size_t(ty) * std::size_t(nx);
    std::uint32_t* const fill = out.start.data();  // cursors first, then each tile's end = the next one's start
    T* col[Cols::count];
    for (int k = 0; k < Cols::count; ++k) col[k] = out.value[k].data();
    for (std::size_t tx = 0; tx < std::size_t(nx); ++tx) fill[tx] = s.tile_start[k0 + tx] - s.tile_start[k0];
    for (std::uint32_t j = s.row_start[std::size_t(ty)]; j < s.row_start[std::size_t(ty) + 1]; ++j) {
        const TileEntry<T, Cols>& d = s.row_entry[j];
        for (int tx = d.rect.tx0; tx <= d.rect.tx1; ++tx) {
            const std::uint32_t e = fill[tx]++;
            for (int k = 0; k < Cols::count; ++k) col[k][e] = d.value[k];
            out.row0[e] = d.rect.row0, out.row1[e] = d.rect.row1;
        }
    }
    for (std::size_t tx = std::size_t(nx); tx-- > 0;) out.start[tx + 1] = out.start[tx];
    out.start[0] = 0;
}

}  // namespace lanecast::detail
