#include "ray_inputs.hpp"

#include <string>

namespace lanecast::python {
namespace {

/// The element stride of a bound: 0 for a scalar (every ray reads the same value), the
/// stride of a (R,) array, or -1 when it cannot be read in place (negative or unaligned).
template <class T>
long bound_stride(const py::array_t<T>& a) {
    if (a.ndim() == 0) return 0;
    if (a.shape(0) <= 1) return 1;
    const auto size = static_cast<py::ssize_t>(sizeof(T));
    return a.strides(0) >= 0 && a.strides(0) % size == 0 ? static_cast<long>(a.strides(0) / size) : -1;
}

/// A bound checked against the ray count: a scalar, or shape (count,).
template <class T>
py::array_t<T> bound(py::handle object, const char* argument, py::ssize_t count) {
    py::array_t<T> a = real_array<T>(object, argument);
    if (a.ndim() == 0 || (a.ndim() == 1 && a.shape(0) == count)) return a;
    throw py::value_error(std::string(argument) + ": expected a scalar or an array of shape (" +
                          std::to_string(count) + ",) like origins, got shape " + shape_text(a));
}

/// `a` broadcast to (count,) and C-contiguous (a scalar becomes `count` copies).
template <class T>
py::array_t<T> full_length(const py::array_t<T>& a, py::ssize_t count) {
    if (a.ndim() == 1) return contiguous(a);
    py::array_t<T> out(count);
    const T v = *a.data();
    T* p = out.mutable_data();
    for (py::ssize_t i = 0; i < count; ++i) p[i] = v;
    return out;
}

}  // namespace

template <class T>
RayInputs<T> ray_inputs(py::handle origins, py::handle directions, py::handle tmin, py::handle tmax) {
    RayInputs<T> in;
    in.origins = real_array<T>(origins, "origins");
    require_rows(in.origins, "origins", 3);
    in.directions = real_array<T>(directions, "directions");
    require_rows(in.directions, "directions", 3);
    const py::ssize_t count = in.origins.shape(0);
    if (in.directions.shape(0) != count) {
        throw py::value_error("directions: expected " + std::to_string(count) + " rows like origins, got " +
                              std::to_string(in.directions.shape(0)));
    }
    std::size_t so = row_stride(in.origins), sd = row_stride(in.directions);
    if (so == 0 || (so != sd && so != 3)) in.origins = contiguous(in.origins), so = 3;
    if (sd == 0 || sd != so) in.directions = contiguous(in.directions), sd = 3;
    in.stream.origin = in.origins.data();
    in.stream.direction = in.directions.data();
    in.stream.count = static_cast<std::size_t>(count);
    in.stream.stride = so;

    // One interval stride serves both bounds: a bound given alone is read in place; two bounds
    // whose strides differ are both made contiguous (a scalar broadcast to every ray).
    const bool has_min = !tmin.is_none(), has_max = !tmax.is_none();
    if (has_min) in.tmin = bound<T>(tmin, "tmin", count);
    if (has_max) in.tmax = bound<T>(tmax, "tmax", count);
    const long smin = has_min ? bound_stride(in.tmin) : -2, smax = has_max ? bound_stride(in.tmax) : -2;
    long stride = has_min ? smin : smax;
    if (smin == -1 || smax == -1 || (has_min && has_max && smin != smax)) {
        if (has_min) in.tmin = full_length(in.tmin, count);
        if (has_max) in.tmax = full_length(in.tmax, count);
        stride = 1;
    }
    in.stream.tmin = has_min ? in.tmin.data() : nullptr;
    in.stream.tmax = has_max ? in.tmax.data() : nullptr;
    in.stream.interval_stride = stride > 0 ? static_cast<std::size_t>(stride) : 0;
    return in;
}

template RayInputs<float> ray_inputs<float>(py::handle, py::handle, py::handle, py::handle);
template RayInputs<double> ray_inputs<double>(py::handle, py::handle, py::handle, py::handle);

}  // namespace lanecast::python
