// Builds without Embree: no embree rows in the scale benchmarks.
#include "embree_scale.hpp"

namespace lanecast::bench {
std::unique_ptr<EmbreeSpheres> make_embree_spheres(const std::vector<SphereDesc>&, float) { return nullptr; }
}  // namespace lanecast::bench
