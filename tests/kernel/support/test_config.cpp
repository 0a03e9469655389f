#include "test_config.hpp"

#include <cstdlib>

namespace lctest {

std::vector<Config> all_configs() {
    std::vector<Config> out;
    for (lanecast::Isa isa : lanecast::supported_isas())
        for (lanecast::Quadratic q : {lanecast::Quadratic::stable, lanecast::Quadratic::textbook}) out.push_back({isa, q});
    return out;
}

const char* name(lanecast::Quadratic q) { return q == lanecast::Quadratic::stable ? "stable" : "textbook"; }

std::string describe(const Config& c) {
    return std::string("isa=") + lanecast::to_string(c.isa) + " quadratic=" + name(c.quadratic);
}

scalar_ref::Quadratic to_ref(lanecast::Quadratic q) {
    return q == lanecast::Quadratic::stable ? scalar_ref::Quadratic::stable : scalar_ref::Quadratic::textbook;
}

std::uint64_t test_seed() {
    if (const char* s = std::getenv("LANECAST_TEST_SEED"); s != nullptr && *s != '\0')
        return std::strtoull(s, nullptr, 0);
    return 20240917u;
}

}  // namespace lctest
