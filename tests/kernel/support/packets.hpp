#pragma once
/// \file packets.hpp
/// Packing rays into the kernel's packets and running a ray list through each entry point.
#include <lanecast/lanecast.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <span>
#include <vector>

namespace lctest {

/// 8 rays as a RayPacket.
template <class T>
[[nodiscard]] lanecast::RayPacket<T> pack(const lanecast::Ray<T>* rays) {
    lanecast::RayPacket<T> p{};
    for (int l = 0; l < lanecast::kPacketSize; ++l) {
        p.ox[l] = rays[l].ox, p.oy[l] = rays[l].oy, p.oz[l] = rays[l].oz;
        p.dx[l] = rays[l].dx, p.dy[l] = rays[l].dy, p.dz[l] = rays[l].dz;
    }
    return p;
}

/// The origins of 8 rays with the direction d shared.
template <class T>
[[nodiscard]] lanecast::CoherentPacket<T> pack_coherent(const lanecast::Ray<T>* rays, T dx, T dy, T dz) {
    lanecast::CoherentPacket<T> p{};
    for (int l = 0; l < lanecast::kPacketSize; ++l) p.ox[l] = rays[l].ox, p.oy[l] = rays[l].oy, p.oz[l] = rays[l].oz;
    p.dx = dx, p.dy = dy, p.dz = dz;
    return p;
}

/// A hit packet pre-filled with values no kernel may leave behind (t = 42, id = 12345),
/// so that unwritten lanes are caught.
template <class T>
[[nodiscard]] lanecast::HitPacket<T> garbage_hits() {
    lanecast::HitPacket<T> h{};
    for (int l = 0; l < lanecast::kPacketSize; ++l) h.t[l] = T(42), h.id[l] = 12345;
    return h;
}

/// Lane l of a hit packet.
template <class T>
[[nodiscard]] lanecast::Hit<T> lane(const lanecast::HitPacket<T>& h, int l) {
    return {h.t[l], h.id[l]};
}

/// Any number of rays through RayPacket::intersect, 8 at a time, the tail as lanes_first(n).
template <class T>
[[nodiscard]] std::vector<lanecast::Hit<T>> via_packets(const lanecast::Scene& scene,
                                                        std::span<const lanecast::Ray<T>> rays) {
    std::vector<lanecast::Hit<T>> out(rays.size());
    for (std::size_t base = 0; base < rays.size(); base += lanecast::kPacketSize) {
        const int n = int(std::min<std::size_t>(lanecast::kPacketSize, rays.size() - base));
        lanecast::Ray<T> buf[lanecast::kPacketSize];
        for (int l = 0; l < lanecast::kPacketSize; ++l) buf[l] = rays[base + std::size_t(l < n ? l : 0)];
        lanecast::HitPacket<T> h = garbage_hits<T>();
        EXPECT_EQ(scene.intersect(pack(buf), h, lanecast::lanes_first(n)), lanecast::Status::ok);
        for (int l = 0; l < n; ++l) out[base + std::size_t(l)] = lane(h, l);
    }
    return out;
}

/// Any number of rays through the stream entry point (outputs pre-filled with garbage).
template <class T>
[[nodiscard]] std::vector<lanecast::Hit<T>> via_stream(const lanecast::Scene& scene,
                                                       std::span<const lanecast::Ray<T>> rays) {
    std::vector<lanecast::Hit<T>> out(rays.size(), lanecast::Hit<T>{T(42), 12345});
    EXPECT_EQ(scene.intersect(rays, std::span<lanecast::Hit<T>>(out)), lanecast::Status::ok);
    return out;
}

}  // namespace lctest
