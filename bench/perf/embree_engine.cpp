// Embree 3 as an expert would use it for this workload: one device, one static scene of
// high build quality, spheres as native sphere points, planes as user geometry with huge
// finite bounds, rtcIntersect8 on 8-ray packets.
#include "embree_engine.hpp"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace lanecast::bench {

namespace {

/// Planes in float, point–normal form (the kernel's normalized normals).
struct PlaneF {
    float px, py, pz, nx, ny, nz;
};

/// A box that contains every ray this program casts yet keeps Embree's surface-area
/// arithmetic finite in float (1e30 would overflow the area to inf).
constexpr float kHuge = 1e15f;

void plane_bounds(const RTCBoundsFunctionArguments* a) {
    *a->bounds_o = RTCBounds{-kHuge, -kHuge, -kHuge, 0, kHuge, kHuge, kHuge, 0};
}

/// t = ((a − o)·n) / (d·n) (docs/design.md §5), accepted if tnear < t < tfar (strict, like the kernel).
void plane_intersect(const RTCIntersectFunctionNArguments* a) {
    const PlaneF& p = static_cast<const PlaneF*>(a->geometryUserPtr)[a->primID];
    RTCRayN* ray = RTCRayHitN_RayN(a->rayhit, a->N);
    RTCHitN* hit = RTCRayHitN_HitN(a->rayhit, a->N);
    for (unsigned i = 0; i < a->N; ++i) {
        if (a->valid[i] != -1) continue;
        const unsigned n = a->N;
        const float num = (p.px - RTCRayN_org_x(ray, n, i)) * p.nx + (p.py - RTCRayN_org_y(ray, n, i)) * p.ny +
                          (p.pz - RTCRayN_org_z(ray, n, i)) * p.nz;
        const float den = RTCRayN_dir_x(ray, n, i) * p.nx + RTCRayN_dir_y(ray, n, i) * p.ny +
                          RTCRayN_dir_z(ray, n, i) * p.nz;
        const float t = num / den;
        if (!(RTCRayN_tnear(ray, n, i) < t && t < RTCRayN_tfar(ray, n, i))) continue;
        RTCRayN_tfar(ray, n, i) = t;
        RTCHitN_Ng_x(hit, n, i) = p.nx, RTCHitN_Ng_y(hit, n, i) = p.ny, RTCHitN_Ng_z(hit, n, i) = p.nz;
        RTCHitN_u(hit, n, i) = 0, RTCHitN_v(hit, n, i) = 0;
        RTCHitN_primID(hit, n, i) = a->primID;
        RTCHitN_geomID(hit, n, i) = a->geomID;
        RTCHitN_instID(hit, n, i, 0) = a->context->instID[0];
    }
}

void on_error(void*, RTCError code, const char* message) {
    std::fprintf(stderr, "lanecast_bench: embree error %d: %s\n", static_cast<int>(code), message);
    std::exit(2);
}

class Engine final : public EmbreeEngine {
public:
    explicit Engine(const Scene& scene) : epsilon_(float(scene.epsilon())), background_(scene.background()) {
        device_ = rtcNewDevice("threads=1");
        rtcSetDeviceErrorFunction(device_, on_error, nullptr);
        scene_ = rtcNewScene(device_);
        rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
        std::vector<float> spheres;
        for (int id = 0; id < int(scene.size()); ++id) {
            colours_.push_back(scene.color(id));
            if (scene.is_sphere(id)) {
                const SphereDesc s = scene.sphere(id);
                spheres.insert(spheres.end(), {float(s.center.x), float(s.center.y), float(s.center.z), float(s.radius)});
                sphere_ids_.push_back(id);
            } else {
                const PlaneDesc p = scene.plane(id);
                planes_.push_back({float(p.point.x), float(p.point.y), float(p.point.z), float(p.normal.x),
                                   float(p.normal.y), float(p.normal.z)});
                plane_ids_.push_back(id);
            }
        }
        if (!sphere_ids_.empty()) {
            RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
            auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                                  4 * sizeof(float), sphere_ids_.size()));
            std::copy(spheres.begin(), spheres.end(), v);
            sphere_geom_ = attach(g);
        }
        if (!plane_ids_.empty()) {
            RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
            rtcSetGeometryUserPrimitiveCount(g, unsigned(planes_.size()));
            rtcSetGeometryUserData(g, planes_.data());
            rtcSetGeometryBoundsFunction(g, plane_bounds, nullptr);
            rtcSetGeometryIntersectFunction(g, plane_intersect);
            plane_geom_ = attach(g);
        }
        rtcCommitScene(scene_);
    }
    ~Engine() override {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    Engine(const Engine&) = delete;
    Engine& operator=(const Engine&) = delete;

    void intersect(std::span<const RayPacket<float>> rays, std::span<HitPacket<float>> hits,
                   bool coherent) const override {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        alignas(32) static constexpr int valid[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
        for (std::size_t k = 0; k < rays.size(); ++k) {
            const RayPacket<float>& p = rays[k];
            RTCRayHit8 rh;
            for (int l = 0; l < 8; ++l) set_ray(rh, l, p.ox[l], p.oy[l], p.oz[l], p.dx[l], p.dy[l], p.dz[l]);
            rtcIntersect8(valid, scene_, &ctx, &rh);
            for (int l = 0; l < 8; ++l) hits[k].id[l] = object_id(rh, l), hits[k].t[l] = hit_t(rh, l);
        }
    }

    void render_into(Frame& frame, const ViewPlane& vp) const override {
        const std::size_t n = std::size_t(vp.hres) * std::size_t(vp.vres);
        frame.hres = vp.hres, frame.vres = vp.vres;
        frame.id.resize(n), frame.t.resize(n), frame.rgb.resize(n);
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        const auto s = float(vp.pixel_size), zw = float(vp.zw);
        for (int r = 0; r < vp.vres; ++r) {
            const float y = s * float(double(r) - 0.5 * vp.vres + 0.5);  // eq. 3.10, as the kernel rounds it
            for (int c0 = 0; c0 < vp.hres; c0 += 8) {
                alignas(32) int valid[8];
                RTCRayHit8 rh;
                for (int l = 0; l < 8; ++l) {
                    valid[l] = c0 + l < vp.hres ? -1 : 0;
                    set_ray(rh, l, s * float(double(c0 + l) - 0.5 * vp.hres + 0.5), y, zw, 0, 0, -1);
                }
                rtcIntersect8(valid, scene_, &ctx, &rh);
                for (int l = 0; l < 8 && c0 + l < vp.hres; ++l) {
                    const std::size_t i = std::size_t(r) * std::size_t(vp.hres) + std::size_t(c0 + l);
                    const int id = object_id(rh, l);
                    frame.id[i] = id;
                    frame.t[i] = hit_t(rh, l);
                    frame.rgb[i] = id < 0 ? background_ : colours_[std::size_t(id)];
                }
            }
        }
    }

private:
    unsigned attach(RTCGeometry g) {
        rtcCommitGeometry(g);
        const unsigned id = rtcAttachGeometry(scene_, g);
        rtcReleaseGeometry(g);
        return id;
    }

    void set_ray(RTCRayHit8& rh, int l, float ox, float oy, float oz, float dx, float dy, float dz) const {
        rh.ray.org_x[l] = ox, rh.ray.org_y[l] = oy, rh.ray.org_z[l] = oz;
        rh.ray.dir_x[l] = dx, rh.ray.dir_y[l] = dy, rh.ray.dir_z[l] = dz;
        rh.ray.tnear[l] = epsilon_, rh.ray.tfar[l] = std::numeric_limits<float>::infinity();
        rh.ray.time[l] = 0, rh.ray.mask[l] = ~0u, rh.ray.id[l] = unsigned(l), rh.ray.flags[l] = 0;
        rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
    }

    int object_id(const RTCRayHit8& rh, int l) const {
        const unsigned g = rh.hit.geomID[l];
        if (g == RTC_INVALID_GEOMETRY_ID) return -1;
        if (g == sphere_geom_) return sphere_ids_[rh.hit.primID[l]];
        return g == plane_geom_ ? plane_ids_[rh.hit.primID[l]] : -1;
    }

    static float hit_t(const RTCRayHit8& rh, int l) {
        return rh.hit.geomID[l] == RTC_INVALID_GEOMETRY_ID ? std::numeric_limits<float>::infinity() : rh.ray.tfar[l];
    }

    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    float epsilon_;
    Color background_;
    std::vector<Color> colours_;
    std::vector<int> sphere_ids_, plane_ids_;  ///< primID → object id, per geometry
    std::vector<PlaneF> planes_;
    unsigned sphere_geom_ = RTC_INVALID_GEOMETRY_ID, plane_geom_ = RTC_INVALID_GEOMETRY_ID;
};

}  // namespace

bool embree_available() noexcept { return true; }

std::unique_ptr<EmbreeEngine> make_embree(const Scene& scene) { return std::make_unique<Engine>(scene); }

FlushDenormals::FlushDenormals() noexcept : ftz_(_MM_GET_FLUSH_ZERO_MODE()), daz_(_MM_GET_DENORMALS_ZERO_MODE()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

FlushDenormals::~FlushDenormals() {
    _MM_SET_FLUSH_ZERO_MODE(ftz_);
    _MM_SET_DENORMALS_ZERO_MODE(daz_);
}

}  // namespace lanecast::bench
