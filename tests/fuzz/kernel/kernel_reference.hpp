#pragma once
/// \file kernel_reference.hpp
/// The kernel against scalar_ref evaluated in long double (docs/design.md §7), asserted only
/// where the reference's answer is unambiguous: no object of the ray in a near-tangent,
/// grazing or origin-on-surface band (nor, for textbook, in the band where b² − 4ac cancels,
/// docs/design.md §6), no other root or object within the t bound of the
/// winner, and no root within the t bound of the interval's ends.
#include "kernel_queries.hpp"

#include <scalar_ref/world.hpp>

#include <memory>
#include <string>

namespace lanecast_fuzz {

/// A scene's objects as the kernel stores them in precision T (values rounded to T), in the
/// long double reference.
class Reference {
public:
    template <class T>
    [[nodiscard]] static Reference of(const lanecast::Scene& scene);

    /// Empty if the nearest answer `a` (an active lane of a T query) is the reference's, or
    /// if the reference is ambiguous or out of range for it; else what differs.
    [[nodiscard]] std::string mismatch(const Answer& a) const;

private:
    struct Object {
        bool sphere;
        long double x, y, z;     ///< centre or plane point
        long double nx, ny, nz;  ///< plane normal as stored
        long double r;           ///< sphere radius
    };
    std::shared_ptr<scalar_ref::World<long double>> world_;
    std::vector<Object> objects_;
    bool textbook_ = false;
    long double u_ = 0;          ///< unit roundoff of T
    long double range_ = 0;      ///< sqrt of T's largest value, /1024: the magnitudes T squares safely
    long double tiny_ = 0;       ///< T's smallest subnormal
};

}  // namespace lanecast_fuzz
