// Global operator new/delete that count bytes (malloc_usable_size), for alloc_meter.hpp.
#include "alloc_meter.hpp"

#include <malloc.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace lanecast::bench {
namespace {
std::atomic<std::size_t> g_now{0}, g_peak{0};

void* counted(void* p) {
    if (p == nullptr) throw std::bad_alloc();
    const std::size_t now = g_now.fetch_add(malloc_usable_size(p), std::memory_order_relaxed) + malloc_usable_size(p);
    std::size_t peak = g_peak.load(std::memory_order_relaxed);
    while (now > peak && !g_peak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {}
    return p;
}
void uncounted(void* p) noexcept {
    if (p == nullptr) return;
    g_now.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
    std::free(p);
}
void* aligned(std::size_t n, std::align_val_t a) {
    const std::size_t al = std::size_t(a);
    return counted(std::aligned_alloc(al, (n + al - 1) / al * al + (n == 0 ? al : 0)));
}
}  // namespace

std::size_t allocated_now() noexcept { return g_now.load(); }
std::size_t allocated_peak() noexcept { return g_peak.load(); }
void reset_peak() noexcept { g_peak.store(g_now.load()); }

}  // namespace lanecast::bench

void* operator new(std::size_t n) { return lanecast::bench::counted(std::malloc(n == 0 ? 1 : n)); }
void* operator new[](std::size_t n) { return lanecast::bench::counted(std::malloc(n == 0 ? 1 : n)); }
void* operator new(std::size_t n, std::align_val_t a) { return lanecast::bench::aligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a) { return lanecast::bench::aligned(n, a); }
void operator delete(void* p) noexcept { lanecast::bench::uncounted(p); }
void operator delete[](void* p) noexcept { lanecast::bench::uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { lanecast::bench::uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { lanecast::bench::uncounted(p); }
void operator delete(void* p, std::align_val_t) noexcept { lanecast::bench::uncounted(p); }
void operator delete[](void* p, std::align_val_t) noexcept { lanecast::bench::uncounted(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { lanecast::bench::uncounted(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { lanecast::bench::uncounted(p); }
