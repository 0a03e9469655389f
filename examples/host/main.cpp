// A host application: check the library's version, build a scene, cast one packet of 8 rays,
// print the hits; then show that a bad scene fails with a code a host can branch on.
#include <lanecast/lanecast.hpp>

#include <cstdio>
#include <cstring>

int main() {
    // The headers' version against the library's: they differ only if a shared liblanecast
    // other than the one compiled against was loaded.
    std::printf("lanecast %s (headers %s)\n", lanecast::version(), LANECAST_VERSION_STRING);
    if (std::strcmp(lanecast::version(), LANECAST_VERSION_STRING) != 0) return 1;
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

    const auto bad = lanecast::SceneBuilder().add(lanecast::SphereDesc{{0, 0, 0}, -1.0}).build();
    if (bad || bad.code() != lanecast::ErrorCode::invalid_object) return 1;
    std::printf("bad scene: %s: %s\n", lanecast::to_string(bad.code()), bad.error().c_str());
}
