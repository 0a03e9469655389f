// NaN, ±inf and zero-direction lanes mixed into packets of valid rays (docs/design.md §5): those
// lanes miss, and every other lane's answer is bitwise the one it gets without them — with
// the bad lanes masked off, or replaced by a copy of a valid ray; the same for coherent
// packets (bad origins per lane) and for streams.
#include "stiff_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <span>

namespace {

using lanecast::Hit;
using lanecast::Ray;

template <class T>
bool valid(const Ray<T>& r) {
    const T c[6] = {r.ox, r.oy, r.oz, r.dx, r.dy, r.dz};
    for (const T v : c)
        if (!std::isfinite(v)) return false;
    return r.dx != 0 || r.dy != 0 || r.dz != 0;
}

template <class T>
bool same(const Hit<T>& a, const Hit<T>& b) {
    return a.id == b.id && std::memcmp(&a.t, &b.t, sizeof(T)) == 0;
}

// Eight rays as a RayPacket, or as a CoherentPacket with ray 0's direction.
template <class T>
lanecast::HitPacket<T> cast_packet(const lanecast::Scene& s, const Ray<T>* r, lanecast::LaneMask mask, bool coherent) {
    lanecast::HitPacket<T> h;
    if (coherent) {
        lanecast::CoherentPacket<T> p{};
        for (int l = 0; l < 8; ++l) p.ox[l] = r[l].ox, p.oy[l] = r[l].oy, p.oz[l] = r[l].oz;
        p.dx = r[0].dx, p.dy = r[0].dy, p.dz = r[0].dz;
        EXPECT_EQ(s.intersect(p, h, mask), lanecast::Status::ok);
    } else {
        lanecast::RayPacket<T> p{};
        for (int l = 0; l < 8; ++l)
            p.ox[l] = r[l].ox, p.oy[l] = r[l].oy, p.oz[l] = r[l].oz, p.dx[l] = r[l].dx, p.dy[l] = r[l].dy, p.dz[l] = r[l].dz;
        EXPECT_EQ(s.intersect(p, h, mask), lanecast::Status::ok);
    }
    return h;
}

// One case: every packet with and without its bad lanes; the stream with and without them.
template <class T>
void check_case(const lanecast::Scene& scene, const std::vector<Ray<T>>& rays, bool coherent) {
    std::vector<Ray<T>> good;
    for (const Ray<T>& r : rays)
        if (valid(r)) good.push_back(r);
    for (std::size_t base = 0; base + 8 <= rays.size(); base += 8) {
        const Ray<T>* r = &rays[base];
        lanecast::LaneMask ok = 0;
        int donor = -1;
        for (int l = 0; l < 8; ++l)
            if (valid(r[l])) ok = lanecast::LaneMask(ok | (1u << l)), donor = donor < 0 ? l : donor;
        if (donor < 0 || ok == lanecast::kAllLanes) continue;
        Ray<T> patched[8];
        for (int l = 0; l < 8; ++l) patched[l] = valid(r[l]) ? r[l] : r[donor];
        const auto all = cast_packet(scene, r, lanecast::kAllLanes, coherent);
        const auto masked = cast_packet(scene, r, ok, coherent);
        const auto clean = cast_packet(scene, patched, lanecast::kAllLanes, coherent);
        for (int l = 0; l < 8; ++l) {
            SCOPED_TRACE("ray " + std::to_string(base + std::size_t(l)) + " (packet lane " + std::to_string(l) + ")");
            const Hit<T> a{all.t[l], all.id[l]}, m{masked.t[l], masked.id[l]}, c{clean.t[l], clean.id[l]};
            if ((ok >> l) & 1u) {
                EXPECT_TRUE(same(a, m)) << "with bad lanes " << a.id << " " << a.t << ", masked " << m.id << " " << m.t;
                EXPECT_TRUE(same(a, c)) << "with bad lanes " << a.id << " " << a.t << ", replaced " << c.id << " " << c.t;
            } else {
                EXPECT_EQ(a.id, -1) << "a NaN/inf/zero lane hit";
                EXPECT_EQ(a.t, std::numeric_limits<T>::infinity());
            }
        }
    }
    std::vector<Hit<T>> mixed(rays.size()), alone(good.size());
    ASSERT_EQ(scene.intersect(std::span<const Ray<T>>(rays), std::span<Hit<T>>(mixed)), lanecast::Status::ok);
    ASSERT_EQ(scene.intersect(std::span<const Ray<T>>(good), std::span<Hit<T>>(alone)), lanecast::Status::ok);
    for (std::size_t i = 0, j = 0; i < rays.size(); ++i) {
        if (!valid(rays[i])) {
            EXPECT_EQ(mixed[i].id, -1) << "stream ray " << i;
            continue;
        }
        EXPECT_TRUE(same(mixed[i], alone[j])) << "stream ray " << i << " differs when the bad rays are removed";
        ++j;
    }
}

template <class T>
class NonFiniteLanes : public testing::Test {};
using Precisions = testing::Types<float, double>;
TYPED_TEST_SUITE(NonFiniteLanes, Precisions);

TYPED_TEST(NonFiniteLanes, OtherLanesAreBitwiseUnaffected) {
    using T = TypeParam;
    const numerics::FamilyInfo& info = *numerics::find_family("nonfinite");
    for (const numerics::Mode mode : info.modes) {
    std::string error;
    const auto* rf = stiff::referenced<T>(info, mode, error);
    ASSERT_NE(rf, nullptr) << error;
    SCOPED_TRACE(std::string(numerics::to_string(mode)) + " seed " + std::to_string(stiff::family_seed(info.name, mode)));
    for (const lanecast::Isa isa : lanecast::supported_isas())
        for (const auto q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook})
            for (std::size_t k = 0; k < rf->refs.size(); ++k) {
                SCOPED_TRACE(std::string(lanecast::to_string(isa)) + (q == lanecast::Quadratic::stable ? " stable" : " textbook") +
                             " case " + std::to_string(k));
                auto scene = numerics::build_scene(rf->family.cases[k], q, isa);
                ASSERT_TRUE(scene.has_value()) << scene.error();
                check_case<T>(*scene, rf->refs[k].rays(), mode == numerics::Mode::coherent);
            }
    }
}

}  // namespace
