#pragma once
/// \file npy_rows.hpp
/// The rows of a 2-d float .npy file read one at a time through a small buffer, so that an
/// array of 10^7 spheres goes to the scene builder without a second copy in memory.
#include <lanecast/status.hpp>

#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lanecast::scenefile::detail {

class NpyRows {
public:
    /// Opens the regular file at `path` and reads its header: '<f4' or '<f8', C order, shape
    /// (rows, columns). Errors name the path: "p.npy: cannot open: ...", "p.npy: not a regular
    /// file", "p.npy: npy header: shape (5, 3): expected (N, 4)".
    [[nodiscard]] static Expected<NpyRows> open(const std::string& path, std::size_t columns);

    [[nodiscard]] std::size_t rows() const { return rows_; }

    /// The next row's `columns` values, as doubles (float32 values exactly); the error if the data
    /// ends early: "p.npy: truncated data: shape (1000, 4) of '<f8' needs 32000 bytes".
    [[nodiscard]] std::optional<std::string> next(double* row);

    /// After the last row: the error if bytes follow the data.
    [[nodiscard]] std::optional<std::string> finish();

private:
    NpyRows(std::unique_ptr<std::FILE, int (*)(std::FILE*)> file, std::string path, std::size_t rows,
            std::size_t columns, std::size_t item_size);
    [[nodiscard]] std::string truncated() const;

    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
    std::string path_;
    std::size_t rows_, columns_, item_size_;
    std::vector<unsigned char> buffer_;
    std::size_t filled_ = 0, used_ = 0;
};

}  // namespace lanecast::scenefile::detail
