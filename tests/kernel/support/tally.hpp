#pragma once
/// \file tally.hpp
/// Lane-by-lane comparison of kernel hits with the reference, accumulated over a sweep:
/// id mismatches outside the ambiguity band are failures (the first few are reported with
/// the ray), and the t error is measured so that the suite can assert and print its bound.
#include "oracle.hpp"
#include "ulp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace lctest {

/// How the t error of a lane is measured.
enum class Metric {
    ulp,     ///< ulp distance to the same-precision reference
    scaled,  ///< |Δt| in ulp(|o − c| + r) of the winning sphere (the orthographic t = fz ∓ √Δ)
};

struct Tally {
    long rays = 0;          ///< lanes compared
    long hits = 0;          ///< lanes the reference says hit
    long excluded = 0;      ///< lanes in the ambiguity band (ids not compared)
    long mismatches = 0;    ///< id differences outside the band
    double max_error = 0;   ///< largest t error outside the band (per the metric)
    std::string worst;      ///< the lane with that error
    std::vector<double> errors;  ///< t error of every compared hit (for quantiles)
    double max_normalized = 0;   ///< float vs double, spheres only: largest |Δt|·|d| / (u·S), docs/design.md §8

    [[nodiscard]] double excluded_fraction() const { return rays > 0 ? double(excluded) / double(rays) : 0; }
    /// The q-quantile (0..1) of the t errors (0 if none).
    [[nodiscard]] double quantile(double q) const;
    /// "rays=… hits=… excluded=… (…%) mismatches=… max=… p99.9=…".
    [[nodiscard]] std::string summary() const;
};

/// What a sweep must satisfy: no id mismatch outside the band, t error (per the metric)
/// at most `max` and its 99.9th percentile at most `p999`, the band under `excluded` of the
/// lanes, and at least a quarter of the lanes hitting (so that the sweep means something).
struct Bounds {
    double max;
    double p999;
    double excluded = 0.02;
};

/// Prints "[measured] label: summary" (for the report) and checks `b`.
void expect_within(const Tally& tally, const Bounds& b, const std::string& label);

/// "o=(…) d=(…)" with every digit.
template <class T>
[[nodiscard]] std::string show(const lanecast::Ray<T>& r) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "o=(%.17g, %.17g, %.17g) d=(%.17g, %.17g, %.17g)", double(r.ox), double(r.oy),
                  double(r.oz), double(r.dx), double(r.dy), double(r.dz));
    return buf;
}

/// Records one lane; reports (at most 5 per tally) a mismatch outside the band as a failure.
template <class T, class R>
void record(Tally& tally, bool ambiguous, const lanecast::Ray<T>& ray, lanecast::Hit<T> got, lanecast::Hit<R> want,
            double error, const std::string& where) {
    ++tally.rays;
    tally.hits += want.id >= 0;
    if (got.id < 0 && got.t != std::numeric_limits<T>::infinity())
        ADD_FAILURE() << where << ": a miss must have t = +inf, got " << got.t;
    if (ambiguous) {
        ++tally.excluded;
        return;
    }
    if (got.id != want.id) {
        if (++tally.mismatches <= 5)
            ADD_FAILURE() << where << ": id " << got.id << " (t=" << double(got.t) << ") but the reference says "
                          << want.id << " (t=" << double(want.t) << ") for " << show(ray);
        return;
    }
    if (got.id >= 0) tally.errors.push_back(error);
    if (got.id >= 0 && error > tally.max_error) {
        tally.max_error = error;
        tally.worst = where + " id " + std::to_string(got.id) + " t " + std::to_string(double(got.t)) + " vs " +
                      std::to_string(double(want.t)) + " " + show(ray);
    }
}

/// The scale of the orthographic t error: |o − c| + r of sphere `id` (0 for a plane).
template <class T>
[[nodiscard]] T ortho_scale(const scalar_ref::World<double>& w, int id, const lanecast::Ray<T>& r) {
    const auto* s = dynamic_cast<const scalar_ref::Sphere<double>*>(w.objects[std::size_t(id)].get());
    if (s == nullptr) return T(0);
    const auto f = scalar_ref::Vector3D<double>(r.ox, r.oy, r.oz) - s->get_center();
    return T(std::sqrt(f * f) + s->get_radius());
}

/// Compares a kernel lane with the reference in the same precision and formulation.
template <class T>
void check_same_precision(Tally& tally, const Oracle<T>& oracle, const lanecast::Ray<T>& ray, lanecast::Hit<T> got,
                          Metric metric, const std::string& where) {
    const lanecast::Hit<T> want = oracle.same_precision(ray);
    double error = 0;
    if (got.id >= 0 && got.id == want.id) {
        const T scale = metric == Metric::scaled ? ortho_scale(oracle.wide(), got.id, ray) : T(0);
        error = scale > T(0) ? scaled_ulps(got.t, want.t, scale) : double(ulp_distance(got.t, want.t));
    }
    record(tally, oracle.ambiguous(ray), ray, got, want, error, where);
}

/// Compares a float kernel lane with the double reference from the same float inputs;
/// the error is the relative error of t; also tracks the scale-normalized error.
void check_against_double(Tally& tally, const Oracle<float>& oracle, const lanecast::Ray<float>& ray,
                          lanecast::Hit<float> got, const std::string& where);

/// Checks that an inactive lane came back as a miss (id −1, t = +inf).
template <class T>
void check_inactive(T t, int id, const std::string& where) {
    EXPECT_EQ(id, -1) << where << ": inactive lane";
    EXPECT_EQ(t, std::numeric_limits<T>::infinity()) << where << ": inactive lane";
}

}  // namespace lctest
