// bench_plot RESULTS.json TABLE.md SWEEP.svg
// Reads lanecast_bench's Google Benchmark JSON (--benchmark_format=json or --benchmark_out) and
// writes (a) a Markdown table of render rays/s and speed-ups per scene and (b) a log-log SVG
// plot of ns/ray against the number of spheres, one line per sweep kind and engine.
// With repetitions the median aggregate is used, else the mean of the runs.
#include <scenefile/atomic_file.hpp>
#include <scenefile/text_file.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Rates = std::map<std::string, double>;  // benchmark name (no min_time/real_time) → rays/s

std::string base_name(std::string name) {
    for (const char* suffix : {"/real_time", "/min_time:"})
        if (const auto at = name.find(suffix); at != std::string::npos) name.erase(at);
    return name;
}

Rates read_rates(const nlohmann::json& doc) {
    std::map<std::string, std::vector<double>> runs;
    Rates medians;
    for (const auto& b : doc.at("benchmarks")) {
        if (b.value("error_occurred", false) || !b.contains("rays/s")) continue;
        const std::string name = base_name(b.value("run_name", b.at("name").get<std::string>()));
        if (b.value("run_type", "") == "aggregate") {
            if (b.value("aggregate_name", "") == "median") medians[name] = b.at("rays/s").get<double>();
        } else {
            runs[name].push_back(b.at("rays/s").get<double>());
        }
    }
    for (const auto& [name, v] : runs)
        if (!medians.count(name)) {
            double sum = 0;
            for (const double x : v) sum += x;
            medians[name] = sum / double(v.size());
        }
    return medians;
}

std::string cell(const Rates& r, const std::string& key, double scale = 1e-6) {
    const auto it = r.find(key);
    if (it == r.end()) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", it->second * scale);
    return buf;
}

std::string ratio(const Rates& r, const std::string& a, const std::string& b) {
    const auto x = r.find(a), y = r.find(b);
    if (x == r.end() || y == r.end()) return "–";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f×", x->second / y->second);
    return buf;
}

/// Engine rows of the table, as name suffixes after "render/<scene>/".
const char* const kKernelF = "kernel/float/threads:1";
const char* const kKernelD = "kernel/double/threads:1";
const char* const kImageF = "kernel_image/float/threads:1";
const char* const kImageD = "kernel_image/double/threads:1";
const char* const kRef = "scalar_ref/double/threads:1";
const char* const kEmbree = "embree/float/threads:1";

std::string table(const Rates& r) {
    std::vector<std::string> scenes;
    for (const auto& [name, rate] : r)
        if (name.starts_with("render/")) {
            const std::string scene = name.substr(7, name.find('/', 7) - 7);
            if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end()) scenes.push_back(scene);
        }
    const std::vector<std::pair<std::string, std::string>> rates{
        {"kernel f32", kKernelF}, {"kernel f64", kKernelD}, {"image f32", kImageF}, {"image f64", kImageD},
        {"f32 binning off", std::string(kKernelF) + "/binning:off"}, {"scalar_ref", kRef}, {"embree", kEmbree}};
    const std::vector<std::tuple<std::string, std::string, std::string>> ratios{
        {"kernel f32 / ref", kKernelF, kRef}, {"kernel f64 / ref", kKernelD, kRef}, {"kernel f32 / embree", kKernelF, kEmbree},
        {"image f32 / ref", kImageF, kRef}, {"image f64 / ref", kImageD, kRef}, {"image f32 / embree", kImageF, kEmbree},
        {"kernel 2 thr / 1", "kernel/float/threads:2", kKernelF}, {"image 2 thr / 1", "kernel_image/float/threads:2", kImageF}};
    std::ostringstream o;
    o << "Render throughput in Mrays/s and speed-ups (ratios within one run). kernel = render_into + display, "
         "image = render_image.\n\n| scene |";
    for (const auto& c : rates) o << ' ' << c.first << " |";
    for (const auto& c : ratios) o << ' ' << std::get<0>(c) << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < rates.size() + ratios.size(); ++i) o << "---|";
    o << '\n';
    for (const std::string& s : scenes) {
        const std::string p = "render/" + s + "/";
        o << "| " << s << " |";
        for (const auto& c : rates) o << ' ' << cell(r, p + c.second) << " |";
        for (const auto& c : ratios) o << ' ' << ratio(r, p + std::get<1>(c), p + std::get<2>(c)) << " |";
        o << '\n';
    }
    return o.str();
}

