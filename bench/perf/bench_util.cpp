#include "bench_util.hpp"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string_view>

namespace lanecast::bench {

void set_rate_counters(benchmark::State& state, double rays_per_iter, double tests_per_iter, double bound) {
    const double iters = static_cast<double>(state.iterations());
    state.SetItemsProcessed(static_cast<std::int64_t>(iters * rays_per_iter));
    state.counters["rays/s"] = benchmark::Counter(iters * rays_per_iter, benchmark::Counter::kIsRate);
    if (tests_per_iter <= 0) return;
    state.counters["tests/s"] = benchmark::Counter(iters * tests_per_iter, benchmark::Counter::kIsRate);
    if (bound > 0)
        state.counters["limit_fraction"] = benchmark::Counter(iters * tests_per_iter / bound, benchmark::Counter::kIsRate);
}

namespace {
int failures = 0;
}  // namespace

const std::string& check_once(const std::string& key, const std::function<std::string()>& check) {
    static std::map<std::string, std::string> results;
    auto it = results.find(key);
    if (it == results.end()) {
        it = results.emplace(key, check()).first;
        if (!it->second.empty()) {
            ++failures;
            std::fprintf(stderr, "lanecast_bench: check failed: %s: %s\n", key.c_str(), it->second.c_str());
        }
    }
    return it->second;
}

int failed_checks() noexcept { return failures; }

bool skip_on_error(benchmark::State& state, const std::string& message) {
    if (message.empty()) return false;
    state.SkipWithError(message.c_str());
    return true;
}

benchmark::internal::Benchmark* add(const std::string& name, std::function<void(benchmark::State&)> fn) {
    return benchmark::RegisterBenchmark(name.c_str(), [fn = std::move(fn)](benchmark::State& s) { fn(s); })
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.1);
}

bool huge_enabled() {
    const char* huge = std::getenv("LANECAST_BENCH_HUGE");
    return huge != nullptr && std::string_view(huge) == "1";
}

}  // namespace lanecast::bench
