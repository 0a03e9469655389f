#pragma once
/// \file npy.hpp
/// The NumPy .npy format (format versions 1.0, 2.0, 3.0: the magic "\x93NUMPY", two version
/// bytes, a little-endian header length of 2 or 4 bytes, then a Python dict literal with
/// 'descr', 'fortran_order' and 'shape', padded so the data starts on a 64-byte boundary),
/// as NumPy's format.py documents it. Read: (R, 6) or (R, 8) float arrays of rays, and the 2-d
/// float arrays a scene's sphere arrays name; written: one record per ray.
#include <lanecast/status.hpp>

#include <cstddef>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lanecast::scenefile {

/// What the header of an array of little-endian floats in C order declares.
struct NpyFloats {
    std::vector<std::size_t> shape;
    std::size_t item_size = 0;  ///< 4 ('<f4', float) or 8 ('<f8', double)
};

/// Parses the dict of a header: descr '<f4' or '<f8', fortran_order False, any shape, keys in
/// any order. Errors (without origin) as parse_npy_rays_dict's, but for the shape.
[[nodiscard]] Expected<NpyFloats> parse_npy_floats_dict(std::string_view dict);

/// Reads the header from `in` (leaving it at the first data byte); errors are
/// "ORIGIN: not a .npy file (no \\x93NUMPY magic)", "ORIGIN: npy header: descr ...".
[[nodiscard]] Expected<NpyFloats> read_npy_floats_header(std::FILE* in, const std::string& origin);

/// A shape as Python prints it, for messages: "(5, 7)", "(3,)".
[[nodiscard]] std::string npy_shape_text(const std::vector<std::size_t>& shape);

/// What a rays .npy header declares.
struct NpyRays {
    std::size_t rows = 0;       ///< R
    std::size_t columns = 0;    ///< 6 (ox..dz) or 8 (+ tmin, tmax)
    std::size_t item_size = 0;  ///< 4 ('<f4', float) or 8 ('<f8', double)
};

/// Parses the dict of a rays header. Accepted: descr '<f4' or '<f8' (little-endian, as
/// NumPy writes them on x86), fortran_order False, shape (R, 6) or (R, 8), keys in any order. Errors (without origin): "shape (5, 7): expected (R, 6) or (R, 8)",
/// "descr '>f8': expected '<f4' or '<f8'", "fortran_order True: expected C order (False)".
[[nodiscard]] Expected<NpyRays> parse_npy_rays_dict(std::string_view dict);

/// Reads the header from `in` (leaving it at the first data byte) and validates it; errors
/// are "ORIGIN: not a .npy file (bad magic)", "ORIGIN: npy header: shape (...): ...".
[[nodiscard]] Expected<NpyRays> read_npy_rays_header(std::FILE* in, const std::string& origin);

/// A version 1.0 header for a C-order array of `shape` (1 to 8 dimensions) of dtype `descr` (a
/// Python literal, e.g. "'|u1'" or "[('id', '<i4'), ('t', '<f8')]"), padded with spaces to a
/// multiple of 64 bytes and to at least `min_size` (a multiple of 64), so that a header written
/// before the row count is known can be rewritten in place with the same length.
[[nodiscard]] std::string npy_header(std::string_view descr, std::span<const std::size_t> shape, std::size_t min_size = 0);
/// npy_header for a 1-d array of `rows` elements.
[[nodiscard]] std::string npy_header(std::string_view descr, std::size_t rows, std::size_t min_size = 0);
/// The size of a 1-d header of `descr` whatever its row count: the `min_size` for a header
/// written before its row count is known.
[[nodiscard]] std::size_t npy_header_reserve(std::string_view descr);

}  // namespace lanecast::scenefile
