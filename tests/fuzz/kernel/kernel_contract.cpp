#include "kernel_contract.hpp"

#include <cmath>
#include <cstdio>

namespace lanecast_fuzz {

std::string describe(const Answer& a) {
    char buf[400];
    const auto& r = a.asked;
    std::snprintf(buf, sizeof buf, "%s ray %zu (o=(%a, %a, %a) d=(%a, %a, %a) interval (%a, %a)): ", a.query, a.ray, r.ox,
                  r.oy, r.oz, r.dx, r.dy, r.dz, a.lo, a.hi);
    return buf;
}

std::string contract_violation(const Answer& a, const std::vector<Answer>& all, std::size_t objects) {
    if (a.status != 0) return describe(a) + "status " + std::to_string(a.status);
    if (a.kind == AnswerKind::geometry) return {};
    const auto& r = a.asked;
    const bool finite = std::isfinite(r.ox) && std::isfinite(r.oy) && std::isfinite(r.oz) && std::isfinite(r.dx) &&
                        std::isfinite(r.dy) && std::isfinite(r.dz);
    const bool zero_dir = r.dx == 0 && r.dy == 0 && r.dz == 0;
    const bool must_miss = !a.active || !finite || zero_dir || !(a.lo < a.hi);
    if (a.kind == AnswerKind::occlusion) {
        if (must_miss && a.id != 0) return describe(a) + "occluded, but the ray must miss";
        const Answer& n = all[std::size_t(a.pair)];
        if (a.active && a.id != int(n.t < a.hi))
            return describe(a) + "occluded " + std::to_string(a.id) + " but the nearest hit is id " + std::to_string(n.id) +
                   " t " + std::to_string(n.t);
        return {};
    }
    char buf[96];
    std::snprintf(buf, sizeof buf, "id %d t %a", int(a.id), a.t);
    const bool miss = a.id == -1 && std::isinf(a.t) && a.t > 0;
    if (must_miss && !miss) return describe(a) + buf + ", but the ray must miss";
    if (miss) return {};
    if (a.id < 0 || std::size_t(a.id) >= objects) return describe(a) + buf + ": no such object";
    if (!(a.lo < a.t && a.t < a.hi)) return describe(a) + buf + ": t outside the interval";
    return {};
}

}  // namespace lanecast_fuzz
