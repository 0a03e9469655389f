#include "kernel_case_print.hpp"

#include <cstdio>

namespace lanecast_fuzz {

std::string print_case(const KernelCase& c, std::size_t max_objects) {
    std::string out;
    char buf[320];
    std::snprintf(buf, sizeof buf, "epsilon %a, %s, %zu objects\n", c.epsilon,
                  c.quadratic == lanecast::Quadratic::stable ? "stable" : "textbook", c.objects.size());
    out += buf;
    for (std::size_t i = 0; i < c.objects.size() && i < max_objects; ++i) {
        if (const auto* s = std::get_if<lanecast::SphereDesc>(&c.objects[i]))
            std::snprintf(buf, sizeof buf, "  %zu sphere {{%a, %a, %a}, %a}\n", i, s->center.x, s->center.y, s->center.z, s->radius);
        else {
            const auto& p = std::get<lanecast::PlaneDesc>(c.objects[i]);
            std::snprintf(buf, sizeof buf, "  %zu plane {{%a, %a, %a}, {%a, %a, %a}}\n", i, p.point.x, p.point.y, p.point.z,
                          p.normal.x, p.normal.y, p.normal.z);
        }
        out += buf;
    }
    for (std::size_t i = 0; i < c.rays.size(); ++i) {
        const auto& r = c.rays[i];
        std::snprintf(buf, sizeof buf, "  ray %zu {%a, %a, %a, %a, %a, %a} interval (%a, %a) mask 0x%02x\n", i, r.ox, r.oy, r.oz,
                      r.dx, r.dy, r.dz, c.intervals[i].tmin, c.intervals[i].tmax, unsigned(c.masks[i / 8]));
        out += buf;
    }
    return out;
}

}  // namespace lanecast_fuzz
