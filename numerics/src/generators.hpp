#pragma once
// The family generators behind families() and the helpers they share.
#include <numerics/families.hpp>
#include <numerics/sampling.hpp>

namespace numerics::gen {

Family regular(Mode mode, std::uint64_t seed);
Family far_small(Mode mode, std::uint64_t seed);
Family huge_near(Mode mode, std::uint64_t seed);
Family tangent(Mode mode, std::uint64_t seed);
Family surface_origin(Mode mode, std::uint64_t seed);
Family grazing_axis(Mode mode, std::uint64_t seed);
Family grazing_oblique(Mode mode, std::uint64_t seed);
Family unnormalized(Mode mode, std::uint64_t seed);
Family nonfinite(Mode mode, std::uint64_t seed);
Family overflow(Mode mode, std::uint64_t seed);

/// Rays of a case in general or coherent mode: fresh directions per ray, or one direction
/// per run of 8 rays (the packets the coherent path casts).
class Directions {
public:
    explicit Directions(Mode mode) noexcept : coherent_(mode == Mode::coherent) {}
    /// Ray i's direction: `fresh()` for general rays and for the first ray of each run of 8.
    template <class Fresh>
    lanecast::Vec3 next(std::size_t i, Fresh&& fresh) {
        if (!coherent_ || i % 8 == 0) last_ = fresh();
        return last_;
    }

private:
    bool coherent_;
    lanecast::Vec3 last_{0, 0, -1};
};

/// A ray whose origin is `distance` before `target` along the unit `dir`, direction `length`·dir.
[[nodiscard]] lanecast::Ray<double> aimed(const lanecast::Vec3& target, const lanecast::Vec3& dir, double distance,
                                          double length = 1);

/// `count` rays at points up to `reach`·r off the centre of a sphere (centre, r) seen along
/// the unit `w` from `dist` away: general rays start at the camera centre − dist·w with a
/// direction per ray; coherent rays share the direction w and start from the plane through
/// the camera perpendicular to w.
void disk_rays(Case& c, Mode mode, Rng& rng, const lanecast::Vec3& centre, double r, const lanecast::Vec3& w,
               double dist, int count, double reach);

/// An orthographic case: the view plane hres × vres, pixel size s, at z = zw.
[[nodiscard]] Case ortho_case(int hres, int vres, double s, double zw);

/// A family of `count` cases; case k is make(k, rng) with rng seeded from the k-th draw of
/// `seed`, and that seed is recorded in the case (a failure names it; it regenerates it).
template <class Make>
[[nodiscard]] Family draw(const char* name, Mode mode, std::uint64_t seed, int count, Make&& make) {
    Rng rng(seed);
    Family f{name, mode, {}};
    for (int k = 0; k < count; ++k) {
        const std::uint64_t s = rng.next_seed();
        Rng local(s);
        Case c = make(k, local);
        c.seed = s;
        f.cases.push_back(std::move(c));
    }
    return f;
}

/// The pixel-centre x of column c (eq. 3.10, in double): s(c − hres/2 + 0.5).
[[nodiscard]] double pixel_x(const lanecast::ViewPlane& vp, int c) noexcept;

}  // namespace numerics::gen
