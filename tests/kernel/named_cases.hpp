#pragma once
/// \file named_cases.hpp
/// The named intersection cases of docs/design.md §5, constructed so that every intermediate value
/// is exact in float and double: the expected id and t are exact, for both formulations and
/// for the orthographic fast path alike.
#include "random_scene.hpp"

#include <lanecast/lanecast.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace lctest {

/// One ray against one small scene with the exact expected answer.
template <class T>
struct NamedCase {
    std::string name;
    std::vector<ObjectDesc> objects;
    double epsilon = 1e-6;
    lanecast::Ray<T> ray;
    int id = -1;                                ///< expected winner, −1 for a miss
    T t = std::numeric_limits<T>::infinity();   ///< expected t, exact
    /// Whether scaling d by 2 or 1/2 scales t by 1/2 or 2 exactly with the same winner (false
    /// where the root is placed relative to epsilon, which scaling would move).
    bool scalable = true;
};

/// 2^-10: an epsilon for which 1 + ε, (1 + ε)² and the roots below are exact.
inline constexpr double kPow2Epsilon = 0x1p-10;

/// The cases (the T-dependent ones use T's own rounding of 1e-6 and its successor).
template <class T>
std::vector<NamedCase<T>> named_cases() {
    using R = lanecast::Ray<T>;
    const T inf = std::numeric_limits<T>::infinity();
    const T e = T(kPow2Epsilon);
    const T eps6 = T(1e-6);
    const ObjectDesc unit = sphere({0, 0, 0}, 1);
    const ObjectDesc far_miss = sphere({50, 50, 50}, 1);
    const ObjectDesc floor_z0 = plane({0, 0, 0}, {0, 0, 1});
    const ObjectDesc y0 = plane({0, 0, 0}, {0, 1, 0});
    const ObjectDesc a1 = sphere({0, 0, 0}, 1), b2 = sphere({0, 0, -1}, 2);  // both hit (0,0,5)−z at t = 4
    const ObjectDesc tilted = plane({0, 0, 1}, {0, 1, 1});                    // (0,0,5)−z hits it at t = 4
    const R down{0, 0, 5, 0, 0, -1};
    // Ties beyond the first object blocks: 9 never-hit spheres, then the tying pair at ids 9
    // and 13 (8-lane blocks) and a sphere 17 / plane 18 pair (16-lane blocks).
    std::vector<ObjectDesc> high_ids(9, far_miss);
    high_ids.push_back(b2);
    high_ids.insert(high_ids.end(), 3, far_miss);
    high_ids.push_back(a1);
    std::vector<ObjectDesc> block16(17, far_miss);
    block16.push_back(a1);
    block16.push_back(tilted);
    return {
        // From inside, the far root exactly at epsilon (the near root is negative): a miss.
        {"sphere far root exactly at epsilon: miss", {unit}, kPow2Epsilon, {0, 0, -1 + e, 0, 0, -1}, -1, inf, false},
        {"sphere far root at 2 epsilon", {unit}, kPow2Epsilon, {0, 0, -1 + 2 * e, 0, 0, -1}, 0, 2 * e, false},
        {"sphere far root exactly at epsilon along +x: miss", {unit}, kPow2Epsilon, {1 - e, 0, 0, 1, 0, 0}, -1, inf, false},
        {"tie sphere/sphere at ids 9 and 13", high_ids, 1e-6, down, 9, 4},
        {"tie sphere 17 / plane 18", block16, 1e-6, down, 17, 4},
        // Epsilon: strict acceptance, epsilon < t.
        {"sphere near root exactly at epsilon: far side", {unit}, kPow2Epsilon, {0, 0, 1 + e, 0, 0, -1}, 0, 2 + e, false},
        {"sphere near root just above epsilon", {unit}, kPow2Epsilon, {0, 0, 1 + 2 * e, 0, 0, -1}, 0, 2 * e, false},
        {"plane root exactly at default epsilon", {floor_z0}, 1e-6, {0, 0, eps6, 0, 0, -1}, -1, inf, false},
        {"plane root one ulp above default epsilon", {floor_z0}, 1e-6,
         {0, 0, std::nextafter(eps6, inf), 0, 0, -1}, 0, std::nextafter(eps6, inf), false},
        {"plane root exactly at scene epsilon 0.001", {floor_z0}, 0.001, {0, 0, T(0.001), 0, 0, -1}, -1, inf, false},
        {"plane root 0.0005 below scene epsilon 0.001", {floor_z0}, 0.001, {0, 0, T(0.0005), 0, 0, -1}, -1, inf, false},
        {"plane root 0.0005 above default epsilon", {floor_z0}, 1e-6, {0, 0, T(0.0005), 0, 0, -1}, 0, T(0.0005), false},
        // Ties: the lower id wins.
        {"tie sphere/sphere, smaller first", {a1, b2}, 1e-6, down, 0, 4},
        {"tie sphere/sphere, larger first", {b2, a1}, 1e-6, down, 0, 4},
        {"tie sphere/sphere after a miss", {far_miss, b2, a1}, 1e-6, down, 1, 4},
        {"tie sphere/plane, plane first", {tilted, a1}, 1e-6, down, 0, 4},
        {"tie sphere/plane, sphere first", {a1, tilted}, 1e-6, down, 0, 4},
        {"tie duplicate spheres", {far_miss, a1, a1}, 1e-6, down, 1, 4},
        // Tangent rays: disc = 0 exactly is a hit.
        {"tangent ray along -z", {unit}, 1e-6, {1, 0, 5, 0, 0, -1}, 0, 5},
        {"tangent ray along -x", {unit}, 1e-6, {5, 1, 0, -1, 0, 0}, 0, 5},
        // Origins inside and on the surface (Figure 3.8).
        {"inside, off centre: far side", {sphere({0, 0, 0}, 2)}, 1e-6, {0, 0, 1, 0, 0, 1}, 0, 1},
        {"inside, off centre, along -z: far side", {sphere({0, 0, 0}, 2)}, 1e-6, {0, 0, -1, 0, 0, -1}, 0, 1},
        {"inside, at the centre (b' = 0)", {sphere({0, 0, 0}, 2)}, 1e-6, {0, 0, 0, 0, 0, -1}, 0, 2},
        {"on the surface pointing out", {unit}, 1e-6, {0, 0, 1, 0, 0, 1}, -1, inf},
        {"on the surface pointing out along x", {unit}, 1e-6, {1, 0, 0, 1, 0, 0}, -1, inf},
        {"on the surface pointing in", {unit}, 1e-6, {0, 0, 1, 0, 0, -1}, 0, 2},
        {"on the surface pointing in along x", {unit}, 1e-6, {1, 0, 0, -1, 0, 0}, 0, 2},
        // Misses.
        {"sphere behind the origin", {sphere({0, 0, -5}, 1)}, 1e-6, {0, 0, 0, 0, 0, 1}, -1, inf},
        {"sphere behind the origin along -z", {sphere({0, 0, 10}, 1)}, 1e-6, {0, 0, 0, 0, 0, -1}, -1, inf},
        {"plane parallel, above", {y0}, 1e-6, {0, 1, 0, 0, 0, -1}, -1, inf},
        {"plane parallel, below", {y0}, 1e-6, {0, -1, 0, 1, 0, 0}, -1, inf},
        {"ray lying in the plane (0/0)", {y0}, 1e-6, {3, 0, 2, 0, 0, -1}, -1, inf},
        {"plane behind the origin", {y0}, 1e-6, {0, 1, 0, 0, 1, 0}, -1, inf},
        {"empty scene", {}, 1e-6, down, -1, inf},
        // Extreme but representable directions: d·d = 2^-100 and 2^80 are normal numbers in float.
        {"tiny direction |d| = 2^-50", {unit}, 1e-6, {0, 0, 5, 0, 0, -T(0x1p-50)}, 0, T(0x1p52)},
        {"huge direction |d| = 2^40, epsilon 0", {unit}, 0.0, {0, 0, 5, 0, 0, -T(0x1p40)}, 0, T(0x1p-38)},
        // Nearest wins across kinds.
        {"plane in front of a sphere", {sphere({0, 0, -10}, 1), floor_z0}, 1e-6, down, 1, 5},
        {"sphere in front of a plane", {plane({0, 0, -10}, {0, 0, 1}), unit}, 1e-6, down, 1, 4},
    };
}

}  // namespace lctest
