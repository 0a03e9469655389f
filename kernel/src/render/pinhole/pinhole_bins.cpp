#include "render/pinhole/pinhole_bins.hpp"
#include "render/pinhole/pinhole_project.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace lanecast::detail {

namespace {

// Stable counting sort of the visible spheres into 4096 depth buckets of their keys (a bucket
// index is monotone in the key); each bucket's smallest key then stands for all of its entries,
// so the bounds are non-decreasing in the order and below every entry's own bound. On `team`
// threads, each counting and placing a contiguous chunk of the ids: a bucket lists chunk 0's
// spheres, then chunk 1's, ..., i.e. ascending ids as on one thread.
template <class T>
void depth_order(PinholeWork<T>& w, std::size_t n, int team) {
    constexpr std::uint32_t kBuckets = 4096;
    constexpr float inf = std::numeric_limits<float>::infinity();
    auto visible = [&](std::size_t i) { return w.by_id[i].rect.tx0 <= w.by_id[i].rect.tx1; };
    float lo = inf, hi = -inf;
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1) reduction(min : lo) reduction(max : hi)
    for (std::ptrdiff_t k = 0; k < count; ++k)
        if (visible(std::size_t(k)) && std::isfinite(w.key[std::size_t(k)])) lo = std::min(lo, w.key[std::size_t(k)]), hi = std::max(hi, w.key[std::size_t(k)]);
    const double scale = hi > lo ? (kBuckets - 1) / (double(hi) - double(lo)) : 0.0;
    auto bucket = [&](float k) -> std::uint32_t {
        if (!std::isfinite(k)) return 0;  // −inf: spheres around the eye come first
        return std::min<std::uint32_t>(std::uint32_t((double(k) - double(lo)) * scale), kBuckets - 1);
    };
    w.count.assign(std::size_t(team) * kBuckets, 0);
    w.bucket_low.assign(std::size_t(team) * kBuckets, inf);
#pragma omp parallel for schedule(static, 1) num_threads(team) if (team > 1)
    for (int c = 0; c < team; ++c) {
        std::uint32_t* const tally = w.count.data() + std::size_t(c) * kBuckets;
        float* const low = w.bucket_low.data() + std::size_t(c) * kBuckets;
        for (auto [i, end] = chunk_of(n, team, c); i < end; ++i) {
            if (!visible(i)) continue;
            const std::uint32_t b = bucket(w.key[i]);
            ++tally[b], low[b] = std::min(low[b], w.key[i]);
        }
    }
    // Each chunk's first slot per bucket (bucket-major, chunks in order); chunk 0's lows become
    // the buckets' lows over every chunk.
    std::uint32_t total = 0;
    for (std::uint32_t b = 0; b < kBuckets; ++b)
        for (int c = 0; c < team; ++c) {
            std::uint32_t& slot = w.count[std::size_t(c) * kBuckets + b];
            const std::uint32_t here = slot;
            slot = total, total += here;
            w.bucket_low[b] = std::min(w.bucket_low[b], w.bucket_low[std::size_t(c) * kBuckets + b]);
        }
    w.order.resize(total);
#pragma omp parallel for schedule(static, 1) num_threads(team) if (team > 1)
    for (int c = 0; c < team; ++c) {
        std::uint32_t* const next = w.count.data() + std::size_t(c) * kBuckets;
        for (auto [i, end] = chunk_of(n, team, c); i < end; ++i) {
            if (!visible(i)) continue;
            const std::uint32_t b = bucket(w.key[i]);
            w.order[next[b]++] = std::uint32_t(i);
            w.key[i] = w.bucket_low[b];  // from here on the key is the bucket's bound
        }
    }
}

/// xs[c] = x of column c and ys[r] = y of row r (the basis's rounding) over whole tiles:
/// nx·kPinTileCols columns and ny·kPinTileRows rows, past the image in the last tile column and row.
template <class T>
void view_plane_coords(PinholeWork<T>& w, const PinholeBasis<T>& b, int nx, int ny) {
    const int cols = nx * kPinTileCols, rows = ny * kPinTileRows;
    w.xs.resize(std::size_t(cols)), w.ys.resize(std::size_t(rows));
    for (int c = 0; c < cols; ++c) w.xs[std::size_t(c)] = b.x_of(c);
    for (int r = 0; r < rows; ++r) w.ys[std::size_t(r)] = b.y_of(r);
}

