// scalar_ref_selftest, ray-level cases: docs/design.md §5 semantics with exact expectations,
// for float, double, long double and __float128, both sphere formulations.
#include "selftest_check.hpp"

#include <limits>

namespace selftest {
namespace {

using scalar_ref::Quadratic;

template <class Real>
struct Case {
    scalar_ref::World<Real> w;
    std::string name;
    Quadratic quad;

    Case(Quadratic q, const std::string& what)
        : name(std::string(type_name<Real>()) + "/" + quad_name(q) + ": " + what), quad(q) {}
    void sphere(Real cx, Real cy, Real cz, Real r, scalar_ref::RGBColor c = scalar_ref::white) {
        w.add_sphere({cx, cy, cz}, r, c, quad);
    }
    void plane(Real px, Real py, Real pz, Real nx, Real ny, Real nz) { w.add_plane({px, py, pz}, {nx, ny, nz}); }
    scalar_ref::ShadeRec<Real> cast(Real ox, Real oy, Real oz, Real dx, Real dy, Real dz) const {
        return w.hit_bare_bones_objects(scalar_ref::Ray<Real>({ox, oy, oz}, {dx, dy, dz}));
    }
    void expect_miss(const scalar_ref::ShadeRec<Real>& s) const {
        check(!s.hit_an_object && s.object_id == -1 && !(s.t < scalar_ref::ref_infinity<Real>()),
              name + ": expected a miss, got id " + std::to_string(s.object_id) + " t " + str(s.t));
    }
    void expect_hit(const scalar_ref::ShadeRec<Real>& s, int id, Real t) const {
        check(s.hit_an_object && s.object_id == id && s.t == t,
              name + ": expected id " + std::to_string(id) + " t " + str(t) + ", got id " +
                  std::to_string(s.object_id) + " t " + str(s.t));
    }
};

template <class Real>
void cases(Quadratic q) {
    const Real nan = std::numeric_limits<double>::quiet_NaN();
    const Real inf = scalar_ref::ref_infinity<Real>();
    {
        Case<Real> k(q, "origin inside hits the far side");
        k.sphere(0, 0, 0, 2);
        const auto s = k.cast(0, 0, 0, 0, 0, -1);
        k.expect_hit(s, 0, 2);
        check(s.normal == scalar_ref::Normal<Real>(0, 0, -1) && s.local_hit_point == scalar_ref::Point3D<Real>(0, 0, -2),
              k.name + ": normal/hit point of the far side");
    }
    {
        Case<Real> k(q, "origin on the surface");
        k.sphere(0, 0, 0, 5);
        k.expect_miss(k.cast(3, 4, 0, 3, 4, 0));    // pointing out: roots 0 and −2
        k.expect_hit(k.cast(3, 4, 0, -3, -4, 0), 0, 2);  // pointing in: roots 0 and 2
    }
    {
        Case<Real> k(q, "tangent ray (disc = 0) hits with t exact");
        k.sphere(0, 0, 0, 1);
        const auto s = k.cast(1, 0, 5, 0, 0, -1);
        k.expect_hit(s, 0, 5);
        check(s.normal == scalar_ref::Normal<Real>(1, 0, 0), k.name + ": tangent normal");
    }
    {
        Case<Real> k(q, "origin at the tangent point (b' = 0, delta = 0)");
        k.sphere(0, 0, 0, 1);
        k.expect_miss(k.cast(1, 0, 0, 0, 0, -1));  // double root t = 0 ≤ epsilon
        k.w.set_epsilon(Real(-1));
        k.expect_hit(k.cast(1, 0, 0, 0, 0, -1), 0, 0);
    }
    {
        Case<Real> k(q, "epsilon is strict");
        k.plane(0, 0, 0, 0, 0, 1);
        k.sphere(0, 0, -1, 1);
        k.w.set_epsilon(Real(0.5));
        const auto s = k.cast(0, 0, Real(0.5), 0, 0, -1);  // plane t = 0.5, sphere roots 0.5 and 2.5
        k.expect_hit(s, 1, Real(2.5));
        k.w.set_epsilon(Real(0.25));
        k.expect_hit(k.cast(0, 0, Real(0.5), 0, 0, -1), 0, Real(0.5));  // tie at 0.5: plane (id 0)
    }
    {
        Case<Real> k(q, "plane: parallel and in-plane rays miss");
        k.plane(0, 0, 0, 0, 1, 0);
        k.expect_miss(k.cast(0, 1, 0, 1, 0, 0));
        k.expect_miss(k.cast(0, 0, 0, 1, 0, 0));
        k.expect_miss(k.cast(0, -1, 0, 0, 0, 1));
        const auto s = k.cast(1, 5, 2, 0, -2, 0);
        k.expect_hit(s, 0, Real(2.5));
        check(s.normal == scalar_ref::Normal<Real>(0, 1, 0) && s.local_hit_point == scalar_ref::Point3D<Real>(1, 0, 2),
              k.name + ": plane normal and hit point");
        // Object level (the world loop alone would mask t = +inf): parallel → false, nothing written.
        const scalar_ref::Plane<Real> tilted({0, 0, 0}, {0, 0, 2});
        scalar_ref::ShadeRec<Real> sr(k.w);
        Real t = -1;
        check(!tilted.hit(scalar_ref::Ray<Real>({0, 0, -1}, {1, 0, 0}), t, sr) && t == -1,
              k.name + ": Plane::hit parallel (t = 2/+0 = +inf) is rejected");
        check(tilted.hit(scalar_ref::Ray<Real>({0, 0, 1}, {0, 0, -1}), t, sr) && t == 1 &&
                  sr.normal == scalar_ref::Normal<Real>(0, 0, 2),
              k.name + ": Plane::hit keeps the normal as given");
    }
    {
        Case<Real> k(q, "negative epsilon: the smaller root is tried first");
        k.sphere(0, 0, 0, 1);
        k.w.set_epsilon(Real(-10));
        k.expect_hit(k.cast(0, 0, -2, 0, 0, -1), 0, -3);  // roots -3 and -1
    }
    {
        Case<Real> k(q, "exact tie: the lower id wins");
        k.sphere(0, 0, 0, 1, scalar_ref::red);
        k.sphere(0, 0, 0, 1, scalar_ref::white);
        k.plane(0, 0, 1, 0, 0, 1);
        const auto s = k.cast(0, 0, 5, 0, 0, -1);
        k.expect_hit(s, 0, 4);
        check(s.color == scalar_ref::red, k.name + ": colour of id 0");
    }
    {
        Case<Real> k(q, "nearest wins; its normal and hit point are reported");
        k.sphere(0, 0, -10, 1);
        k.sphere(0, 0, 0, 1);
        k.plane(0, 0, -20, 0, 0, 1);
        const auto s = k.cast(0, 0, 5, 0, 0, -1);
        k.expect_hit(s, 1, 4);
        check(s.normal == scalar_ref::Normal<Real>(0, 0, 1) && s.local_hit_point == scalar_ref::Point3D<Real>(0, 0, 1),
              k.name + ": winner's normal and hit point");
        k.expect_hit(k.cast(0, 0, -15, 0, 0, -1), 2, 5);
        k.expect_miss(k.cast(0, 0, -25, 0, 0, -1));
    }
    {
        // Origin at the centre, r = 2^-k, d = (0, 0, -2^-k): exit root t = 1 exactly, but a·Δ
        // = 2^-4k underflows to 0, so q = 0 (the guarded case). Listing 3.6's disc underflows too.
        const int k2 = sizeof(Real) == sizeof(float) ? 40 : sizeof(Real) == sizeof(double) ? 270 : 4200;
        Real p = 1;
        for (int i = 0; i < k2; i++) p *= Real(0.5);
        Case<Real> k(q, "b' = 0 with a*delta underflowing");
        k.sphere(0, 0, 0, p);
        const auto s = k.cast(0, 0, 0, 0, 0, -p);
        if (q == Quadratic::stable) k.expect_hit(s, 0, 1);
        else k.expect_miss(s);
    }
    {
        // |f|² overflows float (f = 3e19, r = 1e19): the entry root is 2e19, the exit root 4e19.
        Case<Real> k(q, "|f|^2 overflow gives a miss or the entry root, never the exit root");
        k.sphere(0, 0, 0, Real(1e19));
        const auto s = k.cast(0, 0, Real(3e19), 0, 0, -1);
        const bool entry = s.hit_an_object && scalar_ref::ref_fabs(s.t - Real(2e19)) <= Real(1e-5) * Real(2e19);
        check(!s.hit_an_object || entry, k.name + ": got t " + str(s.t));
        check(sizeof(Real) == sizeof(float) || entry, k.name + ": double and wider must hit, got t " + str(s.t));
    }
    {
        Case<Real> k(q, "NaN, inf and zero directions never hit");
        k.sphere(0, 0, 0, 1);
        k.plane(0, 0, -5, 0, 0, 1);
        k.expect_miss(k.cast(nan, 0, 5, 0, 0, -1));
        k.expect_miss(k.cast(0, 0, 5, 0, nan, -1));
        k.expect_miss(k.cast(0, 0, inf, 0, 0, -1));
        k.expect_miss(k.cast(0, 0, 5, 0, 0, -inf));
        k.expect_miss(k.cast(0, 0, 5, 0, 0, 0));
        k.expect_miss(k.cast(0, 0, 0, 0, 0, 0));
    }
}

}  // namespace

void run_hit_cases() {
    for (const Quadratic q : {Quadratic::stable, Quadratic::textbook}) {
        cases<float>(q);
        cases<double>(q);
        cases<long double>(q);
        cases<__float128>(q);
    }
}

}  // namespace selftest

int main() {
    selftest::run_hit_cases();
    selftest::run_render_cases();
    selftest::run_camera_cases();
    if (selftest::failures != 0) {
        std::fprintf(stderr, "scalar_ref_selftest: %d check(s) failed\n", selftest::failures);
        return 1;
    }
    std::printf("scalar_ref_selftest: all checks passed\n");
    return 0;
}
