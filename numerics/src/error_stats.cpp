#include <numerics/error_stats.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace numerics {

void ErrorStats::add(const Verdict& v, const std::string& where) {
    ++rays;
    if (v.compared) {
        ++compared;
        errors.push_back(v.error);
        conditioned.push_back(v.conditioned);
        if (v.kappa <= kWellConditioned) well_conditioned.push_back(v.error);
        max_ulps = std::max(max_ulps, v.ulps);
        max_rel = std::max(max_rel, v.rel);
    }
    ambiguous += v.ambiguous ? 1 : 0;
    misclassified += v.misclassified ? 1 : 0;
    for (int k = 0; k < kHardKinds; ++k) hard[k] += (v.hard >> k) & 1u;
    hard_rays_ += v.hard != 0 ? 1 : 0;
    if ((v.misclassified || v.hard != 0) && examples.size() < kMaxExamples) examples.push_back(where);
}

void ErrorStats::merge(const ErrorStats& o) {
    rays += o.rays, compared += o.compared, ambiguous += o.ambiguous, misclassified += o.misclassified;
    for (int k = 0; k < kHardKinds; ++k) hard[k] += o.hard[k];
    hard_rays_ += o.hard_rays_;
    errors.insert(errors.end(), o.errors.begin(), o.errors.end());
    conditioned.insert(conditioned.end(), o.conditioned.begin(), o.conditioned.end());
    well_conditioned.insert(well_conditioned.end(), o.well_conditioned.begin(), o.well_conditioned.end());
    max_ulps = std::max(max_ulps, o.max_ulps);
    max_rel = std::max(max_rel, o.max_rel);
    for (const std::string& e : o.examples)
        if (examples.size() < kMaxExamples) examples.push_back(e);
}

double ErrorStats::quantile_of(const std::vector<double>& v, double q) {
    if (v.empty()) return 0;
    std::vector<double> e = v;
    const std::size_t rank = std::size_t(std::ceil(q * double(e.size())));
    const std::size_t k = std::min(e.size() - 1, rank == 0 ? 0 : rank - 1);
    std::nth_element(e.begin(), e.begin() + std::ptrdiff_t(k), e.end());
    return e[k];
}

std::string ErrorStats::summary() const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "rays=%zu compared=%zu p50=%.3g p99=%.3g max=%.3g cond_max=%.3g max_ulps=%.3g max_rel=%.3g "
                  "misclassified=%zu ambiguous=%zu hard=%zu",
                  rays, compared, quantile(0.5), quantile(0.99), max_error(), conditioned_quantile(1), max_ulps,
                  max_rel, misclassified,
                  ambiguous, hard_total());
    return buf;
}

}  // namespace numerics