/// Unbinned: per sphere i < n, in id order, f = e − c (fx, fy, fz) and c = |f|² − r², rounded
/// in T. Assumes `a` holds at least n spheres.
template <class T>
void eye_terms(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeBasis<T>& b, std::size_t n) {
    w.fx.resize(n), w.fy.resize(n), w.fz.resize(n), w.c.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const T fx = b.ex - a.cx[i], fy = b.ey - a.cy[i], fz = b.ez - a.cz[i];
        w.fx[i] = fx, w.fy[i] = fy, w.fz[i] = fz;
        w.c[i] = (fx * fx + fy * fy + fz * fz) - a.r2[i];
    }
}

/// Binned: by_id[i] = sphere i's eye terms (as eye_terms), r², id and reachable tiles, and
/// key[i] = root_floor of its roots, for i < n. The padding sphere (r² = −inf, never hit)
/// reaches no tile, its key 0. Runs on `team` threads; the result does not depend on it.
template <class T>
void sphere_entries(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                    const PinholeBasis<T>& b, std::size_t n, int team) {
    const Frame3 fr = pinhole_frame(cam);
    const double u = std::numeric_limits<T>::epsilon();
    w.by_id.resize(n), w.key.resize(n);
    const std::ptrdiff_t count = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static) num_threads(team) if (team > 1)
    for (std::ptrdiff_t k = 0; k < count; ++k) {
        const std::size_t i = std::size_t(k);
        const T fx = b.ex - a.cx[i], fy = b.ey - a.cy[i], fz = b.ez - a.cz[i];
        const bool real = a.r2[i] > T(0);  // the padding sphere is never listed
        const double dx = fx, dy = fy, dz = fz, r = a.r[i];
        const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
        const TileRect none{0, -1, 0, -1, 0, -1};
        w.by_id[i] = PinholeEntry<T>{fx, fy, fz, (fx * fx + fy * fy + fz * fz) - a.r2[i], a.r2[i], T(0), a.sid[i],
                                     real ? sphere_rect(dx, dy, dz, len, r, u, fr, cam, vp) : none};
        w.key[i] = real ? root_floor(len, r, u) : 0.0f;
    }
}

/// First counting pass of the row lists: entry[j] = by_id[order[j]] with its bucket's bound as
/// `lower`, and per chunk of `entry`, its entries per tile (tile_count) and per tile row
/// (row_cursor). Assumes depth_order has run; tiles are ny rows of nx.
template <class T>
void count_entries(PinholeWork<T>& w, int nx, int ny, int chunks) {
    const std::size_t tiles = std::size_t(nx) * std::size_t(ny), rows_n = std::size_t(ny), listed = w.order.size();
    w.entry.resize(listed);
    w.tile_count.assign(std::size_t(chunks) * tiles, 0), w.row_cursor.assign(std::size_t(chunks) * rows_n, 0);
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        std::uint32_t* const tally = w.tile_count.data() + std::size_t(c) * tiles;
        std::uint32_t* const row_tally = w.row_cursor.data() + std::size_t(c) * rows_n;
        for (auto [j, end] = chunk_of(listed, chunks, c); j < end; ++j) {
            const std::uint32_t i = w.order[j];
            PinholeEntry<T>& e = w.entry[j];
            e = w.by_id[i], e.lower = T(w.key[i]);
            for (int ty = e.rect.ty0; ty <= e.rect.ty1; ++ty) {
                ++row_tally[ty];
                for (int tx = e.rect.tx0; tx <= e.rect.tx1; ++tx) ++tally[std::size_t(ty) * std::size_t(nx) + std::size_t(tx)];
            }
        }
    }
}

/// Second pass: tile_start and row_start from the counts, then each chunk of `entry` sends its
/// entries to the lists of the rows they reach (row_entry). Returns the most entries of any
/// tile row. Assumes count_entries has run with the same `chunks`.
template <class T>
std::size_t send_to_rows(PinholeWork<T>& w, int nx, int ny, int chunks) {
    const std::size_t tiles = std::size_t(nx) * std::size_t(ny), rows_n = std::size_t(ny);
    w.tile_start.resize(tiles + 1), w.row_start.resize(rows_n + 1);
    const std::size_t row_max = tile_starts(w.tile_count, chunks, std::size_t(nx), w.tile_start);
    const std::uint32_t in_rows = row_cursors(w.row_cursor, chunks, rows_n, w.row_start);
    w.row_entry.resize(in_rows);
#pragma omp parallel for schedule(static, 1) num_threads(chunks) if (chunks > 1)
    for (int c = 0; c < chunks; ++c) {
        std::uint32_t* const next = w.row_cursor.data() + std::size_t(c) * rows_n;
        for (auto [j, end] = chunk_of(w.entry.size(), chunks, c); j < end; ++j)
            for (int ty = w.entry[j].rect.ty0; ty <= w.entry[j].rect.ty1; ++ty) w.row_entry[next[ty]++] = w.entry[j];
    }
    return row_max;
}

