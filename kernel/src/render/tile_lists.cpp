#include "render/tile_lists.hpp"

#include <algorithm>

namespace lanecast::detail {

std::size_t tile_starts(const std::vector<std::uint32_t>& count, int chunks, std::size_t nx,
                        std::vector<std::uint32_t>& start) {
    const std::size_t tiles = start.size() - 1;
    std::uint32_t total = 0;
    std::size_t row_max = 0;
    for (std::size_t k = 0; k < tiles; ++k) {
        start[k] = total;
        for (int c = 0; c < chunks; ++c) total += count[std::size_t(c) * tiles + k];
        if ((k + 1) % nx == 0) row_max = std::max<std::size_t>(row_max, total - start[k + 1 - nx]);
    }
    start[tiles] = total;
    return row_max;
}

std::uint32_t row_cursors(std::vector<std::uint32_t>& cursor, int chunks, std::size_t rows,
                          std::vector<std::uint32_t>& row_start) {
    std::uint32_t listed = 0;
    for (std::size_t ty = 0; ty < rows; ++ty) {
        row_start[ty] = listed;
        for (int c = 0; c < chunks; ++c) {
            std::uint32_t& slot = cursor[std::size_t(c) * rows + ty];
            const std::uint32_t here = slot;
            slot = listed, listed += here;
        }
    }
    row_start[rows] = listed;
    return listed;
}

}  // namespace lanecast::detail
