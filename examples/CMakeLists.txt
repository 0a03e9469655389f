# examples/: the `lanecast` tool and the built-in scenes (examples/scenes/, embedded by
# scenefile/). examples/host/ is a standalone project built against an installed lanecast (see
# its CMakeLists.txt); it is deliberately not added here.
add_subdirectory(lanecast)
