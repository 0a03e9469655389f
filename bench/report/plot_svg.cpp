// The error-against-run-time plot as a hand-written SVG: x = ns per ray–object test, y = the
// scale-normalized error on a log axis; per row a marker at p99 and a thin line from p50 to
// max. Colour = family; shape = precision × formulation (circle float stable, square float
// textbook, triangle double stable, diamond double textbook), hollow = orthographic path; a
// red ring when the row has misclassifications or hard failures. Variants are numbered above
// their columns; legends on the right.
#include "format.hpp"
#include "report_rows.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace report {
namespace {

constexpr double kW = 1000, kH = 640, kLeft = 80, kRight = 250, kTop = 90, kBottom = 60;
constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escape(const std::string& s) {
    std::string out;
    for (const char c : s) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
    return out;
}

// The marker of a row's variant at (x, y) in `colour`.
std::string marker(const Row& r, double x, double y, const char* colour) {
    const std::string paint = format("fill='%s' stroke='%s' stroke-width='1.5'", r.ortho ? "white" : colour, colour);
    switch ((r.is_float ? 0 : 2) + (r.stable ? 0 : 1)) {
        case 0: return format("<circle cx='%g' cy='%g' r='4.5' %s/>", x, y, paint.c_str());
        case 1: return format("<rect x='%g' y='%g' width='8' height='8' %s/>", x - 4, y - 4, paint.c_str());
        case 2: return format("<path d='M%g %gl5 9h-10z' %s/>", x, y - 5.5, paint.c_str());
        default: return format("<path d='M%g %gl5 5l-5 5l-5 -5z' %s/>", x, y - 5, paint.c_str());
    }
}

template <class Seq>
int index_of(const Seq& seq, const std::string& s) {
    return int(std::find(seq.begin(), seq.end(), s) - seq.begin());
}

struct Axes {
    double x_max, y_lo, y_hi;  // y in decades
    [[nodiscard]] double x(double ns) const { return kLeft + (kW - kLeft - kRight) * ns / x_max; }
    [[nodiscard]] double y(double e) const {
        const double d = std::clamp(std::log10(std::max(e, std::pow(10.0, y_lo))), y_lo, y_hi);
        return kTop + (kH - kTop - kBottom) * (y_hi - d) / (y_hi - y_lo);
    }
};

Axes axes_for(const std::vector<Row>& rows) {
    double x_max = 0, lo = 1e300, hi = 0;
    for (const Row& r : rows) {
        x_max = std::max(x_max, r.ns_per_test);
        if (r.p50 > 0) lo = std::min(lo, r.p50);
        hi = std::max(hi, r.max);
    }
    if (hi <= 0) hi = 1, lo = 0.1;
    return {x_max > 0 ? x_max * 1.1 : 1, std::floor(std::log10(std::min(lo, 0.1))), std::ceil(std::log10(hi))};
}

std::string grid(const Axes& a) {
    std::string out;
    for (int d = int(a.y_lo); d <= int(a.y_hi); ++d) {
        const double y = a.y(std::pow(10.0, d));
        out += format("<line x1='%g' y1='%g' x2='%g' y2='%g' stroke='#ddd'/>", kLeft, y, kW - kRight, y);
        out += format("<text x='%g' y='%g' text-anchor='end' font-size='12'>1e%d</text>\n", kLeft - 6, y + 4, d);
    }
    const double step = std::pow(10.0, std::floor(std::log10(a.x_max / 2)));
    for (double v = 0; v <= a.x_max + 1e-12; v += step) {
        const double x = a.x(v);
        out += format("<line x1='%g' y1='%g' x2='%g' y2='%g' stroke='#eee'/>", x, kTop, x, kH - kBottom);
        out += format("<text x='%g' y='%g' text-anchor='middle' font-size='12'>%g</text>\n", x, kH - kBottom + 18, v);
    }
    out += format("<rect x='%g' y='%g' width='%g' height='%g' fill='none' stroke='#333'/>\n", kLeft, kTop,
               kW - kLeft - kRight, kH - kTop - kBottom);
    out += format("<text x='%g' y='%g' text-anchor='middle' font-size='14'>ns per ray–object test (median)</text>\n",
               (kLeft + kW - kRight) / 2, kH - 15);
    out += format("<text transform='translate(22 %g) rotate(-90)' text-anchor='middle' font-size='14'>"
               "scale-normalized t error (units of u): dot = p99, line = p50..max</text>\n",
               (kTop + kH - kBottom) / 2);
    return out;
}

}  // namespace

