#pragma once
/// \file cast_kernel.hpp
/// One chunk of rays through the kernel, read in place from rows of 6 or 8 values
/// (`ox,oy,oz,dx,dy,dz[,tmin,tmax]`, docs/design.md §14).
#include <lanecast/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace lanecast::cli {

/// `cast --query`: the nearest hit (id, t) or whether anything is hit (1/0).
enum class Query { nearest, occluded };

/// Where a chunk's answers go: `t` and `id` for nearest, `occluded` for occlusion (count each).
template <class T>
struct ChunkResults {
    T* t = nullptr;
    std::int32_t* id = nullptr;
    std::uint8_t* occluded = nullptr;
};

/// Casts `count` rays stored as rows of `columns` (6 or 8) values. Returns "" or the
/// kernel's error as text.
template <class T>
[[nodiscard]] std::string cast_rows(const Scene& scene, Query query, const T* rows, std::size_t count,
                                    std::size_t columns, const ChunkResults<T>& out);

}  // namespace lanecast::cli
