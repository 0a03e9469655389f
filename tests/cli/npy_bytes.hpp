#pragma once
/// \file npy_bytes.hpp
/// .npy files built and taken apart by hand in the tests, independently of the tool's code.
#include <cstddef>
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

}  // namespace lanecast::testing
