// lanecast_stream_timing SCENE RAYS.bin float|double REPEATS: the C++ side of
// python/bench/compare.py. Reads R rows of 6 numbers (ox, oy, oz, dx, dy, dz; raw native
// float32 or float64, as numpy's tofile writes them), casts them REPEATS times through the
// in-place stream API Scene::intersect(RayStream, HitStream) on one thread, rows read in place
// (stride 6) exactly as the Python module reads rays[:, :3] and rays[:, 3:], and prints the best
// time per ray in ns and a checksum of the hits (so the work cannot be elided and the Python side
// can check it cast the same rays).
#include <lanecast/scene.hpp>
#include <scenefile/builtin_scenes.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

template <class T>
int run(const lanecast::Scene& scene, const std::string& path, int repeats) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.is_open() || in.bad() || bytes.size() % (6 * sizeof(T)) != 0) {
        std::fprintf(stderr, "lanecast_stream_timing: %s: expected rows of 6 %s\n", path.c_str(),
                     sizeof(T) == 4 ? "float32" : "float64");
        return 2;
    }
    std::vector<T> rays(bytes.size() / sizeof(T));
    std::copy_n(bytes.data(), bytes.size(), reinterpret_cast<char*>(rays.data()));
    const std::size_t count = rays.size() / 6;
    std::vector<T> t(count);
    std::vector<std::int32_t> id(count);
    const lanecast::RayStream<T> stream{rays.data(), rays.data() + 3, count, 6};
    const lanecast::HitStream<T> hits{t.data(), id.data()};
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        if (scene.intersect(stream, hits) != lanecast::Status::ok) return std::fprintf(stderr, "cast failed\n"), 2;
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    long long checksum = 0;
    for (const std::int32_t i : id) checksum += i;
    std::printf("%.4f %lld\n", best * 1e9 / double(count), checksum);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: lanecast_stream_timing SCENE RAYS.bin float|double REPEATS\n");
        return 2;
    }
    const std::string precision = argv[3];
    const int repeats = std::max(1, std::atoi(argv[4]));
    auto desc = lanecast::scenefile::load_scene(argv[1]);
    if (!desc) return std::fprintf(stderr, "lanecast_stream_timing: %s\n", desc.error().c_str()), 2;
    auto scene = lanecast::scenefile::build_scene(*desc);
    if (!scene) return std::fprintf(stderr, "lanecast_stream_timing: %s\n", scene.error().c_str()), 2;
    if (precision == "float") return run<float>(*scene, argv[2], repeats);
    if (precision == "double") return run<double>(*scene, argv[2], repeats);
    return std::fprintf(stderr, "lanecast_stream_timing: precision must be float or double\n"), 2;
}
