#include <lanecast/scenefile/rays_csv.hpp>
#include <lanecast/scenefile/text_file.hpp>

#include "float_cast.hpp"

namespace lanecast::scenefile {

Expected<std::vector<Ray<double>>> parse_rays_csv(std::string_view text, const std::string& origin) {
    using Result = Expected<std::vector<Ray<double>>>;
    std::vector<double> rows;
    if (const auto err = parse_ray_lines(text, 6, rows))
        return Result::failure(origin + ": line " + std::to_string(err->line) + ": " + err->message);
    std::vector<Ray<double>> rays(rows.size() / 6);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const double* r = rows.data() + 6 * i;
        rays[i] = {r[0], r[1], r[2], r[3], r[4], r[5]};
    }
    return rays;
}

Expected<std::vector<Ray<double>>> load_rays_csv(const std::string& path) {
    const auto text = read_text_file(path);
    if (!text) return Expected<std::vector<Ray<double>>>::failure(text.code(), text.error());
    return parse_rays_csv(*text, input_name(path));
}

void round_to_float(std::span<const double> in, float* out) noexcept {
    for (std::size_t i = 0; i < in.size(); ++i) out[i] = detail::to_float(in[i]);
}

std::vector<Ray<float>> to_float(std::span<const Ray<double>> rays) {
    std::vector<Ray<float>> out;
    out.reserve(rays.size());
    for (const auto& r : rays)
        out.push_back({detail::to_float(r.ox), detail::to_float(r.oy), detail::to_float(r.oz),
                       detail::to_float(r.dx), detail::to_float(r.dy), detail::to_float(r.dz)});
    return out;
}

}  // namespace lanecast::scenefile
