#pragma once
/// \file hits_npy.hpp
/// Hits as .npy records (docs/design.md §11): one packed record (id '<i4', t '<f4' or '<f8') per
/// ray or pixel, the layout `lanecast cast` and `lanecast render --hits` write and NumPy reads
/// as a structured array (`a['id']`, `a['t']`).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace lanecast::scenefile {

/// The records' dtype: "[('id', '<i4'), ('t', '<f4')]" when `t_size` is 4, else '<f8'.
[[nodiscard]] std::string hits_npy_descr(std::size_t t_size);

/// Writes `n` records (id[i], t[i]) at `out`, n · (4 + sizeof t) bytes, packed (t unaligned).
void pack_hit_records(const std::int32_t* id, const float* t, std::size_t n, std::uint8_t* out) noexcept;
void pack_hit_records(const std::int32_t* id, const double* t, std::size_t n, std::uint8_t* out) noexcept;

/// A whole .npy file of the records (ids[i], t[i]) as an array of `shape`, C order; t narrowed
/// to '<f4' when `single` (exact for a float render's t, which Frame widened exactly).
/// Precondition: the product of `shape` is ids.size() == t.size().
[[nodiscard]] std::string format_hits_npy(std::span<const std::int32_t> ids, std::span<const double> t,
                                          std::span<const std::size_t> shape, bool single);

}  // namespace lanecast::scenefile
