#pragma once
/// \file error_stats.hpp
/// Verdicts aggregated over a family: counts, error quantiles, and the first failures.
#include <numerics/verdict.hpp>

#include <bit>
#include <cstddef>
#include <string>
#include <vector>

namespace numerics {

/// The metrics of many rays (docs/design.md §8).
struct ErrorStats {
    std::size_t rays = 0, compared = 0, ambiguous = 0, misclassified = 0;
    std::size_t hard[kHardKinds] = {};   ///< per Hard bit
    std::vector<double> errors;          ///< scale-normalized error of every compared ray
    std::vector<double> conditioned;     ///< conditioned error of every compared ray
    std::vector<double> well_conditioned;  ///< scale-normalized error of the compared rays with kappa ≤ kWellConditioned
    double max_ulps = 0, max_rel = 0;
    std::vector<std::string> examples;   ///< the first kMaxExamples failing rays, described

    static constexpr std::size_t kMaxExamples = 5;
    /// kappa ≤ 4 (a sphere: l* ≤ 0.95 r; a plane: ≥ 14.5° from the ray): the raw error there
    /// is the formula's own, at most 4× the conditioned error. Beyond, kappa grows without
    /// bound towards tangency, so the raw maximum over more rays is the maximum of a heavy tail.
    static constexpr double kWellConditioned = 4;

    /// Counts one verdict; `where` (a describe() line) is kept if it failed and room is left.
    void add(const Verdict& v, const std::string& where);
    /// Adds all of `o`.
    void merge(const ErrorStats& o);
    /// Rays with the hard failure `kind` (one Hard bit).
    [[nodiscard]] std::size_t hard_count(Hard kind) const noexcept { return hard[std::countr_zero(unsigned(kind))]; }
    /// Rays with at least one hard failure bit.
    [[nodiscard]] std::size_t hard_total() const noexcept { return hard_rays_; }
    /// The q-quantile (0 ≤ q ≤ 1, nearest rank) of `errors`; 0 when nothing was compared.
    [[nodiscard]] double quantile(double q) const { return quantile_of(errors, q); }
    [[nodiscard]] double max_error() const { return quantile(1); }
    /// The largest scale-normalized error among the rays with kappa ≤ kWellConditioned; 0 if none.
    [[nodiscard]] double max_well_conditioned() const { return quantile_of(well_conditioned, 1); }
    /// The same over `conditioned`.
    [[nodiscard]] double conditioned_quantile(double q) const { return quantile_of(conditioned, q); }
    /// The q-quantile (nearest rank) of `v`, 0 if empty.
    [[nodiscard]] static double quantile_of(const std::vector<double>& v, double q);
    /// misclassified / rays.
    [[nodiscard]] double misclassified_rate() const noexcept { return rays ? double(misclassified) / double(rays) : 0; }
    /// "rays=… compared=… p50=… p99=… max=… cond_max=… max_ulps=… max_rel=… misclassified=… ambiguous=… hard=…".
    [[nodiscard]] std::string summary() const;

private:
    std::size_t hard_rays_ = 0;
};

}  // namespace numerics
