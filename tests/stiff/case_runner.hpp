#pragma once
// Runs one small case through every path and ISA, for tests with exact expectations.
#include <numerics/paths.hpp>

#include <optional>
#include <string>
#include <vector>

namespace stiff {

/// One ray's answer from one path on one ISA.
template <class T>
struct Answer {
    std::string where;  ///< "avx2 packet", "sse4.2 render-binned", …
    lanecast::Hit<T> hit;
};

/// A single-ray case: `objects` and `ray`, and optionally the same ray as pixel `pixel` of
/// `view` (the ray must then be that pixel's ray, d = (0, 0, −1)) so the renderer runs too.
struct SingleRay {
    std::vector<numerics::Object> objects;
    lanecast::Ray<double> ray;
    std::optional<lanecast::ViewPlane> view;
    std::size_t pixel = 0;
    double epsilon = 1e-6;  ///< the scene's acceptance epsilon
};

/// The answer for `c.ray` from the packet, stream and coherent paths (and, with a view, the
/// coherent orthographic path and both renders) on every supported ISA, formulation `q`.
/// Failures to build or cast are reported as gtest failures and skipped.
template <class T>
[[nodiscard]] std::vector<Answer<T>> answers_everywhere(const SingleRay& c, lanecast::Quadratic q);

}  // namespace stiff
