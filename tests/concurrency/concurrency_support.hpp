#pragma once
/// \file concurrency_support.hpp
/// Scenes, rays and "everything a thread asks" for the concurrency suite (docs/design.md §17):
/// each test computes a thread's answers once on one thread, then again on many threads at
/// once, and requires the same bits.
#include <lanecast/scene.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace lanecast::concurrency {

/// Threads that query one scene at once (the issue asks for 8).
inline constexpr int kThreads = 8;

/// `spheres` seeded random spheres in [-20, 20]^3 (radii 0.2..3) and two planes, with `accel`.
[[nodiscard]] SceneBuilder random_builder(std::uint64_t seed, int spheres, Accel accel = Accel::automatic);

/// `n` seeded rays from [-30, 30]^3, most aimed near the origin, some with zero, subnormal or
/// huge direction components.
template <class T>
[[nodiscard]] std::vector<Ray<T>> random_rays(std::uint64_t seed, std::size_t n);

/// The outputs of every query kind over one set of rays, flattened in a fixed order.
template <class T>
struct Answers {
    std::vector<T> t;                 ///< nearest t of every nearest-hit query, then hit geometry
    std::vector<std::int32_t> id;     ///< ids of every nearest-hit query
    std::vector<std::uint8_t> occ;    ///< occlusion bits/bytes of every occlusion query
    std::vector<int> status;          ///< each call's Status
};

/// Asks `scene` about `rays` in every way the API offers: RayPacket (with geometry, partial
/// masks), CoherentPacket, packets with intervals, spans with and without intervals, RayStream
/// into HitStream, and occlusion for packets, spans and RayStream.
template <class T>
[[nodiscard]] Answers<T> query_all(const Scene& scene, std::span<const Ray<T>> rays);

/// Equal sizes and bit-identical contents; names the first difference.
template <class T>
[[nodiscard]] ::testing::AssertionResult same_bits(const Answers<T>& expected, const Answers<T>& actual);

/// Runs body(0..n-1) on n std::threads released together, and joins them.
void run_together(int n, const std::function<void(int)>& body);

}  // namespace lanecast::concurrency
