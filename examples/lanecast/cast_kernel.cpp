#include "cast_kernel.hpp"

#include <vector>

namespace lanecast::cli {

template <class T>
std::string cast_rows(const Scene& scene, Query query, const T* rows, std::size_t count, std::size_t columns,
                      const ChunkResults<T>& out) {
    if (columns != 6 || query != Query::nearest) return "only 6-column nearest-hit casts are available";
    thread_local std::vector<Ray<T>> rays;
    thread_local std::vector<Hit<T>> hits;
    rays.resize(count);
    hits.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        const T* r = rows + 6 * i;
        rays[i] = {r[0], r[1], r[2], r[3], r[4], r[5]};
    }
    const Status s = scene.intersect(std::span<const Ray<T>>(rays), std::span<Hit<T>>(hits));
    if (s != Status::ok) return to_string(s);
    for (std::size_t i = 0; i < count; ++i) out.t[i] = hits[i].t, out.id[i] = hits[i].id;
    return "";
}

template std::string cast_rows(const Scene&, Query, const float*, std::size_t, std::size_t, const ChunkResults<float>&);
template std::string cast_rows(const Scene&, Query, const double*, std::size_t, std::size_t, const ChunkResults<double>&);

}  // namespace lanecast::cli
