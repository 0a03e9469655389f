#pragma once
/// \file ray_inputs.hpp
/// The arguments of Scene.intersect / Scene.occluded turned into a kernel RayStream that reads
/// the caller's arrays in place (docs/design.md §16).
#include "arrays.hpp"

#include <lanecast/packet.hpp>

namespace lanecast::python {

/// A RayStream over numpy arrays, and the arrays it points into (kept alive with it).
/// Copies are made only where the kernel cannot read the caller's memory as it is: a dtype
/// other than T, origins and directions whose row strides differ (the one that is not
/// 3 elements apart is copied), columns not adjacent, or negative strides.
template <class T>
struct RayInputs {
    py::array_t<T> origins, directions, tmin, tmax;
    RayStream<T> stream;
};

/// origins, directions: (R, 3); tmin, tmax: None (the scene's epsilon, +inf), a scalar, or
/// shape (R,). Raises ValueError naming the argument on a wrong dtype, shape or length.
template <class T>
[[nodiscard]] RayInputs<T> ray_inputs(py::handle origins, py::handle directions, py::handle tmin,
                                      py::handle tmax);

}  // namespace lanecast::python
