#pragma once
/// \file scalar_ref.hpp
/// Everything of the scalar reference (the chapter's classes, docs/design.md §7), in one include.
#include <scalar_ref/camera.hpp>
#include <scalar_ref/geometric_object.hpp>
#include <scalar_ref/multiple_objects.hpp>
#include <scalar_ref/pinhole.hpp>
#include <scalar_ref/plane.hpp>
#include <scalar_ref/quadratic.hpp>
#include <scalar_ref/ray.hpp>
#include <scalar_ref/ref_math.hpp>
#include <scalar_ref/render_output.hpp>
#include <scalar_ref/rgb_color.hpp>
#include <scalar_ref/shade_rec.hpp>
#include <scalar_ref/single_sphere.hpp>
#include <scalar_ref/sphere.hpp>
#include <scalar_ref/tone_map.hpp>
#include <scalar_ref/tracer.hpp>
#include <scalar_ref/vector3d.hpp>
#include <scalar_ref/view_plane.hpp>
#include <scalar_ref/world.hpp>
