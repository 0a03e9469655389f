#pragma once
/// \file npy_bytes.hpp
/// .npy files built and taken apart by hand in the tests, independently of the tool's code.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace lanecast::testing {

/// A version-1 .npy file: the dict text as given (padded here), then `data` as raw bytes.
[[nodiscard]] std::string npy_file(const std::string& dict, const std::string& data, int major = 1);

/// The raw bytes of `values` as float32 (`single`) or float64.
[[nodiscard]] std::string npy_floats(const std::vector<double>& values, bool single);

/// A parsed .npy file: the header dict text and the data bytes; ok = false if malformed.
struct NpyParts {
    bool ok = false;
    std::string dict;
    std::string data;
};
[[nodiscard]] NpyParts npy_split(const std::string& file);

/// `count` seeded rays through the opener's window (z = 100 towards −z, tmin in [0, 150],
/// tmax in [100, 300] when columns = 8), every value exact in float, so the CSV text, the
/// float32 and the float64 arrays hold the same numbers. The flat values, row by row.
[[nodiscard]] std::vector<double> random_rays(std::size_t count, std::size_t columns, std::uint64_t seed);
/// The values as CSV lines of `columns` numbers, each printed exactly (%.17g).
[[nodiscard]] std::string csv_text(const std::vector<double>& values, std::size_t columns);
/// The dict of a (rows, columns) rays array of dtype `descr` ("<f4" or "<f8").
[[nodiscard]] std::string rays_dict(const char* descr, std::size_t rows, std::size_t columns);


/// The records of a hits .npy's data as "id,t" lines, t printed as %.17g of the widened value
/// (`t_size` 4 or 8).
[[nodiscard]] std::string records_as_lines(const std::string& data, std::size_t t_size);
/// CSV answers re-printed as "%d,%.17g" lines, so that both sides use one format.
[[nodiscard]] std::string normalized(const std::string& csv);

}  // namespace lanecast::testing
