#include "kernel_diff.hpp"

#include "kernel_contract.hpp"
#include "kernel_queries.hpp"
#include "kernel_reference.hpp"

#include <cstring>

namespace lanecast_fuzz {
namespace {

using lanecast::Accel;

/// Accel::automatic builds the BVH from this many spheres (README, docs/design.md §12).
constexpr std::size_t kDocumentedCrossover = 768;

struct Build {
    std::string name;
    lanecast::Expected<lanecast::Scene> scene;
};

std::vector<Build> builds(const KernelCase& c, lanecast::Precisions p) {
    std::vector<Build> out;
    for (const lanecast::Isa isa : lanecast::supported_isas())
        for (const Accel accel : {Accel::none, Accel::bvh, Accel::automatic}) {
            lanecast::SceneBuilder b = builder_of(c);
            b.isa(isa).accel(accel);
            const char* an = accel == Accel::none ? "brute force" : accel == Accel::bvh ? "bvh" : "automatic";
            out.push_back({std::string(lanecast::to_string(isa)) + " " + an, b.build(p)});
        }
    return out;
}

bool same(const Answer& x, const Answer& y) {
    return x.status == y.status && x.id == y.id && x.t_bits == y.t_bits && x.active == y.active;
}

template <class T>
std::string check_precision(const std::vector<Build>& all, const KernelCase& c) {
    const lanecast::Scene& first = all.front().scene.value();
    const std::vector<Answer> expected = ask_all<T>(first, c);
    const char* precision = sizeof(T) == 4 ? "float " : "double ";
    for (const Answer& a : expected)
        if (std::string why = contract_violation(a, expected, first.size()); !why.empty())
            return precision + all.front().name + ": contract: " + why;
    const Reference ref = Reference::of<T>(first);
    for (const Answer& a : expected)
        if (a.kind == AnswerKind::nearest && a.active)
            if (std::string why = ref.mismatch(a); !why.empty())
                return precision + all.front().name + ": against scalar_ref (long double): " + describe(a) + why;
    for (std::size_t b = 1; b < all.size(); ++b) {
        const std::vector<Answer> got = ask_all<T>(all[b].scene.value(), c);
        for (std::size_t i = 0; i < expected.size(); ++i)
            if (!same(expected[i], got[i]))
                return precision + all[b].name + " differs from " + all.front().name + ": " + describe(got[i]) + "id " +
                       std::to_string(got[i].id) + " t " + std::to_string(got[i].t) + ", expected id " +
                       std::to_string(expected[i].id) + " t " + std::to_string(expected[i].t) +
                       (got[i].kind == AnswerKind::geometry ? " (geometry field)" : "");
    }
    return {};
}

}  // namespace

std::string run_case(const KernelCase& c) {
    lanecast::Precisions p = lanecast::Precisions::both;
    std::vector<Build> all = builds(c, p);
    if (all.front().scene.code() == lanecast::ErrorCode::beyond_float_range) {
        p = lanecast::Precisions::double_only;
        all = builds(c, p);
    }
    for (const Build& b : all) {
        if (b.scene.code() != all.front().scene.code() || b.scene.error() != all.front().scene.error())
            return b.name + " build: \"" + b.scene.error() + "\", but " + all.front().name + ": \"" + all.front().scene.error() + "\"";
        if (!b.scene) continue;
        const bool bvh = b.name.ends_with("bvh") ||
                         (b.name.ends_with("automatic") && b.scene->sphere_count() >= kDocumentedCrossover);
        if ((b.scene->accel() == Accel::bvh) != (bvh && b.scene->sphere_count() > 0))
            return b.name + " built " + b.scene->describe();
    }
    if (!all.front().scene) return {};
    if (p != lanecast::Precisions::double_only)
        if (std::string why = check_precision<float>(all, c); !why.empty()) return why;
    return check_precision<double>(all, c);
}

}  // namespace lanecast_fuzz
