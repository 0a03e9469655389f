#include "npy_bytes.hpp"

#include <lanecast/scenefile/random_scene.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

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

std::vector<double> random_rays(std::size_t count, std::size_t columns, std::uint64_t seed) {
    lanecast::scenefile::SplitMix64 rng(seed);
    std::vector<double> v;
    for (std::size_t i = 0; i < count; ++i) {
        const double row[8] = {rng.uniform(-100, 100), rng.uniform(-100, 100), 100, rng.uniform(-0.1, 0.1),
                               rng.uniform(-0.1, 0.1), -1, rng.uniform(0, 150), rng.uniform(100, 300)};
        for (std::size_t k = 0; k < columns; ++k) v.push_back(static_cast<double>(static_cast<float>(row[k])));
    }
    return v;
}

std::string csv_text(const std::vector<double>& values, std::size_t columns) {
    std::string text;
    char number[40];
    for (std::size_t i = 0; i < values.size(); ++i) {
        std::snprintf(number, sizeof number, "%.17g", values[i]);  // exact as double, hence as float
        text += number;
        text += (i + 1) % columns == 0 ? '\n' : ',';
    }
    return text;
}

std::string rays_dict(const char* descr, std::size_t rows, std::size_t columns) {
    return "{'descr': '" + std::string(descr) + "', 'fortran_order': False, 'shape': (" + std::to_string(rows) +
           ", " + std::to_string(columns) + "), }";
}

std::string records_as_lines(const std::string& data, std::size_t t_size) {
    std::string out;
    char line[64];
    for (std::size_t at = 0; at + 4 + t_size <= data.size(); at += 4 + t_size) {
        std::int32_t id = 0;
        std::memcpy(&id, data.data() + at, 4);
        double t = 0;
        if (t_size == 4) {
            float f = 0;
            std::memcpy(&f, data.data() + at + 4, 4);
            t = f;
        } else {
            std::memcpy(&t, data.data() + at + 4, 8);
        }
        std::snprintf(line, sizeof line, "%d,%.17g\n", id, t);
        out += line;
    }
    return out;
}

std::string normalized(const std::string& csv) {
    std::string out;
    char line[64];
    std::istringstream in(csv);
    for (std::string l; std::getline(in, l);) {
        const auto comma = l.find(',');
        std::snprintf(line, sizeof line, "%d,%.17g\n", std::atoi(l.c_str()), std::strtod(l.c_str() + comma + 1, nullptr));
        out += line;
    }
    return out;
}

}  // namespace lanecast::testing
