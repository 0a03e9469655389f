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
/// g.nx·kPinTileCols columns and g.ny·kPinTileRows rows, past the image in the last tile column and row.
template <class T>
void view_plane_coords(PinholeWork<T>& w, const PinholeBasis<T>& b, const TileGrid& g) {
    const int cols = g.nx * kPinTileCols, rows = g.ny * kPinTileRows;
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
        w.by_id[i] = {{fx, fy, fz, (fx * fx + fy * fy + fz * fz) - a.r2[i], a.r2[i], T(0), a.sid[i]},  // PinholeColumns
                      real ? sphere_rect(dx, dy, dz, len, r, u, fr, cam, vp) : none};
        w.key[i] = real ? root_floor(len, r, u) : 0.0f;
    }
}

/// The tile rows' lists (tile_lists.hpp), in the depth order: each chunk of the order gathers
/// its entries, by_id[order[j]] with the bucket's bound as `lower` (one scattered read per
/// sphere). A list holds chunk 0's entries, then chunk 1's, ...: the depth order itself,
/// whatever the team. Assumes depth_order has run.
template <class T>
void row_lists(PinholeWork<T>& w, const TileGrid& g, int team) {
    const int chunks = w.order.size() >= kParallelBinFrom ? team : 1;
    list_rows(w.lists, g, w.order.size(), chunks, [&](std::size_t j, TileEntry<T, PinholeColumns>& e) {
        const std::uint32_t i = w.order[j];
        e = w.by_id[i], e.value[PinholeColumns::lower] = T(w.key[i]);
    });
}

}  // namespace

template <class T>
void prepare_pinhole_view(PinholeWork<T>& w, const SoaArrays<T>& a, const PinholeCamera& cam, const ViewPlane& vp,
                          const PinholeBasis<T>& b, const TileGrid& g, bool binning, int threads) {
    view_plane_coords(w, b, g);
    const std::size_t n = a.view.spheres.n;  // may include padding that never hits (r² = −inf)
    if (!binning) return eye_terms(w, a, b, n);
    const int team = n >= kParallelBinFrom ? std::max(threads, 1) : 1;
    sphere_entries(w, a, cam, vp, b, n, team);
    depth_order(w, n, team);
    row_lists(w, g, team);
    size_row_buffers(w.rows, w.lists, g.nx, threads);
}

template void prepare_pinhole_view<float>(PinholeWork<float>&, const SoaArrays<float>&, const PinholeCamera&,
                                          const ViewPlane&, const PinholeBasis<float>&, const TileGrid&, bool, int);
template void prepare_pinhole_view<double>(PinholeWork<double>&, const SoaArrays<double>&, const PinholeCamera&,
                                           const ViewPlane&, const PinholeBasis<double>&, const TileGrid&, bool, int);

}  // namespace lanecast::detail