std::string svg(const std::vector<Row>& rows) {
    std::vector<std::string> variants, families;
    for (const Row& r : rows) {
        if (index_of(variants, r.variant) == int(variants.size())) variants.push_back(r.variant);
        if (index_of(families, r.family) == int(families.size())) families.push_back(r.family);
    }
    const Axes a = axes_for(rows);
    std::string out = format("<svg xmlns='http://www.w3.org/2000/svg' width='%g' height='%g' font-family='sans-serif'>\n"
                          "<rect width='100%%' height='100%%' fill='white'/>\n"
                          "<text x='%g' y='24' font-size='16'>lanecast: error against run time</text>\n",
                          kW, kH, kLeft);
    out += grid(a);
    for (const Row& r : rows) {
        const int fi = index_of(families, r.family);
        const double x = a.x(r.ns_per_test) + (fi - 0.5 * double(families.size())) * 2.5;
        const char* colour = kColours[fi % 10];
        out += format("<g><title>%s / %s: %.3f ns/test, p50 %.3g, p99 %.3g, max %.3g, misclassified %zu, hard %zu</title>",
                   escape(r.variant).c_str(), escape(r.family).c_str(), r.ns_per_test, r.p50, r.p99, r.max,
                   r.misclassified, r.hard);
        out += format("<line x1='%g' y1='%g' x2='%g' y2='%g' stroke='%s' stroke-width='1'/>", x, a.y(r.p50), x, a.y(r.max),
                   colour);
        const double y = a.y(r.p99);
        if (r.misclassified + r.hard > 0)
            out += format("<circle cx='%g' cy='%g' r='8' fill='none' stroke='#e00' stroke-width='1.5'/>", x, y);
        out += marker(r, x, y, colour) + "</g>\n";
    }
    double ly = kTop;
    const double lx = kW - kRight + 16;
    out += format("<text x='%g' y='%g' font-size='13' font-weight='bold'>variants</text>\n", lx, ly);
    double level_end[4] = {-1e9, -1e9, -1e9, -1e9};  // rightmost label x per label row
    for (std::size_t v = 0; v < variants.size(); ++v) {
        const Row& first = *std::find_if(rows.begin(), rows.end(), [&](const Row& r) { return r.variant == variants[v]; });
        const double x = a.x(first.ns_per_test);
        int level = 0;  // the lowest label row with room (labels are ~20 px wide)
        while (level < 3 && std::fabs(x - level_end[level]) < 22) ++level;
        level_end[level] = x;
        const double top = kTop - 10 - 15.0 * level;
        out += format("<line x1='%g' y1='%g' x2='%g' y2='%g' stroke='#999' stroke-dasharray='2 2'/>", x, top + 3, x, kTop);
        out += format("<text x='%g' y='%g' text-anchor='middle' font-size='12' font-weight='bold'>V%zu</text>\n", x, top,
                   v + 1);
        ly += 17;
        out += marker(first, lx + 5, ly - 4, "#555");
        out += format("<text x='%g' y='%g' font-size='12'>V%zu %s</text>\n", lx + 16, ly, v + 1, escape(variants[v]).c_str());
    }
    out += format("<text x='%g' y='%g' font-size='13' font-weight='bold'>families</text>\n", lx, ly += 28);
    for (std::size_t f = 0; f < families.size(); ++f) {
        ly += 16;
        out += format("<circle cx='%g' cy='%g' r='4' fill='%s'/><text x='%g' y='%g' font-size='12'>%s</text>\n", lx + 4,
                   ly - 4, kColours[f % 10], lx + 14, ly, escape(families[f]).c_str());
    }
    out += format("<circle cx='%g' cy='%g' r='7' fill='none' stroke='#e00' stroke-width='1.5'/><text x='%g' y='%g' "
               "font-size='12'>misclassified or hard failures</text>\n",
               lx + 4, ly + 20, lx + 14, ly + 24);
    out += format("<text x='%g' y='%g' font-size='11'>errors of 0 sit on the bottom axis</text>\n", lx, ly + 44);
    return out + "</svg>\n";
}

}  // namespace report