/// The tile rows' lists, by counting sorts that keep the depth order (bins.hpp's scheme): each
/// chunk of the order gathers its entries (one scattered read per sphere) and counts them per
/// tile and per tile row, then sends them to their rows' lists (a few sequential streams). A
/// list holds chunk 0's entries, then chunk 1's, ...: the depth order itself, whatever the
/// team. Returns the most entries of any tile row. Assumes depth_order has run.
template <class T>
std::size_t row_lists(PinholeWork<T>& w, int nx, int ny, int team) {
    const int chunks = w.order.size() >= kParallelBinFrom ? team : 1;
    count_entries(w, nx, ny, chunks);
    return send_to_rows(w, nx, ny, chunks);
}

/// One row buffer per render thread (max(threads, 1)), each sized for nx tiles and `row_max`
/// entries, allocated here: nothing allocates inside the render loop.
template <class T>
void size_row_buffers(PinholeWork<T>& w, int nx, std::size_t row_max, int threads) {
    w.rows.resize(std::size_t(std::max(threads, 1)));
    for (PinholeTiled<T>& t : w.rows) {
        t.start.resize(std::size_t(nx) + 1);
        for (auto* v : {&t.fx, &t.fy, &t.fz, &t.c, &t.r2, &t.lower, &t.id}) v->resize(row_max);
        t.row0.resize(row_max), t.row1.resize(row_max);
    }
}

}  // namespace

template <class T>
void prepare_pinhole_view(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                          const PinholeBasis<T>& b, int nx, int ny, bool binning, int threads) {
    view_plane_coords(w, b, nx, ny);
    const std::size_t n = a.view.spheres.n;  // may include padding that never hits (r² = −inf)
    if (!binning) return eye_terms(w, a, b, n);
    const int team = n >= kParallelBinFrom ? std::max(threads, 1) : 1;
    sphere_entries(w, a, cam, vp, b, n, team);
    depth_order(w, n, team);
    size_row_buffers(w, nx, row_lists(w, nx, ny, team), threads);
}

template <class T>
void fill_pinhole_row(const PinholeWork<T>& w, int nx, int ty, PinholeTiled<T>& out) noexcept {
    const std::size_t k0 = std::size_t(ty) * std::size_t(nx);
    std::uint32_t* const fill = out.start.data();  // cursors first, then each tile's end = the next one's start
    for (std::size_t tx = 0; tx < std::size_t(nx); ++tx) fill[tx] = w.tile_start[k0 + tx] - w.tile_start[k0];
    for (std::uint32_t j = w.row_start[std::size_t(ty)]; j < w.row_start[std::size_t(ty) + 1]; ++j) {
        const PinholeEntry<T>& d = w.row_entry[j];
        for (int tx = d.rect.tx0; tx <= d.rect.tx1; ++tx) {
            const std::uint32_t e = fill[tx]++;
            out.fx[e] = d.fx, out.fy[e] = d.fy, out.fz[e] = d.fz, out.c[e] = d.c, out.r2[e] = d.r2;
            out.lower[e] = d.lower, out.id[e] = d.id, out.row0[e] = d.rect.row0, out.row1[e] = d.rect.row1;
        }
    }
    for (std::size_t tx = std::size_t(nx); tx-- > 0;) out.start[tx + 1] = out.start[tx];
    out.start[0] = 0;
}

template void prepare_pinhole_view<float>(PinholeWork<float>&, const SoaArrays<float>&, const PinholeCamera&,
                                          const ViewPlane&, const PinholeBasis<float>&, int, int, bool, int);
template void prepare_pinhole_view<double>(PinholeWork<double>&, const SoaArrays<double>&, const PinholeCamera&,
                                           const ViewPlane&, const PinholeBasis<double>&, int, int, bool, int);
template void fill_pinhole_row<float>(const PinholeWork<float>&, int, int, PinholeTiled<float>&) noexcept;
template void fill_pinhole_row<double>(const PinholeWork<double>&, int, int, PinholeTiled<double>&) noexcept;

}  // namespace lanecast::detail
