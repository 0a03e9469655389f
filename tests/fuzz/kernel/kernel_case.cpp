#include "kernel_case.hpp"

#include <cmath>
#include <cstring>
#include <limits>

namespace lanecast_fuzz {
namespace {

using lanecast::PlaneDesc;
using lanecast::SphereDesc;

/// Reads bytes in order; past the end every read is 0.
class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> b) : b_(b) {}
    std::uint8_t byte() { return i_ < b_.size() ? b_[i_++] : 0; }
    /// The next sizeof(U) bytes as a U (little-endian).
    template <class U>
    U raw() {
        static_assert(sizeof(U) <= 8);
        std::uint64_t bits = 0;
        for (std::size_t k = 0; k < sizeof(U); ++k) bits |= std::uint64_t(byte()) << (8 * k);
        U u;
        std::memcpy(&u, &bits, sizeof u);
        return u;
    }

private:
    std::span<const std::uint8_t> b_;
    std::size_t i_ = 0;
};

/// Values that break naive code: signed zeros, subnormals, float's and double's limits,
/// the float |x|² overflow edge, infinities and NaN.
constexpr double kSpecial[16] = {
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::denorm_min(),
    -std::numeric_limits<double>::denorm_min(), double(std::numeric_limits<float>::denorm_min()),
    std::numeric_limits<double>::min(), double(std::numeric_limits<float>::max()),
    1.8e19, 1e-19, 0x1p60, 1e300, -1e300, 1e-300, 1e38, -0x1p-60};

/// One number: mostly small values on a 1/64 grid (so that rays hit and ties happen), some
/// raw floats and doubles, special values and scaled values of extreme magnitude.
double value(Reader& r) {
    const std::uint8_t tag = r.byte();
    switch (tag % 16) {
        case 0: return 0.0;
        case 1: return -0.0;
        case 2: return std::numeric_limits<double>::denorm_min() * double(r.byte());
        case 3: return double(r.raw<double>());
        case 4: return double(r.raw<float>());
        case 5: return kSpecial[r.byte() % 16];
        case 6: return std::ldexp(double(r.raw<std::int16_t>()), int(std::int8_t(r.byte())) * 4);
        default: return double(r.raw<std::int16_t>()) / 64.0;
    }
}

SphereDesc sphere(Reader& r) {
    SphereDesc s;
    s.center = {value(r), value(r), value(r)};
    const std::uint8_t kind = r.byte();
    s.radius = kind % 8 == 0 ? value(r) : kind % 8 == 1 ? std::fabs(value(r)) : 0.25 + double(kind) / 16.0;
    s.color = {float(r.byte()) / 255.0f, 0.5f, 0.5f};
    return s;
}

PlaneDesc plane(Reader& r) {
    PlaneDesc p;
    p.point = {value(r), value(r), value(r)};
    p.normal = {value(r), value(r), value(r)};
    return p;
}

/// `n` spheres spread over [-64, 64]^3 from a seed (splitmix64): enough for the BVH.
void sphere_cloud(KernelCase& c, std::uint64_t seed, int n) {
    auto next = [&seed] {
        std::uint64_t z = (seed += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return double((z ^ (z >> 31)) >> 11) * 0x1p-53;
    };
    for (int i = 0; i < n; ++i)
        c.objects.emplace_back(SphereDesc{{128 * next() - 64, 128 * next() - 64, 128 * next() - 64}, 0.1 + 2 * next()});
}

lanecast::Vec3 anchor(const KernelCase& c, std::size_t k) {
    const auto& o = c.objects[k % c.objects.size()];
    return std::holds_alternative<SphereDesc>(o) ? std::get<SphereDesc>(o).center : std::get<PlaneDesc>(o).point;
}

/// A ray: free, aimed at an object's anchor (centre or plane point) plus an offset, or the
/// previous ray with one component replaced.
lanecast::Ray<double> ray(Reader& r, const KernelCase& c) {
    const std::uint8_t mode = r.byte();
    lanecast::Ray<double> ray{value(r), value(r), value(r), value(r), value(r), value(r)};
    if (mode % 4 == 1 && !c.objects.empty()) {
        const lanecast::Vec3 a = anchor(c, r.byte());
        ray.dx = a.x + ray.dx / 16 - ray.ox, ray.dy = a.y + ray.dy / 16 - ray.oy, ray.dz = a.z + ray.dz / 16 - ray.oz;
    } else if (mode % 4 == 2 && !c.rays.empty()) {
        lanecast::Ray<double> prev = c.rays.back();
        double* fields[6] = {&prev.ox, &prev.oy, &prev.oz, &prev.dx, &prev.dy, &prev.dz};
        *fields[(mode / 4) % 6] = ray.ox;
        ray = prev;
    }
    return ray;
}

}  // namespace

KernelCase decode_case(std::span<const std::uint8_t> bytes) {
    Reader r(bytes);
    KernelCase c;
    const std::uint8_t flags = r.byte();
    c.quadratic = flags & 1 ? lanecast::Quadratic::textbook : lanecast::Quadratic::stable;
    c.epsilon = (flags >> 1) % 4 == 0 ? 1e-6 : (flags >> 1) % 4 == 1 ? 0.0 : (flags >> 1) % 4 == 2 ? 1e-3 : value(r);
    const int objects = r.byte() % 18;
    for (int i = 0; i < objects; ++i) {
        const std::uint8_t kind = r.byte();
        if (kind % 4 == 3 && !c.objects.empty()) c.objects.push_back(c.objects[r.byte() % c.objects.size()]);
        else if (kind % 4 == 2) c.objects.emplace_back(plane(r));
        else c.objects.emplace_back(sphere(r));
    }
    if (flags & 0x80) sphere_cloud(c, r.raw<std::uint64_t>(), 760 + r.byte() % 64);
    const std::size_t n = 1 + r.byte() % 24;
    for (std::size_t i = 0; i < n; ++i) c.rays.push_back(ray(r, c));
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t kind = r.byte();
        c.intervals.push_back(kind % 2 ? lanecast::Interval<double>{value(r), value(r)}
                                       : lanecast::Interval<double>{double(kind) / 64.0, 1e3});
    }
    for (std::size_t i = 0; i < n; i += 8) c.masks.push_back((flags & 0x40) ? r.byte() : lanecast::kAllLanes);
    return c;
}

lanecast::SceneBuilder builder_of(const KernelCase& c) {
    lanecast::SceneBuilder b;
    b.epsilon(c.epsilon).quadratic(c.quadratic);
    for (const auto& o : c.objects) std::visit([&b](const auto& d) { b.add(d); }, o);
    return b;
}

}  // namespace lanecast_fuzz
