#pragma once
/// \file lanecast.hpp
/// The one header a host includes: scenes, packets, hits, view planes, images and the version.
#include <lanecast/packet.hpp>
#include <lanecast/render.hpp>
#include <lanecast/threads.hpp>
#include <lanecast/scene.hpp>
#include <lanecast/status.hpp>
#include <lanecast/vec3.hpp>
#include <lanecast/version.hpp>
