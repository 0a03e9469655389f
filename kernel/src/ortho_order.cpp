#include "ortho_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace lanecast::detail {

namespace {

template <class T>
void sort_front_to_back(FrontToBack<T>& out, const T* cx, const T* cy, const T* cz, const T* r, const T* r2, const T* id,
                        std::size_t n) {
    std::vector<double> front(n);
    for (std::size_t i = 0; i < n; ++i) front[i] = double(cz[i]) + double(r[i]);
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), std::uint32_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return front[a] > front[b]; });
    FrontToBack<T> f;
    for (auto* v : {&f.cx, &f.cy, &f.cz, &f.r, &f.r2, &f.id}) v->resize(n);
    for (std::size_t p = 0; p < n; ++p) {
        const std::uint32_t i = order[p];
        f.cx[p] = cx[i], f.cy[p] = cy[i], f.cz[p] = cz[i], f.r[p] = r[i], f.r2[p] = r2[i], f.id[p] = id[i];
    }
    out = std::move(f);
}

}  // namespace

template <class T>
const FrontToBack<T>& OrthoOrder::get(const T* cx, const T* cy, const T* cz, const T* r, const T* r2, const T* id,
                                      std::size_t n) const {
    // An allocation failure propagates out of call_once (which then stays to be retried) to
    // the renderer's bad_alloc handlers; this is never called inside a parallel region.
    if constexpr (sizeof(T) == sizeof(float)) {
        std::call_once(once_f32_, [&] { sort_front_to_back(f32_, cx, cy, cz, r, r2, id, n); });
        return f32_;
    } else {
        std::call_once(once_f64_, [&] { sort_front_to_back(f64_, cx, cy, cz, r, r2, id, n); });
        return f64_;
    }
}

template const FrontToBack<float>& OrthoOrder::get<float>(const float*, const float*, const float*, const float*,
                                                          const float*, const float*, std::size_t) const;
template const FrontToBack<double>& OrthoOrder::get<double>(const double*, const double*, const double*, const double*,
                                                            const double*, const double*, std::size_t) const;

}  // namespace lanecast::detail
