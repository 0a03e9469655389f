#pragma once
/// \file frame_timing.hpp
/// The timing loop of every engine that fills a Frame: the fill and lanecast::display are
/// timed together, as a host that wants the picture and the per-pixel hits pays for both.
#include "bench_util.hpp"

#include <lanecast/render.hpp>

namespace lanecast::bench {

/// The number of pixels (rays) of a view.
[[nodiscard]] inline double pixels(const ViewPlane& vp) { return double(vp.hres) * double(vp.vres); }

/// Times `fill(frame)` (returning whether it succeeded) followed by display(frame, vp.gamma,
/// ToneMap::max_to_one, threads) per iteration, then sets the rate counters for vp's pixels.
template <class Fill>
void time_frames(benchmark::State& st, Frame& frame, const ViewPlane& vp, int threads, Fill&& fill) {
    for (auto _ : st) {
        const bool ok = fill(frame);
        const Image8 image = display(frame, vp.gamma, ToneMap::max_to_one, threads);
        benchmark::DoNotOptimize(ok);
        benchmark::DoNotOptimize(image.rgb.data());
        benchmark::ClobberMemory();
    }
    set_rate_counters(st, pixels(vp));
}

}  // namespace lanecast::bench
