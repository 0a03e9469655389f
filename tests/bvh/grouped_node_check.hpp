#pragma once
// The grouped node test of the packet traversal (kernel/src/bvh/bvh_packet_node.hpp) against the
// per-ray test it stands for (node_hits, bvh_traverse.hpp), for one ISA: on random nodes (empty
// slots, flat and huge boxes) and random packets of one octant (±0 direction components with
// origins on a box's planes, origins inside boxes, nearest t's before, inside and beyond the
// boxes, tmin one ulp below a child's exit, rays not entering), every ray must keep exactly the
// children node_hits keeps, and each child's entry distance must be the least of its rays'
// entries, bit for bit. Included by one test file per ISA, compiled with that ISA's flags.
#include "bvh/bvh_packet_node.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>

namespace lctest_grouped {

namespace ld = lanecast::detail;

inline float pick(std::mt19937_64& g, float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(g); }

/// A node with random boxes around the origin; a few slots empty, a few boxes flat on a plane.
inline ld::BvhNode random_node(std::mt19937_64& g) {
    ld::BvhNode nd{};
    for (int c = 0; c < ld::kBvhWidth; ++c) {
        const bool empty = g() % 5 == 0;
        for (int a = 0; a < 3; ++a) {
            float lo = pick(g, -4, 4), hi = lo + (g() % 7 == 0 ? 0.0f : pick(g, 0, 3));
            if (g() % 9 == 0) lo = float(int(lo)), hi = lo + 1;  // planes at integers, where origins sit too
            nd.box[a][c] = empty ? INFINITY : lo, nd.box[a + 3][c] = empty ? -INFINITY : hi;
        }
        nd.first[c] = std::uint32_t(c), nd.count[c] = empty ? 0 : std::uint8_t(1 + g() % 3);
    }
    return nd;
}

/// Ray `b`'s exit from child c of `nd`, as node_hits computes it: per axis (far plane − padded
/// origin)·reciprocal, the NaN-dropping min in node_hits's operand order, then the 1 + 2γ₃
/// widening. A tmin just below it puts the verdict one ulp from flipping.
inline float exit_of(const ld::BvhNode& nd, const ld::BoxRay& b, int c) {
    float hi = INFINITY;
    for (int a = 0; a < 3; ++a) {
        const int fp = b.near[a] < 3 ? a + 3 : a;
        const float tf = (nd.box[fp][c] - (fp < 3 ? b.o_lo[a] : b.o_hi[a])) * b.inv[a];
        hi = tf < hi ? tf : hi;  // minps(tf, hi): hi when either is NaN
    }
    return hi * ld::kExitWiden;
}

template <class Arch>
void check_grouped(std::uint64_t seed, int rounds) {
    std::mt19937_64 g(seed);
    ld::Bvh bvh;
    bvh.extent = 8, bvh.min_radius = 0.01;
    ld::set_float_pad_terms(bvh);
    for (int k = 0; k < rounds; ++k) {
        const ld::BvhNode nd = random_node(g);
        const unsigned signs = unsigned(g() % 8);
        ld::PacketRays<8> p;
        for (int l = 0; l < 8; ++l) {
            float o[3], d[3];
            for (int a = 0; a < 3; ++a) {
                o[a] = g() % 6 == 0 ? float(int(pick(g, -4, 4))) : pick(g, -6, 6);  // some on integer planes
                d[a] = g() % 6 == 0 ? 0.0f : pick(g, 0.01f, 1.0f);
                if ((signs >> a) & 1u) d[a] = -d[a];  // −0 where negative: one octant
            }
            const ld::BoxRay b = ld::float_query_box_ray(bvh, 0, o, d);
            p.br[l] = b;
            for (int a = 0; a < 3; ++a) p.o_lo[a][l] = b.o_lo[a], p.o_hi[a][l] = b.o_hi[a], p.inv[a][l] = b.inv[a];
            p.tmin_box[l] = g() % 4 == 0 ? pick(g, 0, 4) : 1e-6f;
            const int c = int(g() % ld::kBvhWidth);
            const float exit = exit_of(nd, b, c);
            if (g() % 3 == 0 && nd.count[c] != 0 && std::isfinite(exit) && exit > 0)
                p.tmin_box[l] = std::nextafter(exit, -INFINITY);  // kept by one ulp
            p.best_box[l] = g() % 3 == 0 ? INFINITY : pick(g, 0, 12);
            p.live |= 1u << l;
        }
        for (int l = 8; l < ld::kRowLanes; ++l) {  // what no ray owns: garbage that must not matter
            for (int a = 0; a < 3; ++a) p.o_lo[a][l] = p.o_hi[a][l] = p.inv[a][l] = NAN;
            p.tmin_box[l] = p.best_box[l] = -INFINITY;
        }
        ASSERT_TRUE(ld::grouped_fits(p));
        ld::PacketSlabs<Arch, 8> slabs;
        slabs.set(p);
        const unsigned rays = unsigned(g() % 256);
        alignas(64) float t[ld::kBvhWidth];
        unsigned by_child[ld::kBvhWidth];
        const unsigned kept = ld::grouped_children(nd, slabs, p.best_box, rays, t, by_child);
        unsigned want_rays[ld::kBvhWidth] = {};
        float want_t[ld::kBvhWidth];
        for (float& v : want_t) v = INFINITY;
        for (int l = 0; l < 8; ++l) {
            if (((rays >> l) & 1u) == 0) continue;
            alignas(64) float tn[ld::kBvhWidth];
            const unsigned bits = ld::node_hits<Arch>(nd, p.br[l], p.tmin_box[l], p.best_box[l], tn);
            for (int c = 0; c < ld::kBvhWidth; ++c)
                if ((bits >> c) & 1u) want_rays[c] |= 1u << l, want_t[c] = tn[c] < want_t[c] ? tn[c] : want_t[c];
        }
        const std::string at = "seed " + std::to_string(seed) + " round " + std::to_string(k);
        for (int c = 0; c < ld::kBvhWidth; ++c) {
            ASSERT_EQ(by_child[c], want_rays[c]) << at << " child " << c;
            ASSERT_EQ(((kept >> c) & 1u) != 0, want_rays[c] != 0) << at << " child " << c;
            if (want_rays[c] != 0) {
                ASSERT_EQ(std::memcmp(&t[c], &want_t[c], sizeof(float)), 0) << at << " child " << c;
            }
            if (nd.count[c] == 0) {
                ASSERT_EQ(want_rays[c], 0u) << at << " empty slot " << c << " kept";
            }
        }
    }
}

}  // namespace lctest_grouped
