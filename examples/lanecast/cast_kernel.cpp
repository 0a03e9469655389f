#include "cast_kernel.hpp"

namespace lanecast::cli {

template <class T>
std::string cast_rows(const Scene& scene, Query query, const T* rows, std::size_t count, std::size_t columns,
                      const ChunkResults<T>& out) {
    // In place: origin at column 0, direction at 3, tmin/tmax at 6/7 of each row (§14); a
    // 6-column row has no interval (the scene's epsilon, +inf).
    RayStream<T> rays;
    rays.origin = rows;
    rays.direction = rows + 3;
    rays.count = count;
    rays.stride = columns;
    if (columns == 8) {
        rays.tmin = rows + 6;
        rays.tmax = rows + 7;
        rays.interval_stride = 8;
    }
    const Status s = query == Query::occluded ? scene.occluded(rays, out.occluded)
                                              : scene.intersect(rays, HitStream<T>{out.t, out.id, 1, 1});
    return s == Status::ok ? std::string() : std::string(to_string(s));
}

template std::string cast_rows(const Scene&, Query, const float*, std::size_t, std::size_t, const ChunkResults<float>&);
template std::string cast_rows(const Scene&, Query, const double*, std::size_t, std::size_t, const ChunkResults<double>&);

}  // namespace lanecast::cli
