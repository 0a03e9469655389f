// Embree 3 over a spheres-only scene for the scale benchmarks (embree_scale.hpp).
#include "embree_scale.hpp"

#include <embree3/rtcore.h>

#include <cstdio>
#include <cstdlib>
#include <limits>

namespace lanecast::bench {

namespace {

void on_error(void*, RTCError code, const char* message) {
    std::fprintf(stderr, "lanecast_bench: embree error %d: %s\n", static_cast<int>(code), message);
    std::exit(2);
}

constexpr float kInf = std::numeric_limits<float>::infinity();
alignas(32) constexpr int kValid8[8] = {-1, -1, -1, -1, -1, -1, -1, -1};

class Spheres final : public EmbreeSpheres {
public:
    Spheres(const std::vector<SphereDesc>& spheres, float epsilon) : eps_(epsilon) {
        device_ = rtcNewDevice("threads=1");
        rtcSetDeviceErrorFunction(device_, on_error, nullptr);
        scene_ = rtcNewScene(device_);
        rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
        RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                              4 * sizeof(float), spheres.size()));
        for (const SphereDesc& s : spheres)
            *v++ = float(s.center.x), *v++ = float(s.center.y), *v++ = float(s.center.z), *v++ = float(s.radius);
        rtcCommitGeometry(g);
        rtcAttachGeometry(scene_, g);
        rtcReleaseGeometry(g);
        rtcCommitScene(scene_);
    }
    ~Spheres() override {
        rtcReleaseScene(scene_);
        rtcReleaseDevice(device_);
    }
    Spheres(const Spheres&) = delete;
    Spheres& operator=(const Spheres&) = delete;

    void intersect8(std::span<const RayPacket<float>> rays, std::span<HitPacket<float>> hits, bool coherent) const override {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        for (std::size_t k = 0; k < rays.size(); ++k) {
            RTCRayHit8 rh;
            set8(rh.ray, rays[k], kInf);
            for (int l = 0; l < 8; ++l) rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect8(kValid8, scene_, &ctx, &rh);
            for (int l = 0; l < 8; ++l) {
                const bool hit = rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
                hits[k].id[l] = hit ? int(rh.hit.primID[l]) : -1, hits[k].t[l] = hit ? rh.ray.tfar[l] : kInf;
            }
        }
    }

    void intersect1(std::span<const Ray<float>> rays, std::span<Hit<float>> hits) const override {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        for (std::size_t i = 0; i < rays.size(); ++i) {
            RTCRayHit rh;
            set1(rh.ray, rays[i], kInf);
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene_, &ctx, &rh);
            const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            hits[i] = {hit ? rh.ray.tfar : kInf, hit ? int(rh.hit.primID) : -1};
        }
    }

    void occluded8(std::span<const RayPacket<float>> rays, std::span<LaneMask> out, float tmax) const override {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        for (std::size_t k = 0; k < rays.size(); ++k) {
            RTCRay8 r;
            set8(r, rays[k], tmax);
            rtcOccluded8(kValid8, scene_, &ctx, &r);
            unsigned m = 0;
            for (int l = 0; l < 8; ++l) m |= (r.tfar[l] == -kInf ? 1u : 0u) << l;
            out[k] = LaneMask(m);
        }
    }

    void occluded1(std::span<const Ray<float>> rays, std::span<std::uint8_t> out, float tmax) const override {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        for (std::size_t i = 0; i < rays.size(); ++i) {
            RTCRay r;
            set1(r, rays[i], tmax);
            rtcOccluded1(scene_, &ctx, &r);
            out[i] = r.tfar == -kInf ? 1 : 0;
        }
    }

private:
    void set8(RTCRay8& r, const RayPacket<float>& p, float tmax) const {
        for (int l = 0; l < 8; ++l) {
            r.org_x[l] = p.ox[l], r.org_y[l] = p.oy[l], r.org_z[l] = p.oz[l];
            r.dir_x[l] = p.dx[l], r.dir_y[l] = p.dy[l], r.dir_z[l] = p.dz[l];
            r.tnear[l] = eps_, r.tfar[l] = tmax, r.time[l] = 0, r.mask[l] = ~0u, r.id[l] = 0, r.flags[l] = 0;
        }
    }
    void set1(RTCRay& r, const Ray<float>& x, float tmax) const {
        r.org_x = x.ox, r.org_y = x.oy, r.org_z = x.oz, r.dir_x = x.dx, r.dir_y = x.dy, r.dir_z = x.dz;
        r.tnear = eps_, r.tfar = tmax, r.time = 0, r.mask = ~0u, r.id = 0, r.flags = 0;
    }

    float eps_;
    RTCDevice device_;
    RTCScene scene_;
};

}  // namespace

std::unique_ptr<EmbreeSpheres> make_embree_spheres(const std::vector<SphereDesc>& spheres, float epsilon) {
    return std::make_unique<Spheres>(spheres, epsilon);
}

}  // namespace lanecast::bench