/// sweep/<kind>/<n>/<engine>/<precision> → series "<kind> <engine>" of (n, ns/ray).
std::string svg(const Rates& r) {
    std::map<std::string, std::vector<std::pair<double, double>>> series;
    for (const auto& [name, rate] : r) {
        if (!name.starts_with("sweep/")) continue;
        std::vector<std::string> part;
        std::stringstream ss(name);
        for (std::string p; std::getline(ss, p, '/');) part.push_back(p);
        if (part.size() < 5) continue;
        series[part[1] + " " + part[3]].emplace_back(std::stod(part[2]), 1e9 / rate);
    }
    double ylo = 1e300, yhi = 0;
    for (auto& [key, pts] : series) {
        std::sort(pts.begin(), pts.end());
        for (const auto& p : pts) ylo = std::min(ylo, p.second), yhi = std::max(yhi, p.second);
    }
    if (series.empty()) ylo = 1, yhi = 10;
    const double y0 = std::floor(std::log10(ylo)), y1 = std::max(y0 + 1, std::ceil(std::log10(yhi)));
    const double W = 720, H = 480, L = 70, R = 200, T = 30, B = 50;
    auto X = [&](double n) { return L + (W - L - R) * std::log10(n) / 5.0; };
    auto Y = [&](double v) { return H - B - (H - T - B) * (std::log10(v) - y0) / (y1 - y0); };
    std::ostringstream o;
    o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif' font-size='12'>\n"
      << "<rect width='100%' height='100%' fill='white'/>\n"
      << "<text x='" << L << "' y='18'>ns per ray against number of spheres (log-log)</text>\n";
    for (int e = 0; e <= 5; ++e)
        o << "<line x1='" << X(std::pow(10, e)) << "' y1='" << T << "' x2='" << X(std::pow(10, e)) << "' y2='" << H - B
          << "' stroke='#ddd'/><text x='" << X(std::pow(10, e)) - 10 << "' y='" << H - B + 18 << "'>1e" << e << "</text>\n";
    for (double e = y0; e <= y1; ++e)
        o << "<line x1='" << L << "' y1='" << Y(std::pow(10, e)) << "' x2='" << W - R << "' y2='" << Y(std::pow(10, e))
          << "' stroke='#ddd'/><text x='" << L - 40 << "' y='" << Y(std::pow(10, e)) + 4 << "'>1e" << e << "</text>\n";
    // One colour per engine; intersect lines are dashed, render lines solid.
    const std::map<std::string, const char*> colours{
        {"kernel", "#d62728"}, {"kernel_image", "#ff7f0e"}, {"embree", "#1f77b4"}, {"scalar_ref", "#2ca02c"}};
    int k = 0;
    for (const auto& [key, pts] : series) {
        const auto it = colours.find(key.substr(key.find(' ') + 1));
        const char* c = it == colours.end() ? "#555555" : it->second;
        o << "<polyline fill='none' stroke='" << c << "' stroke-width='2'"
          << (key.starts_with("intersect") ? " stroke-dasharray='6,4'" : "") << " points='";
        for (const auto& p : pts) o << X(p.first) << ',' << Y(p.second) << ' ';
        o << "'/>\n<text x='" << W - R + 10 << "' y='" << T + 16 * (k + 1) << "' fill='" << c << "'>" << key << "</text>\n";
        ++k;
    }
    o << "<text x='" << (L + W - R) / 2 - 40 << "' y='" << H - 10 << "'>spheres</text>\n</svg>\n";
    return o.str();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: bench_plot RESULTS.json TABLE.md SWEEP.svg\n");
        return 2;
    }
    const auto text = lanecast::scenefile::read_text_file(argv[1]);
    if (!text) return std::fprintf(stderr, "bench_plot: %s\n", text.error().c_str()), 2;
    const auto doc = nlohmann::json::parse(*text, nullptr, false);
    if (doc.is_discarded() || !doc.contains("benchmarks") || !doc.at("benchmarks").is_array())
        return std::fprintf(stderr, "bench_plot: %s: not Google Benchmark JSON output\n", argv[1]), 2;
    Rates rates;
    try {
        rates = read_rates(doc);
    } catch (const nlohmann::json::exception& e) {
        return std::fprintf(stderr, "bench_plot: %s: unexpected field: %s\n", argv[1], e.what()), 2;
    }
    for (const auto& [path, body] : {std::pair{argv[2], table(rates)}, std::pair{argv[3], svg(rates)}})
        if (const auto err = lanecast::scenefile::write_file_atomic(path, body))
            return std::fprintf(stderr, "bench_plot: %s\n", err->c_str()), 2;
    return 0;
}
