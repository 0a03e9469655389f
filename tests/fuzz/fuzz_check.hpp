#pragma once
// What every fuzzed input must get (docs/design.md §11): a rejection is one line that names its
// origin; an accepted input gets the right answers — each hit is checked against the double
// scalar reference with the benchmarks' reference check (the suites' bounds and bands,
// bench/perf/reference_check.hpp) wherever the reference itself is trustworthy.
#include "reference_check.hpp"

#include <lanecast/lanecast.hpp>
#include <scalar_ref/world.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace lanecast_fuzz {

/// Aborts (a libFuzzer crash) when `message` is not one non-empty line starting with `prefix`.
inline void check_one_line_error(const std::string& message, const std::string& prefix) {
    const bool ok = message.size() > prefix.size() && message.compare(0, prefix.size(), prefix) == 0 &&
                    message.find('\n') == std::string::npos;
    if (!ok) {
        std::fprintf(stderr, "bad error message: \"%s\"\n", message.c_str());
        std::abort();
    }
}

/// The scalar reference holding `scene`'s objects as the kernel stores them (double values,
/// normalized plane normals), its epsilon and formulation.
inline std::unique_ptr<scalar_ref::World<double>> reference_world(const lanecast::Scene& scene) {
    auto w = std::make_unique<scalar_ref::World<double>>();
    for (int id = 0; id < int(scene.size()); ++id) {
        const lanecast::Color c = scene.color(id);
        if (scene.is_sphere(id)) {
            const lanecast::SphereDesc s = scene.sphere(id);
            w->add_sphere({s.center.x, s.center.y, s.center.z}, s.radius, scalar_ref::RGBColor(c.r, c.g, c.b));
        } else {
            const lanecast::PlaneDesc p = scene.plane(id);
            w->add_plane({p.point.x, p.point.y, p.point.z}, {p.normal.x, p.normal.y, p.normal.z},
                         scalar_ref::RGBColor(c.r, c.g, c.b));
        }
    }
    w->set_quadratic(scene.quadratic() == lanecast::Quadratic::stable ? scalar_ref::Quadratic::stable
                                                                        : scalar_ref::Quadratic::textbook);
    w->set_epsilon(scene.epsilon());
    return w;
}

/// True when every component is at most `limit` in magnitude and finite: the range in which the
/// naive double reference neither overflows nor loses its own accuracy (|values|² ≪ 1e308).
inline bool moderate(double limit, std::initializer_list<double> values) {
    for (const double v : values)
        if (!(std::fabs(v) <= limit)) return false;
    return true;
}

/// Aborts when the kernel's (id, t) for `ray` is not an acceptable answer per the reference.
inline void check_answer(const scalar_ref::World<double>& w, const scalar_ref::Ray<double>& ray, std::int32_t id,
                         double t, lanecast::Precision p, lanecast::Quadratic q, const char* what) {
    const lanecast::bench::RefHit ref = lanecast::bench::reference_hit(w, ray);
    const std::string why =
        lanecast::bench::check_hit(w, ray, ref, id, t, lanecast::bench::kernel_tolerance(p, q));
    if (why.empty()) return;
    std::fprintf(stderr, "%s: o=(%.17g, %.17g, %.17g) d=(%.17g, %.17g, %.17g): %s\n", what, ray.o.x, ray.o.y, ray.o.z,
                 ray.d.x, ray.d.y, ray.d.z, why.c_str());
    std::abort();
}

}  // namespace lanecast_fuzz
