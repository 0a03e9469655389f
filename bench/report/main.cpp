// lanecast_error_report: for every kernel variant (precision × formulation, general packets
// and coherent orthographic packets) the ns per ray–object test and the error metrics on
// every stiff-case family against the __float128 reference (docs/design.md §8). Prints a Markdown
// table; with --out DIR also writes DIR/error_vs_time.csv, from which bench/plots.py draws the
// figure (error_vs_time.svg).
#include "report_rows.hpp"
#include "variants.hpp"

#include <lanecast/version.hpp>
#include <lanecast/scenefile/atomic_file.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

namespace {

int fail(const std::string& message, int status) {
    std::fprintf(stderr, "lanecast_error_report: %s\n", message.c_str());
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Error against run time for every lanecast kernel variant (docs/design.md §8)."};
    std::string out_dir, isa_name = "best";
    int repetitions = 7;
    app.set_version_flag("--version", lanecast::version_text(), "Print the version and this CPU's ISAs, then exit");
    app.add_option("--out", out_dir, "Directory for error_vs_time.csv (bench/plots.py --errors draws its figure)");
    app.add_option("--repetitions", repetitions, "Timing samples per variant; the median is reported")
        ->check(CLI::Range(1, 1000));
    app.add_option("--isa", isa_name, "Instruction set: sse4.2, avx2, avx512 or best")
        ->check(CLI::IsMember({"sse4.2", "avx2", "avx512", "best"}));
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(e.what(), 2);
    }
    const std::map<std::string, lanecast::Isa> isas{{"sse4.2", lanecast::Isa::sse4_2},
                                                    {"avx2", lanecast::Isa::avx2},
                                                    {"avx512", lanecast::Isa::avx512},
                                                    {"best", lanecast::Isa::best}};
    const auto probe = lanecast::SceneBuilder().isa(isas.at(isa_name)).build();
    if (!probe) return fail("--isa " + isa_name + ": " + probe.error(), 2);
    std::error_code ec;
    if (!out_dir.empty() && !std::filesystem::is_directory(out_dir, ec))
        return fail("--out " + out_dir + ": not an existing directory", 2);

    const auto rows = report::measure_rows(probe->isa(), repetitions);
    if (!rows) return fail(rows.error(), 1);
    std::printf("ISA %s, %d timing samples per variant (median), 256 spheres; errors in units of u "
                "(2^-24 float, 2^-53 double) against the __float128 reference; \"compared\": rays whose t error "
                "is measured, \"in band\": disagreements inside an ambiguity band.\n\n%s",
                lanecast::to_string(probe->isa()), repetitions, report::markdown(*rows).c_str());
    if (out_dir.empty()) return 0;
    const std::string path = (std::filesystem::path(out_dir) / "error_vs_time.csv").string();
    if (const auto err = lanecast::scenefile::write_file_atomic(path, report::csv(*rows))) return fail(*err, 1);
    std::printf("\nwrote %s\n", path.c_str());
    return 0;
}
