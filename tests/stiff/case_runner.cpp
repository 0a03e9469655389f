#include "case_runner.hpp"

#include <gtest/gtest.h>

namespace stiff {
namespace {

template <class T>
void run(const numerics::Case& c, std::size_t index, numerics::Mode mode, lanecast::Quadratic q, lanecast::Isa isa,
         std::vector<Answer<T>>& out) {
    auto scene = numerics::build_scene(c, q, isa);
    if (!scene) {
        ADD_FAILURE() << scene.error();
        return;
    }
    const auto rays = numerics::rays_in<T>(c);
    for (const numerics::Path path : numerics::kAllPaths) {
        if (!numerics::applicable(path, mode)) continue;
        const auto hits = numerics::cast<T>(*scene, c, rays, path);
        if (!hits) {
            ADD_FAILURE() << hits.error();
            continue;
        }
        out.push_back({std::string(lanecast::to_string(isa)) + " " + numerics::to_string(path) + " (" +
                           numerics::to_string(mode) + ")",
                       hits.value()[index]});
    }
}

}  // namespace

template <class T>
std::vector<Answer<T>> answers_everywhere(const SingleRay& c, lanecast::Quadratic q) {
    std::vector<Answer<T>> out;
    numerics::Case general;
    general.objects = c.objects;
    general.rays = {c.ray};
    general.epsilon = c.epsilon;
    numerics::Case ortho;
    if (c.view) {
        ortho.objects = c.objects, ortho.view = *c.view, ortho.epsilon = c.epsilon;
        const lanecast::Ray<double> px = numerics::rays_in<double>(ortho).at(c.pixel);
        if (px.ox != c.ray.ox || px.oy != c.ray.oy || px.oz != c.ray.oz || c.ray.dx != 0 || c.ray.dy != 0 || c.ray.dz != -1)
            ADD_FAILURE() << "pixel " << c.pixel << " of the view is not the case's ray";
    }
    for (const lanecast::Isa isa : lanecast::supported_isas()) {
        run<T>(general, 0, numerics::Mode::coherent, q, isa, out);  // one ray: trivially coherent
        if (c.view) run<T>(ortho, c.pixel, numerics::Mode::ortho, q, isa, out);
    }
    return out;
}

template std::vector<Answer<float>> answers_everywhere<float>(const SingleRay&, lanecast::Quadratic);
template std::vector<Answer<double>> answers_everywhere<double>(const SingleRay&, lanecast::Quadratic);

}  // namespace stiff
