#include <lanecast/scenefile/random_scene.hpp>

#include <string>

namespace lanecast::scenefile {

std::uint64_t SplitMix64::next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

double SplitMix64::uniform() noexcept {
    return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double SplitMix64::uniform(double lo, double hi) noexcept {
    return lo + (hi - lo) * uniform();
}

SceneDescription make_random_scene(std::size_t count, std::uint64_t seed) {
    SceneDescription d;
    d.name = "random-" + std::to_string(count);
    d.source = "procedural: " + std::to_string(count) +
               " spheres, radius 0.5-1.5, splitmix64 seed " + std::to_string(seed);
    d.origin = d.name;
    d.view = ViewPlane{400, 400, 0.5, 1.0, 100.0};
    const double half = 0.5 * d.view.pixel_size * d.view.hres;  // the window is [-half, half]^2
    SplitMix64 rng(seed);
    for (std::size_t i = 0; i < count; ++i) {
        // One draw per statement: the order of draws must not depend on argument evaluation order.
        SphereDesc s;
        s.center.x = rng.uniform(-half, half);
        s.center.y = rng.uniform(-half, half);
        s.center.z = rng.uniform(-200.0, 50.0);
        s.radius = rng.uniform(0.5, 1.5);
        s.color.r = static_cast<float>(rng.uniform(0.2, 1.0));
        s.color.g = static_cast<float>(rng.uniform(0.2, 1.0));
        s.color.b = static_cast<float>(rng.uniform(0.2, 1.0));
        d.builder.add(s);
    }
    d.object_count = count;
    return d;
}

}  // namespace lanecast::scenefile
