// The Morton order that splits the top levels of large BVHs (kernel/src/bvh/bvh_morton.hpp), against
// a bit-by-bit interleave written here. Answers never depend on it (the BVH suites compare
// every query with brute force), so this checks what the builder relies on: the records are
// a permutation of the input, sorted by code, ties in input order, codes as defined.
#include "bvh/bvh_morton.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using lanecast::detail::BvhPrim;

BvhPrim at(float x, float y, float z, std::uint32_t index) {
    BvhPrim p{};
    const float c[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) p.lo[a] = c[a] - 1, p.hi[a] = c[a] + 1, p.c[a] = c[a];
    p.index = index;
    return p;
}

// The cell of the centroid on each axis, floor((c − lo) · (1024 / (hi − lo))) capped at 1023
// (the header's definition), then bit i of the x, y, z cells goes to bit 3i + 2, 3i + 1, 3i.
std::uint32_t code_of(const BvhPrim& p, const double lo[3], const double hi[3]) {
    std::uint32_t cell[3];
    for (int a = 0; a < 3; ++a) {
        const double q = hi[a] > lo[a] ? (double(p.c[a]) - lo[a]) * (1024.0 / (hi[a] - lo[a])) : 0.0;
        cell[a] = std::uint32_t(std::min(1023.0, std::floor(q)));
    }
    std::uint32_t code = 0;
    for (int i = 0; i < 10; ++i)
        for (int a = 0; a < 3; ++a) code |= ((cell[a] >> i) & 1u) << (3 * i + 2 - a);
    return code;
}

void expect_morton_order(const std::vector<BvhPrim>& input, const std::string& what) {
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (const BvhPrim& p : input)
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], double(p.c[a])), hi[a] = std::max(hi[a], double(p.c[a]));
    std::vector<BvhPrim> prims = input;
    const std::vector<std::uint32_t> codes = lanecast::detail::morton_sort(prims);
    ASSERT_EQ(codes.size(), input.size()) << what;
    ASSERT_EQ(prims.size(), input.size()) << what;
    std::vector<bool> seen(input.size());
    for (std::size_t k = 0; k < prims.size(); ++k) {
        const std::uint32_t i = prims[k].index;
        ASSERT_LT(i, input.size()) << what << " position " << k;
        ASSERT_FALSE(seen[i]) << what << ": record " << i << " twice";
        seen[i] = true;
        ASSERT_EQ(codes[k], code_of(input[i], lo, hi)) << what << " position " << k << " record " << i;
        if (k > 0) {
            ASSERT_LE(codes[k - 1], codes[k]) << what << " position " << k;
            if (codes[k - 1] == codes[k]) {
                ASSERT_LT(prims[k - 1].index, i) << what << ": a tie out of input order";
            }
        }
    }
}

TEST(BvhMorton, RandomCentroidsSortByCodeWithTiesInInputOrder) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-50, 50);
    std::vector<BvhPrim> prims;
    for (std::uint32_t i = 0; i < 20000; ++i) prims.push_back(at(u(rng), u(rng), u(rng), i));
    for (std::uint32_t i = 0; i < 500; ++i) {  // exact duplicates: equal codes, kept in order
        BvhPrim p = prims[i];
        p.index = std::uint32_t(prims.size());
        prims.push_back(p);
    }
    expect_morton_order(prims, "random");
}

TEST(BvhMorton, CoincidentFlatAndExtremeCentroids) {
    std::vector<BvhPrim> same, flat, extreme;
    for (std::uint32_t i = 0; i < 600; ++i) {
        same.push_back(at(3, 3, 3, i));
        flat.push_back(at(float(i % 37), 0, float(i % 11), i));  // one axis without extent
    }
    // Centroids at float's limits: the extent, 2·FLT_MAX, is taken in double.
    extreme = {at(FLT_MAX, -FLT_MAX, 0, 0), at(-FLT_MAX, FLT_MAX, 1, 1), at(0, 0, 0, 2), at(1e30f, -1e-30f, 5, 3)};
    expect_morton_order(same, "coincident");
    expect_morton_order(flat, "flat");
    expect_morton_order(extreme, "extreme");
    std::vector<BvhPrim> one = {at(1, 2, 3, 0)};
    expect_morton_order(one, "one");
}

}  // namespace
