// Rays CSV: parse, then cast every ray against a fixed two-object scene in float and double.
// Invariants: no crash or sanitizer report; a rejection is one line naming the file and line;
// every hit is a miss (−1, +inf) or a valid id with epsilon < t < +inf, and, for rays in the
// range where the double reference is trustworthy, the reference's answer within the suites'
// bounds (lanecast_fuzz::check_answer).
#include "fuzz_check.hpp"

#include <lanecast/lanecast.hpp>
#include <lanecast/scenefile/rays_csv.hpp>

#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

namespace {

const lanecast::Scene& fixed_scene() {
    static const lanecast::Scene scene = [] {
        lanecast::SceneBuilder b;
        b.add(lanecast::SphereDesc{{0, 0, 0}, 85, {1, 0, 0}});
        b.add(lanecast::PlaneDesc{{0, 0, 0}, {0, 1, 1}, {0, 0.3f, 0}});
        return b.build().value();
    }();
    return scene;
}

template <class T>
void cast_and_check(const std::vector<lanecast::Ray<T>>& rays) {
    std::vector<lanecast::Hit<T>> hits(rays.size());
    if (fixed_scene().intersect(std::span<const lanecast::Ray<T>>(rays), std::span<lanecast::Hit<T>>(hits)) !=
        lanecast::Status::ok)
        __builtin_trap();
    static const auto world = lanecast_fuzz::reference_world(fixed_scene());
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const auto& h = hits[i];
        const bool miss = h.id == -1 && std::isinf(h.t) && h.t > 0;
        const bool hit = (h.id == 0 || h.id == 1) && h.t > T(1e-6) && std::isfinite(h.t);
        if (!miss && !hit) __builtin_trap();
        const auto& r = rays[i];
        const double len = std::sqrt(double(r.dx) * r.dx + double(r.dy) * r.dy + double(r.dz) * r.dz);
        if (!lanecast_fuzz::moderate(1e4, {double(r.ox), double(r.oy), double(r.oz), double(r.dx), double(r.dy),
                                           double(r.dz)}) || !(len >= 1e-4))
            continue;
        const scalar_ref::Ray<double> ray({double(r.ox), double(r.oy), double(r.oz)}, {double(r.dx), double(r.dy), double(r.dz)});
        lanecast_fuzz::check_answer(*world, ray, h.id, double(h.t),
                                    sizeof(T) == sizeof(float) ? lanecast::Precision::f32 : lanecast::Precision::f64,
                                    lanecast::Quadratic::stable, "fuzz.csv ray");
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto rays = lanecast::scenefile::parse_rays_csv(text, "fuzz.csv");
    if (!rays) {
        lanecast_fuzz::check_one_line_error(rays.error(), "fuzz.csv: line ");
        return 0;
    }
    cast_and_check(rays.value());
    cast_and_check(lanecast::scenefile::to_float(rays.value()));
    return 0;
}
