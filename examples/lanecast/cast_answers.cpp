// A chunk's rays through the kernel, and its answers in the output's format.
#include "cast_stream.hpp"

#include <lanecast/scenefile/hits_npy.hpp>
#include <lanecast/scenefile/rays_csv.hpp>

namespace lanecast::cli {

template <class T>
std::string answers_descr(const CastJob& job) {
    return job.query == Query::occluded ? "'|u1'" : scenefile::hits_npy_descr(sizeof(T));
}

template <class T>
void cast_chunk(const CastJob& job, CastChunk<T>& c) {
    const std::size_t n = c.count;
    c.t.resize(n), c.id.resize(n), c.occluded.resize(n);
    if (std::string err = cast_rows<T>(job.scene, job.query, c.rows.data(), n, c.columns,
                                       {c.t.data(), c.id.data(), c.occluded.data()});
        !err.empty()) {
        c.error = job.origin + ": cast: " + err;
        return;
    }
    const bool occlusion = job.query == Query::occluded;
    if (job.output == Format::npy) {
        if (occlusion) {
            c.out.assign(c.occluded.begin(), c.occluded.end());
            return;
        }
        c.out.resize(n * (4 + sizeof(T)));
        scenefile::pack_hit_records(c.id.data(), c.t.data(), n, reinterpret_cast<std::uint8_t*>(c.out.data()));
        return;
    }
    c.out.resize(n * scenefile::kMaxHitLine);
    char* p = c.out.data();
    if (occlusion) {
        for (std::size_t i = 0; i < n; ++i) *p++ = c.occluded[i] ? '1' : '0', *p++ = '\n';
    } else {
        for (std::size_t i = 0; i < n; ++i) p = scenefile::append_hit(p, c.id[i], static_cast<double>(c.t[i]));
    }
    c.out.resize(static_cast<std::size_t>(p - c.out.data()));
}

template std::string answers_descr<float>(const CastJob&);
template std::string answers_descr<double>(const CastJob&);
template void cast_chunk(const CastJob&, CastChunk<float>&);
template void cast_chunk(const CastJob&, CastChunk<double>&);

}  // namespace lanecast::cli
