// The report's Markdown table and CSV.
#include "format.hpp"
#include "report_rows.hpp"

namespace report {

std::string markdown(const std::vector<Row>& rows) {
    std::string out =
        "| variant | family | ns/test | rays | compared | in band | p50 | p99 | max | misclassified | hard failures |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows)
        out += format("| %s | %s | %.3f | %zu | %zu | %zu | %.3g | %.3g | %.3g | %zu | %zu |\n", r.variant.c_str(),
                      r.family.c_str(), r.ns_per_test, r.rays, r.compared, r.ambiguous, r.p50, r.p99, r.max,
                      r.misclassified, r.hard);
    return out;
}

std::string csv(const std::vector<Row>& rows) {
    std::string out =
        "variant,family,mode,path,ns_per_test,rays,compared,p50,p99,max,cond_max,max_ulps,misclassified,ambiguous,"
        "hard_failures\n";
    for (const Row& r : rows)
        out += format("%s,%s,%s,%s,%.6g,%zu,%zu,%.6g,%.6g,%.6g,%.6g,%.6g,%zu,%zu,%zu\n", r.variant.c_str(),
                      r.family.c_str(), r.mode.c_str(), r.path.c_str(), r.ns_per_test, r.rays, r.compared, r.p50, r.p99,
                      r.max, r.cond_max, r.max_ulps, r.misclassified, r.ambiguous, r.hard);
    return out;
}

}  // namespace report
