// The .npy files lanecast writes: a version 1.0 header, then packed little-endian records.
#include <lanecast/scenefile/hits_npy.hpp>
#include <lanecast/scenefile/npy.hpp>

#include <cstdint>
#include <cstring>
#include <limits>

namespace lanecast::scenefile {
namespace {

template <class T>
void pack(const std::int32_t* id, const T* t, std::size_t n, std::uint8_t* out) noexcept {
    for (std::size_t i = 0; i < n; ++i, out += 4 + sizeof(T)) {
        std::memcpy(out, &id[i], 4);  // records are packed: t is not aligned
        std::memcpy(out + 4, &t[i], sizeof(T));
    }
}

}  // namespace

std::string npy_header(std::string_view descr, std::span<const std::size_t> shape, std::size_t min_size) {
    std::string dict = "{'descr': " + std::string(descr) + ", 'fortran_order': False, 'shape': " +
                       npy_shape_text({shape.begin(), shape.end()}) + ", }";
    const std::size_t unpadded = 10 + dict.size() + 1;  // magic, version, length, dict, '\n'
    const std::size_t aligned = unpadded + (64 - unpadded % 64) % 64;
    dict.append((aligned > min_size ? aligned : min_size) - unpadded, ' ');
    dict += '\n';
    std::string header("\x93NUMPY\x01\x00", 8);
    header += static_cast<char>(dict.size() & 0xFF);
    header += static_cast<char>(dict.size() >> 8);
    return header + dict;
}

std::string npy_header(std::string_view descr, std::size_t rows, std::size_t min_size) {
    return npy_header(descr, std::span<const std::size_t>(&rows, 1), min_size);
}

std::size_t npy_header_reserve(std::string_view descr) {
    return npy_header(descr, std::numeric_limits<std::size_t>::max()).size();
}

std::string hits_npy_descr(std::size_t t_size) {
    return t_size == 4 ? "[('id', '<i4'), ('t', '<f4')]" : "[('id', '<i4'), ('t', '<f8')]";
}

void pack_hit_records(const std::int32_t* id, const float* t, std::size_t n, std::uint8_t* out) noexcept {
    pack(id, t, n, out);
}

void pack_hit_records(const std::int32_t* id, const double* t, std::size_t n, std::uint8_t* out) noexcept {
    pack(id, t, n, out);
}

std::string format_hits_npy(std::span<const std::int32_t> ids, std::span<const double> t,
                            std::span<const std::size_t> shape, bool single) {
    const std::size_t n = ids.size() < t.size() ? ids.size() : t.size();
    std::string file = npy_header(hits_npy_descr(single ? 4 : 8), shape);
    const std::size_t head = file.size();
    file.resize(head + n * (single ? 8 : 12));
    auto* out = reinterpret_cast<std::uint8_t*>(file.data() + head);
    if (!single) {
        pack(ids.data(), t.data(), n, out);
        return file;
    }
    for (std::size_t i = 0; i < n; ++i, out += 8) {  // float renders' t widened exactly: narrowing is exact
        const float f = static_cast<float>(t[i]);
        std::memcpy(out, &ids[i], 4);
        std::memcpy(out + 4, &f, 4);
    }
    return file;
}

}  // namespace lanecast::scenefile
