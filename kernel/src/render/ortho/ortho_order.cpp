#include "render/ortho/ortho_order.hpp"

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
    // Double-checked: the flag is read with acquire, and set with release after the copy is
    // complete. Not std::call_once: its helper templates, instantiated with this lambda, have
    // default visibility and would be exported by the shared library. An allocation failure
    // propagates (the flag stays unset, to be retried) to the renderer's bad_alloc handlers.
    auto build = [&](std::atomic<bool>& ready, FrontToBack<T>& out) -> const FrontToBack<T>& {
        if (!ready.load(std::memory_order_acquire)) {
            const std::lock_guard<std::mutex> lock(mutex_);
            if (!ready.load(std::memory_order_relaxed)) {
                sort_front_to_back(out, cx, cy, cz, r, r2, id, n);
                ready.store(true, std::memory_order_release);
            }
        }
        return out;
    };
    if constexpr (sizeof(T) == sizeof(float)) return build(ready_f32_, f32_);
    else return build(ready_f64_, f64_);
}

template const FrontToBack<float>& OrthoOrder::get<float>(const float*, const float*, const float*, const float*,
                                                          const float*, const float*, std::size_t) const;
template const FrontToBack<double>& OrthoOrder::get<double>(const double*, const double*, const double*, const double*,
                                                            const double*, const double*, std::size_t) const;

}  // namespace lanecast::detail
