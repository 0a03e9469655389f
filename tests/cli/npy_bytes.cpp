#include "npy_bytes.hpp"

#include <cstdint>
#include <cstring>

namespace lanecast::testing {

std::string npy_file(const std::string& dict, const std::string& data, int major) {
    const std::size_t len_bytes = major == 1 ? 2 : 4;
    std::string text = dict;
    while ((8 + len_bytes + text.size() + 1) % 64 != 0) text += ' ';
    text += '\n';
    std::string out("\x93NUMPY", 6);
    out += static_cast<char>(major);
    out += '\0';
    for (std::size_t i = 0; i < len_bytes; ++i) out += static_cast<char>((text.size() >> (8 * i)) & 0xFF);
    return out + text + data;
}

std::string npy_floats(const std::vector<double>& values, bool single) {
    std::string out;
    for (double v : values) {
        char bytes[8];
        const float f = static_cast<float>(v);
        if (single) std::memcpy(bytes, &f, 4);
        else std::memcpy(bytes, &v, 8);
        out.append(bytes, single ? 4 : 8);
    }
    return out;
}

NpyParts npy_split(const std::string& file) {
    NpyParts parts;
    if (file.size() < 10 || file.compare(0, 6, "\x93NUMPY") != 0 || file[6] != 1) return parts;
    const std::size_t len = static_cast<unsigned char>(file[8]) | (std::size_t(static_cast<unsigned char>(file[9])) << 8);
    if (file.size() < 10 + len || (10 + len) % 64 != 0 || file[10 + len - 1] != '\n') return parts;
    parts.dict = file.substr(10, len);
    parts.data = file.substr(10 + len);
    parts.ok = true;
    return parts;
}

}  // namespace lanecast::testing
