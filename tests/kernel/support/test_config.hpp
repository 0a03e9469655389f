#pragma once
/// \file test_config.hpp
/// What every kernel suite is parameterized over: the precisions (typed suites), the ISAs
/// this CPU runs and the two sphere formulations, plus the seed of the randomized tests.
#include <lanecast/lanecast.hpp>
#include <scalar_ref/quadratic.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace lctest {

/// One kernel variant under test: an ISA this CPU runs and a sphere formulation.
struct Config {
    lanecast::Isa isa;
    lanecast::Quadratic quadratic;
};

/// Every ISA in lanecast::supported_isas() × {stable, textbook}.
[[nodiscard]] std::vector<Config> all_configs();

/// "isa=avx2 quadratic=stable".
[[nodiscard]] std::string describe(const Config& c);

/// "stable" or "textbook".
[[nodiscard]] const char* name(lanecast::Quadratic q);

/// The reference's enum for the kernel's.
[[nodiscard]] scalar_ref::Quadratic to_ref(lanecast::Quadratic q);

/// The seed of the randomized tests: LANECAST_TEST_SEED if set, else a fixed default,
/// so that runs are reproducible and any failure can be replayed.
[[nodiscard]] std::uint64_t test_seed();

/// "float" or "double".
template <class T>
[[nodiscard]] constexpr const char* precision_name() {
    return sizeof(T) == sizeof(float) ? "float" : "double";
}

/// The precisions of the typed suites, named float / double in test names.
using RealTypes = ::testing::Types<float, double>;
struct RealTypeNames {
    template <class T>
    static std::string GetName(int) { return precision_name<T>(); }
};

/// Runs fn(config) for every config, with a SCOPED_TRACE naming it.
template <class Fn>
void for_each_config(Fn&& fn) {
    for (const Config& c : all_configs()) {
        SCOPED_TRACE(describe(c));
        fn(c);
    }
}

}  // namespace lctest
