#include "render_hits.hpp"

#include <lanecast/scenefile/hits_npy.hpp>
#include <lanecast/scenefile/rays_csv.hpp>

#include <array>
#include <new>
#include <string>

namespace lanecast::cli {

scenefile::Error write_hits(scenefile::Output& out, Format format, const Frame& frame, bool single) {
    std::string bytes;
    try {
        if (format == Format::csv) {
            bytes = scenefile::format_hits(frame.id, frame.t);
        } else {
            const std::array<std::size_t, 2> shape{std::size_t(frame.vres), std::size_t(frame.hres)};
            bytes = scenefile::format_hits_npy(frame.id, frame.t, shape, single);
        }
    } catch (const std::bad_alloc&) {
        return out.name() + ": out of memory formatting the hits";
    }
    return out.write(bytes.data(), bytes.size());
}

}  // namespace lanecast::cli
