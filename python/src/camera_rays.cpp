// lanecast.camera_rays: the rays a render casts, one per pixel (docs/design.md §10, §13, §16).
#include "camera_arg.hpp"
#include "names.hpp"
#include "py_scene.hpp"
#include "render_binding.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

namespace lanecast::python {
namespace {

namespace py = pybind11;

/// The orthographic ray of pixel (row, column), row 0 = bottom, exactly as the renderer builds
/// it (kernel/src/render/ortho/): x = T(s)·T(c − hres/2 + 0.5) and y alike, the offsets computed
/// in double and rounded to T; z = T(zw); direction (0, 0, −1).
template <class T>
Ray<T> orthographic_ray(const ViewPlane& vp, int row, int column) {
    const T s = T(vp.pixel_size);
    return {s * T(double(column) - 0.5 * vp.hres + 0.5), s * T(double(row) - 0.5 * vp.vres + 0.5), T(vp.zw), T(0), T(0), T(-1)};
}

template <class T>
py::array_t<T> rays_of(const ViewPlane& vp, const Camera& camera) {
    py::array_t<T> out({py::ssize_t{vp.vres}, py::ssize_t{vp.hres}, py::ssize_t{6}});
    T* p = out.mutable_data();
    const bool pinhole = camera.projection == Projection::pinhole;
    for (int i = 0; i < vp.vres; ++i) {
        const int row = vp.vres - 1 - i;  // the image's row i is the view plane's row vres - 1 - i
        for (int c = 0; c < vp.hres; ++c, p += 6) {
            const Ray<T> r = pinhole ? pinhole_ray<T>(camera.pinhole, vp, row, c) : orthographic_ray<T>(vp, row, c);
            p[0] = r.ox, p[1] = r.oy, p[2] = r.oz, p[3] = r.dx, p[4] = r.dy, p[5] = r.dz;
        }
    }
    return out;
}

py::array camera_rays_py(std::optional<const PyScene*> scene, std::optional<int> hres, std::optional<int> vres,
                         std::optional<double> pixel_size, std::optional<double> zw, py::handle camera,
                         const std::string& precision) {
    const PyScene* self = scene.value_or(nullptr);
    const ViewPlane vp = view_arg(self ? self->view : ViewPlane{}, hres, vres, pixel_size, std::nullopt, zw);
    if (vp.hres <= 0 || vp.vres <= 0) throw py::value_error("hres, vres: must be > 0");
    if (!std::isfinite(vp.pixel_size) || !(vp.pixel_size > 0)) throw py::value_error("pixel_size: must be finite and > 0");
    if (!std::isfinite(vp.zw)) throw py::value_error("zw: must be finite");
    const Camera c = camera_arg(camera, self ? self->camera : Camera{});
    if (to_precision(precision) == Precision::f32) return rays_of<float>(vp, c);
    return rays_of<double>(vp, c);
}

}  // namespace

void bind_camera_rays(py::module_& m) {
    using namespace pybind11::literals;
    m.def("camera_rays", &camera_rays_py, "scene"_a = py::none(), "hres"_a = py::none(), "vres"_a = py::none(),
          "pixel_size"_a = py::none(), "zw"_a = py::none(), "camera"_a = py::none(), "precision"_a = "float",
          R"(The rays render casts through a view: a (vres, hres, 6) array (ox, oy, oz, dx, dy, dz) of
float32 (precision="float") or float64, rows top to bottom like render's image, equal bit for bit to
the renderer's own rays, so that scene.cast_rays(rays.reshape(-1, 6)) gives render's "ids" and "t"
buffers. The view is the scene's (its view plane and camera; without a scene 200x200, pixel size 1,
zw 100, orthographic), each keyword overriding one field; camera as render's. Orthographic rays
start on the view plane at z = zw and go along -z; pinhole rays start at the eye, unit directions.)");
}

}  // namespace lanecast::python
