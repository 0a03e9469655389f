#pragma once
/// \file view_packets.hpp
/// A view's rays as the Embree rows cast them: float rays in 4×2-pixel packets, exactly the
/// rays lanecast's renderer casts for the same pixels, and the packets' hits written back as a
/// Frame, so that the rest of the row (display, checks) is the kernel's.
#include <lanecast/lanecast.hpp>

#include <span>
#include <vector>

namespace lanecast::bench {

/// Packet k holds rows 2·(k / kx) + l / 4 and columns 4·(k % kx) + l % 4 in lane l; lanes beyond
/// the frame repeat pixel (0, 0) and are never written back.
struct ViewPackets {
    int kx = 0;  ///< packets per two pixel rows: ⌈hres / 4⌉
    std::vector<RayPacket<float>> packets;
};

/// The rays of `vp` through `camera`: pinhole_ray<float> for a pinhole; for the orthographic
/// view (docs/design.md §10) origins (s·x_c, s·y_r, zw) with x_c = c − hres/2 + 0.5 and
/// y_r = r − vres/2 + 0.5, rounded to float and multiplied in float as the renderer does,
/// direction (0, 0, −1). Precondition: check_camera(camera) is empty.
[[nodiscard]] ViewPackets view_packets(const Camera& camera, const ViewPlane& vp);

/// Writes `hits` (one per packet of `p`) into `frame` (sized to vp first): id, t and the
/// colour tracer's rgb (the object's colour, the background on a miss), as render_into would.
void write_hits(Frame& frame, const ViewPlane& vp, const ViewPackets& p, std::span<const HitPacket<float>> hits,
                const Scene& scene);

}  // namespace lanecast::bench
