// Runs a case's rays through each kernel entry point, as a host would call it.
#include <numerics/paths.hpp>

#include <algorithm>
#include <cstring>
#include <span>
#include <string>

namespace numerics {

using lanecast::Expected;
using lanecast::Hit;
using lanecast::Ray;

const char* to_string(Path p) noexcept {
    switch (p) {
        case Path::packet: return "packet";
        case Path::stream: return "stream";
        case Path::coherent: return "coherent";
        case Path::render_binned: return "render-binned";
        case Path::render_unbinned: return "render-unbinned";
    }
    return "?";
}

bool applicable(Path p, Mode m) noexcept {
    switch (p) {
        case Path::packet:
        case Path::stream: return true;
        case Path::coherent: return m != Mode::general;
        case Path::render_binned:
        case Path::render_unbinned: return m == Mode::ortho;
    }
    return false;
}

Expected<lanecast::Scene> build_scene(const Case& c, lanecast::Quadratic q, lanecast::Isa isa) {
    lanecast::SceneBuilder b;
    b.epsilon(c.epsilon).quadratic(q).isa(isa);
    for (const Object& o : c.objects) {
        if (o.is_sphere) b.add(o.sphere); else b.add(o.plane);
    }
    auto both = b.build();
    return both ? both : b.build(lanecast::Precisions::double_only);
}

template <class T>
std::vector<Ray<T>> rays_in(const Case& c) {
    std::vector<Ray<T>> out;
    if (c.rays.empty()) {
        const lanecast::ViewPlane& vp = c.view;
        const T s = T(vp.pixel_size);
        for (int r = 0; r < vp.vres; ++r)
            for (int col = 0; col < vp.hres; ++col)
                out.push_back({s * T(double(col) - 0.5 * vp.hres + 0.5), s * T(double(r) - 0.5 * vp.vres + 0.5), T(vp.zw),
                               T(0), T(0), T(-1)});
        return out;
    }
    for (const Ray<double>& r : c.rays) out.push_back({T(r.ox), T(r.oy), T(r.oz), T(r.dx), T(r.dy), T(r.dz)});
    return out;
}

namespace {

template <class T>
Expected<std::vector<Hit<T>>> failed(const std::string& what) {
    return Expected<std::vector<Hit<T>>>::failure(what);
}

// Compared as bits: a NaN shared direction is still one direction.
template <class T>
bool same_bits(T a, T b) noexcept {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Copies a packet's first n lanes out.
template <class T>
void take(const lanecast::HitPacket<T>& h, std::size_t base, std::size_t n, std::vector<Hit<T>>& out) {
    for (std::size_t l = 0; l < n; ++l) out[base + l] = Hit<T>{h.t[l], h.id[l]};
}

template <class T>
Expected<std::vector<Hit<T>>> render(const lanecast::Scene& scene, const Case& c, std::size_t n, bool binning) {
    lanecast::RenderOptions opt;
    opt.precision = sizeof(T) == sizeof(float) ? lanecast::Precision::f32 : lanecast::Precision::f64;
    opt.binning = binning;
    // One thread: the frames are tiny (waking a team costs more than the frame), and each
    // pixel's answer does not depend on how tiles are shared out.
    opt.threads = 1;
    auto frame = lanecast::render(scene, c.view, opt);
    if (!frame) return failed<T>(frame.error());
    if (frame->t.size() != n) return failed<T>("render: frame size differs from the case's pixel count");
    std::vector<Hit<T>> out(n);
    // A float frame holds float t widened exactly, so narrowing back is exact.
    for (std::size_t i = 0; i < n; ++i) out[i] = Hit<T>{T(frame->t[i]), frame->id[i]};
    return out;
}

}  // namespace

template <class T>
Expected<std::vector<Hit<T>>> cast(const lanecast::Scene& scene, const Case& c, const std::vector<Ray<T>>& rays, Path path) {
    const bool render_path = path == Path::render_binned || path == Path::render_unbinned;
    if (render_path && !c.rays.empty())
        return failed<T>(std::string(to_string(path)) + ": needs the pixel rays of a view plane");
    const std::size_t n = rays.size();
    std::vector<Hit<T>> out(n);
    lanecast::Status st = lanecast::Status::ok;
    if (path == Path::stream) {
        st = scene.intersect(std::span<const Ray<T>>(rays), std::span<Hit<T>>(out));
    } else if (path == Path::packet || path == Path::coherent) {
        for (std::size_t base = 0; base < n && st == lanecast::Status::ok; base += 8) {
            const std::size_t m = std::min<std::size_t>(8, n - base);
            lanecast::HitPacket<T> h;
            if (path == Path::packet) {
                lanecast::RayPacket<T> p{};
                for (std::size_t l = 0; l < m; ++l) {
                    const Ray<T>& r = rays[base + l];
                    p.ox[l] = r.ox, p.oy[l] = r.oy, p.oz[l] = r.oz, p.dx[l] = r.dx, p.dy[l] = r.dy, p.dz[l] = r.dz;
                }
                st = scene.intersect(p, h, lanecast::lanes_first(int(m)));
            } else {
                lanecast::CoherentPacket<T> p{};
                const Ray<T>& first = rays[base];
                p.dx = first.dx, p.dy = first.dy, p.dz = first.dz;
                for (std::size_t l = 0; l < m; ++l) {
                    const Ray<T>& r = rays[base + l];
                    if (!same_bits(r.dx, first.dx) || !same_bits(r.dy, first.dy) || !same_bits(r.dz, first.dz))
                        return failed<T>("coherent: rays " + std::to_string(base) + ".." + std::to_string(base + m - 1) +
                                         " do not share a direction");
                    p.ox[l] = r.ox, p.oy[l] = r.oy, p.oz[l] = r.oz;
                }
                st = scene.intersect(p, h, lanecast::lanes_first(int(m)));
            }
            take(h, base, m, out);
        }
    } else {
        return render<T>(scene, c, n, path == Path::render_binned);
    }
    if (st != lanecast::Status::ok) return failed<T>(std::string(to_string(path)) + ": " + lanecast::to_string(st));
    return out;
}

template std::vector<Ray<float>> rays_in<float>(const Case&);
template std::vector<Ray<double>> rays_in<double>(const Case&);
template Expected<std::vector<Hit<float>>> cast<float>(const lanecast::Scene&, const Case&, const std::vector<Ray<float>>&, Path);
template Expected<std::vector<Hit<double>>> cast<double>(const lanecast::Scene&, const Case&, const std::vector<Ray<double>>&, Path);

}  // namespace numerics
