#pragma once
/// \file sanitized.hpp
/// Whether this is a sanitized build (kSanitized; every test program has tests/common on its
/// include path), and test sizes for one. Under AddressSanitizer+UBSan or ThreadSanitizer the kernel
/// runs 5–20× slower, and the few suites that render 10^5-sphere scenes unbinned, or the
/// chapter's opener through the packet path, took half of CI's sanitizer stage. Under a sanitizer
/// they run the same cases on smaller views and fewer rays: the sanitizers look for memory and
/// undefined-behaviour errors, which the code paths show at any size; the Release run keeps the
/// full sizes and the statistical bounds measured on them.
#include <lanecast/lanecast.hpp>

namespace lctest {

// gcc defines __SANITIZE_ADDRESS__ / __SANITIZE_THREAD__; clang answers __has_feature.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

/// `full` in a plain build; under a sanitizer `full / divisor`, at least 1.
[[nodiscard]] constexpr int sanitized_count(int full, int divisor = 4) noexcept {
    return kSanitized ? (full / divisor > 0 ? full / divisor : 1) : full;
}

/// `vp` in a plain build; under a sanitizer the same window (and view plane) in pixels twice as
/// large, a quarter as many: half the columns and rows, rounded up.
[[nodiscard]] inline lanecast::ViewPlane sanitized_view(lanecast::ViewPlane vp) noexcept {
    if constexpr (kSanitized) {
        vp.hres = (vp.hres + 1) / 2, vp.vres = (vp.vres + 1) / 2;
        vp.pixel_size *= 2;
    }
    return vp;
}

}  // namespace lctest
