#include "bins.hpp"

namespace lanecast::detail {

void bin_spheres(const TileGrid& g, const std::vector<DiskRect>& rects, Bins& bins) {
    const std::size_t tiles = std::size_t(g.nx) * std::size_t(g.ny);
    bins.start.assign(tiles + 1, 0);
    auto visit = [&](const DiskRect& d, auto&& fn) {
        if (d.c0 > d.c1 || d.r0 > d.r1) return;
        for (int ty = d.r0 / g.tile_h; ty <= d.r1 / g.tile_h; ++ty)
            for (int tx = d.c0 / g.tile_w; tx <= d.c1 / g.tile_w; ++tx) fn(std::size_t(ty) * std::size_t(g.nx) + std::size_t(tx));
    };
    for (const DiskRect& d : rects) visit(d, [&](std::size_t k) { ++bins.start[k + 1]; });
    for (std::size_t k = 0; k < tiles; ++k) bins.start[k + 1] += bins.start[k];
    bins.items.resize(bins.start[tiles]);
    std::vector<std::uint32_t> fill(bins.start.begin(), bins.start.end() - 1);
    for (std::size_t i = 0; i < rects.size(); ++i)
        visit(rects[i], [&](std::size_t k) { bins.items[fill[k]++] = std::uint32_t(i); });
}

}  // namespace lanecast::detail
