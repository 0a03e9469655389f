// A host application: build a scene, cast one packet of 8 rays, print the hits.
#include <lanecast/lanecast.hpp>

#include <cstdio>

int main() {
    auto scene = lanecast::SceneBuilder()
                     .add(lanecast::SphereDesc{{0, 0, 0}, 1.0, {1, 0, 0}})
                     .add(lanecast::PlaneDesc{{0, -1, 0}, {0, 1, 0}, {0, 1, 0}})
                     .build();
    if (!scene) {
        std::fprintf(stderr, "host: %s\n", scene.error().c_str());
        return 1;
    }
    lanecast::RayPacket<float> rays{};  // from (0,0,5) through (x, -0.5, 0), x = -1.75 ... 1.75
    for (int i = 0; i < 8; ++i) {
        rays.ox[i] = 0;
        rays.oy[i] = 0;
        rays.oz[i] = 5;
        rays.dx[i] = -1.75f + 0.5f * float(i);
        rays.dy[i] = -0.5f;
        rays.dz[i] = -5;
    }
    lanecast::HitPacket<float> hits;
    if (scene->intersect(rays, hits) != lanecast::Status::ok) return 1;
    for (int i = 0; i < 8; ++i) std::printf("ray %d: id %d t %.9g\n", i, int(hits.id[i]), double(hits.t[i]));
    std::printf("%s\n", scene->describe().c_str());
}
