#include "arrays.hpp"

#include <cstdint>

namespace lanecast::python {

template <class T>
py::array_t<T> real_array(py::handle object, const char* argument) {
    py::array a = py::array::ensure(object);
    if (!a) throw py::value_error(std::string(argument) + ": expected an array of numbers");
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u') {
        throw py::value_error(std::string(argument) + ": expected a real-valued array (float32 or float64), got dtype " +
                              py::str(a.dtype()).cast<std::string>());
    }
    // Same dtype (native byte order, aligned): the caller's memory itself.
    const bool aligned = reinterpret_cast<std::uintptr_t>(a.data()) % alignof(T) == 0;
    if (aligned && a.dtype().equal(py::dtype::of<T>())) return py::reinterpret_borrow<py::array_t<T>>(a);
    return py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
}

template <class T>
py::array_t<T> contiguous(const py::array_t<T>& a) {
    if (a.flags() & py::array::c_style) return a;
    return py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
}

std::string shape_text(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

void require_rows(const py::array& a, const char* argument, py::ssize_t width) {
    if (a.ndim() == 2 && a.shape(1) == width) return;
    throw py::value_error(std::string(argument) + ": expected an array of shape (R, " + std::to_string(width) +
                          "), got shape " + shape_text(a));
}

template <class T>
std::size_t row_stride(const py::array_t<T>& a) {
    constexpr auto size = static_cast<py::ssize_t>(sizeof(T));
    if (a.ndim() != 2) return 0;
    if (a.shape(0) <= 1) return static_cast<std::size_t>(a.shape(1));  // the row stride is never used
    if (a.shape(1) > 1 && a.strides(1) != size) return 0;
    if (a.strides(0) < 0 || a.strides(0) % size != 0) return 0;
    return static_cast<std::size_t>(a.strides(0) / size);
}

template py::array_t<float> real_array<float>(py::handle, const char*);
template py::array_t<double> real_array<double>(py::handle, const char*);
template py::array_t<float> contiguous<float>(const py::array_t<float>&);
template py::array_t<double> contiguous<double>(const py::array_t<double>&);
template std::size_t row_stride<float>(const py::array_t<float>&);
template std::size_t row_stride<double>(const py::array_t<double>&);

}  // namespace lanecast::python
