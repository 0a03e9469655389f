#include "sweep.hpp"

namespace lctest {

lanecast::LaneMask sweep_mask(Rng& rng, int k) {
    switch (k % 8) {
        case 0: return lanecast::lanes_first(0);
        case 1: return lanecast::lanes_first(1);
        case 2: return lanecast::lanes_first(7);
        case 3: return lanecast::lanes_first(8);
        case 4: return lanecast::LaneMask(1u << rng.below(8));                  // one random lane
        case 5: return lanecast::LaneMask(~(1u << rng.below(8)) & 0xFFu);       // all but one
        case 6: return lanecast::LaneMask(rng.below(256));                      // any subset
        default: return lanecast::kAllLanes;
    }
}

std::string SweepScene::trace() const {
    return "seed=" + std::to_string(test_seed()) + " scene_seed=" + std::to_string(seed) +
           " objects=" + std::to_string(count) + " mix=" + name(mix);
}

std::vector<SweepScene> sweep_scenes(std::uint64_t seed) {
    std::vector<SweepScene> out;
    Rng rng(seed);
    for (int count : kObjectCounts) {
        for (Mix mix : {Mix::spheres, Mix::planes, Mix::mixed}) {
            if ((count == 0 && mix != Mix::spheres) || (count == 1 && mix == Mix::mixed)) continue;
            SweepScene s{count, mix, rng.next(), {}};
            Rng objects(s.seed ^ 0x9E3779B97F4A7C15ull);
            s.objects = random_objects(objects, count, mix);
            out.push_back(std::move(s));
        }
    }
    return out;
}

}  // namespace lctest
