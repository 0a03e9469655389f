#include "common/memory_budget.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include <sys/resource.h>
#include <unistd.h>

namespace lanecast::detail {
namespace {

constexpr std::size_t kMiB = std::size_t(1) << 20;

/// Field `index` (0-based) of /proc/self/statm, in bytes (0 when unreadable).
std::size_t statm_bytes(int index) noexcept {
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    if (f == nullptr) return 0;
    unsigned long long v[7] = {};
    const int got = std::fscanf(f, "%llu %llu %llu %llu %llu %llu %llu", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]);
    std::fclose(f);
    return got > index ? std::size_t(v[index]) * std::size_t(::sysconf(_SC_PAGESIZE)) : 0;
}

/// The first number in `path` ("max" or unreadable: false).
bool read_number(const char* path, std::size_t& out) noexcept {
    std::FILE* f = std::fopen(path, "r");
    if (f == nullptr) return false;
    unsigned long long v = 0;
    const bool ok = std::fscanf(f, "%llu", &v) == 1;
    std::fclose(f);
    out = std::size_t(v);
    return ok;
}

/// MemAvailable of /proc/meminfo in bytes.
bool mem_available(std::size_t& out) noexcept {
    std::FILE* f = std::fopen("/proc/meminfo", "r");
    if (f == nullptr) return false;
    char line[256];
    bool found = false;
    while (!found && std::fgets(line, sizeof line, f) != nullptr) {
        unsigned long long kb = 0;
        if (std::sscanf(line, "MemAvailable: %llu kB", &kb) == 1) out = std::size_t(kb) * 1024, found = true;
    }
    std::fclose(f);
    return found;
}

void tighten(MemoryBudget& b, std::size_t limit, std::size_t used, const char* source) noexcept {
    const std::size_t left = limit > used ? limit - used : 0;
    if (left < b.bytes) b.bytes = left, b.source = source;
}

}  // namespace

std::size_t MemoryBudget::reserve(int threads) const noexcept {
    if (std::strcmp(source, "RLIMIT_AS") == 0) return 32 * kMiB + std::size_t(threads > 0 ? threads : 1) * 72 * kMiB;
    return 32 * kMiB;
}

MemoryBudget available_memory() noexcept {
    MemoryBudget b{SIZE_MAX, "unlimited"};
    rlimit lim{};
    if (::getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
        tighten(b, std::size_t(lim.rlim_cur), statm_bytes(0), "RLIMIT_AS");
    if (::getrlimit(RLIMIT_DATA, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
        tighten(b, std::size_t(lim.rlim_cur), statm_bytes(5), "RLIMIT_DATA");
    std::size_t max = 0, current = 0;
    if (read_number("/sys/fs/cgroup/memory.max", max) && read_number("/sys/fs/cgroup/memory.current", current))
        tighten(b, max, current, "cgroup memory.max");
    if (std::size_t avail = 0; mem_available(avail)) tighten(b, avail, 0, "MemAvailable");
    return b;
}

}  // namespace lanecast::detail
