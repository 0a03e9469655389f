#pragma once
/// \file case_set.hpp
/// Stiff cases (docs/design.md §8): a scene description and the rays cast into it, grouped in
/// families. Descriptions are in double, as a host gives them; each precision rounds them.
#include <lanecast/lanecast.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace numerics {

/// How a case's rays are arranged, which decides the kernel paths that can cast them.
enum class Mode {
    general,   ///< each ray has its own direction (RayPacket, stream)
    coherent,  ///< each run of 8 consecutive rays shares one direction (also CoherentPacket)
    ortho,     ///< the pixel rays of `Case::view`, d = (0, 0, −1) (also the renderer)
};

/// "general", "coherent" or "ortho".
[[nodiscard]] const char* to_string(Mode m) noexcept;

/// One object of a case, in the host's double description (id = index in Case::objects).
struct Object {
    bool is_sphere = true;
    lanecast::SphereDesc sphere;  ///< when is_sphere
    lanecast::PlaneDesc plane;    ///< otherwise
};

/// A scene and its rays. For Mode::ortho, `rays` is empty and the rays are the pixels of
/// `view` (see rays_in, paths.hpp); otherwise `rays` are the double descriptions.
struct Case {
    std::uint64_t seed = 0;               ///< the seed this case was drawn from (printed on failure)
    std::string note;                     ///< what is stiff about it, e.g. "D/r=3.2e+05"
    std::vector<Object> objects;
    std::vector<lanecast::Ray<double>> rays;
    lanecast::ViewPlane view;             ///< Mode::ortho only
    double epsilon = 1e-6;
};

/// One family of docs/design.md §8 drawn in one mode.
struct Family {
    std::string name;
    Mode mode = Mode::general;
    std::vector<Case> cases;
};

/// Appends a sphere / plane to a case's objects.
void add_sphere(Case& c, const lanecast::Vec3& centre, double radius);
void add_plane(Case& c, const lanecast::Vec3& point, const lanecast::Vec3& normal);

}  // namespace numerics
