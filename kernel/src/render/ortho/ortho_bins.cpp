#include "render/ortho/ortho_bins.hpp"
#include "render/ortho/ortho_project.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

namespace {

template <class Fn>
void visit(const TileGrid& g, const TileRect& d, Fn&& fn) {
    for (int ty = d.ty0; ty <= d.ty1; ++ty)
        for (int tx = d.tx0; tx <= d.tx1; ++tx) fn(std::size_t(ty) * std::size_t(g.nx) + std::size_t(tx));
}

}  // namespace

std::size_t tile_starts(const std::vector<std::uint32_t>& count, int chunks, std::size_t nx,
                        std::vector<std::uint32_t>& start) {
    const std::size_t tiles = start.size() - 1;
    std::uint32_t total = 0;
    std::size_t row_max = 0;
    for (std::size_t k = 0; k < tiles; ++k) {
        start[k] = total;
        for (int c = 0; c < chunks; ++c) total += count[std::size_t(c) * tiles + k];
        if ((k + 1) % nx == 0) row_max = std::max<std::size_t>(row_max, total - start[k + 1 - nx]);
    }
    start[tiles] = total;
    return row_max;
}

std::uint32_t row_cursors(std::vector<std::uint32_t>& cursor, int chunks, std::size_t rows,
                          std::vector<std::uint32_t>& row_start) {
    std::uint32_t listed = 0;
    for (std::size_t ty = 0; ty < rows; ++ty) {
        row_start[ty] = listed;
        for (int c = 0; c < chunks; ++c) {
            std::uint32_t& slot = cursor[std::size_t(c) * rows + ty];
            const std::uint32_t here = slot;
            slot = listed, listed += here;
        }
    }
    row_start[rows] = listed;
    return listed;
}

template <class T>
void bin_rows(const TileGrid& g, const BinInput<T>& in, int threads, BinScratch<T>& s) {
    const std::size_t tiles = std::size_t(g.nx) * std::size_t(g.ny), rows = std::size_t(g.ny), n = in.n;
    const int chunks = n >= kParallelBinFrom ? std::max(threads, 1) : 1;
    const double ps = in.pixel_size;
    const DiskView w{1 / ps, std::numeric_limits<T>::epsilon(), ps * (in.hres + in.vres), 0.5 * in.hres - 0.5,
                     0.5 * in.vres - 0.5, in.hres, in.vres};
    const T zw = T(in.zw);
    s.entry.resize(n);
    s.count.assign(std::size_t(chunks) * tiles, 0), s.row_count.assign(std::size_t(chunks) * rows, 0);
    s.row_start.resize(rows + 1), s.start.resize(tiles + 1);
    auto chunk = [&](int c) { return chunk_of(n, chunks, c); };

    // Pass 1, per chunk: each sphere's view terms and tiles, counted per tile and per row.
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        std::uint32_t* count = s.count.data() + std::size_t(c) * tiles;
        std::uint32_t* row_count = s.row_count.data() + std::size_t(c) * rows;
        for (auto [p, end] = chunk(c); p < end; ++p) {
            const T cx = in.cx[p], cy = in.cy[p], r = in.r[p], fz = zw - in.cz[p];
            const TileRect d = disk_rect(w, double(cx), double(cy), double(r), fz + r > in.epsilon);
            s.entry[p] = BinEntry<T>{cx, cy, fz, in.r2[p], T(float_below(double(fz - r))), in.id[p],
                                     d.tx0, d.tx1, d.ty0, d.ty1, d.row0, d.row1};
            visit(g, d, [&](std::size_t k) { ++count[k]; });
            for (int ty = d.ty0; ty <= d.ty1; ++ty) ++row_count[ty];
        }
    }
    // Tiles: entries of every chunk. Rows: chunk 0's spheres, then chunk 1's, ...: the row
    // counts become each chunk's cursor in the row's list.
    s.row_max = tile_starts(s.count, chunks, std::size_t(g.nx), s.start);
    const std::uint32_t listed = row_cursors(s.row_count, chunks, rows, s.row_start);
    s.row_entry.resize(listed);

    // Pass 2, per chunk: each sphere's entry into the lists of its rows (a few sequential
    // streams; the fill then reads its row's entries in sequence, not scattered).
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        std::uint32_t* cursor = s.row_count.data() + std::size_t(c) * rows;
        for (auto [p, end] = chunk(c); p < end; ++p)
            for (int ty = s.entry[p].ty0; ty <= s.entry[p].ty1; ++ty) s.row_entry[cursor[ty]++] = s.entry[p];
    }
}

template <class T>
void fill_row(const TileGrid& g, const BinScratch<T>& s, int ty, TiledSpheres<T>& out) noexcept {
    const std::size_t nx = std::size_t(g.nx), k0 = std::size_t(ty) * nx;
    std::uint32_t* const fill = out.start.data();  // cursors first, then each tile's end = the next one's start
    for (std::size_t tx = 0; tx < nx; ++tx) fill[tx] = s.start[k0 + tx] - s.start[k0];
    for (std::uint32_t j = s.row_start[std::size_t(ty)]; j < s.row_start[std::size_t(ty) + 1]; ++j) {
        const BinEntry<T>& d = s.row_entry[j];
        for (int tx = d.tx0; tx <= d.tx1; ++tx) {
            const std::uint32_t e = fill[tx]++;
            out.cx[e] = d.cx, out.cy[e] = d.cy, out.fz[e] = d.fz, out.r2[e] = d.r2, out.lower[e] = d.lower, out.id[e] = d.id;
            out.row0[e] = d.row0, out.row1[e] = d.row1;
        }
    }
    for (std::size_t tx = nx; tx-- > 0;) out.start[tx + 1] = out.start[tx];
    out.start[0] = 0;
    // Keys made a suffix minimum: the order is only nearly front to back (cz + r rounded in
    // double, fz − r in T).
    for (std::size_t tx = 0; tx < nx; ++tx) {
        T low = std::numeric_limits<T>::infinity();
        for (std::uint32_t e = out.start[tx + 1]; e-- > out.start[tx];) low = out.lower[e] = std::min(low, out.lower[e]);
    }
}

template void bin_rows<float>(const TileGrid&, const BinInput<float>&, int, BinScratch<float>&);
template void bin_rows<double>(const TileGrid&, const BinInput<double>&, int, BinScratch<double>&);
template void fill_row<float>(const TileGrid&, const BinScratch<float>&, int, TiledSpheres<float>&) noexcept;
template void fill_row<double>(const TileGrid&, const BinScratch<double>&, int, TiledSpheres<double>&) noexcept;

}  // namespace lanecast::detail
