#include "render/ortho/ortho_bins.hpp"
#include "render/ortho/ortho_project.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lanecast::detail {

template <class T>
void bin_rows(const TileGrid& g, const BinInput<T>& in, int threads, RowLists<T, OrthoColumns>& s) {
    const int chunks = in.n >= kParallelBinFrom ? std::max(threads, 1) : 1;
    const double ps = in.pixel_size;
    const DiskView w{1 / ps, std::numeric_limits<T>::epsilon(), ps * (in.hres + in.vres), 0.5 * in.hres - 0.5,
                     0.5 * in.vres - 0.5, in.hres, in.vres};
    const T zw = T(in.zw);
    // Each sphere's view terms and tiles, in the cached order (columns in OrthoColumns order).
    list_rows(s, g, in.n, chunks, [&](std::size_t p, TileEntry<T, OrthoColumns>& e) {
        const T cx = in.cx[p], cy = in.cy[p], r = in.r[p], fz = zw - in.cz[p];
        e = {{cx, cy, fz, in.r2[p], T(float_below(double(fz - r))), in.id[p]},
             disk_rect(w, double(cx), double(cy), double(r), fz + r > in.epsilon)};
    });
}

template <class T>
void fill_row(const TileGrid& g, const RowLists<T, OrthoColumns>& s, int ty, TileLists<T, OrthoColumns>& out) noexcept {
    fill_tiles(s, g.nx, ty, out);
    // Keys made a suffix minimum: the order is only nearly front to back (cz + r rounded in
    // double, fz − r in T).
    T* const lower = out.value[OrthoColumns::lower].data();
    for (std::size_t tx = 0; tx < std::size_t(g.nx); ++tx) {
        T low = std::numeric_limits<T>::infinity();
        for (std::uint32_t e = out.start[tx + 1]; e-- > out.start[tx];) low = lower[e] = std::min(low, lower[e]);
    }
}

template void bin_rows<float>(const TileGrid&, const BinInput<float>&, int, RowLists<float, OrthoColumns>&);
template void bin_rows<double>(const TileGrid&, const BinInput<double>&, int, RowLists<double, OrthoColumns>&);
template void fill_row<float>(const TileGrid&, const RowLists<float, OrthoColumns>&, int,
                              TileLists<float, OrthoColumns>&) noexcept;
template void fill_row<double>(const TileGrid&, const RowLists<double, OrthoColumns>&, int,
                               TileLists<double, OrthoColumns>&) noexcept;

}  // namespace lanecast::detail
