#include "bins.hpp"

#include <array>
#include <cmath>
#include <cstring>

namespace lanecast::detail {

namespace {

// Order-preserving map of a finite float to an unsigned key (negatives reversed).
std::uint32_t sortable(float f) noexcept {
    std::uint32_t u;
    std::memcpy(&u, &f, sizeof u);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
}

// Stable LSD radix sort of 0..n−1 by key, into scratch.order: three passes of 11 bits.
void radix_order(const float* key, std::size_t n, BinScratch& scratch) {
    std::vector<std::uint32_t>& order = scratch.order;
    std::vector<std::uint32_t>& tmp = scratch.tmp;
    std::vector<std::uint32_t>& bits = scratch.bits;
    order.resize(n), tmp.resize(n), bits.resize(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = std::uint32_t(i), bits[i] = sortable(key[i]);
    for (int shift = 0; shift < 33; shift += 11) {
        std::array<std::uint32_t, 2049> count{};
        for (std::size_t i = 0; i < n; ++i) ++count[((bits[order[i]] >> shift) & 2047u) + 1];
        for (std::size_t b = 0; b < 2048; ++b) count[b + 1] += count[b];
        for (std::size_t i = 0; i < n; ++i) tmp[count[(bits[order[i]] >> shift) & 2047u]++] = order[i];
        order.swap(tmp);
    }
}

}  // namespace

float float_below(double x) noexcept {
    float f = float(x);
    if (double(f) > x) f = std::nextafter(f, -INFINITY);
    return f;
}

template <class T>
void bin_spheres(const TileGrid& g, const BinInput<T>& in, BinScratch& scratch, TiledSpheres<T>& out) {
    const std::size_t tiles = std::size_t(g.nx) * std::size_t(g.ny);
    auto visit = [&](const TileRect& d, auto&& fn) {
        for (int ty = d.ty0; ty <= d.ty1; ++ty)
            for (int tx = d.tx0; tx <= d.tx1; ++tx) fn(std::size_t(ty) * std::size_t(g.nx) + std::size_t(tx));
    };
    out.start.assign(tiles + 1, 0);
    for (std::size_t i = 0; i < in.n; ++i) visit(in.rect[i], [&](std::size_t k) { ++out.start[k + 1]; });
    for (std::size_t k = 0; k < tiles; ++k) out.start[k + 1] += out.start[k];
    const std::size_t total = out.start[tiles];
    for (auto* v : {&out.cx, &out.cy, &out.fz, &out.r2, &out.lower, &out.id}) v->resize(total);
    out.row0.resize(total), out.row1.resize(total);
    scratch.fill.assign(out.start.begin(), out.start.end() - 1);
    std::vector<std::uint32_t>& fill = scratch.fill;
    radix_order(in.key, in.n, scratch);
    for (const std::uint32_t i : scratch.order) {
        visit(in.rect[i], [&](std::size_t k) {
            const std::uint32_t e = fill[k]++;
            out.cx[e] = in.cx[i], out.cy[e] = in.cy[i], out.fz[e] = in.fz[i], out.r2[e] = in.r2[i];
            out.lower[e] = T(in.key[i]), out.id[e] = in.id[i];
            out.row0[e] = in.rect[i].row0, out.row1[e] = in.rect[i].row1;
        });
    }
}

template void bin_spheres<float>(const TileGrid&, const BinInput<float>&, BinScratch&, TiledSpheres<float>&);
template void bin_spheres<double>(const TileGrid&, const BinInput<double>&, BinScratch&, TiledSpheres<double>&);

}  // namespace lanecast::detail
