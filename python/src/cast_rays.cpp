// Scene.cast_rays: rays as one (R, 6) or (R, 8) array (Open3D's layout) in, a CastResult with
// t, ids and, on request, hit points and normals out (docs/design.md §16).
#include "arrays.hpp"
#include "names.hpp"
#include "parallel_cast.hpp"
#include "py_scene.hpp"
#include "query_args.hpp"
#include "ray_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace lanecast::python {
namespace {

/// What cast_rays returns; the arrays are read-only attributes (None when not asked for).
struct CastResult {
    py::object t, ids, points, normals;
};

/// Rows [begin, end) of the requested geometry. A hit's point is o + t·d computed in double
/// and rounded to T once; its normal, in double: (p − c)/|p − c| for a sphere (p the point in
/// double), the plane's normalized normal as given (not turned towards the ray) for a plane.
/// A miss has NaN in every column.
template <class T>
void geometry(const PyScene& self, const RayStream<T>& rays, const T* t, const std::int32_t* ids, T* points,
              T* normals, std::size_t begin, std::size_t end) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    for (std::size_t i = begin; i < end; ++i) {
        T* p = points != nullptr ? points + 3 * i : nullptr;
        T* n = normals != nullptr ? normals + 3 * i : nullptr;
        if (ids[i] < 0) {
            if (p != nullptr) std::fill_n(p, 3, nan);
            if (n != nullptr) std::fill_n(n, 3, nan);
            continue;
        }
        const T* o = rays.origin + i * rays.stride;
        const T* d = rays.direction + i * rays.stride;
        double q[3];
        for (int k = 0; k < 3; ++k) q[k] = double(o[k]) + double(t[i]) * double(d[k]);
        if (p != nullptr)
            for (int k = 0; k < 3; ++k) p[k] = T(q[k]);
        if (n == nullptr) continue;
        double v[3];
        if (self.scene.is_sphere(ids[i])) {
            const Vec3 c = self.scene.sphere(ids[i]).center;
            v[0] = q[0] - c.x, v[1] = q[1] - c.y, v[2] = q[2] - c.z;
        } else {
            const Vec3 u = self.scene.plane(ids[i]).normal;
            v[0] = u.x, v[1] = u.y, v[2] = u.z;
        }
        const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
        for (int k = 0; k < 3; ++k) n[k] = T(v[k] / length);
    }
}

/// `rays` as (R, 6) or (R, 8) rows of T: the columns as the views intersect reads in place.
template <class T>
CastResult cast_as(const PyScene& self, py::handle rays_object, bool want_points, bool want_normals,
                   unsigned threads) {
    const py::array_t<T> rays = real_array<T>(rays_object, "rays");
    if (rays.ndim() != 2 || (rays.shape(1) != 6 && rays.shape(1) != 8)) {
        throw py::value_error("rays: expected an array of shape (R, 6) (ox, oy, oz, dx, dy, dz) or (R, 8) "
                              "(..., tmin, tmax), got shape " + shape_text(rays));
    }
    const py::slice all(0, rays.shape(0), 1);
    auto columns = [&](py::ssize_t first, py::ssize_t last) { return rays[py::make_tuple(all, py::slice(first, last, 1))]; };
    auto column = [&](py::ssize_t c) { return rays[py::make_tuple(all, py::int_(c))]; };
    const bool bounded = rays.shape(1) == 8;
    const py::object tmin = bounded ? py::object(column(6)) : py::object(py::none());
    const py::object tmax = bounded ? py::object(column(7)) : py::object(py::none());
    const RayInputs<T> in = ray_inputs<T>(columns(0, 3), columns(3, 6), tmin, tmax);
    const auto count = static_cast<py::ssize_t>(in.stream.count);
    py::array_t<std::int32_t> ids(count);
    py::array_t<T> t(count);
    py::array_t<T> points, normals;
    if (want_points) points = py::array_t<T>({count, py::ssize_t{3}});
    if (want_normals) normals = py::array_t<T>({count, py::ssize_t{3}});
    const HitStream<T> hits{t.mutable_data(), ids.mutable_data()};
    T* const p = want_points ? points.mutable_data() : nullptr;
    T* const n = want_normals ? normals.mutable_data() : nullptr;
    const Status status = cast_in_chunks(in.stream.count, threads, [&](std::size_t begin, std::size_t end) {
        HitStream<T> part = hits;
        part.t += begin, part.id += begin;
        const Status s = self.scene.intersect(slice(in.stream, begin, end), part);
        if (s == Status::ok && (p != nullptr || n != nullptr)) geometry(self, in.stream, hits.t, hits.id, p, n, begin, end);
        return s;
    });
    if (status != Status::ok) raise_status(status, sizeof(T) == sizeof(float));
    return {t, ids, want_points ? py::object(points) : py::none(), want_normals ? py::object(normals) : py::none()};
}

}  // namespace

void bind_cast_rays(py::class_<PyScene>& scene, py::module_& m) {
    using namespace pybind11::literals;
    py::class_<CastResult>(m, "CastResult", R"(What Scene.cast_rays returns: read-only attributes
t (R,) float32 or float64 (inf on a miss), ids (R,) int32 (-1 on a miss), points (R, 3) and
normals (R, 3) of the query's dtype, or None when not asked for.)")
        .def_readonly("t", &CastResult::t, "(R,) ray parameters of the nearest hits; inf on a miss")
        .def_readonly("ids", &CastResult::ids, "(R,) int32 object ids; -1 on a miss")
        .def_readonly("points", &CastResult::points, "(R, 3) hit points o + t*d (NaN on a miss), or None")
        .def_readonly("normals", &CastResult::normals, "(R, 3) unit outward normals (NaN on a miss), or None")
        .def("__repr__", [](const CastResult& r) {
            return "<lanecast.CastResult: " + std::to_string(py::len(r.t)) + " rays" +
                   (r.points.is_none() ? "" : ", points") + (r.normals.is_none() ? "" : ", normals") + ">";
        });
    scene.def(
        "cast_rays",
        [](const PyScene& self, py::handle rays, bool points, bool normals, const std::string& precision,
           int threads) {
            const unsigned n = thread_count(threads);
            return to_precision(precision) == Precision::f32 ? cast_as<float>(self, rays, points, normals, n)
                                                             : cast_as<double>(self, rays, points, normals, n);
        },
        "rays"_a, py::kw_only(), "points"_a = false, "normals"_a = false, "precision"_a = "float", "threads"_a = 0,
        R"(Nearest hit of each row of rays, an (R, 6) array (ox, oy, oz, dx, dy, dz) or (R, 8)
(..., tmin, tmax; else the scene's epsilon and +inf), as a CastResult: t and ids exactly as
intersect(rays[:, :3], rays[:, 3:6], ...) gives them; with points=True, points = o + t*d computed
in double and rounded to the query's dtype once; with normals=True, the unit outward normal at each
hit, computed in double: (p - c)/|p - c| for a sphere of centre c, the plane's normalized normal
(not turned towards the ray) for a plane. Rows of a miss are NaN in points and normals.
precision, threads and Ctrl-C (KeyboardInterrupt, nothing returned) as intersect.)");
}

}  // namespace lanecast::python
