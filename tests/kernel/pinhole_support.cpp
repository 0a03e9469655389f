#include "pinhole_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace lctest {

std::vector<NamedCamera> figure_cameras() {
    using lanecast::PinholeCamera;
    return {
        {"default", PinholeCamera{}},
        {"in_sphere", PinholeCamera{{5, 3, 10}, {-40, -20, -60}, {0, 1, 0}, 150, 1}},
        {"cluster", PinholeCamera{{-3, 12, -40}, {30, -10, -90}, {0, 1, 0}, 120, 1}},
        {"far", PinholeCamera{{1e4, 6e3, 1.5e4}, {0, 0, -30}, {0, 1, 0}, 400, 40}},
        {"up", PinholeCamera{{10, -400, 20}, {0, 0, -30}, {0, 0, -1}, 300, 1}},
        {"zoomed", PinholeCamera{{40, 60, 400}, {5, 3, 0}, {0, 1, 0}, 400, 4}},
        {"oblique", PinholeCamera{{-250, 120, 260}, {0, 0, -40}, {0.3, 1, -0.2}, 380, 1.3}},
    };
}

template <class T>
lanecast::Frame packet_path_frame(const lanecast::Scene& scene, const lanecast::ViewPlane& vp,
                                  const lanecast::PinholeCamera& cam) {
    lanecast::Frame f;
    f.hres = vp.hres, f.vres = vp.vres;
    const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
    f.id.assign(n, -2), f.t.assign(n, 0);
    for (int r = 0; r < vp.vres; ++r)
        for (int c0 = 0; c0 < vp.hres; c0 += 8) {
            const int count = std::min(8, vp.hres - c0);
            lanecast::RayPacket<T> p{};
            for (int l = 0; l < count; ++l) {
                const lanecast::Ray<T> ray = lanecast::pinhole_ray<T>(cam, vp, r, c0 + l);
                p.ox[l] = ray.ox, p.oy[l] = ray.oy, p.oz[l] = ray.oz;
                p.dx[l] = ray.dx, p.dy[l] = ray.dy, p.dz[l] = ray.dz;
            }
            lanecast::HitPacket<T> h;
            EXPECT_EQ(scene.intersect(p, h, lanecast::lanes_first(count)), lanecast::Status::ok);
            for (int l = 0; l < count; ++l) {
                const std::size_t i = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c0 + l);
                f.id[i] = h.id[l], f.t[i] = double(h.t[l]);
            }
        }
    return f;
}

template lanecast::Frame packet_path_frame<float>(const lanecast::Scene&, const lanecast::ViewPlane&,
                                                  const lanecast::PinholeCamera&);
template lanecast::Frame packet_path_frame<double>(const lanecast::Scene&, const lanecast::ViewPlane&,
                                                   const lanecast::PinholeCamera&);

}  // namespace lctest
