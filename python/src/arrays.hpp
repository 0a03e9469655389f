#pragma once
/// \file arrays.hpp
/// numpy arrays in, checked and typed (docs/design.md §16). An array whose dtype is already
/// `T` is used in place (no copy); any other real dtype (float, int, uint) is converted by
/// numpy's cast into a new C-contiguous array. Anything else — bool, complex, object,
/// strings — and every wrong shape raise ValueError naming the argument.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <string>

namespace lanecast::python {

namespace py = pybind11;

/// `object` as an array of `T` (in place when possible, see above), any shape.
template <class T>
[[nodiscard]] py::array_t<T> real_array(py::handle object, const char* argument);

/// A C-contiguous copy when `a` is not C-contiguous, else `a`.
template <class T>
[[nodiscard]] py::array_t<T> contiguous(const py::array_t<T>& a);

/// Raises ValueError("ARG: expected an array of shape (R, WIDTH), got shape (...)") unless
/// `a` is 2-D with `width` columns.
void require_rows(const py::array& a, const char* argument, py::ssize_t width);

/// "(5, 3)": the shape as Python prints it.
[[nodiscard]] std::string shape_text(const py::array& a);

/// Distance in elements of `T` between rows of a 2-D array whose elements within a row are
/// adjacent, or 0 when the rows cannot be read as `T` at fixed element offsets (negative or
/// unaligned strides, or a column stride other than one element).
template <class T>
[[nodiscard]] std::size_t row_stride(const py::array_t<T>& a);

}  // namespace lanecast::python
