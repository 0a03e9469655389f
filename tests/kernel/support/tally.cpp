#include "tally.hpp"

#include <bound_report.hpp>

#include <algorithm>
#include <iostream>

namespace lctest {

double Tally::quantile(double q) const {
    if (errors.empty()) return 0;
    std::vector<double> e = errors;
    const auto k = std::size_t(q * double(e.size() - 1));
    std::nth_element(e.begin(), e.begin() + std::ptrdiff_t(k), e.end());
    return e[k];
}

std::string Tally::summary() const {
    char buf[320];
    std::snprintf(buf, sizeof buf, "rays=%ld hits=%ld excluded=%ld (%.3f%%) mismatches=%ld max=%.4g p99.9=%.4g", rays,
                  hits, excluded, 100 * excluded_fraction(), mismatches, max_error, quantile(0.999));
    std::string out = buf;
    if (max_normalized > 0) {
        std::snprintf(buf, sizeof buf, " max_normalized=%.4g", max_normalized);
        out += buf;
    }
    return out;
}

void expect_within(const Tally& tally, const Bounds& b, const std::string& label) {
    std::cout << "[measured] " << label << ": " << tally.summary() << "\n";
    lanecast::bounds::report_bound(label + " max", tally.max_error, b.max);
    lanecast::bounds::report_bound(label + " p99.9", tally.quantile(0.999), b.p999);
    EXPECT_EQ(tally.mismatches, 0) << label;
    EXPECT_LE(tally.max_error, b.max) << label << ", worst: " << tally.worst;
    EXPECT_LE(tally.quantile(0.999), b.p999) << label;
    EXPECT_LT(tally.excluded_fraction(), b.excluded) << label;
    EXPECT_GT(tally.hits, tally.rays / 4) << label << ": the sweep must mostly hit to mean something";
}

namespace {

// S = |o| + |c| + r for a sphere (docs/design.md §8); 0 for a plane, whose t·|d| is unbounded
// (grazing rays), so that no scale makes its error comparable.
double error_scale(const scalar_ref::World<double>& w, int id, const lanecast::Ray<float>& r) {
    const scalar_ref::Vector3D<double> o(r.ox, r.oy, r.oz);
    if (const auto* s = dynamic_cast<const scalar_ref::Sphere<double>*>(w.objects[std::size_t(id)].get()))
        return std::sqrt(o * o) + std::sqrt(s->get_center() * s->get_center()) + s->get_radius();
    return 0;
}

}  // namespace

void check_against_double(Tally& tally, const Oracle<float>& oracle, const lanecast::Ray<float>& ray,
                          lanecast::Hit<float> got, const std::string& where) {
    const lanecast::Hit<double> want = oracle.in_double(ray);
    const bool ambiguous = oracle.ambiguous(ray);
    double error = 0;
    if (got.id >= 0 && got.id == want.id) {
        const double dt = std::fabs(double(got.t) - want.t);
        error = dt / std::fabs(want.t);
        if (const double scale = error_scale(oracle.wide(), got.id, ray); !ambiguous && scale > 0) {
            const double len = std::sqrt(double(ray.dx) * ray.dx + double(ray.dy) * ray.dy + double(ray.dz) * ray.dz);
            const double u = std::numeric_limits<float>::epsilon() / 2;
            tally.max_normalized = std::max(tally.max_normalized, dt * len / (u * scale));
        }
    }
    record(tally, ambiguous, ray, got, want, error, where);
}

}  // namespace lctest
